#!/usr/bin/env python3
"""scenario_sim's Kinect noise model against real Kinect captures (mOSD), binned by depth:
the capture-to-capture depth difference on static table pixels and the table-plane residual,
next to the published Kinect v1 model. Writes results/sim_vs_real.md and results/sim_vs_real.png.

    export PATH=/usr/bin:$PATH; source devel/setup.bash
    /usr/bin/python3 eval/sim_vs_real.py [--out-dir eval/results]

Real: every consecutive pair of captures of each folder (one static camera pose per folder),
table pixels (label 1..9); plane residuals of each capture's table top, 4 px in from its borders.
Simulated: a floor seen from a fixed pose at 35 deg below the horizon (the mOSD table is seen
at about the same slant) from two heights, rendered through Scenario.render at VGA; dz between
seed 0 and seed 1 (two recordings of one device: the same fixed depth error, fresh per-frame
noise), without and with the per-recording calibration error.
"""
import argparse
import dataclasses
import glob
import os
import sys

import numpy as np
from scipy import ndimage

EVAL_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, EVAL_DIR)

from scd_eval import noise_check as nc  # noqa: E402
from scd_common.pcd import read_pcd_fields  # noqa: E402
from scd_eval.real_bench import REAL_DATA_DIR, capture_key  # noqa: E402

REAL_SETS = ("mosd", "mosd_stacked")
SHAPE = (480, 640)
TABLE_LABELS = (1, 9)
BORDER_PX = 4                  # mixed pixels at the table's edges and around objects
SIM_HEIGHTS_M = (0.5, 0.85)    # together they cover 0.55-3.5 m of depth
SIM_DEPRESSION_DEG = 35.0
FIT_SAMPLES = 20000


def log(msg):
    print(f"sim_vs_real: {msg}", file=sys.stderr, flush=True)


def read_capture(path):
    """(xyz (H*W, 3) [m], table mask) of an mOSD capture."""
    fields, _, _ = read_pcd_fields(path)
    xyz = np.column_stack([fields["x"], fields["y"], fields["z"]]).astype(float)
    label = fields["label"]
    return xyz, (label >= TABLE_LABELS[0]) & (label <= TABLE_LABELS[1])


class Pool:
    """Depths and values gathered over many frames, one list per quantity."""

    def __init__(self):
        self.data = {}

    def add(self, name, z, values):
        self.data.setdefault(name, ([], []))
        self.data[name][0].append(np.asarray(z, float))
        self.data[name][1].append(np.asarray(values, float))

    def get(self, name):
        z, v = self.data[name]
        return np.concatenate(z), np.concatenate(v)

    def stats(self, name):
        return nc.binned_stats(*self.get(name))

    def depths_in(self, name, lo, hi):
        z = self.get(name)[0]
        return z[(z >= lo) & (z < hi)]


def add_plane(pool, prefix, xyz, mask):
    """Plane residuals of the masked pixels, and their spatially correlated part."""
    normal, offset = nc.fit_plane(xyz[mask])
    r = nc.ray_residuals(xyz[mask], normal, offset)
    inlier = np.abs(r) < nc.MAX_CHANGE_M
    z = xyz[mask, 2]
    pool.add(f"{prefix}_plane", z[inlier], r[inlier])
    image = np.full(mask.size, np.nan)
    image[np.flatnonzero(mask)[inlier]] = r[inlier]
    image = image.reshape(SHAPE)
    low, _ = nc.split_scales(np.nan_to_num(image), np.isfinite(image))
    low = low.ravel()[mask]
    pool.add(f"{prefix}_plane_low", z[np.isfinite(low)], low[np.isfinite(low)])


