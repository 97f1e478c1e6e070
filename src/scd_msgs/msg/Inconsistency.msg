# One cluster of cells where the target disagrees with the model.
uint8 EXCEEDING=0   # occupied in the target, free in the model (something new)
uint8 MISSING=1     # occupied in the model, free in the target (something gone)
uint8 kind

geometry_msgs/Point center   # [m] the object's estimated extent centre (detector default extent_center:
                             # middle of the bounds, bottom at the support); extent_center false:
                             # the volume-weighted mean of the cell centres
float64 volume               # summed cell volume [m^3]
geometry_msgs/Point min      # [m] axis-aligned bounds of the cells, grown over the object's surface the
                             # other recording did not see (detector extent_growth_max_m)
geometry_msgs/Point max
uint32 cell_count            # number of octree leaves in the cluster

# Regions mode only (empty in octree mode): the region that was violated.
string region_id             # key of the region under the regions namespace
string region_name           # human-readable name (e.g. a World Model object name)
