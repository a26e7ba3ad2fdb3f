#include "geometry/collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "geometry/world_impl.h"

namespace limbic {

RobotBody RobotBody::sphere(double radius_m) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("robot radius must be a positive number");
  }
  RobotBody body;
  body.radius_m = radius_m;
  return body;
}

double RobotBody::boundingRadius() const {
  return box_half_extents_m ? box_half_extents_m->norm() : radius_m;
}

struct CollisionChecker::BodyModel {
  /// Radius of the sphere with which FCL finds the triangle nearest to a point (FCL has no
  /// point shape); the distance itself is then computed exactly on that triangle.
  static constexpr double kProbeRadius_m = 1e-6;
  /// The swept sphere is checked this much fatter: FCL's capsule-triangle test is GJK-based
  /// and lets contacts of up to ~1e-7 m through, which the exact sphere-triangle test of
  /// pointFree would flag. With the margin every point of a free segment is pointFree, and
  /// being half the free tolerance, a segment can leave every endpointFree point.
  static constexpr double kSweepMargin_m = 0.5 * kFreeTolerance_m;

  explicit BodyModel(const RobotBody& body)
      : is_sphere(!body.box_half_extents_m), bounding_radius_m(body.boundingRadius()) {
    if (is_sphere) {
      shape = std::make_shared<fcl::Sphered>(body.radius_m);
    } else {
      shape = std::make_shared<fcl::Boxd>(2.0 * *body.box_half_extents_m);
    }
  }

  /// True when the body centred at p touches or overlaps the obstacle (solid) at `pose`.
  bool collides(const SolidGeometry& solid, const Eigen::Isometry3d& pose,
                const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = pose.inverse() * p;
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(bounding_radius_m);
    const Eigen::AlignedBox3d body_box(local - reach, local + reach);
    if (!solid.localBox().intersects(body_box)) return false;
    return solid.contains(local) ||
           solid.surfaceTouches(*shape, fcl::Transform3d(Eigen::Translation3d(p)), pose, body_box);
  }

  /// Pose of an FCL capsule (axis along its local z) whose segment runs from a to b.
  static fcl::Transform3d capsulePose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
    tf.translation() = 0.5 * (a + b);
    return tf;
  }

  /// True when the sphere body swept from a to b (a capsule) touches or overlaps the obstacle:
  /// an exact continuous check. Sphere bodies only.
  bool sweptCollides(const SolidGeometry& solid, const Eigen::Isometry3d& pose,
                     const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const Eigen::Vector3d a_local = pose.inverse() * a, b_local = pose.inverse() * b;
    const double radius_m = bounding_radius_m + kSweepMargin_m;
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius_m);
    const Eigen::AlignedBox3d swept_box(a_local.cwiseMin(b_local) - reach,
                                        a_local.cwiseMax(b_local) + reach);
    if (!solid.localBox().intersects(swept_box)) return false;
    // A capsule inside a solid touches no triangle; its end is then inside too.
    if (solid.contains(a_local)) return true;
    const fcl::Capsuled capsule(radius_m, (b - a).norm());  // along its local z
    return solid.surfaceTouches(capsule, capsulePose(a, b), pose, swept_box);
  }

  /// Distance between the sphere body swept from a to b (a capsule of the body's own radius,
  /// no margin) and the obstacle; nullopt when they touch or the capsule lies inside the solid.
  /// Sphere bodies only.
  std::optional<double> sweptDistance(const SolidGeometry& solid, const Eigen::Isometry3d& pose,
                                      const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    // A capsule inside a solid is apart from every triangle; its end is then inside too.
    if (solid.contains(pose.inverse() * a)) return std::nullopt;
    const double length_m = (b - a).norm();
    const fcl::Capsuled capsule(bounding_radius_m, length_m);  // along its local z
    // Every point of the capsule is within half its length plus its radius of the midpoint.
    return solid.surfaceDistance(capsule, capsulePose(a, b), pose, pose.inverse() * (0.5 * (a + b)),
                                 0.5 * length_m + bounding_radius_m);
  }

  /// Signed distance body <-> obstacle; exact for a sphere, and for a box when apart. A
  /// penetrating box reports centre depth minus bounding radius (a lower bound). The nearest
  /// point is the obstacle point nearest to the body's centre.
  ClearanceResult clearance(const SolidGeometry& solid, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = pose.inverse() * p;
    const SurfacePoint centre = solid.nearestSurfacePoint(local, probe);
    ClearanceResult out;
    out.found = true;
    out.nearest_obstacle_point = pose * centre.point;
    out.distance_m = centre.signed_distance_m - bounding_radius_m;
    if (!is_sphere && centre.signed_distance_m > 0.0) {
      // FCL's nearest points are unreliable for shape-vs-mesh pairs (0.7), so only its distance
      // is used for a box body.
      const std::optional<double> d = solid.surfaceDistance(
          *shape, fcl::Transform3d(Eigen::Translation3d(p)), pose, local, bounding_radius_m);
      if (d) out.distance_m = *d;
    }
    // Away from the obstacle: from its surface towards the centre, or out of it when inside.
    const Eigen::Vector3d away = centre.signed_distance_m >= 0.0
                                     ? Eigen::Vector3d(p - out.nearest_obstacle_point)
                                     : Eigen::Vector3d(out.nearest_obstacle_point - p);
    if (away.norm() > 1e-12) out.direction = away.normalized();
    return out;
  }

  bool is_sphere;
  double bounding_radius_m;
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  fcl::Sphered probe{kProbeRadius_m};
};

