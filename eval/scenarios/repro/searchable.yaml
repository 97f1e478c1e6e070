# Searchable space of the reproduction (shared format: min/max corners in frame_id) [m]:
# both shelf levels of the 2.4 m rack with a margin, from just above level 0's shelf to just
# under the evacuation slope; the floor in front of the rack is left out, as in the dissertation.
frame_id: world
min: [-1.25, -0.65, 0.36]
max: [1.25, 0.65, 1.40]
