#include "planning/navigation_grid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

namespace limbic {
namespace {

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
/// Clearance queries look this many cells far: a larger ball certifies more cells per query,
/// but marking it costs (2·reach + 1)³ cell visits and the query sees more obstacles.
constexpr double kBallRangeCells = 4.0;

// Per-cell knowledge: a free ball's index (>= 0) or one of these.
constexpr std::int32_t kUnknown = -1;
constexpr std::int32_t kBlocked = -2;
constexpr std::int32_t kAssumedFree = -3;  ///< outside the sensed region
constexpr std::int32_t kFromStart = -1;     ///< parent of the seed cells

/// A ball the body may be centred anywhere in: the centre's clearance certifies it.
struct FreeBall {
  Eigen::Vector3d centre;
  double radius_m;
  bool contains(const Eigen::Vector3d& p) const { return (p - centre).norm() < radius_m; }
  /// Radius of the free ball around p (inside this one) that this ball guarantees.
  double freeRadiusAt(const Eigen::Vector3d& p) const { return radius_m - (p - centre).norm(); }
};

struct OpenEntry {
  float f;
  float g;
  std::int32_t cell;
  std::int32_t parent;
  bool operator>(const OpenEntry& other) const { return f > other.f; }
};

}  // namespace

/// One route search; the scratch state of NavigationGrid::route.
class GridSearch {
 public:
  GridSearch(const NavigationGrid& grid, const QueryScope& scope, const SensedRegion* sensed)
      : grid_(grid),
        checker_(grid.checker_),
        scope_(scope),
        sensed_(sensed),
        knowledge_(grid.cellCount(), kUnknown),
        best_g_(grid.cellCount(), std::numeric_limits<float>::infinity()),
        parent_(grid.cellCount(), kFromStart),
        closed_(grid.cellCount(), 0) {
    ball_scope_ = scope;
    ball_scope_.max_range_m = std::min(scope.max_range_m, kBallRangeCells * grid.cell_size_m_);
  }

  GridRoute run(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
    const auto start_cell = grid_.cellOf(start);
    goal_cell_ = grid_.cellOf(goal);
    goal_ = goal;
    if (!start_cell || !goal_cell_) {
      result_.status = RouteStatus::kBudgetExhausted;  // outside the grid: no proof either way
      return std::move(result_);
    }
    seed(start, *start_cell);
    while (!open_.empty()) {
      const OpenEntry top = open_.top();
      open_.pop();
      if (!accept(top)) continue;
      if (++result_.expanded_cells > grid_.options_.max_expansions || pastDeadline()) {
        result_.status = RouteStatus::kBudgetExhausted;
        return std::move(result_);
      }
      if (joinsGoal(top.cell)) return reconstruct(top.cell);
      expand(top);
    }
    result_.status = RouteStatus::kNoRoute;
    return std::move(result_);
  }

 private:
  using Cell = NavigationGrid::Cell;

  bool pastDeadline() const {
    constexpr std::size_t kClockEvery = 1024;  // expansions between clock reads
    return result_.expanded_cells % kClockEvery == 0 &&
           (std::chrono::steady_clock::now() > grid_.options_.deadline || grid_.options_.stop());
  }

  /// Seeds the cells near the start that a checked segment joins to it, nearest ring first.
  void seed(const Eigen::Vector3d& start, const Cell& start_cell) {
    for (int radius = 1; radius <= kConnectRadiusCells && open_.empty(); ++radius)
      forEachCellWithin(start_cell, radius, [&](const Cell& c) {
        const auto i = static_cast<std::int32_t>(grid_.index(c));
        if (!cellFree(i) || !segmentFree(start, grid_.centre(c))) return;
        const auto g = static_cast<float>((grid_.centre(c) - start).norm());
        open_.push({g + heuristic(c), g, i, kFromStart});
        best_g_[i] = std::min(best_g_[i], g);
      });
  }