namespace {

/// Calls visit(solid, pose) for every obstacle the scope sees at time_s that may reach into
/// `region` (world frame), in a fixed order: merged static meshes, the static primitives whose
/// boxes meet the region, moving obstacles. Stops when visit returns true.
template <typename Visit>
bool anyObstacleNear(const World::Impl& world, const QueryScope& scope, double time_s,
                     const Eigen::AlignedBox3d& region, Visit visit) {
  if (world.static_meshes && visit(*world.static_meshes, Eigen::Isometry3d::Identity())) {
    return true;
  }
  const bool primitive_hit = world.static_primitive_index.anyIntersecting(region, [&](int i) {
    const PlacedSolid& s = world.static_primitives[i];
    return visit(s.geometry, s.pose);
  });
  if (primitive_hit) return true;
  if (!scope.include_moving) return false;
  for (const MovingSolid& m : world.moving) {
    if (visit(m.geometry, m.poseAt(time_s))) return true;
  }
  return false;
}

Eigen::AlignedBox3d boxAround(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double reach) {
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(reach);
  return Eigen::AlignedBox3d(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin);
}

}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const World> world, RobotBody body)
    : world_(std::move(world)), body_(std::move(body)) {
  if (!world_) throw std::invalid_argument("CollisionChecker: no world");
  const bool box_ok = !body_.box_half_extents_m ||
                      (body_.box_half_extents_m->array() > 0.0).all();
  if (!(body_.radius_m > 0.0) || !box_ok) {
    throw std::invalid_argument("CollisionChecker: robot body dimensions must be > 0");
  }
  model_ = std::make_shared<const BodyModel>(body_);
  RobotBody grown = body_;
  grown.radius_m += kFreeTolerance_m;
  // A box grown by the tolerance on every side holds the body's tolerance neighbourhood.
  if (grown.box_half_extents_m) grown.box_half_extents_m->array() += kFreeTolerance_m;
  endpoint_model_ = std::make_shared<const BodyModel>(grown);
}

bool CollisionChecker::collides(const Eigen::Vector3d& p, const QueryScope& scope,
                                double time_s) const {
  return collides(*model_, p, scope, time_s);
}

bool CollisionChecker::collides(const BodyModel& model, const Eigen::Vector3d& p,
                                const QueryScope& scope, double time_s) const {
  return anyObstacleNear(world_->impl(), scope, time_s, boxAround(p, p, model.bounding_radius_m),
                         [&](const SolidGeometry& solid, const Eigen::Isometry3d& pose) {
                           return model.collides(solid, pose, p);
                         });
}

bool CollisionChecker::pointFree(const Eigen::Vector3d& p, const QueryScope& scope) const {
  point_checks_.fetch_add(1, std::memory_order_relaxed);
  return world_->bounds().contains(p) && !collides(p, scope, scope.time_s);
}

