// Where a /clock tick goes (nodes/clock_publisher.hpp): straight into this
// process's time while its own sim-time subscriber is the only listener,
// published once any other process listens, and published from then on.
#include <gtest/gtest.h>

#include "quadrotor_sim/nodes/simulator/clock_publisher.hpp"

namespace qs = quadrotor_sim;
using Route = qs::ClockListeners::Route;

TEST(ClockListeners, TheOwnSimTimeSubscriberAloneGetsTheTimeSetDirectly) {
  qs::ClockListeners l("/manager");
  EXPECT_EQ(l.route(true), Route::kNone);
  l.connected("/manager");
  EXPECT_EQ(l.route(true), Route::kOwnTime);
  // Not on sim time, roscpp has no subscriber of its own: this one is
  // somebody's, and gets the messages.
  EXPECT_EQ(l.route(false), Route::kPublish);
}

TEST(ClockListeners, ASecondSubscriberInThisProcessIsSentTo) {
  // roscpp makes one /clock subscription of its own; a second one in this
  // process is a nodelet's.
  qs::ClockListeners l("/manager");
  l.connected("/manager");
  l.connected("/manager");
  EXPECT_EQ(l.route(true), Route::kPublish);
  l.disconnected("/manager");
  EXPECT_EQ(l.route(true), Route::kOwnTime);
}

TEST(ClockListeners, FromTheFirstListenerElsewhereOnTicksAreSentForGood) {
  qs::ClockListeners l("/manager");
  l.connected("/manager");
  l.connected("/rviz");
  EXPECT_EQ(l.route(true), Route::kPublish);
  // Once it has gone, a message still queued for the own subscriber could
  // set the time back after a direct set: ticks stay published.
  l.disconnected("/rviz");
  EXPECT_EQ(l.route(true), Route::kPublish);
  l.disconnected("/manager");
  EXPECT_EQ(l.route(true), Route::kNone);
}
