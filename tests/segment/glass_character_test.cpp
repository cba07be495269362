// Glass with character (issue 7 item 2): bubbles, streaks, hammered and rippled surfaces and
// blown thickness.  Each is seeded and reproducible, changes only the channels it should,
// keeps the map valid (colours in [0,1], thickness > 0, unit normals facing the room), shows
// once relit, and is off by default, leaving the map exactly as it was.
#include "params/param_table.hpp"
#include "segment/segment.hpp"
#include "support/reference_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>

using namespace vitrail;

namespace {

// A photo of flat-ish shapes on a gradient, large enough for pieces of a few thousand pixels.
Photo test_photo(unsigned seed, int W, int H) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Photo p;
  p.width = W, p.height = H;
  p.rgb.resize(static_cast<std::size_t>(W) * H * 3);
  struct Blob { double cx, cy, rx, ry; double c[3]; };
  std::vector<Blob> blobs;
  for (int k = 0; k < 8; ++k)
    blobs.push_back({u(rng) * W, u(rng) * H, (0.1 + 0.2 * u(rng)) * W, (0.1 + 0.2 * u(rng)) * H,
                     {40 + 200 * u(rng), 40 + 200 * u(rng), 40 + 200 * u(rng)}});
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double c[3] = {80.0 + 120.0 * y / H, 130.0 + 60.0 * x / W, 200.0 - 60.0 * y / H};
      for (const auto& b : blobs) {
        const double dx = (x - b.cx) / b.rx, dy = (y - b.cy) / b.ry;
        if (dx * dx + dy * dy < 1)
          for (int q = 0; q < 3; ++q) c[q] = b.c[q];
      }
      for (int q = 0; q < 3; ++q)
        p.rgb[(static_cast<std::size_t>(y) * W + x) * 3 + q] = static_cast<std::uint8_t>(std::clamp(c[q], 0.0, 255.0));
    }
  return p;
}

Params base_params(int threads = 0) {
  Params p = default_params();
  p.run.threads = threads;
  p.segment.tiles = 40;
  p.segment.lead_width_px = 4.0;
  p.segment.paint = 0; // these tests measure the glass itself; paint has its own (grisaille_test)
  return p;
}

MapSource segment(const Photo& photo, const std::function<void(SegmentParams&)>& set = {}, int threads = 0,
                  double scale = 1) {
  Params p = base_params(threads);
  if (scale != 1) p.segment.lead_width_px = 4.0 * scale;
  if (set) set(p.segment);
  auto r = segment_photo(photo, p, Log{}, false);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? std::move(r->map) : MapSource{};
}

const Photo& photo() {
  static const Photo p = test_photo(11, 480, 360);
  return p;
}
const MapSource& plain() {
  static const MapSource m = segment(photo());
  return m;
}

bool same_plane(const MapSource& a, const MapSource& b, int ch) {
  const float* p = a.planes.plane(ch);
  const float* q = b.planes.plane(ch);
  return std::equal(p, p + a.planes.pixels(), q);
}

int differing_pixels(const MapSource& a, const MapSource& b, int ch) {
  int n = 0;
  for (std::size_t i = 0; i < a.planes.pixels(); ++i) n += a.planes.plane(ch)[i] != b.planes.plane(ch)[i];
  return n;
}

// Every glass pixel: colours in [0,1], thickness > 0, unit normal facing the room.
void expect_valid(const MapSource& m, const std::string& what) {
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
    for (int c : {ch_r, ch_g, ch_b}) {
      ASSERT_GE(m.planes.plane(c)[i], 0.0f) << what;
      ASSERT_LE(m.planes.plane(c)[i], 1.0f) << what;
    }
    ASSERT_GT(m.planes.plane(ch_thickness)[i], 0.0f) << what;
    const double nx = m.planes.plane(ch_nx)[i], ny = m.planes.plane(ch_ny)[i], nz = m.planes.plane(ch_nz)[i];
    ASSERT_NEAR(nx * nx + ny * ny + nz * nz, 1.0, 1e-5) << what;
    ASSERT_GT(nz, 0.0) << what;
  }
}