bool CollisionChecker::endpointFree(const Eigen::Vector3d& p, const QueryScope& scope) const {
  point_checks_.fetch_add(1, std::memory_order_relaxed);
  return world_->bounds().contains(p) && !collides(*endpoint_model_, p, scope, scope.time_s);
}

std::optional<std::string> CollisionChecker::endpointDefect(const Eigen::Vector3d& p,
                                                            const QueryScope& scope) const {
  if (endpointFree(p, scope)) return std::nullopt;
  if (!world_->bounds().contains(p)) return std::string("outside the bounds");
  std::ostringstream why;
  const bool touching = collides(p, scope, scope.time_s);
  why << (touching ? "in collision" : "too close to an obstacle to leave") << " for robot radius "
      << body_.radius_m << " m (clearance " << nearest(p, scope, scope.time_s).distance_m << " m";
  if (!touching) why << "; free needs more than " << kFreeTolerance_m << " m";
  why << ")";
  return why.str();
}

ClearanceResult CollisionChecker::clearance(const Eigen::Vector3d& p,
                                            const QueryScope& scope) const {
  distance_queries_.fetch_add(1, std::memory_order_relaxed);
  return nearest(p, scope, scope.time_s);
}

ClearanceResult CollisionChecker::nearest(const Eigen::Vector3d& p, const QueryScope& scope,
                                          double time_s) const {
  ClearanceResult best;
  best.distance_m = scope.max_range_m;
  const auto consider = [&](const SolidGeometry& solid, const Eigen::Isometry3d& pose) {
    // An obstacle whose box is farther than the best so far cannot be nearer.
    const double box_gap_m =
        solid.localBox().exteriorDistance(pose.inverse() * p) - model_->bounding_radius_m;
    if (box_gap_m > best.distance_m) return;
    const ClearanceResult c = model_->clearance(solid, pose, p);
    if (c.distance_m <= best.distance_m) best = c;
  };
  const World::Impl& world = world_->impl();
  if (world.static_meshes) consider(*world.static_meshes, Eigen::Isometry3d::Identity());
  world.static_primitive_index.minimum(
      [&](const Eigen::AlignedBox3d& box) {
        // Inside a box, the body's depth in what it holds is unbounded below.
        const double exterior_m = box.exteriorDistance(p);
        if (exterior_m <= 0.0) return -std::numeric_limits<double>::infinity();
        const double gap_m = exterior_m - model_->bounding_radius_m;
        return gap_m > best.distance_m ? std::numeric_limits<double>::infinity() : gap_m;
      },
      [&](int i) {
        consider(world.static_primitives[i].geometry, world.static_primitives[i].pose);
        return best.distance_m;
      });
  if (scope.include_moving) {
    for (const MovingSolid& m : world.moving) consider(m.geometry, m.poseAt(time_s));
  }
  return best;
}

double CollisionChecker::segmentResolution() const {
  // Samples closer than the body is thin: a box sampled at half its bounding radius could step
  // over a plate thinner than its shortest side.
  if (body_.box_half_extents_m) return body_.box_half_extents_m->minCoeff();
  return 0.5 * body_.radius_m;
}

bool CollisionChecker::sweptCollides(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     const QueryScope& scope) const {
  return anyObstacleNear(world_->impl(), scope, scope.time_s,
                         boxAround(a, b, model_->bounding_radius_m + BodyModel::kSweepMargin_m),
                         [&](const SolidGeometry& solid, const Eigen::Isometry3d& pose) {
                           return model_->sweptCollides(solid, pose, a, b);
                         });
}

