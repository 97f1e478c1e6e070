#include "thread_team.h"

#include <deque>
#include <thread>

namespace spatial_change_detection
{
namespace builder
{
namespace team_detail
{
namespace
{
/** The helper threads and the shares waiting for one. */
class Helpers
{
public:
  void post(const std::shared_ptr<Team>& team, int t, RunShare run, const void* work, int helpers)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back({ team, t, run, work });
      // Capped: a caller asking for more threads than this gets the rest done by itself.
      while (started_ < helpers && started_ < kMaxHelpers)
      {
        std::thread([this] { serve(); }).detach();
        ++started_;
      }
    }
    wake_.notify_one();
  }

private:
  static constexpr int kMaxHelpers = 64;
  struct Job
  {
    std::shared_ptr<Team> team;
    int t;
    RunShare run;
    const void* work;  // valid while the share is open or taken (the caller waits for it)
  };

  [[noreturn]] void serve()
  {
    while (true)
    {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return !jobs_.empty(); });
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      std::atomic<int>& state = job.team->state[std::size_t(job.t)];
      int open = Team::kOpen;
      if (!state.compare_exchange_strong(open, Team::kTaken))
        continue;  // the caller did it: its work may be gone, not touched
      job.run(job.work, job.t);
      {
        std::lock_guard<std::mutex> lock(job.team->mutex);
        state = Team::kFinished;
      }
      job.team->finished.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  int started_ = 0;
};

Helpers& helpers()
{
  // Never destroyed: the helpers wait on its members until the process ends.
  static Helpers* const instance = new Helpers;
  return *instance;
}
}  // namespace

void postShare(const std::shared_ptr<Team>& team, int t, RunShare run, const void* work, int helpers_wanted)
{
  helpers().post(team, t, run, work, helpers_wanted);
}

}  // namespace team_detail
}  // namespace builder
}  // namespace spatial_change_detection
