# Targets of the octree builder part (octree_builder_node, build_octree CLI, tests, bench).
