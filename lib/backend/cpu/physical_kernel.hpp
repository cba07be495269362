// The CPU kernel of the physical model: one span of one row, like paper_kernel_row.  It
// evaluates the shared functions of lib/model/physical_model.glsl (physical_geometry,
// band_transmittance, sky_geometry) band by band over a chunk of pixels instead of pixel by
// pixel, so that every loop is a straight vectorised loop; physical_pixel() in the shared
// file is the same sum, and tests/spectral checks the two agree.
#pragma once

#include "backend/cpu/paper_kernel.hpp"
#include "model/physical_model.hpp"

namespace vitrail {

void physical_kernel_row(const RowIn& in, const RowOut& out, int x0, int x1, int y, const FrameConstants& frame,
                         const PhysicalConstants& constants);

} // namespace vitrail
