# All inconsistencies found in one detection cycle, in header.frame_id.
Header header

uint8 MODE_OCTREE=0    # target octree vs model octree
uint8 MODE_REGIONS=1   # target octree vs free/occupied regions
uint8 mode

string model_id    # what the target was compared with (model octree source or regions namespace)
string target_id   # the target octree's source

# The thresholds this cycle used.
float64 exceeding_ratio    # fraction 0..1
float64 missing_ratio      # fraction 0..1
float64 volume_threshold   # [m^3]
string algorithm           # "fast" or "thesis"

Inconsistency[] inconsistencies
