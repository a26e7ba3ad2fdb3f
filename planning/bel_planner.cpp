#include "planning/bel_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "planning/path_shortcut.h"
#include "planning/planner_params.h"

namespace limbic {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Position along a polyline route, tracked monotonically so that a route folding back on
/// itself (out of a bug trap) is followed in order rather than short-circuited.
class RouteFollower {
 public:
  explicit RouteFollower(const Path& route) : route_(route) {}

  /// Advances the progress index to the route vertex nearest p within a short window ahead and
  /// returns the point `lookahead_m` further along the route.
  Eigen::Vector3d carrot(const Eigen::Vector3d& p, double lookahead_m) {
    const std::size_t window_end = std::min(route_.size(), progress_ + kWindow);
    double best = (route_[progress_] - p).squaredNorm();
    for (std::size_t i = progress_ + 1; i < window_end; ++i) {
      const double d = (route_[i] - p).squaredNorm();
      if (d <= best) {
        best = d;
        progress_ = i;
      }
    }
    double remaining = lookahead_m;
    for (std::size_t i = progress_; i + 1 < route_.size(); ++i) {
      const double segment = (route_[i + 1] - route_[i]).norm();
      if (segment >= remaining)
        return route_[i] + (route_[i + 1] - route_[i]) * (remaining / segment);
      remaining -= segment;
    }
    return route_.back();
  }
  const Eigen::Vector3d& current() const { return route_[progress_]; }

 private:
  static constexpr std::size_t kWindow = 12;
  const Path& route_;
  std::size_t progress_ = 0;
};

Eigen::Vector3d unitOrZero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

PlanResult finish(PlannerStatus status, Path path, Clock::time_point start,
                  std::uint64_t checks, std::uint64_t iterations) {
  PlanResult result;
  result.status = status;
  result.path = std::move(path);
  result.stats.planning_time_s = secondsSince(start);
  result.stats.collision_checks = checks;
  result.stats.iterations = iterations;
  return result;
}

}  // namespace

BelWaypointLearner::BelWaypointLearner(const BelPlannerGains& gains) : gains_(gains) { reset(); }

void BelWaypointLearner::reset() {
  for (auto& unit : units_) unit = BelUnit<3>(BelLearningRates{gains_.k_v, gains_.k_w});
}

Eigen::Vector3d BelWaypointLearner::step(const Eigen::Vector3d& u_pf,
                                         const Eigen::Vector3d& upsilon,
                                         const Eigen::Vector3d& effort_channel) {
  // eq. 6.13 / 6.14, per axis, split into the three sensory channels of the unit.
  const auto& s = gains_.k_si;
  const auto& e = gains_.k_es;
  Eigen::Vector3d u_bel;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d si(s[4] * u_pf[a], s[5] * upsilon[a], effort_channel[a]);
    const double es = e[4] * u_pf[a] + e[5] * upsilon[a] + effort_channel[a];
    u_bel[a] = units_[a].step(si, es);  // eq. 6.15, learning towards MO = ES (6.16)
  }
  return u_bel;
}

bool BelWaypointLearner::learningRatesStable() const {
  return std::all_of(units_.begin(), units_.end(),
                     [](const BelUnit<3>& u) { return u.learningRateViolations() == 0; });
}

Eigen::Vector3d potentialField(const Eigen::Vector3d& p, const Eigen::Vector3d& goal,
                               const ClearanceResult& clearance, const BelPlannerGains& gains) {
  Eigen::Vector3d field = clampNorm(gains.attractive_gain * (goal - p), 1.0);
  if (clearance.found && clearance.distance_m < gains.influence_distance_m) {
    // Khatib's repulsion, bounded so a near-contact does not swamp the other channels.
    const double d = std::max(clearance.distance_m, 0.05);
    const double magnitude =
        gains.repulsive_gain * (1.0 / d - 1.0 / gains.influence_distance_m) / (d * d);
    field += std::min(magnitude, 2.0) * clearance.direction;
  }
  return field;
}

BelPlanner::BelPlanner(BelPlannerOptions options) : options_(options) {
  if (options_.step_m <= 0.0 || options_.lookahead_m <= 0.0)
    throw std::invalid_argument("bel planner: step and lookahead must be positive");
}

