// Who commands a vehicle: the senders (node names) of its recent rotor
// commands, on whichever topic, so that a front end can tell when two of
// them mix their commands (each command replaces the other's, and the
// vehicle flies neither). No ROS here: names and times are handed in.
#pragma once

#include <iterator>
#include <map>
#include <set>
#include <string>

namespace quadrotor_sim {

class CommandSources {
 public:
  /// A sender counts as commanding for `window` s after its last command.
  explicit CommandSources(double window = 1.0) : window_(window) {}

  /// `sender` sent a command on `topic` at time `now` (s, any steady clock).
  /// Returns how many senders command the vehicle now (this one included).
  int heard(const std::string& sender, const std::string& topic, double now) {
    // The usual case, one sender on one topic, without touching the map.
    if (senders_.size() == 1) {
      auto& [name, s] = *senders_.begin();
      if (name == sender && s.topics.size() == 1 && *s.topics.begin() == topic) {
        s.last = now;
        return 1;
      }
    }
    for (auto it = senders_.begin(); it != senders_.end();) {
      it = now - it->second.last > window_ && it->first != sender ? senders_.erase(it) : std::next(it);
    }
    Sender& s = senders_[sender];
    s.last = now;
    s.topics.insert(topic);
    return count();
  }

  int count() const { return static_cast<int>(senders_.size()); }

  /// "/a on command/rotor_speeds, /b on command/motor_speed", in name order.
  std::string describe() const {
    std::string out;
    for (const auto& [name, s] : senders_) {
      out += (out.empty() ? "" : ", ") + (name.empty() ? std::string("(unnamed)") : name) + " on ";
      std::string topics;
      for (const std::string& t : s.topics) topics += (topics.empty() ? "" : " and ") + t;
      out += topics;
    }
    return out;
  }

 private:
  struct Sender {
    double last = 0.0;
    std::set<std::string> topics;
  };
  double window_;
  std::map<std::string, Sender> senders_;
};

}  // namespace quadrotor_sim