def measure_real(pool, root):
    for name in REAL_SETS:
        paths = sorted(glob.glob(os.path.join(root, name, "*.pcd")), key=capture_key)
        log(f"real {name}: {len(paths)} captures")
        previous = None
        for path in paths:
            xyz, table = read_capture(path)
            top = ndimage.binary_erosion(table.reshape(SHAPE), iterations=BORDER_PX).ravel()
            add_plane(pool, "real", xyz, top & np.isfinite(xyz[:, 2]))
            if previous is not None:
                pool.add("real_dz", *nc.static_differences(previous[0][:, 2], xyz[:, 2],
                                                           previous[1], table))
            previous = (xyz, table)


def sim_pose(height_m):
    from scenario_sim.geometry import look_at_optical
    ahead = height_m / np.tan(np.radians(SIM_DEPRESSION_DEG))
    return look_at_optical([0.0, -2.0, height_m], [0.0, -2.0 - ahead, 0.0])


def sim_frames(seed, calibration_error, noise):
    """{height: xyz (H*W, 3), NaN where no reading} of one recording from each fixed pose."""
    from scenario_sim.camera import pixel_rays
    from scd_common.rotations import invert_transform as invert
    from scenario_sim.scenario import Scenario, ScenarioConfig
    from scenario_sim.scene import parse_scene
    from scenario_sim.trajectory import TrajectorySample

    # Scenario needs a rack to build its trajectory around; this one stands behind the camera,
    # so every pixel is the floor.
    scene = parse_scene({"objects": [{"id": "rack_r1", "type": "rack"}]})
    cfg = ScenarioConfig(resolution="vga", seed=seed, calibration_error=calibration_error,
                         noise=noise)
    scenario = Scenario(scene, cfg)
    base_from_arm = cfg.robot.static_transforms()[0][2]
    rays = pixel_rays(scenario.camera).reshape(-1, 3)
    out = {}
    for h in SIM_HEIGHTS_M:
        arm_from_ee = invert(base_from_arm) @ sim_pose(h) @ invert(cfg.robot.ee_from_optical())
        frame = scenario.render(TrajectorySample(0.0, np.eye(4), arm_from_ee))
        z = frame.depth_mm.ravel() / 1000.0
        out[h] = rays * np.where(z > 0, z, np.nan)[:, None]
    return out


def measure_sim(pool, temporal_per_m):
    """dz of the default model without and with the calibration error, without the lateral
    jitter, and with the temporal noise alone: N(0, temporal_per_m z^2) per frame, no fixed
    error, no lateral jitter."""
    from scenario_sim.noise import DepthNoiseConfig
    default = DepthNoiseConfig()
    no_lateral = dataclasses.replace(default, lateral_sigma_px=0.0)
    runs = {"sim_dz": (False, default), "sim_dz_calib": (True, default),
            "sim_dz_nolateral": (False, no_lateral),
            "sim_dz_proposed": (False, dataclasses.replace(
                no_lateral, axial_a_m=0.0, axial_b_per_m=0.0, temporal_per_m=temporal_per_m))}
    for name, (calib, noise) in runs.items():
        log(f"sim {name}: rendering seeds 0 and 1")
        a, b = sim_frames(0, calib, noise), sim_frames(1, calib, noise)
        for h in SIM_HEIGHTS_M:
            za, zb = a[h][:, 2], b[h][:, 2]
            pool.add(name, *nc.static_differences(za, zb, np.isfinite(za), np.isfinite(zb)))
            if name == "sim_dz":
                add_plane(pool, "sim", a[h], np.isfinite(za))