  /// Lazy A*: the cell and the move into it are checked when the entry is popped, so the open
  /// list's frontier costs no queries. A blocked move leaves the cell open to other parents.
  bool accept(const OpenEntry& entry) {
    if (closed_[entry.cell] || !cellFree(entry.cell)) return false;
    if (entry.parent != kFromStart && !moveFree(entry.parent, entry.cell)) {
      if (best_g_[entry.cell] >= entry.g) best_g_[entry.cell] = std::numeric_limits<float>::infinity();
      return false;
    }
    closed_[entry.cell] = 1;
    parent_[entry.cell] = entry.parent;
    return true;
  }

  void expand(const OpenEntry& entry) {
    const Offsets& offsets = neighbourOffsets();
    const Cell c = grid_.cellAt(static_cast<std::size_t>(entry.cell));
    for (std::size_t k = 0; k < offsets.steps.size(); ++k) {
      const Cell nb = c + offsets.steps[k];
      if (!grid_.inside(nb)) continue;
      const auto j = static_cast<std::int32_t>(grid_.index(nb));
      if (closed_[j] || knowledge_[j] == kBlocked) continue;
      const float g = entry.g + offsets.lengths[k] * static_cast<float>(grid_.cell_size_m_);
      if (g < best_g_[j]) {
        best_g_[j] = g;
        open_.push({g + heuristic(nb), g, j, entry.cell});
      }
    }
  }

  /// Decides a cell with one clearance query and certifies the whole free ball around it.
  bool cellFree(std::int32_t i) {
    std::int32_t& known = knowledge_[i];
    if (known != kUnknown) return known != kBlocked;
    const Cell c = grid_.cellAt(static_cast<std::size_t>(i));
    const Eigen::Vector3d p = grid_.centre(c);
    if (sensed_ && !sensed_->contains(p)) {
      known = kAssumedFree;
      return true;
    }
    ++result_.collision_checks;
    const ClearanceResult clearance = checker_.clearance(p, ball_scope_);
    const double radius_m = clearance.found ? clearance.distance_m : ball_scope_.max_range_m;
    if (radius_m <= 0.0 || !checker_.world().bounds().contains(p)) {
      known = kBlocked;
      return false;
    }
    const auto ball = static_cast<std::int32_t>(balls_.size());
    balls_.push_back({p, radius_m});
    const int reach = static_cast<int>(std::floor(radius_m / grid_.cell_size_m_));
    forEachCellWithin(c, reach, [&](const Cell& x) {
      std::int32_t& k = knowledge_[grid_.index(x)];
      if (k == kUnknown && balls_[ball].contains(grid_.centre(x))) k = ball;
    });
    known = ball;
    return true;
  }

  /// A move between two free cells: certified when one cell's ball holds both ends (the
  /// segment then lies in the ball) or when the free balls the two centres are known to have
  /// together cover the segment; checked with the geometry service otherwise.
  bool moveFree(std::int32_t from, std::int32_t to) {
    const std::int32_t a = knowledge_[from];
    const std::int32_t b = knowledge_[to];
    if (a == kAssumedFree || b == kAssumedFree) return true;  // optimistic outside the sensed
    const Eigen::Vector3d pa = grid_.centre(grid_.cellAt(static_cast<std::size_t>(from)));
    const Eigen::Vector3d pb = grid_.centre(grid_.cellAt(static_cast<std::size_t>(to)));
    if (a == b || balls_[a].contains(pb) || balls_[b].contains(pa)) return true;
    if (balls_[a].freeRadiusAt(pa) + balls_[b].freeRadiusAt(pb) > (pb - pa).norm()) return true;
    return segmentFree(pa, pb);
  }

  bool joinsGoal(std::int32_t i) {
    const Cell c = grid_.cellAt(static_cast<std::size_t>(i));
    return ((c - *goal_cell_).cwiseAbs().array() <= kConnectRadiusCells).all() &&
           segmentFree(grid_.centre(c), goal_);
  }

