// --pattern FILE.pdf: the cartoon at 1:1, tiled over A4 or Letter pages (--page) through
// cairo.  Neighbouring pages overlap by 10 mm; registration crosses in the overlaps fall on
// the same point of the window on both pages, so the sheets are aligned by laying one cross
// on the other.  Every page carries a 25 mm check square: measure it before cutting.  The
// last page is the key.
#include "cartoon/pattern.hpp"
#include "cartoon/pattern_layout.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vitrail::cartoon {
namespace {

constexpr double pt_per_mm = 72.0 / 25.4;
constexpr double margin_mm = 12, overlap_mm = 10, check_mm = 25;

struct PdfPage {
  double w_mm, h_mm;
};

void pdf_colour(cairo_t* cr, const std::string& hex) {
  unsigned r = 0, g = 0, b = 0;
  std::sscanf(hex.c_str(), "#%02x%02x%02x", &r, &g, &b);
  cairo_set_source_rgb(cr, r / 255.0, g / 255.0, b / 255.0);
}

void pdf_path(cairo_t* cr, const std::vector<Pt>& pts, bool closed) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, pts[i].x, pts[i].y);
  if (closed) cairo_close_path(cr);
}

void pdf_text(cairo_t* cr, double x, double y, double size, const std::string& s, bool centred) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, centred ? x - e.width / 2 - e.x_bearing : x, centred ? y - e.height / 2 - e.y_bearing : y);
  cairo_show_text(cr, s.c_str());
}

// The window in millimetres (cairo's user space is millimetres here).
void draw_window(cairo_t* cr, const Pattern& p) {
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const CutPiece& c : p.pieces) {
    cairo_new_path(cr);
    for (const auto& path : c.cut) pdf_path(cr, path, true);
    pdf_colour(cr, c.colour);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.25);
    cairo_stroke(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_source_rgba(cr, 0.19, 0.19, 0.19, 0.55);
  for (const LeadLine& line : p.lead) {
    cairo_set_line_width(cr, line.face_mm);
    cairo_new_path(cr);
    pdf_path(cr, line.pts, false);
    cairo_stroke(cr);
  }
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const CutPiece& c : p.pieces) pdf_text(cr, c.label.x, c.label.y, number_size_mm(c), std::to_string(c.id), true);
}

void pdf_cross(cairo_t* cr, double x, double y) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.2);
  cairo_new_path(cr);
  cairo_move_to(cr, x - 4, y), cairo_line_to(cr, x + 4, y);
  cairo_move_to(cr, x, y - 4), cairo_line_to(cr, x, y + 4);
  cairo_stroke(cr);
  cairo_arc(cr, x, y, 2, 0, 2 * M_PI);
  cairo_stroke(cr);
}

Status cairo_status_error(cairo_status_t st, const std::string& path) {
  return Error::output(path, std::string("cannot write the PDF: ") + cairo_status_to_string(st));
}

} // namespace

