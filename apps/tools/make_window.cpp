// vitrail-make-window: draws the sample map source shipped in data/, a rose window.
//
// The window is built the way a glazier lays one out: a geometric plan of pieces (a central
// roundel, a ring of petals, twelve lancet medallions, a border of small pieces), each piece
// cut from one sheet of glass (a colour of a cathedral palette, a thickness, a slight tilt),
// lead came of constant width along every joint, and stone outside the circle.  The plan is
// rasterised at 4x, the lead is found with a distance transform, and the coverage is
// averaged down, so lead edges are anti-aliased.  Deterministic for a given --seed.
//
//   vitrail-make-window -o data/rose_window.exr [--size 512 | --width W --height H] [--seed 7]
// A non-square size centres the rose in a wall of stone.

#include "mapsource/map_source.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace {

constexpr double pi = 3.14159265358979323846;

// Linear transmittance colours of real cathedral glass at 3 mm, roughly after Kokomo and
// Lamberts sample sheets: ruby, cobalt, emerald, amber, purple, pale straw, sky blue.
struct Glass {
  float r, g, b;
};
constexpr Glass palette[] = {
    {0.72f, 0.05f, 0.06f}, // ruby
    {0.06f, 0.12f, 0.62f}, // cobalt
    {0.08f, 0.45f, 0.16f}, // emerald
    {0.90f, 0.55f, 0.08f}, // amber
    {0.38f, 0.10f, 0.50f}, // purple
    {0.92f, 0.86f, 0.62f}, // straw
    {0.25f, 0.55f, 0.85f}, // sky
};

// The plan: which piece a point of the unit disc belongs to, 0 for stone.  Returns a piece
// number and, through `colour`, its palette index.
int piece_at(double u, double v, int& colour) {
  const double r = std::hypot(u, v);
  double th = std::atan2(v, u);
  if (th < 0) th += 2 * pi;
  const double sector = 2 * pi / 12;
  if (r > 0.97) return colour = 0, 0;
  if (r > 0.90) { // border: 48 small pieces, alternating
    const int k = static_cast<int>(th / (2 * pi / 48));
    colour = k % 2 ? 0 : 1;
    return 1000 + k;
  }
  if (r > 0.60) { // twelve lancets, each with a roundel medallion
    const int k = static_cast<int>(th / sector);
    const double mid = (k + 0.5) * sector;
    const double cu = 0.755 * std::cos(mid), cv = 0.755 * std::sin(mid);
    if (std::hypot(u - cu, v - cv) < 0.11) {
      colour = k % 3 == 0 ? 3 : (k % 3 == 1 ? 5 : 2);
      return 800 + k;
    }
    const int half = th - k * sector < sector / 2 ? 0 : 1;
    const int inner = r < 0.755 ? 0 : 1;
    colour = k % 2 ? 4 : 1;
    if (inner) colour = k % 2 ? 1 : 6;
    return 600 + k * 4 + half * 2 + inner;
  }
  if (r > 0.30) { // petals, swirled like a wheel
    const double twist = 0.35 * std::sin(pi * (r - 0.30) / 0.30);
    double t = th + twist;
    t = std::fmod(t + 2 * pi, 2 * pi);
    const int k = static_cast<int>(t / sector);
    const int outer = r > 0.46 ? 1 : 0;
    colour = outer ? (k % 2 ? 0 : 3) : (k % 2 ? 6 : 4);
    return 400 + k * 2 + outer;
  }
  if (r > 0.13) { // inner ring of eight
    const int k = static_cast<int>(std::fmod(th + pi / 8, 2 * pi) / (2 * pi / 8));
    colour = k % 2 ? 2 : 0;
    return 200 + k;
  }
  colour = 3; // the central roundel
  return 100;
}

