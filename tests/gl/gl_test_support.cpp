#include "gl/gl_test_support.hpp"

#include "params/param_table.hpp"
#include "relight/frame.hpp"
#include "support/test_support.hpp"

#include <cstdlib>
#include <sstream>
#include <string>

namespace vitrail::test {

GlOrReason make_test_gl(const gl::GlOptions& options, bool egl) {
  GlOrReason r;
  r.egl = egl;
  auto context = egl ? gl::make_egl_context() : gl::make_osmesa_context();
  if (!context) {
    r.no_context = true;
    r.reason = context.error().what();
    return r;
  }
  auto b = gl::make_gl_backend(std::move(*context), options, 2);
  if (!b) {
    r.reason = "an OpenGL context was made but the GL back end failed: " + b.error().what();
    return r;
  }
  r.backend = std::move(*b);
  return r;
}

PreparedMap prepare(const MapSource& map, const RefScene& s) {
  return prepare_map(map, s.ref_thickness, s.window_width, 2);
}

FrameConstants frame_for(const PreparedMap& pm, const RefScene& s) {
  const Params p = scene_params(s);
  FrameGeometry g{pm.width(), pm.height(), pm.window_width_m, pm.window_height_m};
  auto f = make_frame(p, g);
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().what());
  return f.ok() ? *f : FrameConstants{};
}

LinearRGB render_frame(Backend& backend, const PreparedMap& pm, const RefScene& s) {
  LinearRGB out;
  const Status r = backend.render(frame_for(pm, s), out);
  EXPECT_TRUE(r.ok()) << backend.name() << " render: " << (r.ok() ? "" : r.error().what());
  return out;
}

LinearRGB render_with(Backend& backend, const PreparedMap& pm, const RefScene& s) {
  const Status l = backend.load(pm);
  EXPECT_TRUE(l.ok()) << backend.name() << " load: " << (l.ok() ? "" : l.error().what());
  return render_frame(backend, pm, s);
}

namespace {
std::vector<float> flat(const LinearRGB& img) {
  std::vector<float> v;
  v.reserve(img.pixels() * 3);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c) v.push_back(img.at(c, x, y));
  return v;
}
} // namespace

::testing::AssertionResult agree(const LinearRGB& a, const LinearRGB& b, double rel) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return ::testing::AssertionFailure() << "sizes differ: " << a.width() << "x" << a.height()
                                         << " vs " << b.width() << "x" << b.height();
  const CompareResult r = compare(flat(a), flat(b), rel, 0.0, rel, true);
  if (r.pass) return ::testing::AssertionSuccess() << r.summary;
  return ::testing::AssertionFailure() << r.summary;
}

::testing::AssertionResult identical(const LinearRGB& a, const LinearRGB& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return ::testing::AssertionFailure() << "sizes differ";
  for (int c = 0; c < a.channels(); ++c)
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x)
        if (a.at(c, x, y) != b.at(c, x, y))
          return ::testing::AssertionFailure() << "first difference at (" << x << "," << y
                                               << ") channel " << c << ": " << a.at(c, x, y)
                                               << " vs " << b.at(c, x, y);
  return ::testing::AssertionSuccess();
}

double lit_fraction(const LinearRGB& img) {
  std::size_t lit = 0;
  for (int c = 0; c < img.channels(); ++c)
    for (std::size_t i = 0; i < img.pixels(); ++i) lit += img.plane(c)[i] > 0.0f;
  return static_cast<double>(lit) / static_cast<double>(img.pixels() * img.channels());
}

} // namespace vitrail::test
