// The prototype's pipeline. Kept in one translation unit on purpose: PCL's templates are slow to
// compile, and the stages are short.
#include "pcd_change_detector/change_detector.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <pcl/filters/extract_indices.h>
#include <pcl/common/point_tests.h>
#include <pcl/filters/filter.h>
#include <pcl/octree/octree_pointcloud_changedetector.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace pcd_change_detector
{
namespace
{
void require(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("pcd_change_detector config: " + what);
}

std::size_t finiteCount(const Cloud& cloud)
{
  return static_cast<std::size_t>(std::count_if(cloud.begin(), cloud.end(),
                                                [](const Point& p) { return pcl::isFinite(p); }));
}

// Bounds of the finite points of both clouds [m]; false if there are none.
bool commonBounds(const Cloud& a, const Cloud& b, double lo[3], double hi[3])
{
  bool any = false;
  for (const Cloud* cloud : { &a, &b })
    for (const Point& p : *cloud)
    {
      if (!pcl::isFinite(p))
        continue;
      const double v[3] = { p.x, p.y, p.z };
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = any ? std::min(lo[k], v[k]) : v[k];
        hi[k] = any ? std::max(hi[k], v[k]) : v[k];
      }
      any = true;
    }
  return any;
}

Cloud::Ptr extract(const Cloud::ConstPtr& cloud, const pcl::PointIndices::Ptr& indices,
                   bool negative)
{
  pcl::ExtractIndices<Point> extractor;
  extractor.setInputCloud(cloud);
  extractor.setIndices(indices);
  extractor.setNegative(negative);
  Cloud::Ptr out(new Cloud);
  extractor.filter(*out);
  return out;
}

Cluster describe(const Cloud& cloud, const pcl::PointIndices& indices)
{
  Cluster cluster;
  cluster.points.reset(new Cloud(cloud, indices.indices));
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (int a = 0; a < 3; ++a)
  {
    cluster.min[a] = std::numeric_limits<double>::infinity();
    cluster.max[a] = -std::numeric_limits<double>::infinity();
  }
  for (const Point& p : *cluster.points)
  {
    const double v[3] = { p.x, p.y, p.z };
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += v[a];
      cluster.min[a] = std::min(cluster.min[a], v[a]);
      cluster.max[a] = std::max(cluster.max[a], v[a]);
    }
  }
  const double n = static_cast<double>(cluster.points->size());
  for (int a = 0; a < 3; ++a)
    cluster.center[a] = sum[a] / n;
  return cluster;
}

std::string jsonString(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string jsonVector(const double v[3])
{
  std::ostringstream os;
  os << std::setprecision(9) << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return os.str();
}
}  // namespace

void Config::validate() const
{
  require(resolution_m > 0.0, "resolution_m must be > 0 [m]");
  require(ransac_max_iterations > 0, "ransac_max_iterations must be > 0");
  require(plane_distance_m > 0.0, "plane_distance_m must be > 0 [m]");
  require(min_plane_fraction > 0.0 && min_plane_fraction <= 1.0,
          "min_plane_fraction must be in (0, 1]");
  require(cluster_tolerance_m > 0.0, "cluster_tolerance_m must be > 0 [m]");
  require(min_cluster_points >= 1, "min_cluster_points must be >= 1");
  require(max_cluster_points >= min_cluster_points,
          "max_cluster_points must be >= min_cluster_points");
}

double Cluster::boxVolume() const
{
  return (max[0] - min[0]) * (max[1] - min[1]) * (max[2] - min[2]);
}

Cloud::Ptr differenceCloud(const Cloud& model, const Cloud& target, double resolution_m)
{
  // Octree2BufBase keeps the model in one buffer and the target in the other; new leaves are
  // those of the target buffer that the model buffer lacks.
  pcl::octree::OctreePointCloudChangeDetector<Point> octree(resolution_m);
  // The box must cover both clouds before the first point goes in: when PCL grows the root to
  // fit a new point, leaves made before the growth lose their "seen in the model" mark and an
  // unchanged cloud then reports a row of new points.
  double lo[3], hi[3];
  if (!commonBounds(model, target, lo, hi))
    return Cloud::Ptr(new Cloud);
  octree.defineBoundingBox(lo[0], lo[1], lo[2], hi[0] + resolution_m, hi[1] + resolution_m,
                           hi[2] + resolution_m);
  Cloud::ConstPtr model_ptr(new Cloud(model));
  Cloud::ConstPtr target_ptr(new Cloud(target));
  octree.setInputCloud(model_ptr);
  octree.addPointsFromInputCloud();
  octree.switchBuffers();
  octree.setInputCloud(target_ptr);
  octree.addPointsFromInputCloud();
  pcl::Indices new_points;
  octree.getPointIndicesFromNewVoxels(new_points);
  return Cloud::Ptr(new Cloud(target, new_points));
}

