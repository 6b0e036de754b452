// The simulator and the controller as nodelets: in one manager, messages
// between them pass by pointer, without serialisation.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <thread>

#include "quadrotor_sim/nodes/controller/controller_node.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace quadrotor_sim {

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    if (node_) node_->stop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    try {
      node_ = std::make_unique<SimulatorNode>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    // The loop owns time; it serves its own callbacks in its own thread.
    thread_ = std::thread([this] { node_->run(); });
  }

  std::unique_ptr<SimulatorNode> node_;
  std::thread thread_;
};

class ControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
      if (ParamReader(pnh).boolean("shared_queue", false)) {
        // Served by the simulator nodelet's loop, in its thread.
        nh.setCallbackQueue(shared_callback_queue());
        pnh.setCallbackQueue(shared_callback_queue());
      }
      node_ = std::make_unique<ControllerNode>(nh, pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }

  std::unique_ptr<ControllerNode> node_;
};

}  // namespace quadrotor_sim

PLUGINLIB_EXPORT_CLASS(quadrotor_sim::SimulatorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(quadrotor_sim::ControllerNodelet, nodelet::Nodelet)
