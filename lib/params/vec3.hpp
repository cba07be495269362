// A parameter's three numbers (a direction, a position, a colour), as the user gave them.
#pragma once

namespace vitrail {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

} // namespace vitrail
