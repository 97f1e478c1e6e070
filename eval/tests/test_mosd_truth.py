"""Per-pixel ground truth of the real captures, on synthetic organised captures."""
import numpy as np

from scd_eval import mosd, real_bench
from scd_eval.geometry import Detection
from scd_eval.scoring import score_pair_rule

W, H = 40, 30


def capture(name, objects):
    """Table at z = 1.0 m; objects: {group: (rows, cols, z)} drawn in front of it."""
    v, u = np.mgrid[0:H, 0:W]
    z = np.full((H, W), 1.0)
    group = np.zeros((H, W), dtype=np.int64)
    for g, (rows, cols, depth) in objects.items():
        z[rows, cols] = depth
        group[rows, cols] = g
    xyz = np.column_stack([((u - W / 2) * z / 50.0).ravel(), ((v - H / 2) * z / 50.0).ravel(),
                           z.ravel()])
    return mosd.Capture(name, xyz, group.ravel())


def test_added_removed_unmoving_and_ambiguous_objects(monkeypatch):
    monkeypatch.setattr(mosd, "MIN_OBJECT_PIXELS", 10)
    stay = (slice(0, 10), slice(0, 10), 0.8)
    gone = (slice(0, 10), slice(20, 30), 0.8)
    new = (slice(15, 25), slice(0, 10), 0.7)
    model = capture("A", {2: stay, 3: gone, 4: (slice(15, 25), slice(20, 24), 0.8)})
    # Object 5: 3 of its 4 columns where model object 4 was (1 cm closer: unchanged), 1 new
    # column (changed): 25 % changed, ambiguous.
    target = capture("B", {2: stay, 6: new, 5: (slice(15, 25), slice(21, 25), 0.79)})
    t = mosd.pair_truth(model, target)
    assert [b.id for b in t.exceeding] == ["B:obj6"]
    assert [b.id for b in t.unmoving] == ["B:obj2"]
    assert "A:obj3" in [b.id for b in t.missing]
    # Model object 4 is partly gone too (its first column now shows the table behind): 25 %.
    assert [b.id for b in t.ambiguous] == ["B:obj5", "A:obj4"]
    box = t.exceeding[0]
    assert abs(box.min[2] - 0.7) < 1e-3 and abs(box.max[2] - 0.7) < 2e-3


def test_an_unmatched_detection_inside_an_ambiguous_object_is_not_counted():
    truth = mosd.MosdPairTruth()
    truth.ambiguous.append(mosd.Box("x", (0, 0, 0), (1, 1, 1)))
    inside = Detection("exceeding", (0.5, 0.5, 0.5), (0.4, 0.4, 0.4), (0.6, 0.6, 0.6))
    outside = Detection("exceeding", (2.0, 0.5, 0.5), (1.9, 0.4, 0.4), (2.1, 0.6, 0.6))
    score = score_pair_rule(truth, [inside, outside], 0.01, "one-to-one")["exceeding"]
    assert (score.tp, score.fp) == (0, 1)   # only the one outside counts


def test_a_detection_on_a_change_that_an_ambiguous_box_overlaps_is_a_match():
    # A cup moved by less than its width: the new cup is added, the old one only partly gone
    # (ambiguous), and their boxes overlap. The cluster on the new cup is the right answer.
    truth = mosd.MosdPairTruth()
    truth.exceeding.append(mosd.Box("new", (0.3, 0, 0), (1.3, 1, 1)))
    truth.ambiguous.append(mosd.Box("old", (0, 0, 0), (1, 1, 1)))
    on_both = Detection("exceeding", (0.8, 0.5, 0.5), (0.4, 0.1, 0.1), (1.2, 0.9, 0.9))
    score = score_pair_rule(truth, [on_both], 0.01, "one-to-one")["exceeding"]
    assert (score.tp, score.fp, score.fn) == (1, 0, 0)


