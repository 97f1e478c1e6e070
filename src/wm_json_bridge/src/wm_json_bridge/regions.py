"""Free/occupied regions for the detector's regions mode, generated from the World Model.

Every object (box, pallet, ...) becomes an *occupied* region: its bounding volume's axis-aligned
bounds in the model frame. Every container (rack level, floor area) minus the objects inside it
becomes a set of *free* regions: the container's volume is cut along every object face into a
grid of cells, the cells outside all objects are merged greedily into as few boxes as possible
(x runs first, then y, then z), so the free regions tile the empty space exactly without
overlapping each other or the objects. The output is the shared regions YAML format.

Regions are axis-aligned boxes in the model frame, so a container that is not axis-aligned in
the world (e.g. the tilted evacuation slope) gets no free regions (a warning says so): its
axis-aligned bounds would cover its neighbours and the objects on it.
"""

import itertools
from dataclasses import dataclass, field

from scd_common import rotations
from scd_common.boxes import Box



@dataclass
class RegionConfig:
    """Parameters of the region generation. Lengths [m]."""

    #: Node types that become occupied regions.
    object_types: list = field(default_factory=lambda: ["box", "pallet"])
    #: Node types whose remaining volume becomes free regions.
    container_types: list = field(default_factory=lambda: ["rack_level", "floor_area"])
    #: Every region is shrunk by this much on each face, so octree leaves on a box surface (which
    #: straddle the boundary) are not counted in the neighbouring free region [m].
    margin_m: float = 0.02
    #: Regions thinner than this on any axis after shrinking are dropped (slivers between boxes
    #: hold too few leaves to decide anything) [m].
    min_size_m: float = 0.04

    def validate(self):
        """Raises ValueError on a bad value."""
        if self.margin_m < 0:
            raise ValueError("margin_m must be >= 0, got %r" % self.margin_m)
        if self.min_size_m <= 0:
            raise ValueError("min_size_m must be > 0, got %r" % self.min_size_m)
        if set(self.object_types) & set(self.container_types):
            raise ValueError("a node type cannot be both object and container")


@dataclass
class Region:
    """One region in the model frame: centre and size [m], state 'free' or 'occupied'."""

    id: str
    name: str
    box: Box
    state: str
    #: World Model node the region stands for (object id, or the container of a free region).
    node_id: str = ""

    def to_yaml_dict(self):
        return {
            "name": self.name,
            "center": [round(v, 6) for v in self.box.center],
            "size": [round(v, 6) for v in self.box.size],
            "state": self.state,
        }


def generate_regions(model, config=None):
    """Occupied and free regions of a World Model.

    Returns ``(regions, warnings)``: regions in model order (objects then, per container, its
    free regions), and human-readable warnings about parts that could not be represented.
    """
    config = config or RegionConfig()
    config.validate()
    regions, warnings = [], []
    for node in model.of_type(config.object_types):
        if not node.has_volume:
            warnings.append("object %s has no bounding volume; no region" % node.id)
            continue
        box = model.world_aabb(node.id).grown(-config.margin_m)
        if _too_small(box, config):
            warnings.append("object %s is smaller than min_size_m after the margin" % node.id)
            continue
        regions.append(Region(node.id, describe(model, node.id), box, "occupied", node.id))
    for node in model.of_type(config.container_types):
        if not node.has_volume:
            continue
        if not rotations.is_axis_aligned(model.world_transform(node.id)[:3, :3]):
            warnings.append(
                "container %s is not axis-aligned in %s; no free regions for it"
                % (node.id, model.frame_id)
            )
            continue
        regions.extend(_free_regions(model, node, config))
    return regions, warnings


def regions_to_yaml_dict(model, regions):
    """The shared regions YAML document (``rosparam load`` compatible)."""
    return {
        "frame_id": model.frame_id,
        "regions": {r.id: r.to_yaml_dict() for r in regions},
    }


def describe(model, node_id):
    """Human-readable location of a node, e.g. 'box box_b1 on rack rack_r1 level 0'."""
    node = model.nodes[node_id]
    text = "%s %s" % (node.name, node.id)
    container = _container_of(model, node_id)
    if container is not None:
        text += " " + describe_container(model, container.id)
    return text


