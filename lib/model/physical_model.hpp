// C++ view of the physical model's shared source (lib/model/physical_model.glsl), which
// builds on the paper model's helpers.
#pragma once

#include "model/paper_model.hpp"

namespace vitrail::glsl {
#include "model/physical_model.glsl"
} // namespace vitrail::glsl

namespace vitrail {
using glsl::PhysicalConstants;
}
