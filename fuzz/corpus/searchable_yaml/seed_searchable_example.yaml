# Example searchable space: the box the detector and the octree builder look in [m].
frame_id: world
min: [-1.2, -0.8, 0.0]
max: [1.2, 0.8, 2.0]
