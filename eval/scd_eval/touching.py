"""How many groups of touching changed objects a pair holds: about the most one-to-one matches a
detector of connected change can make (objects whose changed surfaces touch, within one voxel,
form one connected change and so one cluster, whose centre lies in one box)."""
import itertools

import numpy as np
from scipy.cluster.hierarchy import DisjointSet

_NEIGHBOURS = [d for d in itertools.product((-1, 0, 1), repeat=3) if d != (0, 0, 0)]


def connected_groups(pointsets, voxel_m):
    """Number of groups of the point sets (each (N, 3), metres) whose voxels (edge voxel_m)
    touch in the 26-neighbourhood, directly or through other sets."""
    owners = {}
    for i, pts in enumerate(pointsets):
        pts = pts[np.all(np.isfinite(pts), axis=1)]
        for key in set(map(tuple, np.floor(pts / voxel_m).astype(np.int64))):
            owners.setdefault(key, set()).add(i)
    groups = DisjointSet(range(len(pointsets)))
    for key, objs in owners.items():
        linked = set(objs)
        for d in _NEIGHBOURS:
            linked |= owners.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]), set())
        first, *rest = linked
        for o in rest:
            groups.merge(first, o)
    return len(groups.subsets())
