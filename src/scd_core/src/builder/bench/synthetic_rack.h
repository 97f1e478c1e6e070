/**
 * @file synthetic_rack.h
 * @brief Depth frames of rack scenes (posts, shelves, small boxes, floor, back wall), ray cast in
 *        C++ for the builder benchmark: realistic ray lengths and endpoint densities.
 */
#ifndef SCD_CORE_BENCH_SYNTHETIC_RACK_H
#define SCD_CORE_BENCH_SYNTHETIC_RACK_H

#include <vector>

#include <octomap/Pointcloud.h>

#include "scd_core/builder/depth_frame.h"

namespace bench
{
/** A camera frame: the cloud in the world frame and the sensor origin; rendered frames also keep their image. */
struct Frame
{
  octomap::Pointcloud points;
  octomap::point3d origin;
  std::vector<float> depth_m;  ///< z-depth per pixel, NaN = no return (empty for a real frame)
  spatial_change_detection::builder::DepthFrame image;  ///< points to depth_m (rebind after copying: view())

  /** The depth frame over this frame's own depth_m. */
  spatial_change_detection::builder::DepthFrame view() const
  {
    spatial_change_detection::builder::DepthFrame f = image;
    f.depth_m = depth_m.data();
    return f;
  }
};

/**
 * Renders frame i of n of a sideways sweep in front of the rack (58 x 45 deg FoV, 0.5-3.5 m,
 * axial noise 1.2 mm + 1.9 mm (z - 0.4)^2), points transformed to the world frame.
 */
Frame renderRackFrame(int width, int height, int i, int n);

/**
 * Frame i of n of a mobile robot's pass along an aisle: camera 1.1 m high, looking across the
 * aisle at a rack row whose face is 3 m away (0.6 m deep), a wall 4 m away behind it, floor;
 * 0.5-5 m range, same FoV and noise as renderRackFrame.
 */
Frame renderAisleFrame(int width, int height, int i, int n);

/** The aisle scene's rack row [m]: the searchable space of renderAisleFrame's frames. */
void aisleRackBox(octomap::point3d* lo, octomap::point3d* hi);
}  // namespace bench

#endif  // SCD_CORE_BENCH_SYNTHETIC_RACK_H
