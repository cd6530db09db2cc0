#pragma once
// The time left of a long computation's current stage, from that stage's own rate since it began. A
// new stage name, or a fraction that falls (the same stage run again, as placement is after its
// real-loop pilot), begins the clock again: time spent before never counts, so an estimate is not
// inflated by an earlier stage nor shrunk by a faster one.
#include <optional>
#include <string>

namespace waymark::base {

class StageClock {
 public:
  // Seconds left, or nothing while the stage has not progressed enough to tell (2% and 1 s).
  std::optional<double> left(const std::string& stage, double fraction, double now_s) {
    if (stage != stage_ || fraction < last_ - 1e-9 || last_ < 0.0) {
      stage_ = stage;
      t0_ = now_s;
      f0_ = fraction;
    }
    last_ = fraction;
    if (!(fraction > 0.0 && fraction < 1.0)) return std::nullopt;
    const double progressed = fraction - f0_, elapsed = now_s - t0_;
    if (progressed < 0.02 || elapsed < 1.0) return std::nullopt;
    return elapsed * (1.0 - fraction) / progressed;
  }

 private:
  std::string stage_;
  double t0_ = 0.0, f0_ = 0.0, last_ = -1.0;
};

}  // namespace waymark::base
