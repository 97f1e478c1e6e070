/**
 * @file pose_jump_gate.h
 * @brief Refuses clouds whose sensor origin jumped implausibly far since the previous cloud.
 */
#ifndef SCD_CORE_BUILDER_POSE_JUMP_GATE_H
#define SCD_CORE_BUILDER_POSE_JUMP_GATE_H

#include <cstddef>

#include <octomap/octomap_types.h>

namespace spatial_change_detection
{
namespace builder
{
/**
 * A tf glitch (a localisation jump, a bad calibration message) would integrate a cloud at the
 * wrong place: a shifted copy of the scene in the map. Each cloud is compared with the previous
 * one, refused or not, so a lasting relocalisation costs one cloud and a one-frame glitch two
 * (there and back), and the gate never locks out a robot that really moved.
 */
class PoseJumpGate
{
public:
  /** @param max_jump_m largest plausible move between two clouds [m]; <= 0 accepts all. */
  explicit PoseJumpGate(double max_jump_m) : max_jump_m_(max_jump_m) {}

  /**
   * @param origin  the cloud's sensor origin [m]
   * @param stamp_s the cloud's time [s]; one older than the previous cloud's (a bag loop) starts afresh
   * @return false when @p origin is more than max_jump_m from the previous cloud's.
   */
  bool accept(const octomap::point3d& origin, double stamp_s)
  {
    const bool first = !has_previous_ || stamp_s < previous_stamp_s_;
    previous_stamp_s_ = stamp_s;
    last_jump_m_ = first ? 0.0 : (origin - previous_).norm();
    previous_ = origin;
    has_previous_ = true;
    if (first || max_jump_m_ <= 0.0 || last_jump_m_ <= max_jump_m_)
      return true;
    ++refused_;
    return false;
  }

  /** Forget the previous cloud (after a jump back in time its pose means nothing). */
  void reset() { has_previous_ = false; }

  std::size_t refused() const { return refused_; }
  double lastJumpM() const { return last_jump_m_; }  ///< distance [m] seen by the last accept()

private:
  double max_jump_m_;
  octomap::point3d previous_;
  double previous_stamp_s_ = 0.0;
  bool has_previous_ = false;
  double last_jump_m_ = 0.0;
  std::size_t refused_ = 0;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_POSE_JUMP_GATE_H
