#pragma once
/// \file
/// Shortcutting: replace runs of waypoints by one straight segment where the checker allows.

#include "geometry/collision_checker.h"
#include "planning/planner.h"

namespace limbic {

/// From each kept waypoint, jumps to the farthest later waypoint found by galloping then
/// bisection whose straight segment is free. Every segment of the result was checked, so a
/// valid input gives a valid output that is never longer. Returns the number of segment checks.
std::size_t shortcutPath(const CollisionChecker& checker, Path& path, const QueryScope& scope = {});

}  // namespace limbic
