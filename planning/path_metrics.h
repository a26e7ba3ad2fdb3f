#pragma once
/// \file
/// Metrics of a geometric path (seed table 6.2 and SPEC section 9).

#include "geometry/collision_checker.h"
#include "planning/planner.h"

namespace limbic {

/// Sum of segment lengths.
double pathLength(const Path& path);
/// Sum of turning angles between consecutive segments, radians.
double pathSmoothness(const Path& path);
/// Minimum clearance of the robot body over the path, sampled at the checker's resolution.
double pathMinClearance(const CollisionChecker& checker, const Path& path);

}  // namespace limbic
