#pragma once
// Trapezoidal velocity profiles: accelerate at the limit, cruise at the speed limit,
// decelerate at the limit; a triangle when the distance is too short to reach the
// speed limit. Used for joint (PTP) moves and for the path speed of linear moves.

namespace ukms {

/// A rest-to-rest profile over a distance (any unit u: mm, rad, or a path fraction).
struct TrapezoidProfile {
  double distance = 0.0;      ///< u, >= 0
  double peak_speed = 0.0;    ///< u/s reached at the end of the acceleration phase
  double acceleration = 0.0;  ///< u/s^2, used for both ramps
  double ramp_time = 0.0;     ///< s, duration of each ramp
  double duration = 0.0;      ///< s, total

  /// Distance covered at time t (clamped to [0, duration]).
  double position(double t) const;
  /// Speed at time t (0 outside [0, duration]).
  double speed(double t) const;
};

/// The fastest profile over `distance` with speed limit `max_speed` and acceleration
/// limit `max_acceleration` (both > 0). Duration: distance / v + v / a when
/// distance >= v^2 / a, else 2 sqrt(distance / a). A zero distance gives duration 0.
TrapezoidProfile make_trapezoid(double distance, double max_speed, double max_acceleration);

}  // namespace ukms
