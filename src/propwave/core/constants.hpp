#pragma once
#include <numbers>

namespace propwave {

inline constexpr double pi = std::numbers::pi;
inline constexpr double two_pi = 2.0 * std::numbers::pi;
// Standard gravity (CGPM 1901); the case file may override it.
inline constexpr double standard_gravity = 9.80665;

}  // namespace propwave
