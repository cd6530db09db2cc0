#pragma once
// Cancellation and progress for long core computations (placement, Monte Carlo, formation search).
// A job polls its token between small units of work and throws Cancelled; progress goes to a callback
// that must not touch UI state (the editor hands results over to its UI thread itself).
#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace waymark::jobs {

class CancelToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return flag_.load(std::memory_order_relaxed); }
  void reset() { flag_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

struct Cancelled : Error {
  Cancelled() : Error("cancelled") {}
};

inline void check(const CancelToken* token) {
  if (token && token->cancelled()) throw Cancelled();
}

struct Progress {
  std::string stage;      // "placing", "pruning", "validating", ...
  double fraction = 0.0;  // 0..1 when known, negative when not
  std::string detail;     // one line for a status bar
  std::vector<Eigen::Vector2d> positions;  // placement: the landmark set so far (fixed first), shown as it grows
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace waymark::jobs
