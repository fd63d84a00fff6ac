#include "ukms/motion/trapezoid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ukms {

TrapezoidProfile make_trapezoid(double distance, double max_speed, double max_acceleration) {
  assert(max_speed > 0 && max_acceleration > 0 && "make_trapezoid(): limits must be positive");
  TrapezoidProfile p;
  p.distance = std::max(0.0, distance);
  p.acceleration = max_acceleration;
  if (p.distance == 0.0) return p;
  if (p.distance >= max_speed * max_speed / max_acceleration) {
    p.peak_speed = max_speed;
    p.ramp_time = max_speed / max_acceleration;
    p.duration = p.distance / max_speed + p.ramp_time;
  } else {  // triangle: never reaches the speed limit
    p.ramp_time = std::sqrt(p.distance / max_acceleration);
    p.peak_speed = max_acceleration * p.ramp_time;
    p.duration = 2.0 * p.ramp_time;
  }
  return p;
}

double TrapezoidProfile::position(double t) const {
  if (duration <= 0.0 || t >= duration) return distance;
  if (t <= 0.0) return 0.0;
  if (t < ramp_time) return 0.5 * acceleration * t * t;
  const double ramp_distance = 0.5 * acceleration * ramp_time * ramp_time;
  if (t <= duration - ramp_time) return ramp_distance + peak_speed * (t - ramp_time);
  const double left = duration - t;
  return distance - 0.5 * acceleration * left * left;
}

double TrapezoidProfile::speed(double t) const {
  if (duration <= 0.0 || t <= 0.0 || t >= duration) return 0.0;
  if (t < ramp_time) return acceleration * t;
  if (t <= duration - ramp_time) return peak_speed;
  return acceleration * (duration - t);
}

}  // namespace ukms
