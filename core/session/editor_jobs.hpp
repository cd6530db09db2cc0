#pragma once
// The jobs the editor starts on the worker's lane (job.hpp): auto-place (and its extension) through jobs::place,
// the repair of place --validate, and the formation optimizer.
#include <memory>
#include <optional>

#include "core/formation/optimizer.hpp"
#include "core/jobs/repair.hpp"
#include "core/placement/placement.hpp"
#include "core/session/job.hpp"
#include "core/session/worker.hpp"

namespace waymark::session {

// Placement through the real-loop pilot, as `waymark place` does (jobs/place.hpp), from a snapshot of the project.
class PlacementJob final : public Job {
 public:
  PlacementJob(std::shared_ptr<const Snapshot> snapshot, placement::Options options)
      : snapshot_(std::move(snapshot)), options_(std::move(options)) {}
  std::string_view name() const override { return "auto-place"; }
  void run(const JobContext& context) override;
  // What it started from: the front end rebases its result onto the edits made while it ran.
  const std::shared_ptr<const Snapshot>& snapshot() const { return snapshot_; }
  const std::optional<placement::Result>& result() const { return result_; }

 private:
  std::shared_ptr<const Snapshot> snapshot_;
  placement::Options options_;
  std::optional<placement::Result> result_;
};

// The repair both front ends mean (place --validate; the editor's Repair here): every landmark kept, placed
// where the guarantee fails, validated in the real loop, and repaired round by round until the verdict meets
// p_min (jobs::validate_and_repair). Each round is a progress report in the words of repair_round_text.
class RepairJob final : public Job {
 public:
  RepairJob(std::shared_ptr<const Snapshot> snapshot, jobs::RepairOptions options)
      : snapshot_(std::move(snapshot)), options_(std::move(options)) {}
  std::string_view name() const override { return "repair"; }
  void run(const JobContext& context) override;
  const std::shared_ptr<const Snapshot>& snapshot() const { return snapshot_; }
  const std::optional<jobs::RepairResult>& result() const { return result_; }

 private:
  std::shared_ptr<const Snapshot> snapshot_;
  jobs::RepairOptions options_;
  std::optional<jobs::RepairResult> result_;
};

// 003's formation optimizer on a team.
class FormationOptimizeJob final : public Job {
 public:
  FormationOptimizeJob(formation::Team team, formation::OptimizerOptions options)
      : team_(std::move(team)), options_(options) {}
  std::string_view name() const override { return "optimizing"; }
  void run(const JobContext& context) override;
  const std::optional<formation::OptimizationResult>& result() const { return result_; }

 private:
  formation::Team team_;
  formation::OptimizerOptions options_;
  std::optional<formation::OptimizationResult> result_;
};

}  // namespace waymark::session
