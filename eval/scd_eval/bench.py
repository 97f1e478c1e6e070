"""One data set through the pipeline: record every scenario, build its octree, detect every pair
under every parameter set, run the prototype, score. ROS-free apart from the tools it calls."""
import os
from dataclasses import dataclass, field

from . import grid
from .reports_in import load_detections, load_prototype, octree_resolution
from .scoring import score_pair_rule, total
from .truth import load_truth, pair_truth


@dataclass
class Recording:
    """One simulated scenario recording and what was built from it."""

    name: str
    scene: str
    seed: int
    bag: str = ""
    truth: str = ""
    octree: str = ""
    cloud: str = ""
    boxes: dict = field(default_factory=dict)


@dataclass
class DataSet:
    """What to run: scenarios (name -> scene YAML), ordered pairs of names, and how to record."""

    name: str
    scenes: dict
    pairs: list
    searchable: str = ""
    trajectory: str = "arm"
    frames: int = 20
    resolution: str = "qvga"
    seed_base: int = 0
    sim_args: tuple = ()
    octree_resolution_m: float = 0.0
    with_grid: bool = True
    # Octrees are built in the searchable box grown by this [m] (build_octree --crop-margin): the detector's tolerance ring
    # and registration need the surfaces just outside the compared space (a shelf top 1 cm
    # under the box's floor shifted 2 cm by a calibration error is otherwise cut off, and the
    # free cells above it look like a missing shelf).
    build_margin_m: float = 0.15
    with_prototype: bool = True
    crop: tuple = None          # prototype: world box to keep of the merged clouds
    noise_scale: float = 1.0    # > 1: noise and calibration error scaled up (noisy_sim)
    mode: str = "octree"        # "regions": regions from the model's truth vs target octree
    aisle: tuple = None         # regions mode: free aisle box (min, max) [m]
    floor_areas: tuple = ()     # regions mode: floor areas (min, max) [m], free but for pallets
    profile: str = ""           # detect --profile for every run ("" = the detector's defaults)
    grid_kind: str = "table9"   # "table9" (the dissertation's grid) or "real" (grid.real_grid)
    viewpoints: tuple = ()      # detect --viewpoint: the one static sensor position [m] if known
    per_pair_table: bool = True  # eval.md lists every pair (off for sets of hundreds of pairs)

    def parameter_sets(self):
        """[(label, params)] this set runs detect with: its default first."""
        return grid.parameter_sets(self.with_grid, self.profile, self.grid_kind, self.viewpoints)

    def steps(self):
        """Number of tool runs, for the progress bar."""
        n = len(self.scenes)
        per_pair = len(self.parameter_sets()) + (1 if self.with_prototype else 0)
        return 2 * n + (n if self.with_prototype else 0) + per_pair * len(self.pairs)


@dataclass
class PairResult:
    """Truth and detections of one ordered pair under every parameter set."""

    model: str
    target: str
    truth: object
    detections: dict = field(default_factory=dict)   # parameter label -> [Detection]
    prototype: list = None                            # [Detection] or None


def record(pipe, ds, tick):
    """{name: Recording}, simulating and building octrees (cached)."""
    recs = {}
    for i, (name, scene) in enumerate(sorted(ds.scenes.items())):
        rec = Recording(name, scene, ds.seed_base + i)
        rec.bag, rec.truth = pipe.simulate(scene, rec.seed, ds.trajectory, ds.frames,
                                           ds.resolution, ds.sim_args, ds.noise_scale)
        tick(f"{ds.name}: simulated {name}")
        margin = ("--crop-margin", str(ds.build_margin_m)) if ds.searchable else ()
        rec.octree = pipe.build_octree(rec.bag, ds.octree_resolution_m or None, ds.searchable, margin)
        tick(f"{ds.name}: octree {name}")
        if ds.with_prototype:
            rec.cloud = pipe.merged_pcd(rec.bag, ds.crop)
            tick(f"{ds.name}: merged cloud {name}")
        rec.boxes = load_truth(rec.truth)
        recs[name] = rec
    return recs


def detect_pairs(pipe, ds, recs, tick):
    """[PairResult] of every pair of ds under every parameter set (and the prototype)."""
    results = []
    for m, t in ds.pairs:
        pr = PairResult(m, t, pair_truth(recs[m].boxes, recs[t].boxes))
        regions = pipe.regions(recs[m].truth, ds.aisle, ds.floor_areas) if ds.mode == "regions" else None
        model = None if regions else recs[m].octree
        for label, params in ds.parameter_sets():
            path = pipe.detect(model, recs[t].octree, params, ds.searchable or None, regions)
            pr.detections[label] = load_detections(path)
            tick(f"{ds.name}: detect {m}->{t} {label}")
        add_prototype(pipe, ds, recs, pr, tick)
        results.append(pr)
    return results


def add_prototype(pipe, ds, recs, pr, tick):
    """Runs the prototype on the pair's clouds into pr.prototype, if the set runs it."""
    if ds.with_prototype:
        pr.prototype = load_prototype(pipe.prototype(recs[pr.model].cloud, recs[pr.target].cloud))
        tick(f"{ds.name}: prototype {pr.model}->{pr.target}")


def margin_m(recs):
    """One voxel: the octrees' leaf size [m] (all recordings of a set share it)."""
    sizes = {octree_resolution(r.octree) for r in recs.values()}
    if len(sizes) != 1:
        raise ValueError(f"recordings have different octree resolutions: {sorted(sizes)}")
    return sizes.pop()


def score_results(results, margin, rule="one-to-one"):
    """{label: {kind: ClassScore}} summed over pairs under a matching rule (scoring.RULES);
    'prototype' holds only exceeding."""
    labels = list(results[0].detections) if results else []
    out = {}
    for label in labels:
        per_pair = [score_pair_rule(r.truth, r.detections[label], margin, rule) for r in results]
        out[label] = {k: total([p[k] for p in per_pair]) for k in ("exceeding", "missing")}
    if results and results[0].prototype is not None:
        per_pair = [score_pair_rule(r.truth, r.prototype, margin, rule, kinds=("exceeding",))
                    for r in results]
        out["prototype"] = {"exceeding": total([p["exceeding"] for p in per_pair])}
    return out


def per_pair_scores(results, margin, label=grid.DEFAULT, rule="one-to-one"):
    """[(model, target, {kind: ClassScore})] of one parameter set, for the per-pair table."""
    return [(r.model, r.target, score_pair_rule(r.truth, r.detections[label], margin, rule))
            for r in results]


def scene_paths(directory, names):
    """{name: path} of scenario YAMLs named <name>.yaml in directory."""
    return {n: os.path.join(directory, f"{n}.yaml") for n in names}
