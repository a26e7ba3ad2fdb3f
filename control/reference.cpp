#include "control/reference.h"

#include <algorithm>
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
  if (!(speed_mps_ > 0.0) || !(acceleration_mps2_ > 0.0)) {
    throw std::invalid_argument("waypoint reference: speed and acceleration must be > 0");
  }
  leg_start_times_s_.push_back(start_time_s);
  for (std::size_t i = 0; i + 1 < waypoints_m_.size(); ++i) {
    const double length_m = (waypoints_m_[i + 1] - waypoints_m_[i]).norm();
    leg_start_times_s_.push_back(leg_start_times_s_.back() + legDuration(length_m));
  }
}

double WaypointReference::legDuration(double length_m) const {
  const double cruise_speed = std::min(speed_mps_, std::sqrt(length_m * acceleration_mps2_));
  if (cruise_speed <= 0.0) return 0.0;
  // Two ramps of v/a each, and the cruise part at v.
  const double ramp_distance = cruise_speed * cruise_speed / acceleration_mps2_;
  return cruise_speed / acceleration_mps2_ + (length_m - ramp_distance) / cruise_speed + cruise_speed / acceleration_mps2_;
}

WaypointReference::LegProgress WaypointReference::progress(std::size_t leg, double t) const {
  const double length_m = (waypoints_m_[leg + 1] - waypoints_m_[leg]).norm();
  const double duration = leg_start_times_s_[leg + 1] - leg_start_times_s_[leg];
  const double a = acceleration_mps2_;
  const double cruise_speed = std::min(speed_mps_, std::sqrt(length_m * a));
  const double ramp_time = cruise_speed / a;
  if (t < ramp_time) return {0.5 * a * t * t, a * t, a};
  if (t > duration - ramp_time) {
    const double to_go = duration - t;
    return {length_m - 0.5 * a * to_go * to_go, a * to_go, -a};
  }
  return {0.5 * a * ramp_time * ramp_time + cruise_speed * (t - ramp_time), cruise_speed, 0.0};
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
  const std::size_t leg = static_cast<std::size_t>(it - leg_start_times_s_.begin()) - 1;
  const Eigen::Vector3d delta = waypoints_m_[leg + 1] - waypoints_m_[leg];
  const double length_m = delta.norm();
  const Eigen::Vector3d direction = length_m > 0.0 ? Eigen::Vector3d(delta / length_m) : Eigen::Vector3d::Zero();
  const LegProgress p = progress(leg, time_s - leg_start_times_s_[leg]);
  s.position_m = waypoints_m_[leg] + p.distance_m * direction;
  s.velocity_mps = p.speed_mps * direction;
  s.acceleration_mps2 = p.acceleration_mps2 * direction;
  return s;
}

}  // namespace limbic
