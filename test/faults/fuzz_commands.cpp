// fuzz_commands: sends a simulator rotor-speed commands at full speed:
// random speeds, NaN, +-Inf, huge and negative values, empty arrays, wrong
// lengths (up to 100,000 elements), stamps in the past and the future.
//   fuzz_commands COUNT ROTORS SEED
// Prints `sent N`, `bad N` (the ones a simulator must reject: wrong length or
// non-finite), `good N`.
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "quadrotor_sim/RotorSpeeds.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "fuzz_commands", ros::init_options::AnonymousName);
  if (argc < 4) {
    std::fprintf(stderr, "usage: fuzz_commands COUNT ROTORS SEED\n");
    return 2;
  }
  const long count = std::stol(argv[1]);
  const int rotors = std::stoi(argv[2]);
  std::mt19937 rng(static_cast<unsigned>(std::stoul(argv[3])));
  ros::NodeHandle nh;
  // A queue as long as the run: nothing is dropped on this side, so what the
  // simulator counts can be compared with what was sent.
  ros::Publisher pub = nh.advertise<quadrotor_sim::RotorSpeeds>("command/rotor_speeds", count + 10);
  while (ros::ok() && pub.getNumSubscribers() == 0) ros::WallDuration(0.01).sleep();
  ros::WallDuration(0.5).sleep();

  std::uniform_int_distribution<int> kind(0, 9), stamp_kind(0, 2);
  std::uniform_real_distribution<double> speed(-2000.0, 2000.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  long bad = 0, good = 0;
  for (long k = 0; k < count && ros::ok(); ++k) {
    quadrotor_sim::RotorSpeeds m;
    const int c = kind(rng);
    const int s = stamp_kind(rng);  // far future, far past, or none
    m.header.stamp = s == 0 ? ros::Time(1e9) : (s == 1 ? ros::Time(0, 1) : ros::Time());
    std::size_t n = static_cast<std::size_t>(rotors);
    if (c == 0) n = 0;                                    // empty
    if (c == 1) n = static_cast<std::size_t>(rotors) + 1 + rng() % 5;  // too long
    if (c == 2 && rotors > 1) n = rng() % rotors;         // too short
    if (k % 10000 == 3) n = 100000;                       // huge, once in 10,000
    m.angular_velocities.resize(n);
    for (double& w : m.angular_velocities) w = speed(rng);
    if (c == 4 && n > 0) m.angular_velocities[rng() % n] = nan;
    if (c == 5 && n > 0) m.angular_velocities[rng() % n] = (rng() % 2 ? inf : -inf);
    if (c == 6 && n > 0) m.angular_velocities[rng() % n] = 1e300;   // huge but finite: clamped
    if (c == 7 && n > 0) m.angular_velocities[rng() % n] = -1e300;  // negative: clamped
    bool rejected = static_cast<int>(n) != rotors;
    for (double w : m.angular_velocities) rejected = rejected || !std::isfinite(w);
    (rejected ? bad : good) += 1;
    pub.publish(m);
  }
  // Let the queue drain before the publisher goes.
  ros::WallDuration(2.0).sleep();
  std::printf("sent %ld\nbad %ld\ngood %ld\n", bad + good, bad, good);
  return 0;
}
