#pragma once
// Landmark placement (000 V-A, Algorithm 1), its baselines (000 VI-D), pruning and constraints.
#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"
#include "core/project/project.hpp"

namespace waymark::placement {

enum class Method { greedy, on_trajectory, on_grid, random };
std::string_view to_string(Method m);
Method method_from_string(std::string_view name);  // throws waymark::Error

// Progress of a placement, with the landmark set so far (fixed first) so that a view can show it grow.
struct Growth : base::Progress {
  std::vector<Eigen::Vector2d> positions;
  // The local search's forecast of its whole time in seconds, from its own trials (negative: none yet);
  // jobs::PlaceClock counts it in the time left.
  double local_search_s = -1.0;
  // Seconds per step of one a-priori analysis of the set, as pruning timed it (negative: not yet), and the drawn
  // routes' steps: what the real-loop pilot's time is estimated from (jobs::PlaceClock).
  double analysis_step_s = -1.0;
  std::int64_t route_steps = 0;
};
using GrowthFn = std::function<void(const Growth&)>;

struct Options {
  Method method = Method::greedy;
  bool prune = true;            // the pruning pass and local search after the greedy
  bool redundancy = false;      // the guarantee must hold with any one placed landmark missing
  bool extend = false;          // keep every landmark there (as if fixed; the flags stay) and add where it fails
  int threads = 0;              // 0: all cores; the result does not depend on it
  int max_landmarks = 0;        // stop after this many placed landmarks (0: no cap; the greedy ends by itself)
  double target_scale = 1.0;    // internal target a_t <= target_scale * d_max(x*_t); repair tightens it (< 1)
  std::optional<double> p_min;  // internal p_min in place of the project's (000 V-B: rerun with a larger p_min)
  std::uint64_t seed = 1;       // the random baseline
  // m: a marker installed this far from its planned position is still seen wherever the plan counts on it
  // (every field-of-view boundary is moved inwards by it while placing; the analysis uses the exact rule).
  double install_tolerance = 0.005;
  // m: a landmark whose measurement is undefined straight overhead (bearing, planar range) counts only where
  // it is at least this far from every point of the deviation ellipse. Nearer, the real EKF's update is far
  // from linear and breaks the filter (docs/model.md, Linearization radius); jobs::place derives it from a
  // pilot of the real loop. 0: the plain rule.
  double linearization_radius = 0.0;
  GrowthFn progress;  // landmarks placed and the share of the route steps covered (fraction)
  const base::CancelToken* cancel = nullptr;
};

struct TrajectoryStatus {
  std::string name;
  int T = 0;
  int t_max = -1;
};

// Why a task cannot be solved: where the guarantee cannot be reached with any single landmark.
struct Infeasibility {
  std::string trajectory;
  int t = 0;
  Eigen::Vector2d where = Eigen::Vector2d::Zero();
  double d_max = 0.0;   // asked there
  double best_a = 0.0;  // the best a_t any candidate landmark reaches there
  std::string message;  // one sentence for the user
};

struct Result {
  std::vector<project::Landmark> landmarks;  // fixed ones first, then the placed ones (new stable ids)
  bool valid = false;                        // t_max = T on every trajectory
  std::vector<TrajectoryStatus> trajectories;
  int fixed_count = 0;
  int greedy_count = 0;  // placed by the greedy (or the baseline) before pruning
  int placed_count = 0;  // placed after pruning and local search
  // Mounting surfaces (docs/model.md, Line of sight): the candidate points along them; 0: none used.
  int surface_candidates = 0;
  std::vector<std::string> surface_layers;
  double seconds = 0.0;
  // Where the time went: the greedy (or the baseline), the removal pass and the local search.
  double greedy_seconds = 0.0, removal_seconds = 0.0, local_search_seconds = 0.0;
  std::optional<Infeasibility> infeasible;
  // Where the greedy gave up on a min_visible it could not raise and a baseline found a set (then pruned):
  // the baseline's name and the greedy's message, said beside the result. Empty otherwise.
  std::string fallback, greedy_gave_up;
};

// Places landmarks for every trajectory of the project (one shared set). Fixed landmarks are kept and used;
// landmarks that are not fixed are replaced. Throws base::Cancelled when cancelled.
Result place_landmarks(const project::Project& p, const Options& options);

struct Context;

// place_landmarks in its two halves, so that a caller can look at the greedy's set before pruning makes it
// smaller (jobs::place runs its pilot there, and prunes only the plan it keeps). `p` must outlive it.
class Planner {
 public:
  // Runs the greedy (or the baseline). Throws as place_landmarks.
  Planner(const project::Project& p, const Options& options);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;
  // Whether the greedy found a set (it may still fail the final check).
  bool found() const;
  // The greedy's set as the project would hold it: fixed first, then the placed ones, named.
  std::vector<project::Landmark> landmarks() const;
  int fixed_count() const { return r_.fixed_count; }
  double seconds() const;  // so far
  // Pruning's removal pass, where pruning is asked (once; finish makes it otherwise). landmarks() follows.
  void remove_landmarks();
  // Prunes (where asked) and checks the set: place_landmarks' result. Once.
  Result finish();

 private:
  bool prunes() const;
  const project::Project& p_;
  Options options_;
  std::unique_ptr<Context> ctx_;
  std::vector<Eigen::Vector2d> set_, greedy_set_;
  Result r_;
  bool removed_ = false;
  std::chrono::steady_clock::time_point start_;
  bool early_ = false;  // the result is already final (no mounting candidate)
};

}  // namespace waymark::placement
