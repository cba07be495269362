// Shared by the GL tests: a GL back end or the reason there is none, scenes as parameters,
// renders on either back end, and the 1e-3 relative comparison of docs/command-line.md.
#pragma once

#include "backend/backend.hpp"
#include "backend/gl/gl_backend.hpp"
#include "core/planes.hpp"
#include "mapsource/map_source.hpp"
#include "relight/prepared_map.hpp"
#include "support/reference_model.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace vitrail::test {

struct GlOrReason {
  std::unique_ptr<gl::GlBackend> backend;
  std::string reason; // why there is none
  bool no_context = false; // true: no context at all (skip); false: a real failure
  bool egl = false;
};

// An OSMesa (or EGL) GL back end.  A context that cannot be made is a skip; a context that
// can be made but a back end that cannot be built is a failure.
GlOrReason make_test_gl(const gl::GlOptions& options = {}, bool egl = false);

// VT_GL_OR_SKIP(gl, test::make_test_gl(options)) declares `gl::GlBackend& gl`.
#define VT_GL_OR_SKIP(var, made)                                                               \
  auto var##_made = (made);                                                                    \
  if (!var##_made.backend) {                                                                   \
    if (var##_made.no_context) VT_SKIP_WITHOUT_GL(var##_made.egl, "no OpenGL context: " << var##_made.reason); \
    FAIL() << var##_made.reason;                                                               \
  }                                                                                            \
  gl::GlBackend& var = *var##_made.backend

PreparedMap prepare(const MapSource& map, const RefScene& s);
FrameConstants frame_for(const PreparedMap& pm, const RefScene& s);

// load() + render() of one frame; ADD_FAILURE on an error.
LinearRGB render_with(Backend& backend, const PreparedMap& pm, const RefScene& s);
LinearRGB render_frame(Backend& backend, const PreparedMap& pm, const RefScene& s);

// Every value within `rel` relative (to max(|b|, 1e-3), as test::compare does).
::testing::AssertionResult agree(const LinearRGB& a, const LinearRGB& b, double rel);
// Bit-for-bit equality, with the first difference named.
::testing::AssertionResult identical(const LinearRGB& a, const LinearRGB& b);
// Fraction of values that are > 0: guards the comparisons against all-black images.
double lit_fraction(const LinearRGB& img);

} // namespace vitrail::test
