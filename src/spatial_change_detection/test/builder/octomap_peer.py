"""What an octomap_server client sees, without octomap_msgs installed: Python classes of the real
octomap_msgs name generated from the compat definitions, and the leaves of a full (.ot) map body."""
import math
import os
import shutil
import struct
import sys

import genpy.generate_initpy
import genpy.generator
import rospkg

# The MD5 sums octomap_msgs's own generated code carries (its rosserial / ROS# bindings).
OCTOMAP_MSGS_MD5 = {
    "Octomap": "9a45536b45c5e409cd49f04bb2d9999f",
    "GetOctomap": "be9d2869d24fe40d6bc21ac21f6bb2c5",
    "BoundingBoxQuery": "93aa3d73b866f04880927745f4aab303",
}
TREE_MAX_KEY = 32768  # liboctomap's key of coordinate 0 (16 levels)
TREE_DEPTH = 16


def generate_octomap_msgs(workdir):
    """Generate the `octomap_msgs` Python package from octomap_compat_msgs's .msg/.srv files.

    :returns: the imported octomap_msgs module (with .msg and .srv)
    """
    rp = rospkg.RosPack()
    compat = rp.get_path("octomap_compat_msgs")
    definitions = os.path.join(workdir, "def")
    out = os.path.join(workdir, "py", "octomap_msgs")
    for kind in ("msg", "srv"):
        shutil.copytree(os.path.join(compat, kind), os.path.join(definitions, kind))
    search_path = {
        "octomap_msgs": [os.path.join(definitions, "msg")],
        "std_msgs": [os.path.join(rp.get_path("std_msgs"), "msg")],
        "geometry_msgs": [os.path.join(rp.get_path("geometry_msgs"), "msg")],
    }
    for kind, generator in (("msg", genpy.generator.MsgGenerator()), ("srv", genpy.generator.SrvGenerator())):
        files = sorted(os.path.join(definitions, kind, f) for f in os.listdir(os.path.join(definitions, kind)))
        if generator.generate_messages("octomap_msgs", files, os.path.join(out, kind), search_path) != 0:
            raise RuntimeError("genpy could not generate octomap_msgs/%s" % kind)
        genpy.generate_initpy.write_modules(os.path.join(out, kind))
    open(os.path.join(out, "__init__.py"), "w").close()
    sys.path.insert(0, os.path.dirname(out))
    import octomap_msgs.msg  # noqa: F401  (the generated package)
    import octomap_msgs.srv

    return octomap_msgs


def full_body_leaves(body, resolution):
    """Leaves of an OcTree full body (liboctomap writeData: per node a float32 log-odds, then a byte
    whose bit i says child i follows, depth first).

    :returns: list of (centre (x, y, z) [m], edge [m], log_odds)
    """
    leaves = []
    stack = [(0, (0, 0, 0))] if body else []  # (depth, first key per axis)
    pos = 0
    while stack:
        depth, first = stack.pop()
        (log_odds,) = struct.unpack_from("<f", body, pos)
        children = body[pos + 4]
        pos += 5
        size = 1 << (TREE_DEPTH - depth)
        if children == 0:
            centre = tuple((f + size / 2.0 - TREE_MAX_KEY) * resolution for f in first)
            leaves.append((centre, size * resolution, log_odds))
            continue
        half = size // 2
        # Depth first in child order: push in reverse so child 0 is read next.
        for i in reversed(range(8)):
            if children & (1 << i):
                stack.append((depth + 1, tuple(first[a] + half * ((i >> a) & 1) for a in range(3))))
    if pos != len(body):
        raise ValueError("full body has %d trailing bytes" % (len(body) - pos))
    return leaves


def logit(p):
    return math.log(p / (1.0 - p))
