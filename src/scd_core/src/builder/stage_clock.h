/**
 * @file stage_clock.h
 * @brief Wall and CPU time of the stages of one integrate() call (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_STAGE_CLOCK_H
#define SCD_CORE_BUILDER_STAGE_CLOCK_H

#include <chrono>
#include <ctime>

namespace spatial_change_detection
{
namespace builder
{
/**
 * Laps of wall time and of the process's CPU time (all threads). The stages join their threads
 * before they end, so a lap's CPU time is the stage's own; on a shared machine it shows the work
 * where the wall time also holds the waits for a core.
 */
class StageClock
{
public:
  StageClock() : wall_(Clock::now()), cpu_ms_(cpuMs()) {}

  /** Stores the time since the last lap (or construction) [ms] and starts the next. */
  void lap(double* wall_ms, double* cpu_ms)
  {
    const Clock::time_point now = Clock::now();
    const double cpu = cpuMs();
    *wall_ms = std::chrono::duration<double, std::milli>(now - wall_).count();
    *cpu_ms = cpu - cpu_ms_;
    wall_ = now;
    cpu_ms_ = cpu;
  }

private:
  using Clock = std::chrono::steady_clock;
  static double cpuMs()
  {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
  }

  Clock::time_point wall_;
  double cpu_ms_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_STAGE_CLOCK_H
