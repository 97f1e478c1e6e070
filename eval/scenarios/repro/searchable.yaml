# Searchable space of the reproduction (shared format: min/max corners in frame_id) [m]:
# both shelf levels of the 2.4 m rack with a margin, from just above level 0's shelf top
# (0.362 m) to just under the evacuation slope; the floor in front of the rack is left out.
frame_id: world
min: [-1.25, -0.65, 0.37]
max: [1.28, 0.68, 1.40]
