# Searchable space of the layout3 pair: the three levels of the 3.0 m rack [m].
frame_id: world
min: [-1.55, -0.65, 0.31]
max: [1.55, 0.65, 1.65]