Status write_pattern_pdf(const Pattern& p, const std::string& path, const std::string& page_name, PendingFiles* defer) {
  const PdfPage page = page_name == "letter" ? PdfPage{215.9, 279.4} : PdfPage{210, 297};
  const double pw = page.w_mm - 2 * margin_mm, ph = page.h_mm - 2 * margin_mm; // printable
  const double step_x = pw - overlap_mm, step_y = ph - overlap_mm;
  const int cols = 1 + static_cast<int>(std::ceil(std::max(0.0, p.width_mm - pw) / step_x - 1e-9));
  const int rows = 1 + static_cast<int>(std::ceil(std::max(0.0, p.height_mm - ph) / step_y - 1e-9));

  auto file = std::make_unique<AtomicFile>(path, ".tmp.pdf");
  VT_TRY(file->status());
  cairo_surface_t* surface = cairo_pdf_surface_create(file->temp_path().c_str(), page.w_mm * pt_per_mm, page.h_mm * pt_per_mm);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const auto st = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    return cairo_status_error(st, path);
  }
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, "vitrail cartoon");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "vitrail");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, pt_per_mm, pt_per_mm); // user space: millimetres on the page
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  char buf[256];
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double ox = c * step_x, oy = r * step_y; // the window's point at the printable area's corner
      cairo_save(cr);
      cairo_rectangle(cr, margin_mm, margin_mm, pw, ph);
      cairo_clip(cr);
      cairo_translate(cr, margin_mm - ox, margin_mm - oy);
      draw_window(cr, p);
      // Registration crosses in the middle of every overlap, at window points that both pages
      // sharing it show (each page's middle along the overlap).
      for (int i = 1; i < cols; ++i)
        for (int j = 0; j < rows; ++j) pdf_cross(cr, i * step_x + overlap_mm / 2, j * step_y + ph / 2);
      for (int j = 1; j < rows; ++j)
        for (int i = 0; i < cols; ++i) pdf_cross(cr, i * step_x + pw / 2, j * step_y + overlap_mm / 2);
      // The overlaps' edges, dashed.
      const double dash[] = {2, 2};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_set_line_width(cr, 0.15);
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      if (c + 1 < cols) cairo_move_to(cr, ox + step_x, oy), cairo_line_to(cr, ox + step_x, oy + ph);
      if (r + 1 < rows) cairo_move_to(cr, ox, oy + step_y), cairo_line_to(cr, ox + pw, oy + step_y);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_restore(cr);
      // The check square, on white, in the printable area's lower left corner.
      const double sx = margin_mm + 3, sy = margin_mm + ph - check_mm - 3;
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_rectangle(cr, sx - 1, sy - 5, check_mm + 2, check_mm + 6);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 0.3);
      cairo_rectangle(cr, sx, sy, check_mm, check_mm);
      cairo_stroke(cr);
      pdf_text(cr, sx, sy - 1.5, 3, "25 mm", false);
      std::snprintf(buf, sizeof buf, "vitrail cartoon: page %d of %d (row %d of %d, column %d of %d). Print at 100%%, no scaling; "
                    "the square is 25 mm.", r * cols + c + 1, rows * cols + 1, r + 1, rows, c + 1, cols);
      pdf_text(cr, margin_mm, margin_mm - 4, 3, buf, false);
      std::snprintf(buf, sizeof buf, "window %.0f x %.0f mm; this page shows x %.0f-%.0f mm, y %.0f-%.0f mm", p.width_mm,
                    p.height_mm, ox, std::min(p.width_mm, ox + pw), oy, std::min(p.height_mm, oy + ph));
      pdf_text(cr, margin_mm, page.h_mm - margin_mm + 7, 3, buf, false);
      cairo_show_page(cr);
    }
  // The key.
  const KeyLayout key = key_layout(p, pw);
  cairo_set_source_rgb(cr, 0, 0, 0);
  pdf_text(cr, margin_mm, margin_mm + 6, 5, "vitrail cartoon: the key", false);
  std::vector<std::string> lines{key.title};
  for (const Warning& w : p.warnings) lines.push_back("warning: " + w.message);
  double y = margin_mm + 14;
  for (const std::string& line : lines) {
    if (y > page.h_mm - margin_mm) break;
    pdf_text(cr, margin_mm, y, 3, line, false);
    y += 5;
  }
  for (const KeyEntry& e : key.entries) {
    const double ey = y + e.y_mm - key.margin_mm;
    if (ey + key.swatch_mm > page.h_mm - margin_mm) break; // more glasses than a page holds
    pdf_colour(cr, e.colour);
    cairo_rectangle(cr, e.x_mm + margin_mm - key.margin_mm, ey, key.swatch_mm, key.swatch_mm);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.2);
    cairo_stroke(cr);
    pdf_text(cr, e.x_mm + margin_mm - key.margin_mm + key.swatch_mm + 2, ey + key.swatch_mm * 0.75, 3.2, e.text, false);
  }
  cairo_show_page(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) return cairo_status_error(st, path);
  if (defer) {
    defer->push_back(std::move(file));
    return {};
  }
  return file->commit();
}

} // namespace vitrail::cartoon
