#pragma once
// Progress of a long command on stderr: a bar redrawn in place on a terminal, plain lines (at most one
// every few seconds) otherwise; elapsed and estimated time left from the fraction done. And Ctrl-C as a
// clean stop: the first SIGINT (or SIGTERM) cancels the job through its token, so nothing half-written is left.
#include <chrono>
#include <string>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"
#include "core/base/stage_clock.hpp"

namespace waymark::app {

class ProgressLine {
 public:
  ProgressLine();
  ~ProgressLine();
  void operator()(const base::Progress& p);
  // Clears the bar (terminal) before the results are printed.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool terminal_;
  Clock::time_point start_, last_;
  base::StageClock stage_clock_;
  bool drawn_ = false;
};

// While alive, SIGINT and SIGTERM cancel `token()` instead of killing the process (a second one kills it); the
// command then ends with "interrupted; nothing was written" and exit status 130.
class InterruptToCancel {
 public:
  InterruptToCancel();
  ~InterruptToCancel();
  const base::CancelToken* token() const;
};

}  // namespace waymark::app
