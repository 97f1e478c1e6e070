/**
 * @file bag_integration.h
 * @brief Builds an octree straight from a bag: depth images (or PointCloud2) + /tf + /tf_static,
 *        without a ROS master or playback (the build_octree CLI). Private to the CLI: its .cpp is
 *        the one place in scd_core that reads rosbag and message types; this header stays ROS-free.
 */
#ifndef SCD_CORE_CLI_BAG_INTEGRATION_H
#define SCD_CORE_CLI_BAG_INTEGRATION_H

#include <cstddef>
#include <functional>
#include <string>

#include <octomap/OcTree.h>

#include "scd_core/builder/fast_integrator.h"

namespace spatial_change_detection
{
namespace builder
{
/** Which topics to read (defaults: the OpenNI2 layout scenario_sim and record.launch write). */
struct BagSourceOptions
{
  std::string bag_path;
  std::string depth_topic = "/camera/depth_registered/image_raw";   ///< 16UC1 [mm] or 32FC1 [m]
  std::string info_topic = "/camera/depth_registered/camera_info";  ///< pinhole K of the depth image
  std::string cloud_topic;       ///< if set: read PointCloud2 from here instead of depth images
  std::string frame_id = "world";  ///< map frame; any tf chain from it to the sensor frame works
  int stride = 1;                ///< use every stride-th depth pixel in both directions
};

/** What integrateBag did with the bag's sensor messages. */
struct BagStats
{
  std::size_t frames = 0;      ///< depth images or clouds found
  std::size_t integrated = 0;  ///< of those, integrated
  std::size_t no_tf = 0;       ///< skipped: no transform to frame_id at the stamp
  std::size_t no_info = 0;     ///< skipped: depth image before any camera_info
  std::size_t bad = 0;         ///< skipped: unsupported encoding or malformed message
  double integrate_ms = 0.;    ///< total integration time [ms]
};

/** Called after each sensor message: (done, total). */
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

/**
 * Reads every /tf and /tf_static message into a tf buffer covering the whole bag, then integrates
 * each depth image (with the latest camera_info) or cloud at its header stamp.
 * @throws std::runtime_error if the bag cannot be opened or read.
 */
BagStats integrateBag(const BagSourceOptions& options, FastIntegrator& integrator, octomap::OcTree& tree,
                      const ProgressCallback& progress = nullptr);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_CLI_BAG_INTEGRATION_H
