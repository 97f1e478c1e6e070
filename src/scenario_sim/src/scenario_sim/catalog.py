"""Sizes of the STAMINA objects (SPEC §6, dissertation §2.4 Tables 1 and 2), [L, W, H] in metres."""

SMALL_BOXES_M = {
    "06432_large": (0.594, 0.396, 0.314),
    "06432_small": (0.396, 0.297, 0.213),
    "06422": (0.594, 0.396, 0.214),
    "BNA20": (0.600, 0.400, 0.200),
    "ANC20": (0.400, 0.300, 0.200),
}

PALLETS_M = {
    "00081": (1.150, 0.800, 0.730),
    "63396": (1.200, 1.000, 0.910),
    "CCF75": (1.200, 1.000, 0.900),
    "CAF75": (1.200, 1.000, 0.900),
    "CCF60": (1.200, 1.000, 0.900),
    "16396": (1.130, 0.970, 0.860),
    "17306": (1.130, 0.970, 0.700),
}

# Defaults for shapes the scene may give without a size: a standing person, a STAMINA-like mobile
# manipulator (base plus folded arm).
DEFAULT_SIZES_M = {
    "person": (0.5, 0.3, 1.75),
    "robot": (0.9, 0.6, 1.4),
}

MODELS_BY_TYPE = {"small_box": SMALL_BOXES_M, "pallet": PALLETS_M}

OBJECT_TYPES = ("rack", "small_box", "pallet", "person", "robot", "obstacle", "box")