std::optional<double> CollisionChecker::sweptDistance(const Eigen::Vector3d& a,
                                                      const Eigen::Vector3d& b,
                                                      const QueryScope& scope) const {
  const Eigen::Vector3d mid = 0.5 * (a + b);
  const double reach_m = 0.5 * (b - a).norm() + model_->bounding_radius_m;
  double best_m = scope.max_range_m;
  bool touching = false;
  const auto consider = [&](const SolidGeometry& solid, const Eigen::Isometry3d& pose) {
    if (touching) return;
    // No point of the capsule is nearer to the obstacle's box than this.
    const double box_gap_m = solid.localBox().exteriorDistance(pose.inverse() * mid) - reach_m;
    if (box_gap_m > best_m) return;
    const std::optional<double> d = model_->sweptDistance(solid, pose, a, b);
    if (!d) {
      touching = true;
    } else {
      best_m = std::min(best_m, *d);
    }
  };
  const World::Impl& world = world_->impl();
  if (world.static_meshes) consider(*world.static_meshes, Eigen::Isometry3d::Identity());
  world.static_primitive_index.minimum(
      [&](const Eigen::AlignedBox3d& box) { return box.exteriorDistance(mid) - reach_m; },
      [&](int i) {
        consider(world.static_primitives[i].geometry, world.static_primitives[i].pose);
        // Contact ends the search: nothing is nearer.
        return touching ? -std::numeric_limits<double>::infinity() : best_m;
      });
  if (scope.include_moving) {
    for (const MovingSolid& m : world.moving) consider(m.geometry, m.poseAt(scope.time_s));
  }
  if (touching) return std::nullopt;
  return best_m;
}

double CollisionChecker::segmentClearance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const QueryScope& scope) const {
  distance_queries_.fetch_add(1, std::memory_order_relaxed);
  // Not free: the clearance at either end bounds the deepest penetration from above.
  const auto not_free = [&] {
    return std::min({0.0, nearest(a, scope, scope.time_s).distance_m,
                     nearest(b, scope, scope.time_s).distance_m});
  };
  if (sweepIsExact(a, b, scope.time_s, scope.time_s)) {
    // FCL's GJK distance converges from above and may overstate by a small fraction of this;
    // nearer than it, segmentFree's own sweep (with its margin) decides, so that the two never
    // disagree on whether the segment is free.
    constexpr double kSettleBand_m = 1e-3;
    const std::optional<double> d = sweptDistance(a, b, scope);
    if (d && *d > kSettleBand_m) return *d;
    if (sweptCollides(a, b, scope)) return not_free();
    return std::max(d.value_or(0.0), BodyModel::kSweepMargin_m);
  }
  // Box bodies, zero-length segments and ends outside the bounds: segmentFree samples them.
  const bool free = !sampledViolation(a, b, scope.time_s, scope.time_s, scope, 0);
  if (!free) return not_free();
  const double length_m = (b - a).norm();
  const int steps = static_cast<int>(std::ceil(length_m / segmentResolution()));
  double lowest_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector3d p = steps == 0 ? a : Eigen::Vector3d(a + (b - a) * (double(k) / steps));
    lowest_m = std::min(lowest_m, nearest(p, scope, scope.time_s).distance_m);
  }
  // A graze between segmentFree's samples that these samples see: segmentFree passed it.
  return lowest_m > 0.0 ? lowest_m : std::numeric_limits<double>::min();
}

bool CollisionChecker::sweepIsExact(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    double time_a_s, double time_b_s) const {
  // The bounds are a box, so a segment is inside them when both its ends are.
  return model_->is_sphere && time_a_s == time_b_s && (b - a).norm() > 0.0 &&
         world_->bounds().contains(a) && world_->bounds().contains(b);
}

std::optional<PathViolation> CollisionChecker::firstViolation(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time_a_s, double time_b_s,
    const QueryScope& scope, std::size_t segment) const {
  if (!sweepIsExact(a, b, time_a_s, time_b_s)) {
    return sampledViolation(a, b, time_a_s, time_b_s, scope, segment);
  }
  QueryScope at_time = scope;
  at_time.time_s = time_a_s;
  // A cheap certificate first: one distance query whose free ball around the midpoint holds
  // the whole segment (with the sweep margin) saves the capsule sweep, whose bounding-volume
  // fit dominates short segments.
  const double half_length_m = 0.5 * (b - a).norm();
  QueryScope near_midpoint = at_time;
  near_midpoint.max_range_m = std::min(scope.max_range_m, 2.0 * half_length_m + 1.0);
  const ClearanceResult mid = nearest(0.5 * (a + b), near_midpoint, time_a_s);
  if (mid.distance_m > half_length_m + BodyModel::kSweepMargin_m) return std::nullopt;
  if (!sweptCollides(a, b, at_time)) return std::nullopt;
  // The exact check found contact; locate it as sampling would, or where it is deepest.
  if (auto sampled = sampledViolation(a, b, time_a_s, time_b_s, scope, segment)) return sampled;
  return PathViolation{segment, nearestApproach(a, b, at_time), PathViolation::Reason::kCollision};
}

