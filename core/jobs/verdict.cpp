#include "core/jobs/verdict.hpp"

#include <cmath>
#include <cstdio>

#include "core/base/compare_text.hpp"

namespace waymark::jobs {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string interval(const montecarlo::Interval& i, const char* f) {
  return "[" + fmt(f, i.lo) + ", " + fmt(f, i.hi) + "]";
}

Tone tone(montecarlo::Verdict v) {
  switch (v) {
    case montecarlo::Verdict::meets: return Tone::good;
    case montecarlo::Verdict::fails: return Tone::bad;
    case montecarlo::Verdict::undecided: return Tone::open;
  }
  return Tone::unknown;
}

std::string numbers(double p_mc, const montecarlo::Interval& i, double p_run, const montecarlo::Interval& ri) {
  return "p_MC " + fmt("%.4f", p_mc) + " " + interval(i, "%.4f") + ", p_run " + fmt("%.3f", p_run) + " " +
         interval(ri, "%.3f");
}

// A route's row: whether it could be analysed, where it crosses the floor plan, its a-priori check.
VerdictRow route_row(const project::Project& p, const estimation::ProjectAnalysis* analysis, size_t i) {
  VerdictRow r;
  r.trajectory = static_cast<int>(i);
  r.scope = i < p.trajectories.size() && !p.trajectories[i].name.empty() ? p.trajectories[i].name
                                                                         : "route " + std::to_string(i + 1);
  if (analysis && !analysis->trajectories[i].broken.empty()) {
    r.apriori_tone = Tone::bad;
    r.apriori = "NOT ANALYSED: " + analysis->trajectories[i].broken;
    r.broken = true;
    if (i < p.trajectories.size() && !p.trajectories[i].waypoints.empty())
      r.fails_at = p.trajectories[i].waypoints.front().p;
    return r;
  }
  if (analysis && !analysis->trajectories[i].crossings.empty() && analysis->trajectories[i].lin.occluders) {
    const auto& ta = analysis->trajectories[i];
    const auto& c = ta.crossings.front();
    const size_t k = ta.crossings.size();
    r.crossing = "crosses " + estimation::occluder_layer(p, *ta.lin.occluders, c.occluder) + " at t " +
                 std::to_string(c.t) + " (x " + fmt("%.2f", c.at.x()) + ", y " + fmt("%.2f", c.at.y()) + ")" +
                 (k > 1 ? ", " + estimation::crossing_count(k) : "") + ": no robot drives it as drawn";
    r.crossing_at = c.at;
  }
  if (analysis) {
    const auto& ta = analysis->trajectories[i];
    if (ta.guarantee_holds()) {
      r.apriori_tone = Tone::good;
      const int w = ta.worst_t;
      const double d = ta.lin.d_max.empty() ? p.d_max : ta.lin.d_max[w];
      r.apriori = std::string(project::apriori_word(true)) + " (closest at t " + std::to_string(w) + ": a " +
                  base::compare_text(ta.apriori.a[w], "<=", d, "m") + ")";
    } else {
      const int f = ta.first_failure();
      r.apriori_tone = Tone::bad;
      r.fails_t = f;
      r.fails_at = Eigen::Vector2d(ta.trajectory.x[f].head<2>());
      r.apriori = std::string(project::apriori_word(false)) + " at t " + std::to_string(f) + " (x " +
                  fmt("%.2f", r.fails_at->x()) + ", y " + fmt("%.2f", r.fails_at->y()) + "): " + ta.failure_reason(f);
    }
  }
  return r;
}

// The real loop's verdict beside a route's a-priori check, and one line of why where they disagree or it is
// undecided.
void add_montecarlo(VerdictRow& r, const montecarlo::Result& mc, size_t i) {
  const bool run_decides = mc.guarantee == montecarlo::Guarantee::run;
  const auto& t = mc.trajectories[i];
  const montecarlo::Verdict v = run_decides ? t.run_verdict : t.verdict;
  r.montecarlo_tone = tone(v);
  r.montecarlo = std::string(project::verdict_word(v)) + " p_min " + fmt("%.4g", mc.p_min) +
                 (run_decides ? " (whole runs)" : "") + ": " +
                 numbers(t.p_mc, t.interval, t.p_run, t.p_run_interval);
  // Disagreement: the a-priori check is the linearized model's; Monte Carlo runs the real loop.
  const bool apriori_ok = r.apriori_tone == Tone::good, apriori_bad = r.apriori_tone == Tone::bad;
  if (apriori_bad && v == montecarlo::Verdict::meets) {
    r.why = "the linearization is pessimistic here: the ellipse leaves d_max at t " + std::to_string(r.fails_t) +
            ", but the simulated robot stays inside; look at t " + std::to_string(r.fails_t) +
            " before relying on it";
    r.look_at = r.fails_at;
  } else if (apriori_ok && v == montecarlo::Verdict::fails) {
    r.why =
        "the linearization is optimistic here: the real loop leaves d_max more often than the ellipse says; "
        "look at t " +
        std::to_string(t.worst.t_begin) + "-" + std::to_string(t.worst.t_end) + " (" +
        fmt("%.1f", 100.0 * t.worst.peak_miss) + "% of episodes outside at t " + std::to_string(t.worst.peak_t) +
        ")";
    r.look_at = t.worst.from;
  } else if (v == montecarlo::Verdict::undecided) {
    // Undecided explained: which interval, against which p_min, and about how many more episodes decide
    // it (the interval narrows as 1 / sqrt(episodes)).
    const auto& iv = run_decides ? t.p_run_interval : t.interval;
    const double p_hat = run_decides ? t.p_run : t.p_mc, half = 0.5 * (iv.hi - iv.lo);
    const double gap = std::abs(p_hat - mc.p_min);
    const double n = static_cast<double>(mc.episodes_done);
    r.why = "undecided: the 95% interval " + interval(iv, "%.4f") + " of " + (run_decides ? "p_run" : "p_MC") +
            " still contains p_min " + fmt("%.4g", mc.p_min);
    // At p = 1 the interval does not narrow as 1 / sqrt(n): its lower end is n / (n + z^2) (Wilson), which
    // passes p_min after z^2 p_min / (1 - p_min) episodes. Where no more are needed by either, nothing is said
    // (issue 47: "about 0 more episodes").
    double more = n * (half / gap) * (half / gap) - n;
    if (p_hat >= 1.0 - 1e-12 && mc.p_min < 1.0) more = 1.96 * 1.96 * mc.p_min / (1.0 - mc.p_min) - n;
    if (gap > 1e-12 && n > 0 && more >= 0.5)
      r.why += "; about " + fmt("%.0f", more) + " more episodes would likely decide it";
    if (mc.stopped_early && mc.verdict == montecarlo::Verdict::fails)
      r.why += " (the run stopped at " + std::to_string(mc.episodes_done) +
               " episodes: another route already fails, which decides the plan)";
  }
}

// A free-navigation area's row: its lanes that hold, and the first that fails.
VerdictRow area_row(const estimation::ProjectAnalysis& analysis, size_t a) {
  const auto& e = analysis.areas[a];
  VerdictRow r;
  r.area = static_cast<int>(a);
  r.scope = e.name;
  r.apriori_tone = e.holds() ? Tone::good : Tone::bad;
  r.apriori = std::string(project::apriori_word(e.holds())) + " on " + e.holding_text();
  for (const auto& ta : analysis.trajectories)
    if (ta.lin.area == r.area && !ta.guarantee_holds() && ta.first_failure() >= 0) {
      r.fails_t = ta.first_failure();
      r.fails_at = Eigen::Vector2d(ta.trajectory.x[r.fails_t].head<2>());
      r.apriori += "; first: \"" + ta.trajectory.name + "\" at t " + std::to_string(r.fails_t) + ": " +
                   ta.failure_reason(r.fails_t);
      break;
    }
  r.montecarlo = "its missions: waymark validate";
  return r;
}

// Overall: every route must hold; the Monte Carlo verdict is per route too, so an overall interval that
// contains p_min can sit beside a failing verdict: the line says which route decides.
VerdictRow overall_row(const std::vector<VerdictRow>& rows, const estimation::ProjectAnalysis* analysis,
                       const montecarlo::Result* mc, size_t n) {
  const bool run_decides = mc && mc->guarantee == montecarlo::Guarantee::run;
  VerdictRow all;
  all.scope = "overall";
  if (analysis) {
    int ok = 0, broken = 0;
    for (size_t i = 0; i < n; ++i)
      ok += analysis->trajectories[i].guarantee_holds(), broken += !analysis->trajectories[i].broken.empty();
    for (const auto& e : analysis->areas) ok += e.holds();
    const size_t total = n + analysis->areas.size();
    all.apriori_tone = ok == static_cast<int>(total) ? Tone::good : Tone::bad;
    all.apriori = (ok == static_cast<int>(total) ? std::string(project::apriori_word(true)) + " on all "
                                                 : std::string(project::apriori_word(false)) + ": holds on ") +
                  std::to_string(ok) + " of " + std::to_string(total) +
                  (analysis->areas.empty() ? " routes" : " routes and areas") +
                  (broken ? "; " + std::to_string(broken) + " cannot be analysed (fix or delete them)" : "");
    for (const auto& r : rows)
      if (r.fails_at && !all.fails_at)
        all.fails_at = r.fails_at, all.fails_t = r.fails_t, all.trajectory = r.trajectory;
  }
  if (mc) {
    const montecarlo::Verdict v = mc->decisive();
    all.montecarlo_tone = tone(v);
    all.montecarlo = std::string(project::verdict_word(v)) + " p_min " + fmt("%.4g", mc->p_min) +
                     (run_decides ? " (whole runs)" : "") + ": " +
                     numbers(mc->p_mc, mc->interval, mc->p_run, mc->p_run_interval) + ", " +
                     std::to_string(mc->episodes_done) + " episodes" + (mc->complete() ? "" : " so far");
    const montecarlo::Interval& overall = run_decides ? mc->p_run_interval : mc->interval;
    if (v == montecarlo::Verdict::fails && overall.hi >= mc->p_min) {
      for (size_t i = 0; i < mc->trajectories.size() && all.why.empty(); ++i) {
        const auto& t = mc->trajectories[i];
        if ((run_decides ? t.run_verdict : t.verdict) != montecarlo::Verdict::fails) continue;
        const auto& ti = run_decides ? t.p_run_interval : t.interval;
        all.why = "the verdict is per route: " + rows[i].scope + " fails (" + (run_decides ? "p_run " : "p_MC ") +
                  interval(ti, "%.4f") + " < " + fmt("%.4g", mc->p_min) + ") though the routes together reach it";
        all.look_at = t.worst.from;
      }
    } else if (all.apriori_tone == Tone::bad && v == montecarlo::Verdict::meets) {
      all.why =
          "Monte Carlo meets p_min where the a-priori check fails: the linearization is pessimistic on the "
          "failing routes; the a-priori guarantee is the one the plan promises";
    } else if (all.apriori_tone == Tone::good && v == montecarlo::Verdict::fails) {
      all.why = "the a-priori check holds but the real loop fails: the linearization is optimistic; see the routes";
    }
  }
  return all;
}

}  // namespace

