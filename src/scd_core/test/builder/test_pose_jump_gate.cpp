// PoseJumpGate: implausible sensor jumps are refused and counted; real moves are not locked out.
#include <gtest/gtest.h>

#include "scd_core/builder/pose_jump_gate.h"

using spatial_change_detection::builder::PoseJumpGate;
using P = octomap::point3d;

TEST(PoseJumpGate, SmallMovesPassAOneFrameGlitchCostsTwoClouds)
{
  PoseJumpGate gate(0.5);
  EXPECT_TRUE(gate.accept(P(0, 0, 1), 1.0));
  EXPECT_TRUE(gate.accept(P(0.05f, 0, 1), 2.0));
  EXPECT_FALSE(gate.accept(P(1.05f, 0, 1), 3.0));  // 1 m in one frame
  EXPECT_NEAR(gate.lastJumpM(), 1.0, 1e-6);
  EXPECT_FALSE(gate.accept(P(0.1f, 0, 1), 4.0));  // and back
  EXPECT_TRUE(gate.accept(P(0.15f, 0, 1), 5.0));
  EXPECT_EQ(gate.refused(), 2u);
}

TEST(PoseJumpGate, ALastingRelocalisationCostsOneCloud)
{
  PoseJumpGate gate(0.5);
  EXPECT_TRUE(gate.accept(P(0, 0, 1), 6.0));
  EXPECT_FALSE(gate.accept(P(3, 0, 1), 7.0));
  EXPECT_TRUE(gate.accept(P(3.02f, 0, 1), 8.0));
  EXPECT_EQ(gate.refused(), 1u);
}

TEST(PoseJumpGate, ResetAndZeroLimitAcceptAnything)
{
  PoseJumpGate gate(0.5);
  EXPECT_TRUE(gate.accept(P(0, 0, 0), 9.0));
  gate.reset();
  EXPECT_TRUE(gate.accept(P(10, 0, 0), 10.0));
  PoseJumpGate off(0.0);
  EXPECT_TRUE(off.accept(P(0, 0, 0), 11.0));
  EXPECT_TRUE(off.accept(P(100, 0, 0), 12.0));
  EXPECT_EQ(off.refused(), 0u);
}

TEST(PoseJumpGate, TimeGoingBackStartsAfresh)
{
  PoseJumpGate gate(0.5);
  EXPECT_TRUE(gate.accept(P(2, 0, 1), 115.0));
  EXPECT_TRUE(gate.accept(P(0, 0, 1), 100.0));  // a bag loop: the robot is back at the start
  EXPECT_FALSE(gate.accept(P(2, 0, 1), 100.1));
  EXPECT_EQ(gate.refused(), 1u);
}