Eigen::Vector3d CollisionChecker::nearestApproach(const Eigen::Vector3d& a,
                                                  const Eigen::Vector3d& b,
                                                  const QueryScope& scope) const {
  // A graze shallower than sampling can see: report the sample nearest an obstacle.
  const double step_m = 0.125 * segmentResolution();
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
  Eigen::Vector3d worst = a;
  double worst_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / steps);
    const double d = nearest(p, scope, scope.time_s).distance_m;
    if (d < worst_m) {
      worst_m = d;
      worst = p;
    }
  }
  return worst;
}

std::optional<PathViolation> CollisionChecker::sampledViolation(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time_a_s, double time_b_s,
    const QueryScope& scope, std::size_t segment) const {
  const double length_m = (b - a).norm();
  // With obstacles frozen along the segment, conservative advancement: a body with clearance
  // c can move c in any direction without touching anything, so the next sample may be c
  // ahead; never less than segmentResolution() ahead, which is the sampling guarantee.
  const bool frozen = time_a_s == time_b_s;
  double s_m = 0.0;
  while (true) {
    const double f = length_m > 0.0 ? s_m / length_m : 0.0;
    const Eigen::Vector3d p = a + f * (b - a);
    const double time_s = time_a_s + f * (time_b_s - time_a_s);
    if (!world_->bounds().contains(p)) {
      return PathViolation{segment, p, PathViolation::Reason::kOutOfBounds};
    }
    double step_m = segmentResolution();
    if (frozen) {
      const double clearance_m = nearest(p, scope, time_s).distance_m;
      if (clearance_m <= 0.0) return PathViolation{segment, p, PathViolation::Reason::kCollision};
      step_m = std::max(step_m, clearance_m);
    } else if (collides(p, scope, time_s)) {
      return PathViolation{segment, p, PathViolation::Reason::kCollision};
    }
    if (s_m >= length_m) return std::nullopt;
    s_m = std::min(length_m, s_m + step_m);
  }
}

bool CollisionChecker::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const QueryScope& scope) const {
  segment_checks_.fetch_add(1, std::memory_order_relaxed);
  if (sweepIsExact(a, b, scope.time_s, scope.time_s)) return !sweptCollides(a, b, scope);
  return !sampledViolation(a, b, scope.time_s, scope.time_s, scope, 0);
}

std::optional<PathViolation> CollisionChecker::validatePath(
    const std::vector<Eigen::Vector3d>& path, const QueryScope& scope) const {
  return validateTrajectory(path, std::vector<double>(path.size(), scope.time_s), scope);
}

std::optional<PathViolation> CollisionChecker::validateTrajectory(
    const std::vector<Eigen::Vector3d>& points, const std::vector<double>& times_s,
    const QueryScope& scope) const {
  if (points.size() != times_s.size()) {
    throw std::invalid_argument("validateTrajectory: " + std::to_string(points.size()) +
                                " points but " + std::to_string(times_s.size()) + " times");
  }
  assert(std::is_sorted(times_s.begin(), times_s.end()));
  if (points.size() == 1) {
    point_checks_.fetch_add(1, std::memory_order_relaxed);
    return firstViolation(points[0], points[0], times_s[0], times_s[0], scope, 0);
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    segment_checks_.fetch_add(1, std::memory_order_relaxed);
    if (auto violation =
            firstViolation(points[i], points[i + 1], times_s[i], times_s[i + 1], scope, i)) {
      return violation;
    }
  }
  return std::nullopt;
}

QueryCounts CollisionChecker::counts() const {
  return {point_checks_.load(), distance_queries_.load(), segment_checks_.load()};
}

void CollisionChecker::resetCounts() const {
  point_checks_ = 0;
  distance_queries_ = 0;
  segment_checks_ = 0;
}

}  // namespace limbic