  GridRoute reconstruct(std::int32_t last) {
    for (std::int32_t i = last; i != kFromStart; i = parent_[i])
      result_.points.push_back(grid_.centre(grid_.cellAt(static_cast<std::size_t>(i))));
    std::reverse(result_.points.begin(), result_.points.end());
    result_.points.push_back(goal_);
    result_.status = RouteStatus::kFound;
    return std::move(result_);
  }

  bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    ++result_.collision_checks;
    return checker_.segmentFree(a, b, scope_);
  }

  float heuristic(const Cell& c) const {
    return static_cast<float>(grid_.options_.heuristic_weight * (grid_.centre(c) - goal_).norm());
  }

  template <typename F>
  void forEachCellWithin(const Cell& c, int radius, const F& f) const {
    for (int dx = -radius; dx <= radius; ++dx)
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dz = -radius; dz <= radius; ++dz) {
          const Cell cell = c + Cell(dx, dy, dz);
          if (grid_.inside(cell)) f(cell);
        }
  }

  const NavigationGrid& grid_;
  const CollisionChecker& checker_;
  QueryScope scope_;
  QueryScope ball_scope_;
  const SensedRegion* sensed_;
  std::optional<Cell> goal_cell_;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  std::vector<std::int32_t> knowledge_;
  std::vector<float> best_g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint8_t> closed_;
  std::vector<FreeBall> balls_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
  GridRoute result_;
};

NavigationGrid::NavigationGrid(const CollisionChecker& checker, NavigationGridOptions options)
    : checker_(checker),
      options_(options),
      cell_size_m_(options.cell_size_m > 0.0 ? options.cell_size_m
                                             : checker.body().boundingRadius()) {
  const Bounds& bounds = checker.world().bounds();
  origin_ = bounds.min;
  const Eigen::Vector3d cells = bounds.extent() / cell_size_m_;
  dims_ = cells.array().floor().cast<int>().max(1).matrix();
}

std::optional<NavigationGrid::Cell> NavigationGrid::cellOf(const Eigen::Vector3d& p) const {
  if (!checker_.world().bounds().contains(p)) return std::nullopt;
  // The cells stop short of the upper bounds by less than a cell; points there belong to the
  // last cell (they are joined to its centre by a checked segment).
  const Cell c = ((p - origin_) / cell_size_m_).array().floor().cast<int>().matrix();
  return c.cwiseMax(0).cwiseMin(dims_ - Cell::Ones());
}

Eigen::Vector3d NavigationGrid::centre(const Cell& c) const {
  return origin_ + (c.cast<double>().array() + 0.5).matrix() * cell_size_m_;
}

Eigen::AlignedBox3d NavigationGrid::region(const Cell& c) const {
  const Eigen::Vector3d low = origin_ + c.cast<double>() * cell_size_m_;
  Eigen::Vector3d high = low + Eigen::Vector3d::Constant(cell_size_m_);
  for (int axis = 0; axis < 3; ++axis) {
    if (c[axis] == dims_[axis] - 1) high[axis] = checker_.world().bounds().max[axis];
  }
  return Eigen::AlignedBox3d(low, high);
}

bool NavigationGrid::surelyBlocked(const Cell& c, const QueryScope& scope,
                                   std::uint64_t& checks) const {
  ++checks;
  const Eigen::AlignedBox3d box = region(c);
  const double half_diagonal_m = 0.5 * box.diagonal().norm();
  QueryScope near = scope;
  near.max_range_m = std::min(scope.max_range_m, 2.0 * half_diagonal_m);
  // Clearance changes by at most the distance moved: below minus the half diagonal at the
  // centre, it is negative everywhere in the cell.
  return checker_.clearance(box.center(), near).distance_m < -half_diagonal_m;
}