// The window relit by the independent reference model, as luminance per pixel.
std::vector<double> relit(const MapSource& m, const std::array<double, 3>& light) {
  test::RefScene s;
  s.light = light;
  std::vector<double> y(m.planes.pixels());
  for (int j = 0; j < m.height(); ++j)
    for (int i = 0; i < m.width(); ++i) {
      const auto c = test::reference_pixel(m, i, j, s);
      y[static_cast<std::size_t>(j) * m.width() + i] = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    }
  return y;
}
const std::array<double, 3> overhead{0.3, 0.45, -1}, grazing{0.9, 0.3, -0.3};

// Mean over the pieces of the variance of `v` inside each (full-coverage pixels only).
double within_piece_variance(const MapSource& m, const std::vector<double>& v) {
  std::map<int, std::array<double, 3>> acc; // n, sum, sum of squares
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
    if (m.planes.plane(ch_a)[i] != 1.0f) continue;
    auto& a = acc[static_cast<int>(m.planes.plane(ch_tile)[i])];
    a[0] += 1, a[1] += v[i], a[2] += v[i] * v[i];
  }
  double total = 0, n = 0;
  for (const auto& [t, a] : acc) total += a[2] - a[1] * a[1] / a[0], n += a[0];
  return total / n;
}
std::vector<double> channel(const MapSource& m, int ch) {
  const float* p = m.planes.plane(ch);
  return std::vector<double>(p, p + m.planes.pixels());
}

} // namespace

TEST(GlassCharacter, OffByDefaultAndTheDefaultsLeaveTheMapAsItWas) {
  const Params d = default_params();
  EXPECT_EQ(d.segment.bubbles, 0);
  EXPECT_EQ(d.segment.streaks, 0);
  EXPECT_EQ(d.segment.surface, "ream");
  EXPECT_EQ(d.segment.surface_depth, 1);
  EXPECT_EQ(d.segment.blown, 0);
  // The options at their neutral values give bit-identical planes to not passing them.
  Params p = base_params();
  for (const char* opt : {"bubbles=0", "streaks=0", "surface=ream", "surface-depth=1", "blown=0"}) {
    const std::string s(opt);
    const auto eq = s.find('=');
    ASSERT_TRUE(set_param(p, *find_param(s.substr(0, eq)), s.substr(eq + 1)).ok()) << opt;
  }
  auto r = segment_photo(photo(), p, Log{}, false);
  ASSERT_TRUE(r.ok());
  for (int c = 0; c < map_channel_count; ++c) EXPECT_TRUE(same_plane(r->map, plain(), c)) << map_channel_names[c];
}

TEST(GlassCharacter, ReproducibleAtAnyThreadCountAndChangedByTheSeed) {
  const auto all = [](SegmentParams& s) {
    s.bubbles = 3, s.streaks = 0.6, s.surface = "hammered", s.blown = 0.5;
  };
  const MapSource a = segment(photo(), all, 1), b = segment(photo(), all, 2), again = segment(photo(), all, 2);
  for (int c = 0; c < map_channel_count; ++c) {
    EXPECT_TRUE(same_plane(a, b, c)) << map_channel_names[c];
    EXPECT_TRUE(same_plane(b, again, c)) << map_channel_names[c];
  }
  for (const char* surface : {"hammered", "rippled"}) {
    const auto with = [&](std::int64_t seed) {
      return segment(photo(), [&](SegmentParams& s) {
        s.bubbles = 3, s.streaks = 0.6, s.surface = surface, s.blown = 0.5, s.seed = seed;
      });
    };
    const MapSource one = with(5), other = with(6);
    EXPECT_TRUE(same_plane(one, other, ch_tile)) << surface; // the tiling does not depend on the seed
    for (int c : {ch_r, ch_thickness, ch_nx}) EXPECT_GT(differing_pixels(one, other, c), 1000) << surface << " " << c;
  }
}

