/**
 * @file builder_cases.h
 * @brief The builder benchmark's cases: timing ours vs liboctomap on a set of frames, the ray-cap
 *        comparison on the aisle frames, and their Markdown tables.
 */
#ifndef SCD_CORE_BENCH_BUILDER_CASES_H
#define SCD_CORE_BENCH_BUILDER_CASES_H

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/builder/integrator_config.h"
#include "synthetic_rack.h"

namespace bench
{
struct CaseOptions
{
  int frames = 30;       ///< frames timed for ours
  int plain_frames = 5;  ///< frames timed for liboctomap (slow at 2 cm)
};

/** One timed case: medians per frame [ms], mean counts per frame. */
struct Row
{
  std::string scene;
  int width = 0, height = 0;
  double resolution = 0., points = 0., rays = 0., ray_m = 0.;
  double ours2 = 0., ours1 = 0., discrete = 0., plain = 0.;
};

/** liboctomap's trees of a case, built from its first plain_frames frames. */
struct LibTrees
{
  std::unique_ptr<octomap::OcTree> discrete, plain;
};

/** Times ours (2 and 1 threads) and insertPointCloud (discretize, plain) on frames; keeps liboctomap's trees if asked. */
Row runCase(const std::string& scene, const std::vector<Frame>& frames, int width, int height, double resolution,
            const CaseOptions& o, LibTrees* keep = nullptr);

/** The timing table with its explanation. */
std::string timingTable(const std::vector<Row>& rows, const CaseOptions& o, const std::string& real_note);

/** No cap vs the searchable box + margin as crop vs a max range, on the aisle frames at 2 cm. */
std::string rayCapSection(const std::vector<Frame>& aisle, const LibTrees& lib, const CaseOptions& o);

/** A scene for the projective section: its depth frames and liboctomap's discretized tree of them. */
struct ProjectiveCase
{
  std::string scene;
  const std::vector<Frame>* frames;
  const octomap::OcTree* discrete;
  const octomap::OcTree* plain;  ///< liboctomap's plain insertPointCloud tree of the same frames
  std::optional<spatial_change_detection::builder::AxisBox> crop;  ///< both schemes' crop box
};

/** Ray cast vs projective on each case's depth frames: ms per frame, and the projective tree's IoU vs discretize. */
std::string projectiveSection(const std::vector<ProjectiveCase>& cases, const CaseOptions& o);

/** Projective on frames[0, count): ms per frame and IoU vs discretize (bench_builder --projective-iou). */
std::string projectiveIouLine(const std::vector<Frame>& frames, int count, int threads);

/** Ours only: total and per-stage medians over frames, and the last frame's work counts. */
std::string profileLine(const std::vector<Frame>& frames, const spatial_change_detection::builder::IntegratorConfig& c);
}  // namespace bench

#endif  // SCD_CORE_BENCH_BUILDER_CASES_H
