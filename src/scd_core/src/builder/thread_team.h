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

/** Runs share t of a team: work(t) through a type-erased pointer to the caller's work. */
using RunShare = void (*)(const void* work, int t);

/**
 * Hands share t of team to one of the process's helper threads, starting helpers until there
 * are at least `helpers`. A helper runs it only if it takes the share first (Team::kOpen ->
 * kTaken), then marks it kFinished; the helpers live as long as the process and wait for shares
 * between calls (a thread started per stage cost its start and its first page faults at every
 * stage of every scan).
 */
void postShare(const std::shared_ptr<Team>& team, int t, RunShare run, const void* work, int helpers);
}  // namespace team_detail

/**
 * Calls work(t) for t = 0..n-1, work(0) on the calling thread, and returns when all are done.
 * Share t goes to a helper thread of the process (postShare), unless the caller, done with its
 * own, finds that no helper took it yet: then the caller does it itself. On a busy machine a
 * helper may wait a whole time slice for a core; waiting for it would make every stage wait that
 * long. Several callers at once share the helpers (at worst a caller does every share itself).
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
  const team_detail::RunShare run = [](const void* w, int t) { (*static_cast<const Work*>(w))(t); };
  for (int t = 1; t < n; ++t)
    team_detail::postShare(team, t, run, &work, n - 1);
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
