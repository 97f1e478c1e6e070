"""Point-cloud maths for merging a bag into one cloud (ROS-free, numpy).

Lengths in metres; quaternions (x, y, z, w) as in geometry_msgs.
"""
import numpy as np
from scd_common.rotations import matrix_from_quaternion

# Voxel indices are packed into one int64 with 21 bits per axis: +-2^20 voxels per axis, i.e.
# +-10 km at 1 cm voxels, far beyond any warehouse.
_BITS = 21
_OFFSET = 1 << (_BITS - 1)


def transform_points(points: np.ndarray, translation, rotation_xyzw) -> np.ndarray:
    """Apply the rigid transform (translation [m], quaternion) to (N, 3) points."""
    rot = matrix_from_quaternion(rotation_xyzw)
    return points @ rot.T + np.asarray(translation, dtype=float)


def depth_to_points(depth_m: np.ndarray, fx: float, fy: float, cx: float, cy: float,
                    stride: int = 1, min_range_m: float = 0.0, max_range_m: float = np.inf) -> np.ndarray:
    """Back-project a depth image [m] with the pinhole model into optical-frame points (N, 3).

    Pixels that are 0, NaN or outside [min_range_m, max_range_m] are dropped; ``stride`` keeps
    every n-th row and column (a backdrop needs far fewer points than the sensor gives).
    """
    rows = np.arange(0, depth_m.shape[0], stride)
    cols = np.arange(0, depth_m.shape[1], stride)
    z = depth_m[np.ix_(rows, cols)].astype(np.float64)
    u, v = np.meshgrid(cols.astype(np.float64), rows.astype(np.float64))
    valid = np.isfinite(z) & (z > 0.0) & (z >= min_range_m) & (z <= max_range_m)
    z, u, v = z[valid], u[valid], v[valid]
    return np.stack([(u - cx) * z / fx, (v - cy) * z / fy, z], axis=1)


class VoxelAccumulator:
    """Voxel-grid filter fed in chunks: one point per occupied voxel, at the centroid of its points.

    Equivalent to PCL's VoxelGrid over the union of all chunks, with memory bounded by the
    number of occupied voxels rather than the number of input points.
    """

    def __init__(self, voxel_size_m: float):
        if not voxel_size_m > 0.0:
            raise ValueError(f"voxel_size_m must be > 0, got {voxel_size_m}")
        self.voxel_size_m = float(voxel_size_m)
        self._keys = np.zeros(0, dtype=np.int64)
        self._sums = np.zeros((0, 3))
        self._counts = np.zeros(0, dtype=np.int64)
        self.points_in = 0

    def _pack(self, points):
        idx = np.floor(points / self.voxel_size_m).astype(np.int64) + _OFFSET
        if idx.size and (idx.min() < 0 or idx.max() >= (1 << _BITS)):
            raise ValueError("points too far from the origin for this voxel size")
        return (idx[:, 0] << (2 * _BITS)) | (idx[:, 1] << _BITS) | idx[:, 2]

    def add(self, points: np.ndarray) -> None:
        """Add (N, 3) points [m]; non-finite rows are ignored."""
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        points = points[np.isfinite(points).all(axis=1)]
        self.points_in += len(points)
        if not len(points):
            return
        keys = np.concatenate([self._keys, self._pack(points)])
        sums = np.concatenate([self._sums, points])
        counts = np.concatenate([self._counts, np.ones(len(points), dtype=np.int64)])
        uniq, inverse = np.unique(keys, return_inverse=True)
        self._sums = np.stack([np.bincount(inverse, sums[:, k], len(uniq)) for k in range(3)], axis=1)
        self._counts = np.bincount(inverse, counts, len(uniq)).astype(np.int64)
        self._keys = uniq

    def __len__(self):
        return len(self._keys)

    def points(self) -> np.ndarray:
        """The filtered cloud, (M, 3) float32, one centroid per voxel."""
        if not len(self._keys):
            return np.zeros((0, 3), dtype=np.float32)
        return (self._sums / self._counts[:, None]).astype(np.float32)
