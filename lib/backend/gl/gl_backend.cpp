#include "backend/gl/gl_backend.hpp"

#include "backend/gl/gl_functions.hpp"
#include "backend/gl/gl_program.hpp"
#include "backend/gl/gl_shader_sources.hpp"
#include "backend/gl/gl_tiling.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace vitrail::gl {
namespace {

// The uniforms below set FrameConstants member by member; a member added to the struct in
// paper_model.glsl must be added to set_frame() too, and this catches the omission.
static_assert(sizeof(FrameConstants) == 20 * sizeof(float),
              "FrameConstants changed: update GlPass::set_frame() and frame_uniform_names");

enum FrameUniform : int {
  fu_light, fu_light_is_point, fu_eye, fu_eye_is_point, fu_radiance, fu_eta, fu_highlight_n,
  fu_window_size_m, fu_image_size_px, fu_sky, fu_count
};
constexpr const char* frame_uniform_names[fu_count] = {
    "u_frame.light", "u_frame.light_is_point", "u_frame.eye",           "u_frame.eye_is_point",
    "u_frame.radiance", "u_frame.eta",         "u_frame.highlight_n",   "u_frame.window_size_m",
    "u_frame.image_size_px", "u_frame.sky"};

// PhysicalConstants, likewise member by member (arrays element by element).
static_assert(sizeof(PhysicalConstants) == (7 * glsl::VT_BANDS + 2) * sizeof(float),
              "PhysicalConstants changed: update GlPass::set_physical()");

struct PhysicalLocations {
  GLint light_weight[glsl::VT_BANDS];
  GLint sky_weight[glsl::VT_BANDS];
  GLint lambda[glsl::VT_BANDS];
  GLint diffusion, lobe_n;
};

// One linked program per model (shaders/paper_main.frag.glsl, physical_main.frag.glsl), built
// when a map prepared for that model is first loaded: a paper-model run never compiles the
// physical model's 32-band shader (seconds on llvmpipe).
struct ModelProgram {
  GLuint id = 0;
  GLint frame_loc[fu_count] = {};
  GLint origin_loc = -1;
  PhysicalLocations physical{}; // physical program only
};

int program_index(ModelKind m) { return m == ModelKind::physical ? 1 : 0; }

bool is_software_renderer(const std::string& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

std::string gl_string(const GlFunctions& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

// The textures of one tile: the 9 prepared planes packed as (cov.rgb, N.x), (depth.rgb, N.y)
// and N.z.  Packing keeps the fetches per pixel at three.
struct TileTextures {
  std::array<GLuint, 3> tex{0, 0, 0};
};

class GlPass final : public GlBackend {
public:
  GlPass(std::unique_ptr<GlContext> context, GlFunctions gl, GlOptions options, int threads)
      : context_(std::move(context)), gl_(gl), options_(options),
        threads_(resolve_threads(threads)) {}

  ~GlPass() override {
    if (!context_->make_current().ok()) return; // the context goes with its objects
    release_map();
    if (vao_) gl_.DeleteVertexArrays(1, &vao_);
    for (const ModelProgram& p : programs_)
      if (p.id) gl_.DeleteProgram(p.id);
  }
  GlPass(const GlPass&) = delete;
  GlPass& operator=(const GlPass&) = delete;

  // `fragment_override`: one fragment shader for both models, built now (tests of the compile
  // and link errors); nullptr: each model's own, built on first use.
  Status init(const char* fragment_override) {
    GLint major = 0, minor = 0;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    info_.provider = context_->provider();
    info_.vendor = gl_string(gl_, GL_VENDOR);
    info_.renderer = gl_string(gl_, GL_RENDERER);
    info_.version = gl_string(gl_, GL_VERSION);
    info_.software = is_software_renderer(info_.renderer);
    if (major * 10 + minor < 45)
      return Error::runtime("OpenGL", "the context is OpenGL '" + info_.version +
                                          "'; the pass needs 4.5 core");
    GLint max_tex = 0, fb_w = 0, fb_h = 0;
    GLint viewport[2] = {0, 0};
    gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
    gl_.GetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &fb_w);
    gl_.GetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &fb_h);
    gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    info_.max_texture_size = max_tex;
    max_edge_ = std::min({max_tex, fb_w, fb_h, viewport[0], viewport[1]});
    VT_TRY(check_gl(gl_, "querying the driver's limits"));
    if (max_edge_ <= 0) return Error::runtime("OpenGL", "the driver reports no usable texture size");

    fragment_override_ = fragment_override;
    if (fragment_override) VT_TRY(program_for(ModelKind::paper));
    gl_.CreateVertexArrays(1, &vao_); // core profile: a draw needs a VAO even with no attributes
    return check_gl(gl_, "creating the program's objects");
  }

  std::string name() const override { return info_.provider == "egl" ? "egl" : "gl"; }
  std::string description() const override {
    return "OpenGL " + info_.version + " on " + info_.renderer + " via " +
           (info_.provider == "egl" ? std::string("EGL") : std::string("OSMesa"));
  }
  const GlDriverInfo& driver() const override { return info_; }
  int tile_count() const override { return static_cast<int>(plan_.tiles.size()); }
  bool resident() const override { return plan_.resident; }
  long long uploads() const override { return uploads_; }

  Status load(const PreparedMap& map) override {
    VT_TRY(context_->make_current());
    release_map();
    if (map.planes.channels() != prepared_channel_count)
      return Error::runtime("gl back end", "the prepared map has " +
                                               std::to_string(map.planes.channels()) +
                                               " planes, not " +
                                               std::to_string(prepared_channel_count));
    TileLimits limits;
    limits.max_edge = max_edge_;
    limits.memory_budget = options_.memory_budget;
    limits.forced_edge = options_.forced_tile_edge;
    plan_ = plan_tiles(map.width(), map.height(), limits);
    Status s = allocate();
    if (s.ok() && plan_.resident)
      for (std::size_t t = 0; t < plan_.tiles.size() && s.ok(); ++t) s = upload(map, t, t);
    if (s.ok()) s = check_gl(gl_, "uploading the map (" + std::to_string(map.width()) + "x" +
                                      std::to_string(map.height()) + ")");
    if (!s.ok()) {
      release_map();
      return s;
    }
    if (s.ok()) s = program_for(map.model);
    if (!s.ok()) {
      release_map();
      return s;
    }
    map_ = &map;
    return {};
  }

  Status render(const FrameConstants& frame, LinearRGB& out) override {
    if (!map_) return Error::runtime("gl back end", "render() before a successful load()");
    if (map_->model != ModelKind::paper)
      return Error::runtime("gl back end", "the map was prepared for the physical model");
    VT_TRY(context_->make_current());
    return draw(programs_[program_index(ModelKind::paper)], frame, out);
  }

  Status render_physical(const FrameConstants& frame, const PhysicalConstants& constants,
                         LinearRGB& out) override {
    if (!map_) return Error::runtime("gl back end", "render() before a successful load()");
    if (map_->model != ModelKind::physical)
      return Error::runtime("gl back end", "the map was prepared for the paper model");
    VT_TRY(context_->make_current());
    const ModelProgram& p = programs_[program_index(ModelKind::physical)];
    set_physical(p, constants);
    return draw(p, frame, out);
  }

private:
  // The program of `model`, compiled and linked on first use, with its uniforms' locations.
  Status program_for(ModelKind model) {
    ModelProgram& p = programs_[program_index(model)];
    if (p.id) return {};
    const char* source = fragment_override_ ? fragment_override_
                         : model == ModelKind::paper ? paper_fragment_shader_source()
                                                     : physical_fragment_shader_source();
    auto program = build_program(gl_, vertex_shader_source(), source);
    if (!program) return program.error();
    p.id = *program;
    for (int u = 0; u < fu_count; ++u) p.frame_loc[u] = gl_.GetUniformLocation(p.id, frame_uniform_names[u]);
    for (int i = 0; i < glsl::VT_BANDS; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      p.physical.light_weight[i] = gl_.GetUniformLocation(p.id, ("u_physical.light_weight" + k).c_str());
      p.physical.sky_weight[i] = gl_.GetUniformLocation(p.id, ("u_physical.sky_weight" + k).c_str());
      p.physical.lambda[i] = gl_.GetUniformLocation(p.id, ("u_physical.lambda" + k).c_str());
    }
    p.physical.diffusion = gl_.GetUniformLocation(p.id, "u_physical.diffusion");
    p.physical.lobe_n = gl_.GetUniformLocation(p.id, "u_physical.lobe_n");
    p.origin_loc = gl_.GetUniformLocation(p.id, "u_tile_origin");
    if (p.origin_loc < 0)
      return Error::runtime("GL program", "has no uniform u_tile_origin (shaders/relight_inputs.glsl)");
    // A member the compiler dropped (unused by the model) has location -1, which glUniform
    // ignores: legal, so not an error.
    return check_gl(gl_, "building the program");
  }

  Status draw(const ModelProgram& program, const FrameConstants& frame, LinearRGB& out) {
    const int W = map_->width(), H = map_->height();
    if (out.width() != W || out.height() != H || out.channels() != 3) out = LinearRGB(W, H, 3);
    if (plan_.tiles.empty()) return {};

    set_frame(program, frame);
    gl_.UseProgram(program.id);
    gl_.BindVertexArray(vao_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl_.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    Status s;
    for (std::size_t t = 0; t < plan_.tiles.size() && s.ok(); ++t) {
      const Tile& tile = plan_.tiles[t];
      const std::size_t slot = plan_.resident ? t : 0;
      if (!plan_.resident) s = upload(*map_, t, slot);
      if (!s.ok()) break;
      for (GLuint unit = 0; unit < 3; ++unit) gl_.BindTextureUnit(unit, slots_[slot].tex[unit]);
      gl_.ProgramUniform2f(program.id, program.origin_loc, static_cast<float>(tile.x0),
                           static_cast<float>(tile.y0));
      gl_.Viewport(0, 0, tile.width, tile.height);
      gl_.DrawArrays(GL_TRIANGLES, 0, 3);
      // Read back in bands of rows, so the buffer stays small and in cache while it is
      // scattered.  Rows come bottom-up, i.e. framebuffer row 0 first: that is image row y0
      // (see shaders/relight_inputs.glsl), so they land in image order with no flip.
      for (int k0 = 0; k0 < tile.height; k0 += band_rows_) {
        const int rows = std::min(band_rows_, tile.height - k0);
        gl_.ReadPixels(0, k0, tile.width, rows, GL_RGBA, GL_FLOAT, readback_.data());
        scatter(tile, k0, rows, out);
      }
    }
    // Leave no binding behind: the next frame (or another user of the context) starts clean.
    for (GLuint unit = 0; unit < 3; ++unit) gl_.BindTextureUnit(unit, 0);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.BindVertexArray(0);
    gl_.UseProgram(0);
    if (s.ok()) s = check_gl(gl_, "rendering a frame");
    return s;
  }

  void set_physical(const ModelProgram& p, const PhysicalConstants& c) {
    for (int i = 0; i < glsl::VT_BANDS; ++i) {
      const glsl::vec3& w = c.light_weight[i];
      const glsl::vec3& k = c.sky_weight[i];
      gl_.ProgramUniform3f(p.id, p.physical.light_weight[i], w.x, w.y, w.z);
      gl_.ProgramUniform3f(p.id, p.physical.sky_weight[i], k.x, k.y, k.z);
      gl_.ProgramUniform1f(p.id, p.physical.lambda[i], c.lambda[i]);
    }
    gl_.ProgramUniform1f(p.id, p.physical.diffusion, c.diffusion);
    gl_.ProgramUniform1f(p.id, p.physical.lobe_n, c.lobe_n);
  }

  void set_frame(const ModelProgram& p, const FrameConstants& f) {
    auto v3 = [&](int u, const glsl::vec3& v) { gl_.ProgramUniform3f(p.id, p.frame_loc[u], v.x, v.y, v.z); };
    auto v2 = [&](int u, const glsl::vec2& v) { gl_.ProgramUniform2f(p.id, p.frame_loc[u], v.x, v.y); };
    auto v1 = [&](int u, float v) { gl_.ProgramUniform1f(p.id, p.frame_loc[u], v); };
    v3(fu_light, f.light);
    v1(fu_light_is_point, f.light_is_point);
    v3(fu_eye, f.eye);
    v1(fu_eye_is_point, f.eye_is_point);
    v3(fu_radiance, f.radiance);
    v1(fu_eta, f.eta);
    v1(fu_highlight_n, f.highlight_n);
    v2(fu_window_size_m, f.window_size_m);
    v2(fu_image_size_px, f.image_size_px);
    v3(fu_sky, f.sky);
  }

  // Texture slots (one per tile when resident, one for all when streaming) and the target.
  Status allocate() {
    const std::size_t n = plan_.resident ? plan_.tiles.size() : (plan_.tiles.empty() ? 0 : 1);
    slots_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
      const int w = plan_.resident ? plan_.tiles[s].width : plan_.max_width;
      const int h = plan_.resident ? plan_.tiles[s].height : plan_.max_height;
      gl_.CreateTextures(GL_TEXTURE_2D, 3, slots_[s].tex.data());
      for (int i = 0; i < 3; ++i) {
        const GLuint tex = slots_[s].tex[i];
        gl_.TextureStorage2D(tex, 1, i < 2 ? GL_RGBA32F : GL_R32F, w, h);
        // Not mipmapped: with the default MIN_FILTER the texture is incomplete and texelFetch
        // silently returns (0,0,0,1).
        gl_.TextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.TextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      }
      VT_TRY(check_gl(gl_, "allocating " + std::to_string(w) + "x" + std::to_string(h) +
                               " float textures"));
    }
    if (plan_.tiles.empty()) return {};
    gl_.CreateTextures(GL_TEXTURE_2D, 1, &target_);
    gl_.TextureStorage2D(target_, 1, GL_RGBA32F, plan_.max_width, plan_.max_height);
    gl_.CreateFramebuffers(1, &fbo_);
    gl_.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, target_, 0);
    gl_.NamedFramebufferDrawBuffer(fbo_, GL_COLOR_ATTACHMENT0);
    gl_.NamedFramebufferReadBuffer(fbo_, GL_COLOR_ATTACHMENT0);
    const GLenum status = gl_.CheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      return Error::runtime("OpenGL", "the " + std::to_string(plan_.max_width) + "x" +
                                          std::to_string(plan_.max_height) +
                                          " RGBA32F framebuffer is incomplete (status " +
                                          framebuffer_status_name(status) + ")");
    // Bands of about 4 MiB of RGBA32F for the staging and readback buffers: small enough to
    // stay in cache between GL's copy and ours, large enough to amortise the thread hand-off.
    band_rows_ = std::clamp((1 << 18) / std::max(1, plan_.max_width), 1, plan_.max_height);
    const std::size_t band = static_cast<std::size_t>(plan_.max_width) * band_rows_ * 4;
    readback_.assign(band, 0.0f);
    staging_.assign(band, 0.0f);
    return check_gl(gl_, "allocating the framebuffer");
  }

