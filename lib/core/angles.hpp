// pi and degrees to radians, for the geometry of the sun and the room.
#pragma once

namespace vitrail {

constexpr double pi = 3.14159265358979323846;

constexpr double radians(double degrees) { return degrees * pi / 180.0; }

} // namespace vitrail
