#include "cartoon/pattern_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vitrail::cartoon {

KeyLayout key_layout(const Pattern& p, double width_mm) {
  KeyLayout k;
  k.width_mm = width_mm > 0 ? width_mm : p.width_mm;
  char buf[256];
  // The cames to order: each width's length (inside, outline, border; the border is always there).
  std::string cames;
  for (const Came& c : p.cames) {
    std::snprintf(buf, sizeof buf, "%s%.2f m %s %.1f mm", cames.empty() ? "" : ", ", c.length_m, c.use.c_str(), c.face_mm);
    cames += buf;
  }
  std::snprintf(buf, sizeof buf, "%zu pieces, %.0f x %.0f mm; lead %.2f m (%s; heart %.1f mm), %d solder joints%s",
                p.pieces.size(), p.width_mm, p.height_mm, p.lead_length_m, cames.c_str(), p.heart_mm, p.solder_joints,
                p.warnings.empty() ? "" : (", " + std::to_string(p.warnings.size()) + " warnings").c_str());
  k.title = buf;
  const double column_mm = 80, row_mm = 9;
  const int columns = std::max(1, static_cast<int>((k.width_mm - 2 * k.margin_mm) / column_mm));
  const double top = k.margin_mm + 2 * k.font_mm;
  for (std::size_t i = 0; i < p.glasses.size(); ++i) {
    const GlassTotal& g = p.glasses[i];
    KeyEntry e;
    e.x_mm = k.margin_mm + static_cast<double>(i % static_cast<std::size_t>(columns)) * column_mm;
    e.y_mm = top + static_cast<double>(i / static_cast<std::size_t>(columns)) * row_mm;
    e.colour = g.colour;
    std::snprintf(buf, sizeof buf, "%s: %d piece%s, %.3f m2", g.glass.c_str(), g.pieces, g.pieces == 1 ? "" : "s",
                  g.area_mm2 / 1e6);
    e.text = buf;
    k.entries.push_back(std::move(e));
  }
  const std::size_t rows = (p.glasses.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns);
  k.height_mm = top + static_cast<double>(rows) * row_mm + k.margin_mm;
  return k;
}

double number_size_mm(const CutPiece& c) { return std::clamp(0.5 * c.min_width_mm, 2.5, 8.0); }

} // namespace vitrail::cartoon
