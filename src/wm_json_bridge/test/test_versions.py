"""World Model version files: never over an existing one, durable, readable; flat detections."""
import os
import stat

import pytest

from wm_json_bridge.detections import EXCEEDING, Detection
from wm_json_bridge.model import WorldModel
from wm_json_bridge.versions import apply_update, latest_version, write_version


def test_version_file_is_complete_and_readable_by_the_group_only(tmp_path, tiny):
    path = write_version(WorldModel.from_dict(tiny), str(tmp_path), "wm")
    assert latest_version(str(tmp_path), "wm") == (WorldModel.from_dict(tiny).version, path)
    assert WorldModel.load(path).nodes.keys() == WorldModel.from_dict(tiny).nodes.keys()
    assert stat.S_IMODE(os.stat(path).st_mode) == 0o640  # issue 12: planners' group reads, others not
    assert os.listdir(tmp_path) == [os.path.basename(path)]
    with pytest.raises(FileExistsError, match="exists already"):
        write_version(WorldModel.from_dict(tiny), str(tmp_path), "wm")


def test_a_racing_writer_s_version_is_never_overwritten(tmp_path, tiny, monkeypatch):
    model = WorldModel.from_dict(tiny)
    target = os.path.join(str(tmp_path), "wm.v%d.json" % model.version)
    real_fsync = os.fsync

    def other_writer_wins(fd):
        # Another bridge process creates the same version while ours is being synced.
        if not os.path.exists(target):
            with open(target, "w") as f:
                f.write("theirs")
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", other_writer_wins)
    with pytest.raises(FileExistsError):
        write_version(model, str(tmp_path), "wm")
    assert open(target).read() == "theirs"
    assert os.listdir(tmp_path) == [os.path.basename(target)]


def test_a_flat_exceeding_detection_still_becomes_a_node(tiny):
    model = WorldModel.from_dict(tiny)
    det = Detection(EXCEEDING, (1.0, 0.0, 0.4), 0.0, (0.9, -0.1, 0.4), (1.1, 0.1, 0.4))
    entry = apply_update(model, 7, {"type": "unknown_object"}, det)
    node = model.nodes[entry["object_id"]]
    assert node.height == pytest.approx(1e-3)
    assert model.world_aabb(node.id).center == pytest.approx((1.0, 0.0, 0.4))
