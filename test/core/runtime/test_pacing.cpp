// Pacing against the wall clock: the /clock throttle's rate, its held tick
// and its flush. Wall times are multiples of 1/4096 s, exact in binary.
#include <gtest/gtest.h>

#include "quadrotor_sim/core/runtime/pacing.hpp"

namespace qs = quadrotor_sim;

namespace {
constexpr double kTick = 1.0 / 4096.0;  // s of wall time
}

TEST(ClockThrottle, WithoutALimitEveryTickIsSent) {
  qs::ClockThrottle throttle;
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(throttle.tick(k, k * kTick * 1e-3));
}

TEST(ClockThrottle, SendsAtMostItsWallRate) {
  // 4096 ticks a wall second against a limit of 1024: every fourth is sent.
  qs::ClockThrottle throttle(1024.0);
  int sent = 0;
  for (int k = 0; k < 4096; ++k) {
    if (throttle.tick(k, k * kTick)) {
      EXPECT_EQ(k % 4, 0) << k;
      ++sent;
    }
  }
  EXPECT_EQ(sent, 1024);
}

TEST(ClockThrottle, AHeldTickIsFlushedOnceItsIntervalHasPassedAndOnlyOnce) {
  qs::ClockThrottle throttle(1024.0);  // 4 ticks apart
  ASSERT_TRUE(throttle.tick(100, 0.0));
  EXPECT_FALSE(throttle.tick(105, 1 * kTick));
  EXPECT_FALSE(throttle.tick(106, 2 * kTick));  // replaces 105
  EXPECT_FALSE(throttle.flush(3 * kTick));      // too soon
  ASSERT_TRUE(throttle.flush(4 * kTick));
  EXPECT_EQ(throttle.held_stamp(), 106);
  EXPECT_FALSE(throttle.flush(100 * kTick));  // nothing held any more
  // The flush counts as a send: the next tick waits its interval from it.
  EXPECT_FALSE(throttle.tick(107, 5 * kTick));
  EXPECT_TRUE(throttle.tick(108, 8 * kTick));
  EXPECT_FALSE(throttle.flush(100 * kTick));  // a sent tick is not held
}