def describe_container(model, container_id):
    """'on rack R level L' for a rack level, 'in floor_area F' for other containers."""
    node = model.nodes[container_id]
    rack = model.ancestor_of_type(container_id, "rack")
    if node.name == "rack_level" and rack is not None:
        return "on rack %s level %s" % (rack.id, node.properties.get("level", node.id))
    return "in %s %s" % (node.name, node.id)


def _container_of(model, node_id):
    node = model.nodes[node_id]
    return model.nodes[node.parent] if node.parent is not None else None


def _free_regions(model, container, config):
    """Free boxes of one container, computed in the model frame (container is axis-aligned)."""
    outer = model.world_aabb(container.id)
    inner = []
    for oid in model.descendants(container.id):
        if model.nodes[oid].name in config.object_types and model.nodes[oid].has_volume:
            cut = outer.intersection(model.world_aabb(oid))
            if cut is not None:
                inner.append(cut)
    out = []
    for box in _subtract(outer, inner, config.min_size_m / 2.0):
        box = box.grown(-config.margin_m)
        if _too_small(box, config):
            continue
        rid = "%s_free_%d" % (container.id, len(out))
        name = "free space %s (%d)" % (describe_container(model, container.id), len(out))
        out.append(Region(rid, name, box, "free", container.id))
    return out


def _subtract(outer, holes, snap):
    """Tiles ``outer`` minus the union of ``holes`` with non-overlapping boxes (greedy merge).

    Cut planes closer than ``snap`` [m] are merged (objects' faces that nearly line up, a box a
    centimetre behind the shelf edge): otherwise they fragment the free space into slivers too
    thin to keep. A free box may then overlap an object by up to ``snap``; the region margin
    covers that.
    """
    cuts = []
    for axis in range(3):
        vals = []
        for h in holes:
            vals.extend((h.min[axis], h.max[axis]))
        cuts.append(_snapped_cuts(outer.min[axis], outer.max[axis], vals, snap))
    shape = [len(c) - 1 for c in cuts]

    def cell_box(i, j, k):
        return Box(
            (cuts[0][i], cuts[1][j], cuts[2][k]), (cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1])
        )

    free = {}
    for idx in itertools.product(*(range(n) for n in shape)):
        centre = cell_box(*idx).center
        free[idx] = not any(h.contains(centre) for h in holes)
    return [_merged_box(cuts, b) for b in _greedy_boxes(free, shape)]


def _snapped_cuts(lo, hi, values, snap):
    """Sorted cut positions in [lo, hi]: interior values within ``snap`` of a kept cut (or of the
    container's faces, which always stay) are dropped."""
    cuts = [lo]
    for v in sorted(values):
        if v - cuts[-1] >= snap and hi - v >= snap:
            cuts.append(v)
    cuts.append(hi)
    return cuts


def _greedy_boxes(free, shape):
    """Greedy meshing of the free cells: grow along x, then y, then z. Yields index ranges."""
    used = set()
    for k, j, i in itertools.product(range(shape[2]), range(shape[1]), range(shape[0])):
        if not free[(i, j, k)] or (i, j, k) in used:
            continue
        i1 = i
        while i1 + 1 < shape[0] and free[(i1 + 1, j, k)] and (i1 + 1, j, k) not in used:
            i1 += 1
        j1 = j
        while j1 + 1 < shape[1] and _row_free(free, used, range(i, i1 + 1), [j1 + 1], [k]):
            j1 += 1
        k1 = k
        while k1 + 1 < shape[2] and _row_free(
            free, used, range(i, i1 + 1), range(j, j1 + 1), [k1 + 1]
        ):
            k1 += 1
        used.update(itertools.product(range(i, i1 + 1), range(j, j1 + 1), range(k, k1 + 1)))
        yield (i, i1, j, j1, k, k1)


def _row_free(free, used, irange, jrange, krange):
    return all(free[c] and c not in used for c in itertools.product(irange, jrange, krange))


def _merged_box(cuts, b):
    i, i1, j, j1, k, k1 = b
    return Box(
        (cuts[0][i], cuts[1][j], cuts[2][k]), (cuts[0][i1 + 1], cuts[1][j1 + 1], cuts[2][k1 + 1])
    )


def _too_small(box, config):
    """True for a box the margin left empty (None) or thinner than min_size_m on an axis."""
    return box is None or any(s < config.min_size_m for s in box.size)
