#include "core/session/tasks.hpp"

#include <algorithm>

namespace waymark::session {

TaskRunner::~TaskRunner() { cancel_all(); }

void TaskRunner::start(std::shared_ptr<detail::TaskState> state, std::function<void()> body) {
  reap();
  std::lock_guard lock(m_);
  tasks_.push_back({std::move(state), std::thread(std::move(body))});
}

std::vector<std::pair<std::string, base::Progress>> TaskRunner::running() const {
  std::vector<std::pair<std::string, base::Progress>> out;
  std::lock_guard lock(m_);
  for (const auto& t : tasks_) {
    std::lock_guard task_lock(t.state->m);
    if (!t.state->done && !t.state->cancel.cancelled()) out.emplace_back(t.state->name, t.state->progress);
  }
  return out;
}

void TaskRunner::reap() {
  std::vector<Entry> finished;
  {
    std::lock_guard lock(m_);
    auto done = [](const Entry& e) {
      std::lock_guard task_lock(e.state->m);
      return e.state->done;
    };
    auto split = std::stable_partition(tasks_.begin(), tasks_.end(), [&](const Entry& e) { return !done(e); });
    std::move(split, tasks_.end(), std::back_inserter(finished));
    tasks_.erase(split, tasks_.end());
  }
  // A finished task's thread has only its return left to run: joining it here is immediate.
  for (auto& e : finished) e.thread.join();
}

void TaskRunner::cancel_all() {
  std::vector<Entry> all;
  {
    std::lock_guard lock(m_);
    all = std::move(tasks_);
    tasks_.clear();
  }
  for (auto& e : all) e.state->cancel.cancel();
  for (auto& e : all) e.thread.join();
}

}  // namespace waymark::session
