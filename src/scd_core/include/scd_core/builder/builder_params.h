/**
 * @file builder_params.h
 * @brief The octree builder node's parameters and the one place that reads them. ROS-free: values
 *        come through a ParamSource (rosparam in the node, YAML in tests).
 */
#ifndef SCD_CORE_BUILDER_BUILDER_PARAMS_H
#define SCD_CORE_BUILDER_BUILDER_PARAMS_H

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "scd_core/builder/integrator_config.h"

namespace spatial_change_detection
{
namespace builder
{
/**
 * Default carve_stop_before_endpoint_m of the node and the build_octree CLI [m] (the core's
 * IntegratorConfig keeps 0 = liboctomap). Chosen by bench/builder/carve_stop.sh: on two noisy
 * recordings of one rack at 2 cm it cut occupied-vs-free disagreements by 44 % and raised the IoU
 * vs ground truth from 0.52 to 0.58; more stop gained little and removes free space near surfaces.
 */
constexpr double kDefaultCarveStopM = 0.04;
/** Default of BuilderNodeConfig::crop_margin_m [m] (chosen by the evaluation, eval/README.md). */
constexpr double kDefaultCropMarginM = 0.15;

/** Everything octree_builder_node is configured with (names as in config/builder.yaml). */
struct BuilderNodeConfig
{
  BuilderNodeConfig() { integrator.carve_stop_before_endpoint_m = kDefaultCarveStopM; }

  std::string frame_id = "world";     ///< fixed frame of the map; clouds are transformed into it
  IntegratorConfig integrator;        ///< resolution, sensor model, crop box, threads
  std::string searchable_space_file;  ///< searchable-space YAML, the crop box ("" = none/params)
  /// The map is built this far [m] beyond the searchable space on every side: the detector
  /// compares inside the exact box, and needs the support under a box's bottom face (a shelf
  /// just below the box floor) that a crop at the box itself would cut away.
  double crop_margin_m = kDefaultCropMarginM;
  double publish_rate_hz = 1.0;       ///< map publishing rate [Hz]; <= 0: after every cloud
  std::string save_path = "octree.ot";  ///< file for ~save and save_on_shutdown (.ot or .bt)
  /// ~save writes only inside this directory (~save_path is re-read at each call, and anyone
  /// can set a rosparam); "" = the directory of save_path at start.
  std::string save_dir;
  bool save_on_shutdown = false;      ///< write save_path when the node exits
  int tf_queue_size = 5;              ///< clouds waiting for their transform before being dropped
  /// A cloud whose sensor origin moved more than this [m] since the previous cloud is refused
  /// (counted, not integrated): a tf glitch must not smear a copy of the scene into the map. 0 = off.
  double max_pose_jump_m = 0.5;

  /** @throws std::invalid_argument naming the bad parameter. */
  void validate() const;
  /** @return a multi-line summary for the start-up log. */
  std::string toString() const;
};

/** Where parameter values come from. Names are relative ("sensor_model/hit"). */
class ParamSource
{
public:
  virtual ~ParamSource() = default;
  virtual double getDouble(const std::string& name, double fallback) = 0;
  virtual int getInt(const std::string& name, int fallback) = 0;
  virtual bool getBool(const std::string& name, bool fallback) = 0;
  virtual std::string getString(const std::string& name, const std::string& fallback) = 0;
  virtual std::vector<double> getDoubleList(const std::string& name, const std::vector<double>& fallback) = 0;
};

/**
 * Parameters from a YAML file laid out like config/builder.yaml (nested maps = namespaces).
 * Records which names were asked for, so tests can compare the file with what the code reads.
 */
class YamlParamSource : public ParamSource
{
public:
  /** @throws std::runtime_error if the file cannot be read or is not a YAML mapping. */
  explicit YamlParamSource(const std::string& path);
  ~YamlParamSource() override;
  double getDouble(const std::string& name, double fallback) override;
  int getInt(const std::string& name, int fallback) override;
  bool getBool(const std::string& name, bool fallback) override;
  std::string getString(const std::string& name, const std::string& fallback) override;
  std::vector<double> getDoubleList(const std::string& name, const std::vector<double>& fallback) override;
  /** Names ("a/b") of every scalar or list in the file. */
  std::set<std::string> presentNames() const;
  /** Names asked for so far. */
  const std::set<std::string>& askedNames() const { return asked_; }

private:
  struct Values;
  std::unique_ptr<Values> values_;
  std::set<std::string> asked_;
  std::string path_;
};

/**
 * Reads every parameter (defaults for absent ones), loads the searchable-space file if given
 * (else the box from searchable_space/min and /max if both are set), and validates.
 * @throws std::invalid_argument on a bad value or an unreadable or invalid searchable-space file.
 */
BuilderNodeConfig readBuilderNodeConfig(ParamSource& source);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_BUILDER_PARAMS_H
