#pragma once
#include <numbers>

namespace lintel {

/// Degrees to radians: thresholds are configured in degrees, geometry works in radians.
constexpr double degToRad(double degrees) { return degrees * std::numbers::pi / 180.0; }
/// Radians to degrees, for reports and messages.
constexpr double radToDeg(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace lintel
