// The simulator node's lockstep wait: after each odometry, until every
// vehicle's command stamped with it has come (or its commanders left, or the
// wait timed out). The protocol is quadrotor_sim/core/runtime/lockstep.hpp's.
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace quadrotor_sim {

void SimulatorNode::wait_for_commands(const ros::Time& stamp) {
  // The lockstep protocol: see quadrotor_sim/core/runtime/lockstep.hpp.
  const std::int64_t stamp_ns = static_cast<std::int64_t>(stamp.toNSec());
  const ros::WallTime polled_since = ros::WallTime::now();
  ros::WallTime deadline = polled_since + ros::WallDuration(loop_.command_timeout);
  // The leave rule: a vehicle whose commanders left is not waited for.
  ros::WallTime roll_call = polled_since + ros::WallDuration(lockstep::kFirstRepeat);
  const auto excuse_the_departed = [&] {
    for (const int i : gate_->unanswered(stamp_ns)) {
      if (!vehicles_[i]->commanders_left()) continue;
      gate_->left(i);
      ROS_DEBUG("lockstep: %s: no node publishes there any more: not waiting for it",
                vehicles_[i]->command_topic().c_str());
    }
  };
  while (running()) {
    const ros::WallTime now = ros::WallTime::now();
    if (now >= roll_call || now >= deadline) {
      excuse_the_departed();
      roll_call = now + ros::WallDuration(lockstep::kFirstRepeat);
    }
    switch (gate_->decide(stamp_ns, now >= deadline)) {
      case lockstep::Decision::kGo:
        return;
      case lockstep::Decision::kGiveUp:
        if (lockstep_log_.ready()) {
          const std::vector<int> late = gate_->unanswered(stamp_ns);
          const std::string others =
              late.size() > 1 ? " and " + std::to_string(late.size() - 1) + " other vehicles' command topics" : "";
          ROS_WARN("lockstep: no command stamped %.3f on %s%s within %.2f s (wall): going on with the last one",
                   stamp.toSec(), vehicles_[late.front()]->command_topic().c_str(), others.c_str(),
                   loop_.command_timeout);
        }
        return;
      case lockstep::Decision::kResendFirst:
        for (int i = 0; i < static_cast<int>(vehicles_.size()); ++i) {
          if (gate_->ever_commanded(i)) continue;
          vehicles_[i]->publish_odometry(stamp, &tf_.transform(i));
          tf_.publish_one(i);
        }
        if (lockstep_log_.ready()) {
          ROS_INFO("lockstep: waiting for a first rotor command (sim time held at %.3f s)", stamp.toSec());
        }
        deadline = now + ros::WallDuration(lockstep::kFirstRepeat);
        break;
      case lockstep::Decision::kWait:
        break;
    }
    clock_.flush();
    // Poll for a moment before sleeping on the queue: the answer usually
    // comes within tens of microseconds, and waking a thread costs as much.
    if ((ros::WallTime::now() - polled_since).toSec() < loop_.lockstep_poll) {
      queue_->callAvailable();
    } else {
      queue_->callAvailable(ros::WallDuration(0.0005));
    }
  }
}

}  // namespace quadrotor_sim
