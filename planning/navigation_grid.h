#pragma once
/// \file
/// Environment information Υ(EI) of the BEL planner (seed eqs. 6.11-6.14): a coarse navigation
/// function over the world, found by lazy weighted A* on a 26-connected grid.
///
/// Why a grid route: a plain potential field stalls in U-shapes, bug traps and before a wall with
/// a window. The route tells the BEL planner which way the goal lies *through free space*, so
/// the planner's sensory input points out of a trap instead of into it.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/collision_checker.h"

namespace limbic {

struct NavigationGridOptions {
  /// Cell edge; 0 picks the robot's bounding radius (fine enough for gaps of ~3 diameters).
  /// The BEL planner, given 0, tries twice the radius first and falls back to the radius.
  double cell_size_m = 0.0;
  /// A* heuristic inflation; > 1 expands far fewer cells for a slightly longer route, which the
  /// planner's shortcutting takes back.
  double heuristic_weight = 1.5;
  /// Budget of expanded cells; exhausting it is a timeout, not a proof of infeasibility.
  std::size_t max_expansions = 2'000'000;
};

enum class RouteStatus { kFound, kNoRoute, kBudgetExhausted };

struct GridRoute {
  RouteStatus status = RouteStatus::kNoRoute;
  /// Cell centres from the start's cell to the goal's cell, then the exact goal.
  std::vector<Eigen::Vector3d> points;
  std::size_t expanded_cells = 0;
  std::uint64_t collision_checks = 0;  ///< clearance and segment queries of this search
};

/// A cell is free when the robot body inflated by half a cell diagonal is free at its centre.
/// Invariant this buys: every straight move between two free neighbouring cells is collision-free
/// for the real body (each point of the move lies within half a diagonal of one of its ends), so
/// the route itself is a valid path, not only a hint.
class NavigationGrid {
 public:
  NavigationGrid(const CollisionChecker& checker, NavigationGridOptions options = {});

  /// Route from start to goal through free cells; start and goal are joined to their cells by
  /// checked segments. Deterministic.
  GridRoute route(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                  const QueryScope& scope = {}) const;

  double cellSize() const { return cell_size_m_; }

 private:
  using Cell = Eigen::Vector3i;
  std::optional<Cell> cellOf(const Eigen::Vector3d& p) const;
  Eigen::Vector3d centre(const Cell& c) const;
  std::size_t index(const Cell& c) const;
  bool inside(const Cell& c) const;

  const CollisionChecker& checker_;
  NavigationGridOptions options_;
  double cell_size_m_;
  double inflation_m_;  ///< half a cell diagonal
  Eigen::Vector3d origin_;
  Eigen::Vector3i dims_;
};

}  // namespace limbic
