/**
 * @file thread_team.h
 * @brief Runs one job on n threads, the caller being one of them (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_THREAD_TEAM_H
#define SCD_CORE_BUILDER_THREAD_TEAM_H

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace spatial_change_detection
{
namespace builder
{
namespace team_detail
{
/** What the caller and its helpers share; held by each helper, so it outlives the caller's wait. */
struct Team
{
  explicit Team(int n) : state(std::size_t(n))
  {
    for (std::atomic<int>& s : state)
      s.store(kOpen);
  }
  enum : int
  {
    kOpen = 0,     // nobody took the share yet
    kTaken = 1,    // a thread is doing it
    kFinished = 2  // its helper is done with it
  };
  std::vector<std::atomic<int>> state;  // per share
  std::mutex mutex;
  std::condition_variable finished;
};
}  // namespace team_detail

/**
 * Calls work(t) for t = 0..n-1, work(0) on the calling thread, and returns when all are done.
 * Share t goes to a new (detached) thread, unless the caller, done with its own, finds that
 * thread not yet started: then the caller does it itself. On a busy machine a new thread may
 * wait a whole time slice for a core; joining it would make every stage wait that long.
 */
template <class Work>
void onThreads(int n, const Work& work)
{
  using team_detail::Team;
  if (n <= 1)
  {
    work(0);
    return;
  }
  const auto team = std::make_shared<Team>(n);
  for (int t = 1; t < n; ++t)
    std::thread([team, t, &work] {
      int open = Team::kOpen;
      if (!team->state[std::size_t(t)].compare_exchange_strong(open, Team::kTaken))
        return;  // the caller did it: work may be gone, not touched
      work(t);
      {
        std::lock_guard<std::mutex> lock(team->mutex);
        team->state[std::size_t(t)] = Team::kFinished;
      }
      team->finished.notify_all();
    }).detach();
  work(0);
  for (int t = 1; t < n; ++t)
  {
    int open = Team::kOpen;
    if (team->state[std::size_t(t)].compare_exchange_strong(open, Team::kTaken))
    {
      work(t);
      continue;
    }
    std::unique_lock<std::mutex> lock(team->mutex);
    team->finished.wait(lock, [&] { return team->state[std::size_t(t)] == Team::kFinished; });
  }
}

/**
 * Calls item(t, i) for every i in [0, count) on n threads, each taking the next index as it
 * goes: on a shared machine one thread may wait for a core, and the other then takes more items.
 */
template <class Item>
void forEachOnThreads(int n, std::size_t count, const Item& item)
{
  std::atomic<std::size_t> next{ 0 };
  onThreads(n, [&](int t) {
    for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < count;
         i = next.fetch_add(1, std::memory_order_relaxed))
      item(t, i);
  });
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_THREAD_TEAM_H