TEST(GlassCharacter, EffectsDrawFromTheirOwnRandomStreams) {
  // Blown glass changes only the thickness, whatever else is on: the hammered surface, the
  // streaks' colours and the bubbles' places stay exactly where they were.
  const auto some = [](SegmentParams& s) { s.bubbles = 3, s.streaks = 0.5, s.surface = "hammered"; };
  const MapSource without = segment(photo(), some);
  const MapSource with = segment(photo(), [&](SegmentParams& s) { some(s), s.blown = 0.7; });
  for (int c : {ch_r, ch_g, ch_b, ch_a, ch_nx, ch_ny, ch_nz, ch_tile})
    EXPECT_TRUE(same_plane(without, with, c)) << map_channel_names[c];
  EXPECT_FALSE(same_plane(without, with, ch_thickness));
}

TEST(GlassCharacter, BubblesAreSmallLensesInsideTheirPieces) {
  const double mean = 3;
  const MapSource m = segment(photo(), [&](SegmentParams& s) { s.bubbles = mean; });
  const MapSource& p = plain();
  expect_valid(m, "bubbles");
  for (int c : {ch_a, ch_tile}) EXPECT_TRUE(same_plane(m, p, c)) << map_channel_names[c];
  const int W = m.width(), H = m.height();
  const std::size_t N = m.planes.pixels();
  // Pixels a bubble touched; everything else is exactly the plain map (the ream, tilts,
  // thicknesses and colours of the plain glass are not disturbed).
  std::vector<char> touched(N, 0);
  for (std::size_t i = 0; i < N; ++i)
    for (int c : {ch_r, ch_g, ch_b, ch_thickness, ch_nx, ch_ny, ch_nz})
      touched[i] |= m.planes.plane(c)[i] != p.planes.plane(c)[i];
  // Each connected patch of touched pixels is one bubble: all of it glass of one piece, at full
  // coverage, and no wider than ~2.5 lead widths plus its rim.
  std::vector<char> seen(N, 0);
  int bubbles = 0;
  double thinned = 0, rim_darker = 0;
  const auto rgb_sum = [](const MapSource& q, int i) {
    return double(q.planes.plane(ch_r)[i]) + q.planes.plane(ch_g)[i] + q.planes.plane(ch_b)[i];
  };
  std::vector<int> stack;
  const float* tile = m.planes.plane(ch_tile);
  for (std::size_t start = 0; start < N; ++start) {
    if (!touched[start] || seen[start]) continue;
    ++bubbles;
    stack.assign(1, static_cast<int>(start));
    seen[start] = 1;
    int x0 = W, x1 = 0, y0 = H, y1 = 0;
    double min_ratio = 1, min_rgb = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % W, y = i / W;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      ASSERT_EQ(tile[i], tile[start]) << "a bubble crosses the lead at " << x << "," << y;
      ASSERT_EQ(m.planes.plane(ch_a)[i], 1.0f) << "a bubble touches the lead at " << x << "," << y;
      min_ratio = std::min(min_ratio, double(m.planes.plane(ch_thickness)[i] / p.planes.plane(ch_thickness)[i]));
      min_rgb = std::min(min_rgb, rgb_sum(m, i) / std::max(1e-6, rgb_sum(p, i)));
      for (int j : {x + 1 < W ? i + 1 : -1, x > 0 ? i - 1 : -1, y + 1 < H ? i + W : -1, y > 0 ? i - W : -1})
        if (j >= 0 && touched[j] && !seen[j]) seen[j] = 1, stack.push_back(j);
    }
    EXPECT_LE(std::max(x1 - x0, y1 - y0) + 1, 2.6 * 4 + 4) << "bubble at " << x0 << "," << y0;
    thinned += min_ratio < 0.95;
    rim_darker += min_rgb < 0.9;
  }
  // Roughly the requested number per piece.
  double pieces = 0;
  for (std::size_t i = 0; i < N; ++i) pieces = std::max(pieces, double(tile[i]));
  EXPECT_GT(bubbles, 0.75 * mean * pieces) << pieces << " pieces";
  EXPECT_LT(bubbles, 1.25 * mean * pieces) << pieces << " pieces";
  EXPECT_GT(thinned, 0.9 * bubbles);    // the void thins the glass
  EXPECT_GT(rim_darker, 0.8 * bubbles); // and its rim scatters light out of the beam (but sub-pixel ones)
  // Seen once lit: under a raking light each bubble shows a bright and a dark side.
  const std::vector<double> lit = relit(m, grazing), base = relit(p, grazing);
  double diff = 0, level = 0;
  int n = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (touched[i]) diff += std::fabs(lit[i] - base[i]), level += base[i], ++n;
  EXPECT_GT(diff / level, 0.25) << "mean relative change of the lit bubbles";
  // More bubbles when asked for more.
  const MapSource more = segment(photo(), [&](SegmentParams& s) { s.bubbles = 3 * mean; });
  EXPECT_GT(differing_pixels(more, p, ch_nx), 2 * differing_pixels(m, p, ch_nx));
}

