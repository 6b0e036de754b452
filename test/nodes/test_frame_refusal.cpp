// A command in a frame the controller does not take: the refusal names the
// frame given, every frame accepted, and the nearest of them when one is near.
#include <gtest/gtest.h>

#include <string>

#include "quadrotor_sim/nodes/common/node_util.hpp"

namespace qs = quadrotor_sim;

TEST(FrameRefusal, ListsTheAcceptedFramesAndSuggestsTheNearest) {
  const std::string why = qs::frame_refusal("a velocity", "wrld", {"world", "heading", "base_link"});
  EXPECT_EQ(why,
            "a velocity in frame 'wrld': the frames accepted are 'world' (also an empty frame_id), 'heading' and "
            "'base_link'; did you mean 'world'?");
}

TEST(FrameRefusal, SuggestsTheNearestOfANamespacedBodyFrame) {
  const std::string why = qs::frame_refusal("a velocity", "uav2/base_lnik", {"world", "uav2/heading", "uav2/base_link"});
  EXPECT_NE(why.find("did you mean 'uav2/base_link'?"), std::string::npos) << why;
}

TEST(FrameRefusal, OneAcceptedFrameAndNoneNear) {
  EXPECT_EQ(qs::frame_refusal("a pose", "map", {"world"}),
            "a pose in frame 'map': the frame accepted is 'world' (also an empty frame_id)");
}