std::vector<VerdictRow> verdict_rows(const project::Project& p, const estimation::ProjectAnalysis* analysis,
                                     const montecarlo::Result* mc) {
  std::vector<VerdictRow> rows;
  // The drawn routes; an area's lanes follow them in the analysis and are summed up in the area's row.
  const size_t n = analysis ? std::min(analysis->trajectories.size(), p.trajectories.size()) : p.trajectories.size();
  for (size_t i = 0; i < n; ++i) {
    VerdictRow r = route_row(p, analysis, i);
    if (!r.broken && mc && i < mc->trajectories.size()) add_montecarlo(r, *mc, i);
    rows.push_back(std::move(r));
  }
  for (size_t a = 0; analysis && a < analysis->areas.size(); ++a) rows.push_back(area_row(*analysis, a));
  rows.insert(rows.begin(), overall_row(rows, analysis, mc, n));
  return rows;
}

std::string verdict_text(const std::vector<VerdictRow>& rows, bool areas) {
  std::string out;
  auto line = [&](const VerdictRow& r, const char* what, const std::string& text) {
    if (!text.empty()) out += "  " + r.scope + ": " + what + ": " + text + "\n";
  };
  for (const auto& r : rows) {
    if (r.area >= 0 && !areas) continue;
    line(r, "a priori", r.apriori);
    line(r, "real loop", r.montecarlo);
    line(r, "floor plan", r.crossing);
    line(r, "why", r.why);
  }
  return out;
}

}  // namespace waymark::jobs
