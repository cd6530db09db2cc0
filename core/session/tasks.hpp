#pragma once
// Background tasks for the front ends: named work with progress, cancel and a typed result or error,
// polled by the UI thread without waiting. The runner owns every thread it starts: a task whose handle is
// dropped is cancelled and joined by the runner, and the runner's destructor cancels and joins them all, so
// nothing is left running unowned. Imports, exports and image decoding run here; the editor's live
// analysis, Monte Carlo and the explicit jobs that must not compete with it (auto-place, formation
// optimize) run on the worker's own lane (worker.hpp).
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"

namespace waymark::session {

namespace detail {
// What a task shares with its handle, whatever it returns.
struct TaskState {
  std::string name;
  base::CancelToken cancel;
  mutable std::mutex m;
  base::Progress progress;
  bool done = false;
  std::exception_ptr error;
  void report(const base::Progress& p) {
    std::lock_guard lock(m);
    progress = p;
  }
};
template <class T>
struct TypedState : TaskState {
  std::optional<T> value;
};
}  // namespace detail

// The handle the UI keeps. Move-only; dropping it cancels the task (the runner still joins it).
template <class T>
class Task {
 public:
  Task() = default;
  explicit Task(std::shared_ptr<detail::TypedState<T>> s) : s_(std::move(s)) {}
  Task(Task&&) noexcept = default;
  Task& operator=(Task&& o) noexcept {
    if (this != &o) {
      cancel();
      s_ = std::move(o.s_);
    }
    return *this;
  }
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  ~Task() { cancel(); }

  explicit operator bool() const { return s_ != nullptr; }
  const std::string& name() const { return s_->name; }
  bool done() const {
    if (!s_) return false;
    std::lock_guard lock(s_->m);
    return s_->done;
  }
  base::Progress progress() const {
    if (!s_) return {};
    std::lock_guard lock(s_->m);
    return s_->progress;
  }
  void cancel() {
    if (s_) s_->cancel.cancel();
  }
  bool cancelled() const { return s_ && s_->cancel.cancelled(); }
  // Once done: the result, or the task's exception rethrown (base::Cancelled when it was cancelled). The
  // handle is empty afterwards.
  T take() {
    auto s = std::move(s_);
    std::lock_guard lock(s->m);
    if (s->error) std::rethrow_exception(s->error);
    return std::move(*s->value);
  }

 private:
  std::shared_ptr<detail::TypedState<T>> s_;
};

class TaskRunner {
 public:
  TaskRunner() = default;
  ~TaskRunner();  // cancels every task and joins it
  TaskRunner(const TaskRunner&) = delete;
  TaskRunner& operator=(const TaskRunner&) = delete;

  // Starts `work(cancel, progress)` on its own thread; it polls `cancel` (base::check) and reports through
  // `progress`, which only stores the last report for the UI to read.
  template <class T>
  Task<T> run(std::string name, std::function<T(const base::CancelToken&, const base::ProgressFn&)> work) {
    auto s = std::make_shared<detail::TypedState<T>>();
    s->name = std::move(name);
    start(s, [s, work = std::move(work)] {
      const base::ProgressFn report = [raw = s.get()](const base::Progress& p) { raw->report(p); };
      std::optional<T> v;
      std::exception_ptr e;
      try {
        v.emplace(work(s->cancel, report));
      } catch (...) {
        e = std::current_exception();
      }
      std::lock_guard lock(s->m);
      s->value = std::move(v);
      s->error = e;
      s->done = true;
    });
    return Task<T>(std::move(s));
  }

  // The names and progress of the tasks still running (the status bar), oldest first.
  std::vector<std::pair<std::string, base::Progress>> running() const;
  // Joins the threads of finished tasks; run() calls it too.
  void reap();
  // Cancels every task and joins it (a project being closed).
  void cancel_all();

 private:
  struct Entry {
    std::shared_ptr<detail::TaskState> state;
    std::thread thread;
  };
  void start(std::shared_ptr<detail::TaskState> state, std::function<void()> body);
  mutable std::mutex m_;
  std::vector<Entry> tasks_;
};

}  // namespace waymark::session