TEST(GlassCharacter, StreaksRunOneWayAcrossEachPiece) {
  const MapSource m = segment(photo(), [](SegmentParams& s) { s.streaks = 1; });
  const MapSource& p = plain();
  expect_valid(m, "streaks");
  for (int c : {ch_a, ch_tile, ch_nx, ch_ny, ch_nz}) EXPECT_TRUE(same_plane(m, p, c)) << map_channel_names[c];
  EXPECT_FALSE(same_plane(m, p, ch_thickness));
  // Plain pieces are one colour; streaky ones vary.
  double var = 0;
  for (int c : {ch_r, ch_g, ch_b}) var += within_piece_variance(m, channel(m, c));
  EXPECT_GT(var, 1e-3);
  EXPECT_GT(within_piece_variance(m, relit(m, overhead)), 4 * within_piece_variance(p, relit(p, overhead)) + 1e-4);
  // Inside a piece, the colour changes little along one direction and much across it: the
  // mean squared difference between pixels 6 px apart, by direction.
  const int W = m.width(), H = m.height();
  const float* tile = m.planes.plane(ch_tile);
  const float* a = m.planes.plane(ch_a);
  std::vector<double> lum(m.planes.pixels());
  for (std::size_t i = 0; i < lum.size(); ++i)
    lum[i] = std::log(std::max(1e-4f, m.planes.plane(ch_r)[i] + m.planes.plane(ch_g)[i] + m.planes.plane(ch_b)[i]));
  std::map<int, int> area;
  for (std::size_t i = 0; i < lum.size(); ++i)
    if (a[i] == 1.0f) ++area[static_cast<int>(tile[i])];
  int big = 0, one_way = 0;
  for (const auto& [t, n] : area) {
    if (n < 3000) continue;
    double lo = 1e300, hi = 0;
    for (int k = 0; k < 36; ++k) {
      const double th = k * 3.14159265358979 / 36, dx = 6 * std::cos(th), dy = 6 * std::sin(th);
      double sum = 0;
      int cnt = 0;
      for (int y = 0; y < H; y += 2)
        for (int x = 0; x < W; x += 2) {
          const std::size_t i = static_cast<std::size_t>(y) * W + x;
          if (tile[i] != static_cast<float>(t) || a[i] != 1.0f) continue;
          const int x2 = x + static_cast<int>(std::lround(dx)), y2 = y + static_cast<int>(std::lround(dy));
          if (x2 < 0 || x2 >= W || y2 < 0 || y2 >= H) continue;
          const std::size_t j = static_cast<std::size_t>(y2) * W + x2;
          if (tile[j] != static_cast<float>(t) || a[j] != 1.0f) continue;
          sum += (lum[i] - lum[j]) * (lum[i] - lum[j]), ++cnt;
        }
      if (cnt < 200) continue;
      lo = std::min(lo, sum / cnt), hi = std::max(hi, sum / cnt);
    }
    if (hi <= 0) continue;
    ++big;
    one_way += lo < 0.2 * hi;
  }
  ASSERT_GT(big, 5);
  EXPECT_GE(one_way, 0.8 * big) << one_way << " of " << big << " pieces streaked one way";
}

