# Searchable space of the aisle pair: both racks, the floor pallets and the aisle in front,
# from 6 cm above the floor (floor cells left out) to 1.9 m [m].
frame_id: world
min: [-3.5, -1.5, 0.06]
max: [3.5, 0.65, 1.9]