Cloud::Ptr keepLargePlanes(const Cloud& cloud, const Config& config,
                           std::vector<std::size_t>* plane_sizes)
{
  // The 30 % is of the whole difference cloud, not of what is left, as in the dissertation: a
  // plane that small is outlier noise, and once one fails, every later one would too.
  const double min_inliers = config.min_plane_fraction * static_cast<double>(cloud.size());
  pcl::SACSegmentation<Point> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(config.ransac_max_iterations);
  seg.setDistanceThreshold(config.plane_distance_m);

  Cloud::Ptr kept(new Cloud);
  Cloud::Ptr remaining(new Cloud(cloud));
  while (remaining->size() >= 3 && static_cast<double>(remaining->size()) >= min_inliers)
  {
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coefficients;
    seg.setInputCloud(remaining);
    seg.segment(*inliers, coefficients);
    if (inliers->indices.empty() || static_cast<double>(inliers->indices.size()) < min_inliers)
      break;
    *kept += *extract(remaining, inliers, false);
    if (plane_sizes)
      plane_sizes->push_back(inliers->indices.size());
    remaining = extract(remaining, inliers, true);
  }
  return kept;
}

std::vector<Cluster> extractClusters(const Cloud& cloud, const Config& config)
{
  std::vector<Cluster> clusters;
  if (cloud.empty())
    return clusters;
  Cloud::Ptr input(new Cloud(cloud));
  pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
  tree->setInputCloud(input);
  pcl::EuclideanClusterExtraction<Point> ec;
  ec.setClusterTolerance(config.cluster_tolerance_m);
  ec.setMinClusterSize(config.min_cluster_points);
  ec.setMaxClusterSize(config.max_cluster_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(input);
  std::vector<pcl::PointIndices> groups;
  ec.extract(groups);
  for (const pcl::PointIndices& group : groups)
    clusters.push_back(describe(*input, group));
  std::sort(clusters.begin(), clusters.end(), [](const Cluster& a, const Cluster& b) {
    return a.points->size() > b.points->size();
  });
  return clusters;
}

Result detectChanges(const Cloud& model, const Cloud& target, const Config& config)
{
  config.validate();
  Result result;
  result.model_points = finiteCount(model);
  result.target_points = finiteCount(target);
  Cloud::Ptr difference = differenceCloud(model, target, config.resolution_m);
  result.difference_points = difference->size();
  Cloud::Ptr planes = keepLargePlanes(*difference, config, &result.plane_sizes);
  // No plane big enough: the dissertation declares the clouds equal and stops here.
  if (result.plane_sizes.empty())
    return result;
  Cloud::Ptr finite(new Cloud);
  pcl::Indices unused;
  pcl::removeNaNFromPointCloud(*planes, *finite, unused);
  result.plane_points = finite->size();
  result.clusters = extractClusters(*finite, config);
  return result;
}

std::string summaryJson(const Result& result, const Config& config, const std::string& model_path,
                        const std::string& target_path,
                        const std::vector<std::string>& cluster_files)
{
  std::ostringstream os;
  os << std::setprecision(9) << "{\n  \"model\": " << jsonString(model_path)
     << ",\n  \"target\": " << jsonString(target_path) << ",\n  \"config\": {"
     << "\"resolution_m\": " << config.resolution_m
     << ", \"ransac_max_iterations\": " << config.ransac_max_iterations
     << ", \"plane_distance_m\": " << config.plane_distance_m
     << ", \"min_plane_fraction\": " << config.min_plane_fraction
     << ", \"cluster_tolerance_m\": " << config.cluster_tolerance_m
     << ", \"min_cluster_points\": " << config.min_cluster_points
     << ", \"max_cluster_points\": " << config.max_cluster_points << "},\n"
     << "  \"model_points\": " << result.model_points
     << ",\n  \"target_points\": " << result.target_points
     << ",\n  \"difference_points\": " << result.difference_points << ",\n  \"plane_sizes\": [";
  for (std::size_t i = 0; i < result.plane_sizes.size(); ++i)
    os << (i ? ", " : "") << result.plane_sizes[i];
  os << "],\n  \"plane_points\": " << result.plane_points << ",\n  \"clusters\": [";
  for (std::size_t i = 0; i < result.clusters.size(); ++i)
  {
    const Cluster& c = result.clusters[i];
    const std::string file = i < cluster_files.size() ? cluster_files[i] : "";
    os << (i ? "," : "") << "\n    {\"kind\": \"exceeding\", \"points\": " << c.points->size()
       << ", \"center\": " << jsonVector(c.center) << ", \"min\": " << jsonVector(c.min)
       << ", \"max\": " << jsonVector(c.max) << ", \"box_volume_m3\": " << c.boxVolume()
       << ", \"file\": " << jsonString(file) << "}";
  }
  os << (result.clusters.empty() ? "" : "\n  ") << "]\n}\n";
  return os.str();
}

}  // namespace pcd_change_detector
