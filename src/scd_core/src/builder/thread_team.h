/**
 * @file thread_team.h
 * @brief Runs one job on n threads, the caller being one of them (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_THREAD_TEAM_H
#define SCD_CORE_BUILDER_THREAD_TEAM_H

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace spatial_change_detection
{
namespace builder
{
/** Calls work(t) for t = 0..n-1, work(0) on the calling thread, and returns when all are done. */
template <class Work>
void onThreads(int n, const Work& work)
{
  std::vector<std::thread> threads;
  threads.reserve(n > 1 ? std::size_t(n - 1) : 0);
  for (int t = 1; t < n; ++t)
    threads.emplace_back([&work, t] { work(t); });
  work(0);
  for (std::thread& t : threads)
    t.join();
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
