"""Running the pipeline's command-line tools, each step cached by content hash.

Steps: simulate (scenario_sim make_scenario) -> build_octree -> detect, plus the prototype
(pcd_change_detector) on merged clouds. Tools are found in the sourced catkin devel space.
A missing tool is a ToolError naming it: the bench never silently skips a step.
"""
import glob
import json
import os
import shutil
import subprocess
import sys

from .cache import Cache, file_hash, key_of, tree_hash

# The detect CLI's flag for each DetectorConfig field we vary (rosparam names, SPEC §3).
DETECT_FLAGS = {"exceeding_ratio": "--exceeding-ratio", "missing_ratio": "--missing-ratio",
                "volume_threshold_m3": "--volume-threshold", "tolerance_m": "--tolerance",
                "min_cells": "--min-cells", "min_extent_m": "--min-extent", "min_width_m": "--min-width",
                "free_max_probability": "--free-max-probability",
                "occupied_min_probability": "--occupied-min-probability"}


def detect_args(params):
    """detect's flags for {DetectorConfig field: value}; a "profile" goes first (it resets the
    others); "viewpoints_m" is a list of (x, y, z) [m], one --viewpoint each."""
    params = dict(params or {})
    args = ["--profile", params.pop("profile")] if "profile" in params else []
    for point in params.pop("viewpoints_m", ()):
        args += ["--viewpoint", ",".join(repr(float(c)) for c in point)]
    for name, value in sorted(params.items()):
        args += [DETECT_FLAGS[name], str(value) if isinstance(value, int) else repr(float(value))]
    return args


#: where scenario_sim bags carry registered depth (OpenNI2 layout)
DEPTH_TOPIC = "/camera/depth_registered/image_raw"


class ToolError(RuntimeError):
    """A tool that is missing or failed; the message says which and shows its stderr."""


def find_tool(package, name):
    """Absolute path of a catkin package's executable (devel or install space)."""
    try:
        out = subprocess.run(["catkin_find", "--first-only", "--libexec", package, name],
                             capture_output=True, text=True, check=False).stdout.strip()
    except FileNotFoundError as e:
        raise ToolError("catkin_find not found: source devel/setup.bash first") from e
    if not out or not os.access(out, os.X_OK):
        raise ToolError(f"{package}/{name} not found: build the workspace and source "
                        "devel/setup.bash (is the tool written yet?)")
    return out


def _local_libraries(binary):
    """Shared libraries a binary loads from outside the system dirs (our own .so files)."""
    out = subprocess.run(["ldd", binary], capture_output=True, text=True, check=False).stdout
    libs = []
    for line in out.splitlines():
        parts = line.split("=>")
        if len(parts) == 2 and parts[1].strip():
            path = parts[1].split("(")[0].strip()
            if path and not path.startswith(("/usr/", "/lib", "/opt/")) and os.path.exists(path):
                libs.append(path)
    return libs


def binary_identity(binary):
    """Hash of a binary and of our own libraries it loads (a rebuild changes it)."""
    return tree_hash([binary] + _local_libraries(binary))


def run(cmd, what, log_path=None, env=None):
    """Run cmd; ToolError with the last lines of stderr if it fails."""
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env)
    if log_path:
        with open(log_path, "w") as f:
            f.write(" ".join(cmd) + "\n--- stdout\n" + proc.stdout + "\n--- stderr\n" + proc.stderr)
    if proc.returncode != 0:
        tail = "\n".join((proc.stderr or proc.stdout).strip().splitlines()[-15:])
        raise ToolError(f"{what} failed (exit {proc.returncode}): {' '.join(cmd)}\n{tail}")
    return proc


