# What changed in an octree builder's map since its previous publication, sent with each map.
# header.stamp is the stamp of the map message it belongs to (octomap_full / octomap_binary),
# header.frame_id the map's frame.
std_msgs/Header header
# Leaf edge of the map [m].
float64 resolution
# Counts the builder's map publications from 1; a receiver that misses one (a gap) must compare
# the next map in full.
uint64 sequence
# True: `boxes` do not cover every change (first map, reset, ~clear_bbx, a sensor model change,
# clouds integrated while nobody listened); compare in full.
bool full
# Every leaf that appeared, vanished or changed value since the previous publication (in the old
# map or the new) lies inside one of these, in header.frame_id [m].
AxisAlignedBox[] boxes
