// What the command-line tools (offline runner, identification) share: the
// usage error, number parsing and the option loop's first checks. No ROS.
#pragma once

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

namespace quadrotor_sim::cli {

/// A bad argument; main() prints it on one line and exits 2.
struct UsageError {
  std::string message;
};

[[noreturn]] inline void bad(const std::string& message) { throw UsageError{message}; }

/// A finite number, or a UsageError naming the option.
inline double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    bad(option + ": '" + text + "' is not a number");
  }
  if (used != text.size()) bad(option + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) bad(option + ": '" + text + "' is not finite");
  return value;
}

/// A whole number from lo to hi (hi the largest long: no upper bound), or a
/// UsageError naming the option and the range.
inline long parse_whole(const std::string& text, const std::string& option, long lo,
                        long hi = std::numeric_limits<long>::max()) {
  const double value = parse_number(text, option);
  const bool unbounded = hi == std::numeric_limits<long>::max();
  // The largest long as a double is 2^63, one past it: strictly below that.
  const double top = static_cast<double>(hi);
  const bool within = value >= static_cast<double>(lo) && (unbounded ? value < top : value <= top);
  if (!within || value != std::floor(value)) {
    bad(option + ": expected a whole number " +
        (unbounded ? ">= " + std::to_string(lo) : "from " + std::to_string(lo) + " to " + std::to_string(hi)));
  }
  return static_cast<long>(value);
}

/// argv[i] as an option: --help prints `usage` and exits 0; anything not
/// starting with "--" is refused.
inline std::string option_at(char** argv, int i, const char* usage) {
  const std::string opt = argv[i];
  if (opt == "--help" || opt == "-h") {
    std::cout << usage;
    std::exit(0);
  }
  if (opt.rfind("--", 0) != 0) bad("unexpected argument '" + opt + "'");
  return opt;
}

/// main() of a tool: `run()`'s exit code, or 2 with one line on stderr for
/// a bad argument or a file that cannot be used (every error of the
/// libraries is a std::exception that names the file and the key).
template <typename Run>
int guarded_main(const char* tool, Run&& run) {
  try {
    return run();
  } catch (const UsageError& e) {
    std::cerr << tool << ": " << e.message << " (see --help)\n";
  } catch (const std::exception& e) {
    std::cerr << tool << ": " << e.what() << '\n';
  }
  return 2;
}

}  // namespace quadrotor_sim::cli
