"""sensor_msgs <-> numpy conversions (message classes only, no rospy node needed)."""
import numpy as np
from sensor_msgs.msg import PointCloud2, PointField

_FIELD_TYPES = {PointField.FLOAT32: "f4", PointField.FLOAT64: "f8"}


class ConversionError(ValueError):
    """A message cannot be converted (unsupported encoding or field layout)."""


def cloud_to_xyz(msg: PointCloud2) -> np.ndarray:
    """The finite x y z of a PointCloud2 as (N, 3) float64 [m, in msg.header.frame_id].

    Raises:
        ConversionError: x, y or z missing or not FLOAT32/FLOAT64.
    """
    fields = {f.name: f for f in msg.fields}
    names, formats, offsets = [], [], []
    endian = ">" if msg.is_bigendian else "<"
    for axis in ("x", "y", "z"):
        field = fields.get(axis)
        if field is None or field.datatype not in _FIELD_TYPES:
            raise ConversionError(f"cloud has no FLOAT32/FLOAT64 field {axis!r}")
        names.append(axis)
        formats.append(endian + _FIELD_TYPES[field.datatype])
        offsets.append(field.offset)
    dtype = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": msg.point_step})
    count = msg.width * msg.height
    if count == 0:
        return np.zeros((0, 3))
    rows = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(msg.height, msg.row_step)
    rows = rows[:, : msg.width * msg.point_step].copy()
    data = rows.view(dtype).reshape(-1)
    xyz = np.stack([data["x"], data["y"], data["z"]], axis=1).astype(np.float64)
    return xyz[np.isfinite(xyz).all(axis=1)]


def xyz_to_cloud(points: np.ndarray, header) -> PointCloud2:
    """An unorganised float32 x y z PointCloud2 with ``header`` (built without per-point packing)."""
    points = np.ascontiguousarray(np.asarray(points, dtype="<f4").reshape(-1, 3))
    msg = PointCloud2()
    msg.header = header
    msg.height = 1
    msg.width = points.shape[0]
    msg.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                  for i, n in enumerate("xyz")]
    msg.is_bigendian = False
    msg.point_step = 12
    msg.row_step = 12 * points.shape[0]
    msg.is_dense = True
    msg.data = points.tobytes()
    return msg


def depth_image_to_m(msg) -> np.ndarray:
    """A sensor_msgs/Image depth image as float64 metres (16UC1 is millimetres, 32FC1 metres).

    Raises:
        ConversionError: any other encoding.
    """
    encodings = {"16UC1": ("u2", 0.001), "mono16": ("u2", 0.001), "32FC1": ("f4", 1.0)}
    if msg.encoding not in encodings:
        raise ConversionError(f"depth encoding {msg.encoding!r} not supported (16UC1 or 32FC1)")
    code, scale = encodings[msg.encoding]
    dtype = np.dtype(code).newbyteorder(">" if msg.is_bigendian else "<")
    width_bytes = msg.width * dtype.itemsize
    raw = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(msg.height, msg.step)
    image = raw[:, :width_bytes].copy().view(dtype).reshape(msg.height, msg.width)
    return image.astype(np.float64) * scale
