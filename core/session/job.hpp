#pragma once
// An explicit job on the worker's lane (auto-place, optimize a formation): one type each, run by the worker with
// its progress and cancel token, holding its own result once done. A new kind of job is a new type: the worker
// runs any Job, and a front end reads the results of the types it knows (JobResult::as).
#include <Eigen/Core>
#include <functional>
#include <string_view>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"

namespace waymark::session {

struct JobContext {
  std::function<void(const base::Progress&)> progress;
  std::function<void(std::vector<Eigen::Vector2d>)> provisional;  // a placement's landmark set so far
  const base::CancelToken* cancel = nullptr;
};

class Job {
 public:
  virtual ~Job() = default;
  virtual std::string_view name() const = 0;  // for the status bar ("auto-place")
  // Throws base::Cancelled when the context's token is cancelled, std::exception on failure.
  virtual void run(const JobContext& context) = 0;
};

}  // namespace waymark::session