UnreachabilityProof NavigationGrid::provesUnreachable(const Eigen::Vector3d& start,
                                                     const Eigen::Vector3d& goal,
                                                     const QueryScope& scope) const {
  UnreachabilityProof proof;
  const std::optional<Cell> start_cell = cellOf(start), goal_cell = cellOf(goal);
  if (!start_cell || !goal_cell || cellCount() > options_.max_cells) return proof;
  const std::size_t goal_index = index(*goal_cell);
  enum : std::uint8_t { kUnseen, kReached, kSurelyBlocked };
  std::vector<std::uint8_t> state(cellCount(), kUnseen);
  std::queue<std::size_t> frontier;
  frontier.push(index(*start_cell));
  state[frontier.front()] = kReached;
  for (std::size_t visited = 1; !frontier.empty(); ++visited) {
    const std::size_t current = frontier.front();
    frontier.pop();
    if (current == goal_index) return proof;
    constexpr std::size_t kClockEvery = 1024;  // cells between clock reads
    if (visited % kClockEvery == 0 &&
        (std::chrono::steady_clock::now() > options_.deadline || options_.stop())) {
      return proof;
    }
    const Cell cell = cellAt(current);
    for (const Eigen::Vector3i& step : neighbourOffsets().steps) {
      const Cell next = cell + step;
      if (!inside(next)) continue;
      const std::size_t i = index(next);
      if (state[i] != kUnseen) continue;
      state[i] = surelyBlocked(next, scope, proof.collision_checks) ? kSurelyBlocked : kReached;
      if (state[i] == kReached) frontier.push(i);
    }
  }
  proof.proved = true;
  return proof;
}

std::size_t NavigationGrid::index(const Cell& c) const {
  return static_cast<std::size_t>(c.x()) +
         static_cast<std::size_t>(dims_.x()) *
             (static_cast<std::size_t>(c.y()) +
              static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(c.z()));
}

NavigationGrid::Cell NavigationGrid::cellAt(std::size_t i) const {
  const auto nx = static_cast<std::size_t>(dims_.x());
  const auto ny = static_cast<std::size_t>(dims_.y());
  return Cell(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny),
              static_cast<int>(i / (nx * ny)));
}

bool NavigationGrid::inside(const Cell& c) const {
  return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
}

void SensedRegion::observe(const Eigen::Vector3d& p) {
  if (centres_.empty() || (centres_.back() - p).norm() >= spacing_m_) centres_.push_back(p);
}

bool SensedRegion::contains(const Eigen::Vector3d& p) const {
  const double range_squared = range_m_ * range_m_;
  return std::any_of(centres_.begin(), centres_.end(), [&](const Eigen::Vector3d& c) {
    return (c - p).squaredNorm() <= range_squared;
  });
}

GridRoute NavigationGrid::route(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                const QueryScope& scope, const SensedRegion* sensed) const {
  if (cellCount() > options_.max_cells) {
    GridRoute too_fine;
    too_fine.status = RouteStatus::kBudgetExhausted;
    return too_fine;
  }
  return GridSearch(*this, scope, sensed).run(start, goal);
}

GridRoute routeCoarseToFine(const CollisionChecker& checker, const NavigationGridOptions& options,
                            const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            const QueryScope& scope, const SensedRegion* sensed) {
  const double radius_m = checker.body().boundingRadius();
  const std::vector<double> cell_sizes_m =
      options.cell_size_m > 0.0 ? std::vector<double>{options.cell_size_m}
                                : std::vector<double>{2.0 * radius_m, radius_m, 0.5 * radius_m};
  GridRoute route;
  std::uint64_t checks = 0;
  for (const double cell_size_m : cell_sizes_m) {
    NavigationGridOptions level = options;
    level.cell_size_m = cell_size_m;
    route = NavigationGrid(checker, level).route(start, goal, scope, sensed);
    checks += route.collision_checks;
    if (route.status != RouteStatus::kNoRoute) break;
  }
  route.collision_checks = checks;
  return route;
}

}  // namespace limbic
