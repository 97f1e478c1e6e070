#pragma once

#include <algorithm>

namespace spatial_change_detection
{
/// Paces detection cycles to at most max_rate_hz on average, without losing a cycle to jitter.
///
/// Why not "start only when a period has passed since the last start": with maps arriving at the
/// rate itself (a 10 Hz camera, max_rate_hz 10) a map that comes a millisecond early waits for the
/// next timer tick, every such wait delays the next one, and one map in four or five never gets a
/// cycle of its own (163 cycles for 207 frames on the live bench). Here each cycle is due one
/// period after the previous one was due (not after it started), and may start up to half a
/// period early: the long-run rate stays bounded, and a late start does not push the next back.
class CyclePacer
{
public:
  /// True when a cycle may start at now_s [s, any monotonic clock].
  bool mayStart(double now_s, double max_rate_hz) const
  {
    return !started_ || now_s >= due_s_ - 0.5 / max_rate_hz;
  }

  /// Records a cycle that starts at now_s.
  void start(double now_s, double max_rate_hz)
  {
    const double period_s = 1.0 / max_rate_hz;
    // After an idle spell the schedule restarts at now: idle time is not saved up for a burst.
    due_s_ = (started_ ? std::max(due_s_, now_s) : now_s) + period_s;
    started_ = true;
  }

private:
  bool started_ = false;
  double due_s_ = 0.0;  ///< when the next cycle is due
};
}  // namespace spatial_change_detection
