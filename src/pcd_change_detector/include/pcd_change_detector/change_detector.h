// The dissertation's prototype (section 4.2): spatial change detection between two point clouds.
// ROS-free: depends on PCL only.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcd_change_detector
{
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

/// All tunables of the prototype; the defaults are the values the dissertation reports.
struct Config
{
  /// Leaf size of the change-detection octree [m]. The dissertation gives no value; 1 cm keeps
  /// a box face inside one or two voxels of a Kinect-class sensor's noise at ~1 m.
  double resolution_m = 0.01;
  /// RANSAC plane segmentation: maximum iterations.
  int ransac_max_iterations = 100;
  /// RANSAC plane segmentation: inlier distance [m].
  double plane_distance_m = 0.01;
  /// A plane is kept only if it holds at least this fraction (0..1] of the difference cloud.
  double min_plane_fraction = 0.30;
  /// Euclidean clustering: two points closer than this are in one cluster [m].
  double cluster_tolerance_m = 0.10;
  /// Euclidean clustering: clusters with fewer / more points than these are dropped.
  int min_cluster_points = 1000;
  int max_cluster_points = 25000;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// One group of changed points: an exceeding object.
struct Cluster
{
  Cloud::Ptr points;
  double center[3];  ///< mean of the points [m]
  double min[3];     ///< axis-aligned bounds [m]
  double max[3];
  /// Volume of the axis-aligned bounding box [m^3] (a point cluster has no volume of its own).
  double boxVolume() const;
};

/// What each stage produced, for the summary.
struct Result
{
  std::size_t model_points = 0;       ///< finite points of the model cloud
  std::size_t target_points = 0;      ///< finite points of the target cloud
  std::size_t difference_points = 0;  ///< points in target voxels absent from the model
  std::vector<std::size_t> plane_sizes;  ///< inliers of every plane kept, in extraction order
  std::size_t plane_points = 0;       ///< points left after plane filtering and NaN removal
  std::vector<Cluster> clusters;      ///< kept clusters, largest first
};

/// Runs the whole prototype: octree change detection -> RANSAC planes -> NaN removal ->
/// Euclidean clustering. Throws std::invalid_argument for a bad config.
Result detectChanges(const Cloud& model, const Cloud& target, const Config& config);

/// Points of target that fall in octree voxels (leaf size resolution_m) the model does not have.
Cloud::Ptr differenceCloud(const Cloud& model, const Cloud& target, double resolution_m);

/// Keeps the points of the planes holding >= min_plane_fraction of cloud; returns their sizes.
Cloud::Ptr keepLargePlanes(const Cloud& cloud, const Config& config,
                           std::vector<std::size_t>* plane_sizes);

/// Euclidean clusters of cloud (NaN-free), largest first.
std::vector<Cluster> extractClusters(const Cloud& cloud, const Config& config);

/// The summary as JSON text; cluster_files[i] is where clusters[i] was written ("" if not).
std::string summaryJson(const Result& result, const Config& config, const std::string& model_path,
                        const std::string& target_path,
                        const std::vector<std::string>& cluster_files);

}  // namespace pcd_change_detector
