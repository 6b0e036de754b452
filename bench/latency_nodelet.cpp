// quadrotor_sim/LatencyProbe: the latency probe of closed_loop_probe as a
// nodelet, to load into the simulator's manager (bench/run_benchmarks.py).
//   ~periods       answers to measure (after the warm-up)
//   ~output        file the figures are written to when done
//   ~samples       file every sample is written to (optional)
//   ~shared_queue  serve the probe's callbacks in the simulator nodelet's
//                  thread (as the controller nodelet can), so a period
//                  needs no thread switch
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "latency_probe.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace quadrotor_sim::bench {

class LatencyProbeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    ParamReader params(pnh);
    const int periods = params.integer("periods", 5000, 100);
    output_ = params.text("output", "");
    samples_ = params.text("samples", "");
    if (params.boolean("shared_queue", false)) {
      nh.setCallbackQueue(shared_callback_queue());
      pnh.setCallbackQueue(shared_callback_queue());
    }
    params.reject_unknown();
    if (output_.empty()) throw std::runtime_error("~output: a file for the figures is needed");
    probe_ = std::make_unique<LatencyProbe>(nh, periods);
    check_ = pnh.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) { finish_when_done(); });
  }

  void finish_when_done() {
    if (!probe_ || !probe_->done()) return;
    // The samples first: the figures' file is the sign that all is written.
    if (!samples_.empty() && !probe_->write_samples(samples_)) {
      NODELET_ERROR("~samples: cannot write %s", samples_.c_str());
    }
    std::FILE* f = std::fopen(output_.c_str(), "w");
    if (f == nullptr) {
      NODELET_ERROR("~output: cannot write %s", output_.c_str());
    } else {
      probe_->report(f);
      std::fclose(f);
    }
    probe_.reset();  // stops answering
    check_.stop();
  }

  std::string output_, samples_;
  std::unique_ptr<LatencyProbe> probe_;
  ros::WallTimer check_;
};

}  // namespace quadrotor_sim::bench

PLUGINLIB_EXPORT_CLASS(quadrotor_sim::bench::LatencyProbeNodelet, nodelet::Nodelet)
