// A publisher that knows, without asking roscpp, whether anyone listens.
// roscpp's publish() and getNumSubscribers() look their topic up by name in
// the list of every publication of the process, under one process-wide lock:
// with hundreds of vehicles of a handful of topics each, that lookup was most
// of a swarm's loop (perf: the list walk and its string compares), and the
// lock made the World's threads wait on each other. Here the count of
// subscribers follows roscpp's connect and disconnect callbacks (served on
// the node handle's queue), and a message nobody listens to is not published.
// Not for latched topics, whose late subscribers need the last message.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <string>

namespace quadrotor_sim {

class ListenedPublisher {
 public:
  ListenedPublisher() = default;

  template <class M>
  static ListenedPublisher advertise(ros::NodeHandle& nh, const std::string& topic, int queue_size) {
    ListenedPublisher p;
    const std::shared_ptr<std::atomic<int>> count = p.count_;
    p.pub_ = nh.advertise<M>(
        topic, queue_size, [count](const ros::SingleSubscriberPublisher&) { count->fetch_add(1); },
        [count](const ros::SingleSubscriberPublisher&) { count->fetch_sub(1); });
    return p;
  }

  /// Someone subscribes (as far as the callbacks served so far tell).
  bool listened() const { return count_->load(std::memory_order_relaxed) > 0; }
  explicit operator bool() const { return static_cast<bool>(pub_); }

  template <class M>
  void publish(const M& message) const {
    if (listened()) pub_.publish(message);
  }
  std::string topic() const { return pub_.getTopic(); }

 private:
  ros::Publisher pub_;
  std::shared_ptr<std::atomic<int>> count_ = std::make_shared<std::atomic<int>>(0);
};

}  // namespace quadrotor_sim
