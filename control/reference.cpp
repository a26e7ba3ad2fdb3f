#include "control/reference.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace limbic {

SetPointReference::SetPointReference(const Eigen::Vector3d& position_m, double yaw_rad) {
  sample_.position_m = position_m;
  sample_.yaw_rad = yaw_rad;
}

ReferenceSample SetPointReference::sample(double /*time_s*/) const { return sample_; }

WaypointReference::WaypointReference(std::vector<Eigen::Vector3d> waypoints_m, double speed_mps,
                                     double acceleration_mps2, double start_time_s, double yaw_rad)
    : waypoints_m_(std::move(waypoints_m)),
      speed_mps_(speed_mps),
      acceleration_mps2_(acceleration_mps2),
      yaw_rad_(yaw_rad) {
  if (waypoints_m_.size() < 2) throw std::invalid_argument("waypoint reference: needs at least 2 waypoints");
  if (!(speed_mps_ > 0.0) || !(acceleration_mps2_ > 0.0) || !std::isfinite(speed_mps_) ||
      !std::isfinite(acceleration_mps2_)) {
    throw std::invalid_argument("waypoint reference: speed and acceleration must be finite and > 0");
  }
  if (!std::isfinite(start_time_s) || !std::isfinite(yaw_rad_) ||
      std::any_of(waypoints_m_.begin(), waypoints_m_.end(), [](const Eigen::Vector3d& w) { return !w.allFinite(); })) {
    throw std::invalid_argument("waypoint reference: waypoints, start time and yaw must be finite");
  }
  leg_start_times_s_.push_back(start_time_s);
  for (std::size_t i = 0; i + 1 < waypoints_m_.size(); ++i) {
    legs_.push_back(makeLeg(waypoints_m_[i], waypoints_m_[i + 1]));
    leg_start_times_s_.push_back(leg_start_times_s_.back() + legs_.back().duration_s);
  }
  // sample() finds the leg by binary search over these times.
  assert(std::is_sorted(leg_start_times_s_.begin(), leg_start_times_s_.end()));
}

WaypointReference::Leg WaypointReference::makeLeg(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  Leg leg;
  leg.length_m = (to - from).norm();
  if (leg.length_m <= 0.0) return leg;
  leg.direction = (to - from) / leg.length_m;
  // A triangular profile when the leg is too short to reach the speed: v_peak = sqrt(L·a).
  leg.cruise_speed_mps = std::min(speed_mps_, std::sqrt(leg.length_m * acceleration_mps2_));
  // Two ramps of v/a each (covering v²/a together) and the cruise at v.
  const double ramp_time_s = leg.cruise_speed_mps / acceleration_mps2_;
  const double ramp_distance_m = leg.cruise_speed_mps * ramp_time_s;
  leg.duration_s = 2.0 * ramp_time_s + (leg.length_m - ramp_distance_m) / leg.cruise_speed_mps;
  return leg;
}

WaypointReference::LegProgress WaypointReference::progress(const Leg& leg, double t) const {
  const double a = acceleration_mps2_;
  const double ramp_time = leg.cruise_speed_mps / a;
  if (t < ramp_time) return {0.5 * a * t * t, a * t, a};
  if (t > leg.duration_s - ramp_time) {
    const double to_go = leg.duration_s - t;
    return {leg.length_m - 0.5 * a * to_go * to_go, a * to_go, -a};
  }
  return {0.5 * a * ramp_time * ramp_time + leg.cruise_speed_mps * (t - ramp_time), leg.cruise_speed_mps, 0.0};
}

ReferenceSample WaypointReference::sample(double time_s) const {
  ReferenceSample s;
  s.yaw_rad = yaw_rad_;
  if (time_s <= leg_start_times_s_.front()) {
    s.position_m = waypoints_m_.front();
    return s;
  }
  if (time_s >= leg_start_times_s_.back()) {
    s.position_m = waypoints_m_.back();
    return s;
  }
  // Legs are few (the square has 7); upper_bound finds the leg in O(log n).
  const auto it = std::upper_bound(leg_start_times_s_.begin(), leg_start_times_s_.end(), time_s);
  const std::size_t i = static_cast<std::size_t>(it - leg_start_times_s_.begin()) - 1;
  const Leg& leg = legs_[i];
  const LegProgress p = progress(leg, time_s - leg_start_times_s_[i]);
  s.position_m = waypoints_m_[i] + p.distance_m * leg.direction;
  s.velocity_mps = p.speed_mps * leg.direction;
  s.acceleration_mps2 = p.acceleration_mps2 * leg.direction;
  return s;
}

}  // namespace limbic
