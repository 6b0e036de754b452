// The lockstep protocol, in one place. The simulator and the controller both
// follow it; no ROS here (stamps are integer nanoseconds of sim time).
//
// Who waits for what:
//   1. The simulator owns sim time. It steps the world until odometry falls
//      due (every 1 / odom_rate s of sim time), publishes the odometry of
//      every vehicle stamped with the sim time t_k, and then holds sim time
//      at t_k until every vehicle has a command that answers it.
//   2. The controller answers each odometry message at once, in the thread
//      that receives it, with one rotor command.
// The stamp rule: a command answers odometry stamped t_k when its header
//   stamp is t_k or later. The controller stamps each command with the stamp
//   of the odometry it answers (command_stamp_for). A command with a zero
//   stamp counts as "commanded" but answers no particular odometry.
// The first-command rule: until a vehicle's first command arrives, the
//   simulator sends that vehicle's odometry again every kFirstRepeat s of wall
//   time (a controller that was still connecting may have missed it) and
//   holds sim time for as long as that takes.
// Timeouts: once a vehicle has been commanded, the simulator waits at most
//   the command timeout (wall time) for an answer, then warns and goes on
//   with the last command; the vehicle's own command timeout (sim time) then
//   spins its rotors down if no command comes at all.
// The leave rule: a vehicle whose commanders all left (no node publishes on
//   its command topics any more: a controller stopped, or the launch is
//   shutting down) is not waited for, and no warning is due; from its next
//   command on it is waited for again.
//
// A swarm in K shards (simulator processes with ~shard_index s, ~shard_count
// K, ~swarm_count N; core/runtime/shard.hpp keeps the books):
//   Blocks: shard s steps a contiguous block of uav1 ... uavN (shard_block),
//     each vehicle with its swarm-wide index's topics, frame, services, wind
//     stream and sensor seed.
//   Windows: a window is the odometry period (window_steps physics steps).
//     At each window end t_w every shard publishes its ShardState on
//     shard_barrier (stamp t_w, step w, the positions, world velocities and
//     masses of its vehicles, whom it waits for) and holds until every
//     shard it waits for has reported step w (or is past it). Only then does
//     it resolve collisions, publish odometry (and, in lockstep, wait for
//     the commands above) and step the next window. So no shard starts
//     window w + 1 before all have finished window w, and sim time advances
//     only when every shard has finished the window: shard 0 alone
//     publishes /clock (at window ends only) and serves pause / unpause.
//   Collisions: once per window, at its end, for every pair alike (within a
//     shard too; one process steps them per physics step): every shard
//     evaluates all pairs over every vehicle reported for w, in swarm-wide
//     order, with the same code on the same numbers, so each gets the same
//     bits, and writes only its own vehicles. A pair is owned (logged,
//     counted in collision_pairs) by the shard of its lower-indexed vehicle;
//     each vehicle counts its own contacts. No pair is missed or counted
//     twice, and K = 1 and K = 2 give the same trajectories. Two vehicles
//     closing at v may overlap by up to v * window before they are pushed
//     apart (2 m/s at 50 Hz: 4 cm); a window must be shorter than 2 r / v
//     for them not to pass through each other.
//   Alive: a waiting shard sends its last report again every kFirstRepeat s
//     of wall time (waiting for shards, commands, or paused).
//   Timeouts: a shard waited for that says nothing for ~shard_timeout s of
//     wall time (default ~command_timeout) is named in a rate-limited
//     warning and no longer waited for; the others go on without its
//     vehicles. Heard again, it is waited for again.
//   Start and rejoin: the start (step 0) waits for every shard with no
//     timeout: a swarm starts whole. A starting shard that hears a shard
//     past step 0 that does not wait for it is a restart: it starts its
//     vehicles at their initial states at that shard's step, the swarm's
//     current sim time.
//   Refused: a report from an unknown shard, a swarm of another size, a
//     window of another length or an end off the window grid, a block that
//     is not the sender's, or non-finite numbers: logged (rate-limited, with
//     the topic and why) and counted (reports_rejected), never waited on.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace quadrotor_sim::lockstep {

/// s of wall time between repeats of the first odometry.
constexpr double kFirstRepeat = 0.1;

/// The header stamp a controller puts on the command answering odometry
/// stamped `odometry_stamp_ns`.
inline std::int64_t command_stamp_for(std::int64_t odometry_stamp_ns) { return odometry_stamp_ns; }

/// What the simulator does next while it waits.
enum class Decision {
  kGo,           ///< every vehicle answered: step on
  kWait,         ///< keep serving callbacks
  kResendFirst,  ///< past the deadline, some vehicle never commanded: resend its odometry, wait kFirstRepeat more
  kGiveUp,       ///< past the deadline: warn and step on with the last commands
};

/// The simulator's side: which vehicle has answered which odometry.
class Gate {
 public:
  explicit Gate(int vehicles) : stamps_(vehicles, kNever) {}

  /// Vehicle i accepted a command with this header stamp (ns; 0: none).
  void commanded(int i, std::int64_t stamp_ns) { stamps_[i] = stamp_ns == 0 ? 1 : stamp_ns; }
  /// Vehicle i went back to its start: it waits for a first command again.
  void forget(int i) { stamps_[i] = kNever; }
  /// Vehicle i's commanders left: not waited for until its next command.
  void left(int i) { stamps_[i] = kLeft; }
  bool ever_commanded(int i) const { return stamps_[i] != kNever; }
  /// Vehicle i has a command for odometry stamped `stamp_ns` (the stamp rule).
  bool answered(int i, std::int64_t stamp_ns) const { return ever_commanded(i) && stamps_[i] >= stamp_ns; }

  Decision decide(std::int64_t stamp_ns, bool past_deadline) const {
    bool all = true, any_never = false;
    for (int i = 0; i < static_cast<int>(stamps_.size()); ++i) {
      all = all && answered(i, stamp_ns);
      any_never = any_never || !ever_commanded(i);
    }
    if (all) return Decision::kGo;
    if (!past_deadline) return Decision::kWait;
    return any_never ? Decision::kResendFirst : Decision::kGiveUp;
  }
  /// The vehicles without an answer to odometry stamped `stamp_ns`.
  std::vector<int> unanswered(std::int64_t stamp_ns) const {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(stamps_.size()); ++i) {
      if (!answered(i, stamp_ns)) out.push_back(i);
    }
    return out;
  }

 private:
  static constexpr std::int64_t kNever = -1;
  static constexpr std::int64_t kLeft = std::numeric_limits<std::int64_t>::max();  // answers every stamp
  std::vector<std::int64_t> stamps_;
};

}  // namespace quadrotor_sim::lockstep
