#pragma once
// Per-method call counts and time, kept by the generated counting decorators.
#include <chrono>
#include <cstdint>
#include <string_view>

namespace meshswap::glue {

struct CallStats {
  std::string_view name;   // the IDL method name
  std::uint64_t calls = 0;
  double seconds = 0.0;    // wall time inside the calls (steady_clock), their callees included
};

/// Counts one call into `stats` when it ends, returning or throwing.
class CallTimer {
 public:
  explicit CallTimer(CallStats& stats) : stats_(stats), start_(std::chrono::steady_clock::now()) {}
  ~CallTimer() {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
    ++stats_.calls;
    stats_.seconds += elapsed.count();
  }
  CallTimer(const CallTimer&) = delete;
  CallTimer& operator=(const CallTimer&) = delete;

 private:
  CallStats& stats_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace meshswap::glue