PlanResult BelPlanner::solve(const PlanningProblem& problem) {
  const Clock::time_point start_time = Clock::now();
  const CollisionChecker& checker = *problem.checker;
  std::uint64_t checks = 0;
  const auto segmentFree = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    ++checks;
    return checker.segmentFree(a, b);
  };

  checks += 2;
  if (!checker.pointFree(problem.start) || !checker.pointFree(problem.goal))
    return finish(PlannerStatus::kInvalidInput, {}, start_time, checks, 0);

  // Υ(EI): the coarse navigation route through free space.
  const NavigationGrid grid(checker, options_.grid);
  const GridRoute route = grid.route(problem.start, problem.goal);
  checks += grid.collisionChecks() + route.expanded_cells;  // lazy cell + join checks
  if (route.status == RouteStatus::kNoRoute)
    return finish(PlannerStatus::kInfeasible, {}, start_time, checks, 0);
  if (route.status == RouteStatus::kBudgetExhausted)
    return finish(PlannerStatus::kTimeout, {}, start_time, checks, 0);

  RouteFollower follower(route.points);
  BelWaypointLearner learner(options_.gains);
  const QueryScope repulsion_scope{0.0, true, options_.gains.influence_distance_m};
  Path path{problem.start};
  Eigen::Vector3d p = problem.start;
  std::uint64_t iteration = 0;
  for (; iteration < options_.max_iterations; ++iteration) {
    const double to_goal = (problem.goal - p).norm();
    if (to_goal <= options_.step_m && segmentFree(p, problem.goal)) {
      if (to_goal > 0.0) path.push_back(problem.goal);
      break;
    }
    if (secondsSince(start_time) > problem.time_limit_s)
      return finish(PlannerStatus::kTimeout, std::move(path), start_time, checks, iteration);

    ++checks;
    const ClearanceResult clearance = checker.clearance(p, repulsion_scope);
    const Eigen::Vector3d u_pf = potentialField(p, problem.goal, clearance, options_.gains);
    const Eigen::Vector3d carrot = follower.carrot(p, options_.lookahead_m);
    const Eigen::Vector3d upsilon = unitOrZero(carrot - p);
    const Eigen::Vector3d u_bel = learner.step(u_pf, upsilon, Eigen::Vector3d::Zero());

    const Eigen::Vector3d delta = clampNorm(options_.step_m * u_bel, options_.step_m);
    if (delta.squaredNorm() < 1e-12) continue;  // weights start at 0: the first steps learn
    Eigen::Vector3d next = p + delta;
    // A blocked BEL step falls back to the navigation route, whose moves are free by
    // construction (planning/navigation_grid.h): first towards the carrot, then onto the route.
    if (!segmentFree(p, next)) {
      next = p + clampNorm(carrot - p, options_.step_m);
      if (!segmentFree(p, next)) {
        next = follower.current();
        if (!segmentFree(p, next))
          return finish(PlannerStatus::kApproximateSolution, std::move(path), start_time, checks,
                        iteration);
      }
    }
    path.push_back(next);
    p = next;
  }
  if ((path.back() - problem.goal).norm() > problem.goal_tolerance_m)
    return finish(PlannerStatus::kTimeout, std::move(path), start_time, checks, iteration);

  if (options_.shortcut) checks += shortcutPath(checker, path);
  // Never report a path that fails the geometry service's check as a success.
  checks += path.size();
  const PlannerStatus status = checker.validatePath(path)
                                   ? PlannerStatus::kApproximateSolution
                                   : PlannerStatus::kExactSolution;
  return finish(status, std::move(path), start_time, checks, iteration);
}

/// Visits every named parameter of the options, so reading and listing share one table.
template <typename Options, typename F>
void forEachParam(Options& o, const F& f) {
  for (std::size_t i = 0; i < 6; ++i) {
    f("k_si" + std::to_string(i + 1), o.gains.k_si[i]);
    f("k_es" + std::to_string(i + 1), o.gains.k_es[i]);
  }
  f("k_v", o.gains.k_v);
  f("k_w", o.gains.k_w);
  f("attractive_gain", o.gains.attractive_gain);
  f("repulsive_gain", o.gains.repulsive_gain);
  f("influence_distance", o.gains.influence_distance_m);
  f("step", o.step_m);
  f("lookahead", o.lookahead_m);
  f("max_iterations", o.max_iterations);
  f("shortcut", o.shortcut);
  f("cell_size", o.grid.cell_size_m);
  f("heuristic_weight", o.grid.heuristic_weight);
}

PlannerParams BelPlanner::params() const {
  PlannerParams listed;
  forEachParam(options_, [&](const std::string& name, const auto& value) {
    listed[name] = formatParam(value);
  });
  return listed;
}

std::unique_ptr<Planner> BelPlanner::fromParams(const PlannerParams& params) {
  BelPlannerOptions options;
  ParamReader reader("bel", params);
  forEachParam(options, [&](const std::string& name, auto& value) { reader.read(name, value); });
  reader.rejectUnread();
  return std::make_unique<BelPlanner>(options);
}

}  // namespace limbic
