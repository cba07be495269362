#include "web/page_spectra.hpp"

#include "model/output_encoding.hpp"
#include "spectral/colour_system.hpp"
#include "spectral/glass_spectra.hpp"

#include <algorithm>
#include <unordered_map>

namespace vitrail {
namespace {

// The widest palette texture row: every WebGL2 holds 4096 (its MAX_TEXTURE_SIZE is at least
// 2048; in practice 4096 and more).
constexpr int palette_row = 2048;

} // namespace

Result<PageSpectra> page_spectra(const PageTextures& t, int threads) {
  auto cs = spectral::colour_system();
  if (!cs) return cs.error();
  const std::size_t pixels = static_cast<std::size_t>(t.width) * t.height;
  // The distinct glass colours (pixels whose coverage code is not 0, as the fit's own test
  // A > 0 reads the decoded map), in order of first appearance.
  std::unordered_map<std::uint32_t, std::uint32_t> entry_of;
  std::vector<std::uint32_t> codes;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (t.cover[i * 3] == 0) continue;
    const std::uint32_t code = (static_cast<std::uint32_t>(t.glass[i * 3]) << 16) |
                               (static_cast<std::uint32_t>(t.glass[i * 3 + 1]) << 8) | t.glass[i * 3 + 2];
    if (entry_of.emplace(code, static_cast<std::uint32_t>(codes.size())).second) codes.push_back(code);
  }
  // One glass pixel per colour, decoded as the page decodes it: fit_glass_spectra sees the
  // same colours as on the whole decoded map, and fits each the same way.
  const int n = std::max<int>(1, static_cast<int>(codes.size()));
  MapSource swatches = make_blank_map(n, 1);
  for (int k = 0; k < static_cast<int>(codes.size()); ++k)
    for (int c = 0; c < 3; ++c) {
      const unsigned byte = (codes[static_cast<std::size_t>(k)] >> (16 - 8 * c)) & 0xff;
      swatches.planes.row(ch_r + c, 0)[k] = glsl::srgb_decode(static_cast<float>(byte) * (1.0f / 255.0f));
    }
  if (codes.empty()) swatches.planes.row(ch_a, 0)[0] = 0.0f;
  Planes coeffs(n, 1, 3);
  spectral::fit_glass_spectra(**cs, swatches, coeffs, 0, threads);

  PageSpectra s;
  s.entries = n;
  s.palette_width = std::min(n, palette_row);
  s.palette_height = (n + palette_row - 1) / palette_row;
  s.palette.assign(static_cast<std::size_t>(s.palette_width) * s.palette_height * 3, 0.0f);
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) s.palette[static_cast<std::size_t>(k) * 3 + c] = coeffs.row(c, 0)[k];
  s.index.assign(pixels * 3, 0);
  for (std::size_t i = 0; i < pixels; ++i) {
    if (t.cover[i * 3] == 0) continue; // lead: coverage 0, any entry gives 0
    const std::uint32_t code = (static_cast<std::uint32_t>(t.glass[i * 3]) << 16) |
                               (static_cast<std::uint32_t>(t.glass[i * 3 + 1]) << 8) | t.glass[i * 3 + 2];
    const std::uint32_t e = entry_of.at(code);
    s.index[i * 3] = static_cast<std::uint8_t>(e & 0xff);
    s.index[i * 3 + 1] = static_cast<std::uint8_t>((e >> 8) & 0xff);
    s.index[i * 3 + 2] = static_cast<std::uint8_t>((e >> 16) & 0xff);
  }
  return s;
}

} // namespace vitrail
