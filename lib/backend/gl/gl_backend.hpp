// The models as one OpenGL pass: the prepared planes are uploaded once per map as float
// textures, and each frame is one full-screen triangle per tile into an RGBA32F framebuffer,
// read back into the planar LinearRGB that the output stage encodes.  Each model has its own
// program, built when a map prepared for it is loaded.
#pragma once

#include "backend/backend.hpp"
#include "backend/gl/gl_context.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace vitrail::gl {

struct GlOptions {
  // Bytes of textures and render target the pass may hold.  A map that fits stays uploaded
  // for every frame; a larger one is streamed tile by tile each frame.
  std::size_t memory_budget = std::size_t{1} << 30;
  // > 0 forces this tile edge in pixels (tests of tiling).  It is deliberately not clamped to
  // the driver's limits, so that a value above GL_MAX_TEXTURE_SIZE makes GL itself fail.
  int forced_tile_edge = 0;
};

struct GlDriverInfo {
  std::string provider; // "osmesa" or "egl"
  std::string vendor, renderer, version;
  int max_texture_size = 0;
  bool software = false; // llvmpipe, softpipe or swrast: a CPU rasteriser
};

class GlBackend : public Backend {
public:
  virtual const GlDriverInfo& driver() const = 0;
  // Tiles of the loaded map, and whether they stay uploaded between frames.
  virtual int tile_count() const = 0;
  virtual bool resident() const = 0;
  // Tile uploads since the back end was made: one per tile per load() when resident.
  virtual long long uploads() const = 0;
};

// Takes the context (current on the calling thread), checks it is OpenGL 4.5 and loads the
// entry points; load() builds the program of the map's model.  Every later call must come
// from one thread at a time.
Result<std::unique_ptr<GlBackend>> make_gl_backend(std::unique_ptr<GlContext> context,
                                                   const GlOptions& options, int threads);

// The same, with one fragment shader's source given for both models, built at once (tests of
// the compile and link error paths).
Result<std::unique_ptr<GlBackend>> make_gl_backend_with_shader(
    std::unique_ptr<GlContext> context, const GlOptions& options, int threads,
    const char* fragment_source);

} // namespace vitrail::gl