TEST(GlassCharacter, HammeredAndRippledSurfacesChangeOnlyTheFace) {
  const MapSource& p = plain();
  std::size_t glass = 0;
  for (std::size_t i = 0; i < p.planes.pixels(); ++i) glass += p.planes.plane(ch_a)[i] == 1.0f;
  const double plain_lit = within_piece_variance(p, relit(p, grazing));
  for (const char* surface : {"hammered", "rippled"}) {
    const MapSource m = segment(photo(), [&](SegmentParams& s) { s.surface = surface; });
    expect_valid(m, surface);
    for (int c : {ch_r, ch_g, ch_b, ch_a, ch_tile})
      EXPECT_TRUE(same_plane(m, p, c)) << surface << " " << map_channel_names[c];
    EXPECT_GT(differing_pixels(m, p, ch_nx), 0.9 * static_cast<double>(glass)) << surface;
    double min_nz = 1;
    for (std::size_t i = 0; i < m.planes.pixels(); ++i) min_nz = std::min(min_nz, double(m.planes.plane(ch_nz)[i]));
    EXPECT_GT(min_nz, std::cos(35 * 3.14159265358979 / 180)) << surface << ": a texture, not a landscape";
    EXPECT_LT(min_nz, std::cos(8 * 3.14159265358979 / 180)) << surface;
    // Under a raking light the texture shows far more than the ream of plain glass.
    EXPECT_GT(within_piece_variance(m, relit(m, grazing)), 3 * plain_lit) << surface;
    // --surface-depth scales the relief: none leaves each piece's face flat.
    const MapSource flat = segment(photo(), [&](SegmentParams& s) { s.surface = surface, s.surface_depth = 0; });
    const MapSource deep = segment(photo(), [&](SegmentParams& s) { s.surface = surface, s.surface_depth = 2; });
    EXPECT_LT(within_piece_variance(flat, channel(flat, ch_nx)), 1e-10) << surface;
    EXPECT_GT(within_piece_variance(deep, channel(deep, ch_nx)), 3 * within_piece_variance(m, channel(m, ch_nx)))
        << surface;
  }
  // The ream is the default surface, and --surface-depth scales it too.
  const MapSource ream2 = segment(photo(), [&](SegmentParams& s) { s.surface_depth = 2; });
  EXPECT_GT(within_piece_variance(ream2, channel(ream2, ch_nx)), 3 * within_piece_variance(p, channel(p, ch_nx)));
}

TEST(GlassCharacter, HammeringLooksTheSameAtAnyResolution) {
  // The same photo at twice the size, with lead twice as wide: the dimples scale with it, so
  // the faces tilt by the same angles (slopes are dimensionless).
  const auto mean_tilt = [](const MapSource& m) {
    double sum = 0, n = 0;
    for (std::size_t i = 0; i < m.planes.pixels(); ++i)
      if (m.planes.plane(ch_a)[i] == 1.0f) sum += std::acos(double(m.planes.plane(ch_nz)[i])), n += 1;
    return sum / n;
  };
  const auto hammered = [](SegmentParams& s) { s.surface = "hammered"; };
  const double small = mean_tilt(segment(photo(), hammered));
  const double large = mean_tilt(segment(test_photo(11, 960, 720), hammered, 0, 2.0));
  EXPECT_NEAR(large / small, 1.0, 0.15) << small << " vs " << large << " rad";
}