int usage() {
  std::fprintf(stderr, "usage: vitrail-make-window -o OUT.exr [--size N | --width W --height H] [--seed S] "
                       "[--lead-width PX]\n");
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  std::string out;
  int size = 512, width = 0, height = 0;
  unsigned seed = 7;
  double lead_px = 0; // 0: size / 110
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) return usage();
    if (a == "-o") out = argv[++k];
    else if (a == "--size") size = std::atoi(argv[++k]);
    else if (a == "--width") width = std::atoi(argv[++k]);
    else if (a == "--height") height = std::atoi(argv[++k]);
    else if (a == "--seed") seed = static_cast<unsigned>(std::strtoul(argv[++k], nullptr, 10));
    else if (a == "--lead-width") lead_px = std::atof(argv[++k]);
    else return usage();
  }
  if (width == 0) width = size;
  if (height == 0) height = size;
  if (out.empty() || width < 64 || height < 64 || width > 8192 || height > 8192) return usage();
  size = std::min(width, height); // the rose's diameter
  if (lead_px <= 0) lead_px = size / 110.0;

  // 1. The plan at 4x: piece ids.
  constexpr int ss = 4;
  const int S = size * ss, SW = width * ss, SH = height * ss;
  cv::Mat1i ids(SH, SW);
  std::vector<int> colour_of(2000, 0);
  for (int y = 0; y < SH; ++y)
    for (int x = 0; x < SW; ++x) {
      const double u = (x + 0.5 - SW / 2.0) / S * 2, v = (SH / 2.0 - y - 0.5) / S * 2;
      int colour = 0;
      const int id = piece_at(u, v, colour);
      ids(y, x) = id;
      colour_of[id] = colour;
    }

  // 2. Lead: every sample within half the lead width of a joint, and all stone.
  cv::Mat1b not_joint(SH, SW, uchar(255));
  for (int y = 0; y < SH; ++y)
    for (int x = 0; x < SW; ++x) {
      const int id = ids(y, x);
      if ((x + 1 < SW && ids(y, x + 1) != id) || (y + 1 < SH && ids(y + 1, x) != id)) not_joint(y, x) = 0;
    }
  cv::Mat1f dist;
  cv::distanceTransform(not_joint, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat1f glass(SH, SW);
  const float half_lead = static_cast<float>(lead_px * ss / 2);
  for (int y = 0; y < SH; ++y)
    for (int x = 0; x < SW; ++x) glass(y, x) = (ids(y, x) != 0 && dist(y, x) > half_lead) ? 1.0f : 0.0f;
  cv::Mat1f coverage;
  cv::resize(glass, coverage, cv::Size(width, height), 0, 0, cv::INTER_AREA);

  // 3. Each piece's sheet of glass: colour with a little variation, thickness, tilt.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.06f, 0.06f), thick(2.4f, 3.8f), tilt(-0.06f, 0.06f);
  struct Sheet {
    float r, g, b, d, tx, ty;
  };
  std::vector<Sheet> sheet(2000);
  for (auto& s : sheet) {
    s.d = thick(rng);
    s.tx = tilt(rng);
    s.ty = tilt(rng);
    const float j = jitter(rng);
    s.r = s.g = s.b = j;
  }

  vitrail::MapSource map = vitrail::make_blank_map(width, height, 3.0f);
  map.has_thickness = map.has_normals = map.has_tiles = true;
  auto& P = map.planes;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // The piece under the pixel's centre sample (lead pixels keep the nearest piece's id 0).
      const int id = ids(y * ss + ss / 2, x * ss + ss / 2);
      const Glass& g = palette[colour_of[id]];
      const Sheet& s = sheet[id];
      const float a = coverage(y, x);
      auto clamp01 = [](float c) { return c < 0.01f ? 0.01f : (c > 0.98f ? 0.98f : c); };
      P.at(vitrail::ch_r, x, y) = clamp01(g.r * (1 + s.r));
      P.at(vitrail::ch_g, x, y) = clamp01(g.g * (1 + s.g));
      P.at(vitrail::ch_b, x, y) = clamp01(g.b * (1 + s.b));
      P.at(vitrail::ch_a, x, y) = a;
      // Antique glass is thicker towards one side of the sheet and rippled.
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      const double ripple = std::sin(2 * pi * (u * 23 + v * 7) + id) * std::sin(2 * pi * (v * 19 - u * 5));
      P.at(vitrail::ch_thickness, x, y) = static_cast<float>(s.d * (1 + 0.08 * ripple));
      const double nx = s.tx + 0.04 * std::cos(2 * pi * (u * 23 + v * 7) + id);
      const double ny = s.ty + 0.04 * std::cos(2 * pi * (v * 19 - u * 5));
      const double n = std::sqrt(nx * nx + ny * ny + 1);
      P.at(vitrail::ch_nx, x, y) = static_cast<float>(nx / n);
      P.at(vitrail::ch_ny, x, y) = static_cast<float>(ny / n);
      P.at(vitrail::ch_nz, x, y) = static_cast<float>(1 / n);
      P.at(vitrail::ch_tile, x, y) = a > 0 ? static_cast<float>(id) : 0.0f;
    }

  const vitrail::Attributes attrs = {{"vitrail:generator", "vitrail-make-window"},
                                     {"vitrail:seed", std::to_string(seed)},
                                     {"vitrail:lead_width_px", std::to_string(lead_px)}};
  const auto st = vitrail::write_map_source(map, out, 3.0, 1.0, attrs);
  if (!st.ok()) {
    std::fprintf(stderr, "vitrail-make-window: error: %s\n", st.error().what().c_str());
    return 1;
  }
  return 0;
}