  static std::string framebuffer_status_name(GLenum s) {
    switch (s) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case 0: return "0, an error in the query itself";
    default: return gl_error_name(s);
    }
  }

  // Uploads tile t into `slot`: two packed planes interleaved band by band through staging_,
  // and N.z straight from its plane (GL_UNPACK_ROW_LENGTH strides over the map's rows).
  Status upload(const PreparedMap& map, std::size_t t, std::size_t slot) {
    const Tile& tile = plan_.tiles[t];
    const Planes& p = map.planes;
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    const int packs[2][4] = {{pc_cov_r, pc_cov_g, pc_cov_b, pc_nx},
                             {pc_depth_r, pc_depth_g, pc_depth_b, pc_ny}};
    for (int i = 0; i < 2; ++i)
      for (int k0 = 0; k0 < tile.height; k0 += band_rows_) {
        const int rows = std::min(band_rows_, tile.height - k0);
        interleave(p, packs[i], tile, k0, rows);
        gl_.TextureSubImage2D(slots_[slot].tex[i], 0, 0, k0, tile.width, rows, GL_RGBA,
                              GL_FLOAT, staging_.data());
      }
    gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, map.width());
    gl_.TextureSubImage2D(slots_[slot].tex[2], 0, 0, 0, tile.width, tile.height, GL_RED,
                          GL_FLOAT, p.row(pc_nz, tile.y0) + tile.x0);
    gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    ++uploads_;
    return check_gl(gl_, "uploading tile " + std::to_string(t + 1) + " of " +
                             std::to_string(plan_.tiles.size()));
  }

  // Rows [k0, k0 + rows) of the tile, four planes interleaved into staging_ as RGBA.
  void interleave(const Planes& p, const int* c, const Tile& tile, int k0, int rows) {
    parallel_rows(rows, threads_, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r) {
        const int y = tile.y0 + k0 + r;
        const float* a = p.row(c[0], y) + tile.x0;
        const float* b = p.row(c[1], y) + tile.x0;
        const float* g = p.row(c[2], y) + tile.x0;
        const float* d = p.row(c[3], y) + tile.x0;
        float* o = staging_.data() + static_cast<std::size_t>(r) * tile.width * 4;
        for (int x = 0; x < tile.width; ++x) {
          o[4 * x + 0] = a[x];
          o[4 * x + 1] = b[x];
          o[4 * x + 2] = g[x];
          o[4 * x + 3] = d[x];
        }
      }
    }, 8);
  }

  // Read-back RGBA rows [k0, k0 + rows) of a tile into the planar output.
  void scatter(const Tile& tile, int k0, int rows, LinearRGB& out) {
    parallel_rows(rows, threads_, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r) {
        const float* s = readback_.data() + static_cast<std::size_t>(r) * tile.width * 4;
        const int y = tile.y0 + k0 + r;
        float* red = out.row(0, y) + tile.x0;
        float* green = out.row(1, y) + tile.x0;
        float* blue = out.row(2, y) + tile.x0;
        for (int x = 0; x < tile.width; ++x) {
          red[x] = s[4 * x + 0];
          green[x] = s[4 * x + 1];
          blue[x] = s[4 * x + 2];
        }
      }
    }, 8);
  }

  void release_map() {
    for (auto& s : slots_) gl_.DeleteTextures(3, s.tex.data());
    slots_.clear();
    if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
    if (target_) gl_.DeleteTextures(1, &target_);
    fbo_ = target_ = 0;
    std::vector<float>().swap(staging_);
    std::vector<float>().swap(readback_);
    plan_ = TilePlan{};
    map_ = nullptr;
  }

  std::unique_ptr<GlContext> context_; // first member: destroyed after every GL object
  GlFunctions gl_;
  GlOptions options_;
  int threads_;
  GlDriverInfo info_;
  int max_edge_ = 0;
  int band_rows_ = 1; // rows per upload/readback band
  GLuint vao_ = 0, fbo_ = 0, target_ = 0;
  ModelProgram programs_[2]; // paper, physical
  const char* fragment_override_ = nullptr;
  TilePlan plan_;
  std::vector<TileTextures> slots_;
  std::vector<float> staging_, readback_;
  const PreparedMap* map_ = nullptr;
  long long uploads_ = 0;
};

} // namespace

Result<std::unique_ptr<GlBackend>> make_gl_backend_with_shader(
    std::unique_ptr<GlContext> context, const GlOptions& options, int threads,
    const char* fragment_source) {
  if (!context) return Error::runtime("OpenGL", "no context");
  VT_TRY(context->make_current());
  auto gl = load_gl_functions(*context);
  if (!gl) return gl.error();
  auto pass = std::make_unique<GlPass>(std::move(context), *gl, options, threads);
  VT_TRY(pass->init(fragment_source));
  return std::unique_ptr<GlBackend>(std::move(pass));
}

Result<std::unique_ptr<GlBackend>> make_gl_backend(std::unique_ptr<GlContext> context,
                                                   const GlOptions& options, int threads) {
  return make_gl_backend_with_shader(std::move(context), options, threads, nullptr);
}

} // namespace vitrail::gl
