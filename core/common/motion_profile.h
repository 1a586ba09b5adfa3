// Time of a straight move with a trapezoidal velocity profile, shared by planning and kinematics.
#pragma once

#include <cmath>

namespace specscan::core {

/// Time to travel `distance` with a trapezoidal (or triangular, if too short) velocity profile that starts
/// and ends at rest, with cruise speed v and acceleration a. Inputs in m, m/s, m/s^2 (or rad, rad/s,
/// rad/s^2); returns s; 0 for a distance <= 0. Pure function.
inline double trapezoidTime(double distance, double v, double a) {
  if (!(distance > 0.0)) return 0.0;
  if (distance >= v * v / a) return distance / v + v / a;  // accelerate to v, cruise, brake from v
  return 2.0 * std::sqrt(distance / a);                    // never reaches cruise speed
}

}  // namespace specscan::core
