# An octree builder's map nodes over what changed since its previous publication
# (scd_core/octree_delta.h): applied to the map of publication `changes.sequence - 1`, in
# header.frame_id, it gives the map of `changes.sequence` node for node (structure, log-odds,
# inner nodes), as decoding that octomap_full would, without the whole map.
# The octomap_changes message of the same publication: header (stamp of its map), resolution,
# sequence (from 1; a receiver that misses one waits for a full map) and full (true: the entries
# do not cover every change, and are empty; take the full map).
OctomapChanges changes
# Depth of the replaced cells: the tree depth (16) - 4, cubes of 16 x 16 x 16 leaves.
uint8 cell_depth
# Entry i replaces the map's node at depths[i] (<= cell_depth: a cell, or the pruned leaf that
# holds it) that holds the key (keys[3i], keys[3i+1], keys[3i+2]) (octomap OcTreeKey).
uint16[] keys
uint8[] depths
# Nodes of entry i's subtree in log_odds / child_masks, in pre-order; 0: unknown there (no node).
uint32[] node_counts
# Per node, in entry order: its log-odds, and which of its 8 children follow (bit c: child c).
float32[] log_odds
uint8[] child_masks