def test_captures_sort_by_series_and_number_and_pair_consecutively_both_ways(tmp_path):
    names = ["test16", "learn9", "learn10", "learn17"]
    assert sorted(names, key=real_bench.capture_key) == ["learn9", "learn10", "learn17", "test16"]
    assert real_bench.consecutive_pairs(["a", "b", "c"]) == [("a", "b"), ("b", "c"), ("b", "a"), ("c", "b")]


def test_every_described_folder_of_captures_is_a_real_set(tmp_path):
    for folder, files in (("boxes", ["README.md", "learn1.pcd", "learn2.pcd"]),
                          ("undescribed", ["learn1.pcd", "learn2.pcd"]),
                          ("notes", ["README.md"])):
        (tmp_path / folder).mkdir()
        for f in files:
            (tmp_path / folder / f).write_text("")
    sets = real_bench.discover(str(tmp_path))
    assert [ds.name for ds in sets] == ["real/boxes", "real/boxes/all-pairs"]
    assert sets[0].pairs == [("learn1", "learn2"), ("learn2", "learn1")]
    assert all(ds.profile == "fixed-camera" for ds in sets)


def test_the_all_pairs_set_scores_every_ordered_pair_with_the_defaults_only(tmp_path):
    (tmp_path / "README.md").write_text("captures")
    for n in ("learn1", "learn2", "learn3"):
        (tmp_path / f"{n}.pcd").write_text("")
    ds = real_bench.all_pairs_dataset(str(tmp_path))
    assert len(ds.pairs) == 6 and len(set(ds.pairs)) == 6
    assert all(m != t for m, t in ds.pairs)
    assert [label for label, _ in ds.parameter_sets()] == [ds.parameter_sets()[0][0]]
    assert not ds.with_prototype and not ds.per_pair_table


def test_pinhole_intrinsics_are_recovered_from_the_points():
    # (The real captures give fx = fy = 525, cx = 319.5, cy = 239.5 to 1e-7.)
    from scd_eval.mosd_bag import depth_mm, fit_intrinsics
    c = capture("A", {2: (slice(0, 10), slice(0, 10), 0.8)})
    fx, fy, cx, cy = fit_intrinsics(c, W, H)
    assert abs(fx - 50.0) < 1e-6 and abs(fy - 50.0) < 1e-6
    assert abs(cx - W / 2) < 1e-6 and abs(cy - H / 2) < 1e-6
    assert depth_mm(c, W, H)[0, 0] == 800 and depth_mm(c, W, H)[20, 30] == 1000


def test_real_sets_pass_the_camera_position_to_every_detect_run(tmp_path):
    """The captures' sensor sits at the origin of their frame: every run (default and grid) gets
    --viewpoint 0,0,0 after --profile, which would otherwise reset it."""
    from scd_eval.tools import detect_args
    folder = tmp_path / "set"
    folder.mkdir()
    (folder / "README.md").write_text("captures")
    for n in ("a1", "a2"):
        (folder / f"{n}.pcd").write_text("")
    ds = real_bench.dataset(str(folder))
    for _, params in ds.parameter_sets():
        args = detect_args(params)
        assert args[:2] == ["--profile", "fixed-camera"]
        assert args[2:4] == ["--viewpoint", "0.0,0.0,0.0"]


def test_added_objects_side_by_side_are_one_group_and_apart_two(monkeypatch):
    monkeypatch.setattr(mosd, "MIN_OBJECT_PIXELS", 10)
    model = capture("A", {})
    touching = capture("B", {2: (slice(5, 15), slice(5, 10), 0.7), 3: (slice(5, 15), slice(10, 15), 0.7)})
    apart = capture("C", {2: (slice(5, 15), slice(5, 10), 0.7), 3: (slice(5, 15), slice(25, 30), 0.7)})
    t = mosd.pair_truth(model, touching)
    assert len(t.exceeding) == 2 and t.change_groups == {"exceeding": 1, "missing": 0}
    assert mosd.pair_truth(model, apart).change_groups["exceeding"] == 2
    assert mosd.pair_truth(touching, model).change_groups == {"exceeding": 0, "missing": 1}
