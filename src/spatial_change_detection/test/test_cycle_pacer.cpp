#include <gtest/gtest.h>

#include <random>

#include "../src/node/cycle_pacer.h"

namespace
{
using spatial_change_detection::CyclePacer;

// Maps arrive at the pacer's own rate with arrival jitter, and the node looks for them on a timer
// of four ticks per period (detector_node's tick): the cycles the node would run.
int cyclesForJitteredMaps(int maps, double rate_hz, double jitter_s, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, jitter_s);
  const double period = 1.0 / rate_hz, tick = period / 4.0;
  CyclePacer pacer;
  int cycles = 0;
  bool pending = false;
  int next_map = 0;
  double next_arrival = jitter(rng);
  for (double now = 0.0; now < maps * period + 1.0; now += tick)
  {
    while (next_map < maps && next_arrival <= now)
    {
      pending = true;  // a newer map replaces an unprocessed one, as in the node
      ++next_map;
      next_arrival = next_map * period + jitter(rng);
    }
    if (pending && pacer.mayStart(now, rate_hz))
    {
      pacer.start(now, rate_hz);
      pending = false;
      ++cycles;
    }
  }
  return cycles;
}

TEST(CyclePacer, EveryMapAtTheRateGetsItsCycleDespiteJitter)
{
  EXPECT_EQ(cyclesForJitteredMaps(200, 10.0, 0.03, 1), 200);
  EXPECT_EQ(cyclesForJitteredMaps(200, 2.0, 0.2, 2), 200);
}

TEST(CyclePacer, MapsFasterThanTheRateAreThinnedToTheRate)
{
  // 30 Hz maps against a 10 Hz limit: 10 s of them give at most 10 * 10 + 1 cycles.
  CyclePacer pacer;
  int cycles = 0;
  for (int i = 0; i < 300; ++i)
  {
    const double now = i / 30.0;
    if (pacer.mayStart(now, 10.0))
    {
      pacer.start(now, 10.0);
      ++cycles;
    }
  }
  EXPECT_LE(cycles, 101);
  EXPECT_GE(cycles, 95);
}

TEST(CyclePacer, NoTwoCyclesCloserThanHalfAPeriod)
{
  CyclePacer pacer;
  EXPECT_TRUE(pacer.mayStart(5.0, 2.0));  // the first cycle is never held back
  pacer.start(5.0, 2.0);
  EXPECT_FALSE(pacer.mayStart(5.2, 2.0));
  EXPECT_TRUE(pacer.mayStart(5.25, 2.0));
}

TEST(CyclePacer, IdleTimeIsNotSavedUpForABurst)
{
  CyclePacer pacer;
  pacer.start(0.0, 10.0);
  pacer.start(60.0, 10.0);  // a minute without input
  EXPECT_FALSE(pacer.mayStart(60.04, 10.0));
  EXPECT_TRUE(pacer.mayStart(60.06, 10.0));
  pacer.start(60.06, 10.0);
  EXPECT_FALSE(pacer.mayStart(60.14, 10.0));  // due at 60.2: half a period early at the most
  EXPECT_TRUE(pacer.mayStart(60.16, 10.0));
}
}  // namespace
