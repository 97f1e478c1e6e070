# Targets of the detector part (core library, detector_node, detect CLI, tests, bench).
