#include "planning/navigation_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace limbic {
namespace {

enum class CellState : std::uint8_t { kUnknown, kFree, kBlocked };

constexpr std::int32_t kNoParent = -1;

struct OpenEntry {
  float f;
  std::int32_t cell;
  bool operator>(const OpenEntry& other) const { return f > other.f; }
};

/// The 26 neighbour offsets with their lengths in cells.
struct Offsets {
  std::vector<Eigen::Vector3i> steps;
  std::vector<float> lengths;
  Offsets() {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          steps.emplace_back(dx, dy, dz);
          lengths.push_back(static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz)));
        }
  }
};
const Offsets& neighbourOffsets() {
  static const Offsets offsets;
  return offsets;
}

/// Cells within this many cells of the start (goal) may be joined to it by a checked segment.
constexpr int kConnectRadiusCells = 2;

/// Clearance queries look this many cells far; a larger free ball marks more cells per query
/// but each query then sees more obstacles.
constexpr double kBallRangeCells = 8.0;

/// Calls f on every in-grid cell of the cube of half-width `radius` around `c`.
template <typename Inside, typename F>
void forEachCellInCube(const Eigen::Vector3i& c, int radius, const Inside& inside, const F& f) {
  for (int dx = -radius; dx <= radius; ++dx)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dz = -radius; dz <= radius; ++dz) {
        const Eigen::Vector3i cell = c + Eigen::Vector3i(dx, dy, dz);
        if (inside(cell)) f(cell);
      }
}

}  // namespace

NavigationGrid::NavigationGrid(const CollisionChecker& checker, NavigationGridOptions options)
    : checker_(checker),
      options_(options),
      cell_size_m_(options.cell_size_m > 0.0 ? options.cell_size_m
                                             : checker.body().boundingRadius()),
      inflation_m_(0.5 * std::sqrt(3.0) * cell_size_m_) {
  const Bounds& bounds = checker.world().bounds();
  origin_ = bounds.min;
  const Eigen::Vector3d cells = bounds.extent() / cell_size_m_;
  dims_ = cells.array().floor().cast<int>().max(1).matrix();
}

std::optional<NavigationGrid::Cell> NavigationGrid::cellOf(const Eigen::Vector3d& p) const {
  const Cell c = ((p - origin_) / cell_size_m_).array().floor().cast<int>().matrix();
  if (!inside(c)) return std::nullopt;
  return c;
}

Eigen::Vector3d NavigationGrid::centre(const Cell& c) const {
  return origin_ + (c.cast<double>().array() + 0.5).matrix() * cell_size_m_;
}

std::size_t NavigationGrid::index(const Cell& c) const {
  return static_cast<std::size_t>(c.x()) +
         static_cast<std::size_t>(dims_.x()) *
             (static_cast<std::size_t>(c.y()) +
              static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(c.z()));
}

bool NavigationGrid::inside(const Cell& c) const {
  return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
}

GridRoute NavigationGrid::route(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                const QueryScope& scope) const {
  GridRoute result;
  const auto start_cell = cellOf(start);
  const auto goal_cell = cellOf(goal);
  if (!start_cell || !goal_cell) return result;

  const std::size_t n = static_cast<std::size_t>(dims_.prod());
  std::vector<CellState> state(n, CellState::kUnknown);
  std::vector<float> g(n, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> parent(n, kNoParent);
  std::vector<bool> closed(n, false);

  const auto segmentFree = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    ++result.collision_checks;
    return checker_.segmentFree(a, b, scope);
  };
  // One clearance query decides a whole ball of cells: every cell centre within
  // (clearance − inflation) of a free centre is free for the inflated body too.
  QueryScope ball_scope = scope;
  ball_scope.max_range_m = std::min(scope.max_range_m, kBallRangeCells * cell_size_m_);
  const auto isFree = [&](const Cell& c) {
    CellState& s = state[index(c)];
    if (s != CellState::kUnknown) return s == CellState::kFree;
    ++result.collision_checks;
    const Eigen::Vector3d p = centre(c);
    const ClearanceResult clearance = checker_.clearance(p, ball_scope);
    const double free_m =
        (clearance.found ? clearance.distance_m : ball_scope.max_range_m) - inflation_m_;
    if (free_m <= 0.0 || !checker_.world().bounds().contains(p)) {
      s = CellState::kBlocked;
      return false;
    }
    const int reach = static_cast<int>(std::floor(free_m / cell_size_m_));
    forEachCellInCube(c, reach, [&](const Cell& x) { return inside(x); }, [&](const Cell& x) {
      if ((centre(x) - p).norm() < free_m) state[index(x)] = CellState::kFree;
    });
    s = CellState::kFree;
    return true;
  };
  const auto heuristic = [&](const Cell& c) {
    return static_cast<float>(options_.heuristic_weight * (centre(c) - goal).norm());
  };
  const auto forEachCellWithin = [&](const Cell& c, int radius, const auto& f) {
    forEachCellInCube(c, radius, [&](const Cell& x) { return inside(x); }, f);
  };
  const auto cellFromIndex = [&](std::int32_t i) {
    const int x = i % dims_.x();
    const int y = (i / dims_.x()) % dims_.y();
    const int z = i / (dims_.x() * dims_.y());
    return Cell(x, y, z);
  };

  // Seed the search with the cells near the start that a checked segment joins to it, trying
  // the nearest ring first: a cell centre may be blocked by the inflation where the start is not.
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  for (int radius = 1; radius <= kConnectRadiusCells && open.empty(); ++radius)
    forEachCellWithin(*start_cell, radius, [&](const Cell& s) {
      if (!isFree(s) || !segmentFree(start, centre(s))) return;
      const auto i = static_cast<std::int32_t>(index(s));
      g[i] = static_cast<float>((centre(s) - start).norm());
      open.push({g[i] + heuristic(s), i});
    });
  const auto joinsGoal = [&](const Cell& c) {
    return ((c - *goal_cell).cwiseAbs().array() <= kConnectRadiusCells).all() &&
           segmentFree(centre(c), goal);
  };

  const Offsets& offsets = neighbourOffsets();
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    if (closed[top.cell]) continue;
    closed[top.cell] = true;
    const Cell c = cellFromIndex(top.cell);
    // Lazy A*: a cell is checked when it is popped, not when it is pushed, so the open list's
    // frontier costs no collision checks.
    if (!isFree(c)) continue;
    if (++result.expanded_cells > options_.max_expansions) {
      result.status = RouteStatus::kBudgetExhausted;
      return result;
    }
    if (joinsGoal(c)) {
      for (std::int32_t i = top.cell; i != kNoParent; i = parent[i])
        result.points.push_back(centre(cellFromIndex(i)));
      std::reverse(result.points.begin(), result.points.end());
      result.points.push_back(goal);
      result.status = RouteStatus::kFound;
      return result;
    }
    for (std::size_t k = 0; k < offsets.steps.size(); ++k) {
      const Cell nb = c + offsets.steps[k];
      if (!inside(nb)) continue;
      const auto j = static_cast<std::int32_t>(index(nb));
      if (closed[j] || state[j] == CellState::kBlocked) continue;
      const float cost = g[top.cell] + offsets.lengths[k] * static_cast<float>(cell_size_m_);
      if (cost < g[j]) {
        g[j] = cost;
        parent[j] = top.cell;
        open.push({cost + heuristic(nb), j});
      }
    }
  }
  result.status = RouteStatus::kNoRoute;
  return result;
}

}  // namespace limbic
