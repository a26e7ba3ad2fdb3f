#pragma once
/// \file
/// Environment information Υ(EI) of the BEL planner (seed eqs. 6.11-6.14): a coarse navigation
/// function over the world, found by lazy weighted A* on a 26-connected grid.
///
/// Why a grid route: a plain potential field stalls in U-shapes, bug traps and before a wall with
/// a window. The route tells the BEL planner which way the goal lies *through free space*, so
/// the planner's sensory input points out of a trap instead of into it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/collision_checker.h"
#include "planning/stop_condition.h"

namespace limbic {

struct NavigationGridOptions {
  /// Cell edge; 0 picks the robot's bounding radius (routeCoarseToFine: 2, 1 and 0.5 radii).
  double cell_size_m = 0.0;
  /// A* heuristic inflation; > 1 expands far fewer cells for a slightly longer route, which the
  /// planner's shortcutting takes back.
  double heuristic_weight = 1.5;
  /// Budgets; exhausting one is a timeout, not a proof of infeasibility.
  std::size_t max_expansions = 2'000'000;
  std::size_t max_cells = 20'000'000;  ///< ~13 bytes each; a finer grid is not searched
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// The caller's stop request, checked with the deadline; it ends a search like the deadline.
  StopCondition stop;
};

enum class RouteStatus { kFound, kNoRoute, kBudgetExhausted };

struct GridRoute {
  RouteStatus status = RouteStatus::kNoRoute;
  /// Cell centres from the start's cell to the goal's cell, then the exact goal.
  std::vector<Eigen::Vector3d> points;
  std::size_t expanded_cells = 0;
  std::uint64_t collision_checks = 0;  ///< clearance and segment queries of this search
};

struct UnreachabilityProof {
  bool proved = false;
  std::uint64_t collision_checks = 0;  ///< clearance queries of the flood
};

/// What an online planner has sensed: the union of balls of the sensing range around the
/// positions it has been at. Outside it the navigation route assumes free space (optimism
/// under uncertainty: the route is replanned as more is sensed).
class SensedRegion {
 public:
  /// A new ball is recorded each time the position moves `spacing_m` from the last one.
  SensedRegion(double range_m, double spacing_m) : range_m_(range_m), spacing_m_(spacing_m) {}
  void observe(const Eigen::Vector3d& p);
  bool contains(const Eigen::Vector3d& p) const;
  double range() const { return range_m_; }

 private:
  double range_m_;
  double spacing_m_;
  std::vector<Eigen::Vector3d> centres_;
};

/// Lazy weighted A* over the cell centres of a grid spanning the world bounds, 26-connected.
/// A cell is free when the robot body is free at its centre, a move between cells when its
/// segment is free. Both are decided lazily and mostly without a query of their own: one
/// clearance query at a centre certifies the whole ball of that clearance, every centre in it
/// and every move inside it (the body centred anywhere in the ball is free). A move that no
/// ball certifies is checked with the geometry service when A* first wants it, so the route is
/// a valid path, not only a hint.
class NavigationGrid {
 public:
  NavigationGrid(const CollisionChecker& checker, NavigationGridOptions options = {});

  /// Route from start to goal through free cells; start and goal are joined to their cells by
  /// checked segments. With `sensed`, cells outside the sensed region are assumed free.
  /// Deterministic.
  GridRoute route(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                  const QueryScope& scope = {}, const SensedRegion* sensed = nullptr) const;

  /// True only when it is proved that no path of the body joins start and goal inside the
  /// bounds (scope's obstacles frozen): a 26-connected flood from the start's cell through
  /// every cell that is not surely blocked (the body collides everywhere in it, by one
  /// clearance query and the 1-Lipschitz bound) never reaches the goal's cell. Sound at any
  /// cell size, since every cell a free path crosses holds a free point; false, proving
  /// nothing, when the flood reaches the goal or the deadline or the cell budget stops it.
  UnreachabilityProof provesUnreachable(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                        const QueryScope& scope = {}) const;

  double cellSize() const { return cell_size_m_; }

 private:
  friend class GridSearch;
  using Cell = Eigen::Vector3i;
  std::optional<Cell> cellOf(const Eigen::Vector3d& p) const;
  Eigen::Vector3d centre(const Cell& c) const;
  /// The region a cell stands for: the last cell on an axis reaches to the upper bound.
  Eigen::AlignedBox3d region(const Cell& c) const;
  bool surelyBlocked(const Cell& c, const QueryScope& scope, std::uint64_t& checks) const;
  std::size_t index(const Cell& c) const;
  Cell cellAt(std::size_t index) const;
  bool inside(const Cell& c) const;
  std::size_t cellCount() const {  // in size_t: a fine grid of a large world overflows int
    return static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
           static_cast<std::size_t>(dims_.z());
  }

  const CollisionChecker& checker_;
  NavigationGridOptions options_;
  double cell_size_m_;
  Eigen::Vector3d origin_;
  Eigen::Vector3i dims_;
};

/// Coarse to fine: grids of twice, once and half the robot radius, each tried only when the
/// coarser one found no route (a coarse grid is cheap but its centres may all miss a narrow
/// opening); only the finest may call the goal unreachable. A cell size given in `options` is
/// used alone.
GridRoute routeCoarseToFine(const CollisionChecker& checker, const NavigationGridOptions& options,
                            const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            const QueryScope& scope = {}, const SensedRegion* sensed = nullptr);

}  // namespace limbic