def temporal_fits(pool):
    """Per bin, (c, static sigma): the c of a per-capture noise N(0, c z^2) that gives the real dz
    std through scenario_sim's own quantisation, and the sigma of a capture-invariant error that
    the real plane residual leaves beside it and the quantisation."""
    from scenario_sim.noise import DepthNoiseConfig, depth_to_mm, quantise_disparity
    cfg = DepthNoiseConfig()

    def quantise(z):
        return depth_to_mm(quantise_disparity(cfg, z)) / 1000.0

    rng = np.random.default_rng(0)
    out = []
    for dz, plane in zip(pool.stats("real_dz"), pool.stats("real_plane")):
        if np.isnan(dz.std):
            out.append((float("nan"), float("nan")))
            continue
        z = pool.depths_in("real_dz", dz.lo, dz.hi)
        z = rng.choice(z, min(FIT_SAMPLES, len(z)), replace=False)
        # The measured depths sit on disparity levels; the true ones anywhere between.
        z = z + (rng.random(len(z)) - 0.5) * nc.kinect_depth_step(z)
        c = nc.fit_temporal_coeff(z, dz.std, quantise, rng)
        q = float(np.mean(nc.kinect_depth_step(z)))
        temporal = c * float(np.mean(z ** 2))
        out.append((c, float(np.sqrt(max(plane.std ** 2 - temporal ** 2 - q ** 2 / 12, 0.0)))))
    return out


def mm(v):
    return "–" if np.isnan(v) else f"{1000 * v:.2f}"


def pct(v):
    return "–" if np.isnan(v) else f"{100 * v:.0f} %"


def num(v):
    return "–" if np.isnan(v) else f"{v:.2f}"