class Pipeline:
    """The tools and the cache. Each method returns paths to (cached) outputs."""

    def __init__(self, cache_dir):
        self.cache = Cache(cache_dir)
        self._ids = {}

    def _tool(self, package, name):
        path = find_tool(package, name)
        if path not in self._ids:
            self._ids[path] = binary_identity(path)
        return path, self._ids[path]

    def _sim_identity(self):
        """make_scenario is a Python script: its identity is the scenario_sim sources."""
        import scenario_sim
        src = os.path.dirname(scenario_sim.__file__)
        here = os.path.dirname(os.path.abspath(__file__))
        return tree_hash(glob.glob(os.path.join(src, "*.py"))
                         + [os.path.join(here, "noisy_sim.py")])

    def simulate(self, scene, seed, trajectory="arm", frames=20, resolution="qvga",
                 extra_args=(), noise_scale=1.0):
        """(bag, truth) paths of a simulated recording of a scene YAML.

        noise_scale > 1 records through noisy_sim (noise and calibration error scaled up)."""
        exe = [find_tool("scenario_sim", "make_scenario")]
        if noise_scale != 1.0:
            exe = [sys.executable, "-m", "scd_eval.noisy_sim", "--scale", repr(noise_scale)]
        args = ["--trajectory", trajectory, "--frames", str(frames), "--resolution", resolution,
                "--seed", str(seed), "--quiet"] + list(extra_args)
        key = key_of(step="sim", tool=self._sim_identity(), scene=file_hash(scene), args=args,
                     noise_scale=noise_scale)

        def make(d):
            env = dict(os.environ, PYTHONPATH=os.pathsep.join(
                [os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                 os.environ.get("PYTHONPATH", "")]))
            run(exe + [scene, "--out", os.path.join(d, "rec.bag")] + args,
                f"make_scenario {os.path.basename(scene)}", os.path.join(d, "log.txt"), env)

        d = self.cache.produce("sim", key, make)
        return os.path.join(d, "rec.bag"), os.path.join(d, "rec_truth.yaml")

    def build_octree(self, bag, resolution_m=None, searchable=None, extra_args=()):
        """Path of the .ot octree built from a bag by build_octree."""
        exe, ident = self._tool("scd_core", "build_octree")
        args = list(extra_args)
        if resolution_m:
            args += ["--resolution", str(resolution_m)]
        inputs = {"bag": file_hash(bag)}
        if searchable:
            inputs["searchable"] = file_hash(searchable)
        key = key_of(step="octree", tool=ident, inputs=inputs, args=args)

        def make(d):
            cmd = [exe, "--bag", bag, "--out", os.path.join(d, "map.ot")] + args
            if searchable:
                cmd += ["--searchable", searchable]
            run(cmd, f"build_octree {bag}", os.path.join(d, "log.txt"))

        return os.path.join(self.cache.produce("octree", key, make), "map.ot")

    def detect(self, model, target, params=None, searchable=None, regions=None):
        """Path of detect's JSON for model/target octrees (model None in regions mode).

        params: {DetectorConfig field: value} to override (None = the detector's defaults).
        """
        exe, ident = self._tool("scd_core", "detect")
        args = detect_args(params)
        inputs = {"target": file_hash(target)}
        for name, path in (("model", model), ("searchable", searchable), ("regions", regions)):
            if path:
                inputs[name] = file_hash(path)
        key = key_of(step="detect", tool=ident, inputs=inputs, args=args)

        def make(d):
            cmd = [exe, "--target", target, "--json", os.path.join(d, "result.json")] + args
            cmd += ["--model", model] if model else []
            cmd += ["--searchable", searchable] if searchable else []
            cmd += ["--regions", regions] if regions else []
            run(cmd, "detect", os.path.join(d, "log.txt"))

        return os.path.join(self.cache.produce("detect", key, make), "result.json")

    def capture_bag(self, pcd, capture):
        """Path of a one-frame bag of an mOSD capture (mosd_bag.write_capture_bag)."""
        from .mosd_bag import write_capture_bag
        src = os.path.dirname(os.path.abspath(__file__))
        key = key_of(step="capture", tool=tree_hash([os.path.join(src, "mosd_bag.py"),
                                                     os.path.join(src, "mosd.py")]),
                     pcd=file_hash(pcd))

        def make(d):
            write_capture_bag(os.path.join(d, "rec.bag"), capture)

        return os.path.join(self.cache.produce("capture", key, make), "rec.bag")

    def regions(self, truth_path, aisle=None, floor_areas=()):
        """Path of a regions YAML made from a recording's truth (regions.regions_from_truth)."""
        import yaml

        from .regions import regions_from_truth, write_regions
        src = os.path.dirname(os.path.abspath(__file__))
        key = key_of(step="regions", tool=file_hash(os.path.join(src, "regions.py")),
                     truth=file_hash(truth_path), aisle=aisle, floor_areas=list(floor_areas))

        def make(d):
            with open(truth_path) as f:
                truth = yaml.safe_load(f)
            write_regions(os.path.join(d, "regions.yaml"), regions_from_truth(truth, aisle, floor_areas))

        return os.path.join(self.cache.produce("regions", key, make), "regions.yaml")

    def merged_pcd(self, bag, crop, leaf_m=0.01):
        """Path of a PCD of all depth frames of a bag merged in the world frame (cropped), by the
        region tool's merge_clouds: the same merge an operator uses as a backdrop."""
        import io

        import numpy as np
        from region_definition_tool import merge_clouds_main as merge_clouds
        from scd_common.pcd import write_pcd
        src = os.path.dirname(os.path.abspath(merge_clouds.__file__))
        ident = tree_hash(glob.glob(os.path.join(src, "*.py")))
        key = key_of(step="merge", tool=ident, bag=file_hash(bag), crop=crop, leaf=leaf_m)

        def make(d):
            config = merge_clouds.MergeConfig(
                bag=bag, output=os.path.join(d, "uncropped.pcd"), voxel_size_m=leaf_m,
                pixel_stride=1, max_range_m=100.0, depth_topics=[DEPTH_TOPIC])
            points = merge_clouds.merge(config, out=io.StringIO())
            os.unlink(config.output)
            if crop is not None:
                lo, hi = np.asarray(crop[0]), np.asarray(crop[1])
                points = points[np.all((points >= lo) & (points <= hi), axis=1)]
            write_pcd(os.path.join(d, "cloud.pcd"), points)

        return os.path.join(self.cache.produce("merge", key, make), "cloud.pcd")

    def prototype(self, model_pcd, target_pcd, extra_args=()):
        """Path of pcd_change_detector's summary JSON for two PCDs."""
        exe, ident = self._tool("pcd_change_detector", "pcd_change_detector")
        args = list(extra_args)
        key = key_of(step="proto", tool=ident, model=file_hash(model_pcd),
                     target=file_hash(target_pcd), args=args)

        def make(d):
            out = os.path.join(d, "clusters")
            run([exe, "--model", model_pcd, "--target", target_pcd, "--out-dir", out,
                 "--json", os.path.join(d, "summary.json")] + args, "pcd_change_detector",
                os.path.join(d, "log.txt"))
            shutil.rmtree(out, ignore_errors=True)   # the cluster PCDs are not needed here

        return os.path.join(self.cache.produce("proto", key, make), "summary.json")


def write_json(path, doc):
    """Pretty JSON, parent directories created."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(doc, f, indent=2, sort_keys=False)
        f.write("\n")
