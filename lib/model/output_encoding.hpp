// C++ view of lib/model/output_encoding.glsl (the tone maps and the sRGB curve), compiled as
// C++: lib/output/encode.cpp's writers and lib/web's page textures use it.
#pragma once

#include "model/glsl_compat.hpp"

namespace vitrail::glsl {
#include "model/output_encoding.glsl"
} // namespace vitrail::glsl
