# searchable_space_tool parameters (private, ~name). Lengths in metres.
frame_id: world                   # frame of the box (a loaded file's frame_id wins)
file: searchable_space.yaml       # default save/load path; loaded at start if it exists
file_dir: ""                      # ~save/~load reach only files in this directory; "" = the directory of file
initial_min_m: [-1.0, -1.0, 0.0]  # first corner when no file exists [m]
initial_max_m: [1.0, 1.0, 2.0]    # opposite corner [m]
handle_diameter_m: 0.08           # size of the two corner spheres [m]
