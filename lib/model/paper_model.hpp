// C++ view of the shared model source: lib/model/paper_model.glsl compiled as C++.
#pragma once

#include "model/glsl_compat.hpp"

namespace vitrail::glsl {
#include "model/paper_model.glsl"
} // namespace vitrail::glsl

namespace vitrail {
using glsl::FrameConstants;
}