TEST(GlassCharacter, BlownGlassVariesOnlyTheThicknessSmoothly) {
  const MapSource m = segment(photo(), [](SegmentParams& s) { s.blown = 1; });
  const MapSource& p = plain();
  expect_valid(m, "blown");
  for (int c : {ch_r, ch_g, ch_b, ch_a, ch_nx, ch_ny, ch_nz, ch_tile})
    EXPECT_TRUE(same_plane(m, p, c)) << map_channel_names[c];
  const int W = m.width();
  const float* tile = m.planes.plane(ch_tile);
  const float* a = m.planes.plane(ch_a);
  std::vector<double> ratio(m.planes.pixels(), 1);
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    ratio[i] = m.planes.plane(ch_thickness)[i] / p.planes.plane(ch_thickness)[i];
    ASSERT_GE(ratio[i], 0.6 - 1e-5);
    ASSERT_LE(ratio[i], 1.4 + 1e-5);
  }
  // Smooth: neighbours differ by a few percent at most, but over a piece by tens of percent.
  std::map<int, std::pair<double, double>> range;
  for (std::size_t i = 0; i + 1 < ratio.size(); ++i) {
    if (a[i] != 1.0f) continue;
    if (a[i + 1] == 1.0f && tile[i + 1] == tile[i] && (i + 1) % W != 0) {
      ASSERT_LT(std::fabs(ratio[i + 1] - ratio[i]), 0.03);
    }
    auto [it, fresh] = range.try_emplace(static_cast<int>(tile[i]), ratio[i], ratio[i]);
    if (!fresh) it->second.first = std::min(it->second.first, ratio[i]), it->second.second = std::max(it->second.second, ratio[i]);
  }
  double spread = 0;
  for (const auto& [t, r] : range) spread += r.second - r.first;
  EXPECT_GT(spread / static_cast<double>(range.size()), 0.25) << "mean thickness range over a piece";
  // Relit: thicker glass is darker, thinner lighter: within each piece the lit value falls as
  // the thickness rises (Bouguer-Lambert), and the blown window varies more than the plain.
  const std::vector<double> lit = relit(m, overhead);
  const std::vector<double> thick = channel(m, ch_thickness);
  std::map<int, std::array<double, 6>> acc; // n, sum t, sum v, sum tt, sum vv, sum tv
  for (std::size_t i = 0; i < lit.size(); ++i) {
    if (a[i] != 1.0f) continue;
    auto& s = acc[static_cast<int>(tile[i])];
    s[0] += 1, s[1] += thick[i], s[2] += lit[i], s[3] += thick[i] * thick[i], s[4] += lit[i] * lit[i],
        s[5] += thick[i] * lit[i];
  }
  double ctv = 0, ctt = 0, cvv = 0;
  for (const auto& [t, s] : acc) {
    ctv += s[5] - s[1] * s[2] / s[0], ctt += s[3] - s[1] * s[1] / s[0], cvv += s[4] - s[2] * s[2] / s[0];
  }
  EXPECT_LT(ctv / std::sqrt(ctt * cvv), -0.5) << "within pieces, lit value against thickness";
  EXPECT_GT(within_piece_variance(m, lit), 1.5 * within_piece_variance(p, relit(p, overhead)) + 1e-5);
}

TEST(GlassCharacter, CommandLine) {
  test::TempDir d;
  const std::string photo_path = test::data_path("photos/coffee.png");
  auto r = test::run_vitrail({"segment", photo_path, "-o", d.file("map.exr"), "--bubbles", "3", "--streaks", "0.5",
                              "--surface", "hammered", "--blown", "0.5", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_image(d.file("map.exr")).channels, 10) << "the contract's channels, paint included";
  const std::string params = test::read_attribute(d.file("map.exr"), "vitrail:params");
  EXPECT_NE(params.find("\"surface\":\"hammered\""), std::string::npos) << params;
  EXPECT_NE(params.find("\"bubbles\":3"), std::string::npos) << params;
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--streaks", "2"}, {"--surface", "pebbled"},
                                               {"--bubbles", "-1"}, {"--blown", "1.5"}, {"--surface-depth", "x"}}) {
    const auto before = d.entries();
    auto e = test::run_vitrail({"segment", photo_path, "-o", d.file("bad.exr"), bad[0], bad[1]});
    EXPECT_EQ(e.exit_code, 2) << bad[0] << ": " << e.err;
    ASSERT_EQ(e.err_lines().size(), 1u) << e.err;
    EXPECT_NE(e.err.find(bad[0]), std::string::npos) << e.err;
    EXPECT_EQ(d.entries(), before) << "something was written for " << bad[0];
  }
}
