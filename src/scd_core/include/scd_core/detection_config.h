/**
 * @file detection_config.h
 * @brief Parameters of one detection cycle (same names as detector_node's rosparams and
 *        cfg/Detector.cfg). ROS-free.
 */
#ifndef SCD_CORE_DETECTION_CONFIG_H
#define SCD_CORE_DETECTION_CONFIG_H

#include <optional>
#include <string>
#include <vector>

#include "scd_core/bounding_box.h"

namespace spatial_change_detection
{
/// Which implementation runs; both give identical results.
enum class Algorithm
{
  Fast,   ///< key lookups and union-find over cells: near-linear (default)
  Thesis  ///< the dissertation as written: nested box iteration, quadratic flood fill
};

std::string toString(Algorithm algorithm);
/// "fast" / "thesis"; false for anything else.
bool parseAlgorithm(const std::string& text, Algorithm* algorithm);

/// The searchable space: only cells inside it are compared (SPEC §3), in frame_id.
struct SearchableBox
{
  std::string frame_id = "world";
  BoundingBox box;
};

/**
 * Robust defaults, measured on simulated recordings with a per-recording calibration error (see
 * the package README): tolerance_m, the probability margins and missing_ratio deviate from the
 * SPEC §3 reading. DetectionConfig::spec() gives the exact SPEC §3 semantics.
 */
struct DetectionConfig
{
  /// Octree mode: an occupied target cell is exceeding if occupied/known model leaves under it
  /// is <= this. Regions mode: a free region is exceeding if its occupied fraction is > this. [0..1]
  double exceeding_ratio = 0.0;
  /// Octree mode: an occupied model cell is missing if occupied/known target leaves under it is
  /// <= this. Regions mode: an occupied region is missing if its occupied fraction is < this
  /// (so 0 never reports a region missing; the default 0.05 is for regions mode: in octree
  /// mode it only differs from 0 for coarse model cells over >= 20 target leaves). [0..1]
  double missing_ratio = 0.05;
  /**
   * How far a surface may move between two recordings (calibration error, noise) [m], >= 0.
   * Octree mode: a cell is inconsistent only if, besides the ratio test, no leaf of the other
   * tree that the tree classifies occupied overlaps the cell's box grown by this on every side
   * (rounded up to whole voxels; leaves overlapping the cell itself are left to the ratio test).
   * Regions mode: every region is shrunk by this on every side before it is checked. 0 = SPEC.
   */
  double tolerance_m = 0.04;
  /// A leaf is evidence of free space only if the tree classifies it free and its occupancy
  /// probability is <= this; free leaves above it count as unknown. >= the tree's occupancy
  /// threshold (0.5 by default) = every free leaf (SPEC). [0..1]
  double free_max_probability = 0.45;
  /// A leaf is evidence of occupied space only if the tree classifies it occupied and its
  /// occupancy probability is >= this; occupied leaves below it count as unknown (they still
  /// block as possible surfaces in the tolerance test). <= the tree's threshold = SPEC. [0..1]
  double occupied_min_probability = 0.6;
  /**
   * Octree mode: before comparing, the target is registered onto the model (ICP over occupied
   * cell centres, see registration.h) and resampled, removing the per-recording calibration
   * offset. An estimate that moves a point of the compared space by more than this is rejected
   * as unreliable (the target is then used as it is) [m], >= 0. 0 = no registration (SPEC).
   */
  double registration_max_shift_m = 0.0;
  /// Octree mode: an exceeding cluster is kept only if at least this fraction of its volume is
  /// firmly free in the model (probability <= model_firm_free_max_probability): rays that only
  /// grazed a surface (a shelf's end face seen edge-on) leave a free claim barely below 0.5 that
  /// a later recording contradicts. A model of one view has no firm free space (one miss: 0.40),
  /// so the fixed-camera profile turns it off. [0..1]; 0 = off (SPEC).
  double exceeding_firm_free_min_fraction = 0.5;
  /// Firmly free: model occupancy probability <= this (0.2: 4+ net misses at liboctomap's 0.4). (0, 0.5)
  double model_firm_free_max_probability = 0.2;
  /**
   * Which centre a cluster reports. false (SPEC): the volume-weighted mean of its cells. true:
   * the centre of the object's estimated extent: per axis the middle between the outermost cells
   * (the camera sees the front and top faces, so the cell mean sits on those faces, 5-10 cm off
   * for a small box); in octree mode the bottom is taken down to the support the cluster rests
   * on (the first cell below it occupied in both trees, through the cluster's own tree's occupied
   * cells, at most tolerance + 1 voxel down), since the contact layer is never inconsistent.
   */
  bool extent_center = true;
  /// With extent_center, in octree mode: how far past its cells a cluster's bounds (and so its
  /// extent centre) may reach [m], through voxels its own tree holds occupied and the other tree
  /// does not, and that are no other cluster's cells: the object's surface out of the other
  /// recording's sight (a removed box seen there only from the front) or beside an unchanged one
  /// (the band the ring vetoed). Whole voxels, within the cells' height, at most the cells'
  /// largest side (extent_growth.h). Clusters of one kind whose growth reached each other's
  /// cells are one (piece_merge.h: an occluder split the object).
  /// >= 0; 0 = the cells' bounds, no joining.
  double extent_growth_max_m = 0.3;
  /// SPEC's size filter: clusters with less summed cell volume are dropped [m^3], >= 0. The
  /// cells are the visible surface shell, so this asks a bigger object at a finer resolution
  /// (0.001 m^3 is 8 cells at 5 cm but 125 at 2 cm, a face of 22 cm); 0 = off (default).
  double volume_threshold_m3 = 0.0;
  /// Object-sized filter: a cluster is kept only if the largest side of its bounds is at least
  /// this [m] (a 6 cm cup at 2 cm leaves spans >= 6 cm) ...
  double min_extent_m = 0.05;
  /// ... and its second-largest side is at least this [m]: what a depth camera sees of an
  /// object is a patch, at least 3 cells wide for a 6 cm object at 1 m, while a cluster one
  /// voxel thick in two directions is a line (a cropped table edge, a grazing ray) ...
  double min_width_m = 0.04;
  /// ... and holds more leaf-size cells than one face of the smallest object: a 6 cm object at
  /// 2 cm shows a 3x3 face (a removed one may leave only that face: carving stops short of the
  /// surface behind), while sensor specks are a handful. A pruned cell counts as the leaves it
  /// stands for. All three 0 = off.
  int min_cells = 10;
  /// Octree mode: each kept cluster is continued over the surface next to it that its own tree
  /// shows occupied and the other tree has no evidence for (no leaf, or one between the probability
  /// margins), up to this far [m], rounded up
  /// to whole voxels, >= 0: the builder leaves unknown the band just in front of every surface
  /// (its carve stop, 0.04 m, plus half a voxel), so a change that reaches into the other
  /// recording's band is cut there. Clusters are never joined. 0 = off (SPEC, and the robot
  /// default, where extent_growth_max_m reaches over such surface with the bounds only); the
  /// fixed-camera profile sets 0.05 (there the extent growth is off).
  double unseen_growth_m = 0.0;
  /// Octree mode: where the sensor stood while the trees were recorded [m, tree frame] (a static
  /// camera: its one position). A cell is inconsistent only if the tree that calls it free had a
  /// line of sight to it from one of these (visibility.h): free space behind an occluder comes
  /// from rays grazing past it. Empty = no visibility test (a robot's many poses, SPEC).
  std::vector<Vec3> viewpoints_m;
  /// Compare only inside this box; none = all space.
  std::optional<SearchableBox> searchable;
  Algorithm algorithm = Algorithm::Fast;
  /// Threads of the `fast` comparison walk (the subtrees below the root's first levels are
  /// shared out; the cells found are the same for any number). >= 1.
  int num_threads = 2;

  /// @return empty if valid, else what is wrong (ratios outside [0, 1] or NaN, negative volume,
  ///         searchable box with min >= max or non-finite corners).
  std::string validate() const;

  /// A named parameter set: "robot" (the defaults: recordings from a moving robot, whose poses
  /// differ by calibration and localisation error up to ~4 cm) or "fixed-camera" (both
  /// recordings from one static camera pose: no pose error, tolerance 0). false if unknown.
  static bool profile(const std::string& name, DetectionConfig* config);

  /// The exact SPEC §3 semantics (the dissertation's, ratios 0): no tolerance, every known leaf
  /// is evidence, volume threshold 0.001 m^3.
  static DetectionConfig spec();
};

}  // namespace spatial_change_detection

#endif  // SCD_CORE_DETECTION_CONFIG_H