def report(pool, fits, proposed, path):
    s = {k: pool.stats(k) for k in pool.data}
    from scenario_sim.noise import DepthNoiseConfig
    real_z = pool.get("real_plane")[0]
    lines = [
        "# Simulated vs real Kinect depth noise",
        "",
        "Written by `eval/sim_vs_real.py` (regenerate: `export PATH=/usr/bin:$PATH; source "
        "devel/setup.bash; /usr/bin/python3 eval/sim_vs_real.py`).",
        "",
        "Real: mOSD captures (`mosd/`, `mosd_stacked/`, one static Kinect pose per folder); dz "
        "over every consecutive pair, on pixels that are table in both, finite in both, "
        "|dz| < 5 cm; plane: a robust least-squares plane per capture through its table top "
        f"({BORDER_PX} px in from the edges), residual along the ray. Sim: `scenario_sim` "
        "default `DepthNoiseConfig`, VGA, a floor seen 35 deg below the horizon from "
        f"{' and '.join(f'{h:g}' for h in SIM_HEIGHTS_M)} m height through `Scenario.render`; dz "
        "between seed 0 and seed 1 (two recordings of one device, device seed 0: the same fixed "
        "depth error, fresh per-frame noise, like two frames of one recording), "
        "without and with the per-recording calibration error. Kinect model: sigma_z = 1.425e-3 "
        "z^2 m at the bin centre (Khoshelham & Elberink, Sensors 12 (2012) 1437). All in mm; "
        "std = standard deviation; – = no data (the real table spans "
        f"{real_z.min():.2f}-{real_z.max():.2f} m).",
        "",
        "| depth bin [m] | real static dz std | sim static dz std (no calib. error) | sim static "
        "dz std (with calib. error) | real plane residual std | sim plane residual std | "
        "Kinect model sigma_z |",
        "|---|---|---|---|---|---|---|",
    ]
    for k, b in enumerate(s["real_dz"]):
        centre = (b.lo + b.hi) / 2
        lines.append(f"| {b.lo:g}-{b.hi:g} | {mm(b.std)} | {mm(s['sim_dz'][k].std)} | "
                     f"{mm(s['sim_dz_calib'][k].std)} | {mm(s['real_plane'][k].std)} | "
                     f"{mm(s['sim_plane'][k].std)} | {mm(nc.kinect_sigma_z(centre))} |")
    lines += [
        "",
        "Details (real / sim where two numbers):",
        "",
        "- mean depth [m] and pixel count of the bin's dz pixels;",
        "- median \\|dz\\| and the share of pixels with dz = 0 (same disparity level in both "
        "captures), sim without the calibration error;",
        "- sim dz std with the lateral jitter off / with the temporal noise alone "
        "(`axial_a_m=0, axial_b_per_m=0, temporal_per_m=c_t, lateral_sigma_px=0`, c_t = "
        f"{1000 * proposed:.2f}e-3 /m, the median of the per-bin fits; the default "
        f"`temporal_per_m` is {1000 * DepthNoiseConfig().temporal_per_m:.2f}e-3 /m);",
        "- the spatially correlated part of the plane residual: std of its 15 px box mean;",
        "- the depth quantisation as c in step = c z^2 [1e-3 /m] (Kinect 2.85; scenario_sim "
        "1 / (8 f b) = 2.89);",
        "- from the real data: c_t [1e-3 /m] of a per-capture noise N(0, c_t z^2) that gives the "
        "real dz std through scenario_sim's quantisation, and the sigma of a capture-invariant "
        "error the real plane residual leaves beside it (sqrt(residual^2 - temporal^2 - "
        "step^2 / 12)).",
        "",
        "| depth bin [m] | mean depth | n dz | median \\|dz\\| | dz = 0 | sim dz std: no "
        "lateral jitter / proposed | plane residual, correlated part | step c | fitted temporal "
        "c_t | static sigma left |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k, b in enumerate(s["real_dz"]):
        sim = s["sim_dz"][k]
        c_t, static = fits[k]
        steps = [1000 * nc.step_constant(pool.depths_in(f"{p}_plane", b.lo, b.hi))
                 for p in ("real", "sim")]
        lines.append(
            f"| {b.lo:g}-{b.hi:g} | {num(b.z_mean)} / {num(sim.z_mean)} | {b.n} / {sim.n} | "
            f"{mm(b.median_abs)} / {mm(sim.median_abs)} | "
            f"{pct(b.zero_fraction)} / {pct(sim.zero_fraction)} | "
            f"{mm(s['sim_dz_nolateral'][k].std)} / {mm(s['sim_dz_proposed'][k].std)} | "
            f"{mm(s['real_plane_low'][k].std)} / "
            f"{mm(s['sim_plane_low'][k].std)} | {num(steps[0])} / {num(steps[1])} | "
            f"{num(1000 * c_t)} | {mm(static)} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def plot(pool, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    curves = (("real_dz", "real static dz", "C0", "o-"), ("sim_dz", "sim static dz", "C1", "o-"),
              ("sim_dz_calib", "sim static dz, calib. error", "C1", "o:"),
              ("real_plane", "real plane residual", "C0", "s--"),
              ("sim_plane", "sim plane residual", "C1", "s--"),
              ("sim_dz_proposed", "sim static dz, temporal noise alone", "C2", "o-"))
    for name, label, colour, style in curves:
        st = [b for b in pool.stats(name) if not np.isnan(b.std)]
        ax.plot([b.z_mean for b in st], [1000 * b.std for b in st], style, color=colour,
                label=f"{label} (std)")
    z = np.linspace(0.5, 3.5, 100)
    ax.plot(z, 1000 * nc.kinect_sigma_z(z), "k-", label="Kinect sigma_z = 1.425e-3 z² (K&E 2012)")
    ax.plot(z, 1000 * nc.kinect_depth_step(z), "k:", label="one disparity step 2.85e-3 z²")
    ax.set(yscale="log", xlabel="depth [m]", ylabel="std [mm]",
           title="Kinect depth noise: real (mOSD) vs scenario_sim")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out-dir", default=os.path.join(EVAL_DIR, "results"))
    p.add_argument("--data-root", default=REAL_DATA_DIR, help="folder holding mosd/ etc.")
    args = p.parse_args(argv)
    pool = Pool()
    measure_real(pool, args.data_root)
    log("fitting the temporal noise")
    fits = temporal_fits(pool)
    proposed = float(np.nanmedian([c for c, _ in fits]))
    measure_sim(pool, proposed)
    md, png = (os.path.join(args.out_dir, f"sim_vs_real.{e}") for e in ("md", "png"))
    report(pool, fits, proposed, md)
    plot(pool, png)
    log(f"wrote {md}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
