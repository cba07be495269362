// The segmentation section of the parameter table.
#include "params/param_table.hpp"

namespace vitrail {

void add_segment_params(std::vector<ParamDef>& t) {
  auto add = [&](ParamDef d) { t.push_back(d); };
  constexpr unsigned cmd_from_photo = cmd_segment | cmd_render | cmd_sequence;

  add({"tiles", ParamType::integer, cmd_from_photo, "Segmentation", "0",
       "target number of glass pieces (the result is within a few tens of percent of it); 0: "
       "automatic, 150 or fewer where the lead would otherwise cover too much of a small photo", 0,
       100000, nullptr, nullptr, +[](Params& p) -> std::int64_t& { return p.segment.tiles; }});
  add({"tile-size", ParamType::real, cmd_from_photo, "Segmentation", nullptr,
       "mean side of a piece in pixels of the photo; instead of --tiles", 4, 100000, nullptr,
       nullptr, +[](Params& p) -> std::optional<double>& { return p.segment.tile_size_px; }});
  add({"lead-width", ParamType::real, cmd_from_photo, "Segmentation", nullptr,
       "width of the lead came between pieces in pixels of the photo; default 0.4% of sqrt(width*height), at "
       "least 1.5",
       1, 1000, nullptr, nullptr,
       +[](Params& p) -> std::optional<double>& { return p.segment.lead_width_px; }});
  add({"lead-mm", ParamType::real, cmd_from_photo, "Segmentation", nullptr,
       "width of the lead came's face in millimetres of the window (--window-width, default 1 m), "
       "instead of --lead-width in pixels; common cames are 4 to 12 mm",
       0.5, 100, nullptr, nullptr, +[](Params& p) -> std::optional<double>& { return p.segment.lead_mm; }});
  add({"outline-lead", ParamType::real, cmd_from_photo, "Segmentation", "1.5",
       "face width of the came on the window's strongest outlines (the subject against its "
       "ground: where the colours on either side differ most along a contour of the photo), as a "
       "multiple of the came's (--lead-width); 1: one came throughout",
       1, 3, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.outline_lead; }});
  add({"frame-lead", ParamType::real, cmd_from_photo, "Segmentation", "1.6",
       "face width of the border came round the window's edge, as a multiple of the came's "
       "(--lead-width)",
       1, 4, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.frame_lead; }});
  add({"palette", ParamType::path, cmd_from_photo, "Segmentation", "cathedral",
       "glass colours: cathedral (real cathedral glass), heraldic (Mould's tinctures), photo "
       "(each piece's mean colour), or a palette file (lines 'R G B [name]' in 0-255 sRGB or "
       "'#RRGGBB [name]'; '#' and ';' start comments)",
       unbounded_lo, unbounded_hi, nullptr, nullptr,
       +[](Params& p) -> std::string& { return p.segment.palette; }});
  add({"glass-for", ParamType::choice, cmd_segment, "Segmentation", "paper",
       "the model whose lit window chooses the glass: each piece's transmittance is solved so "
       "that relight at its defaults shows the piece's colour; render and sequence use --model",
       unbounded_lo, unbounded_hi, "paper|physical", nullptr,
       +[](Params& p) -> std::string& { return p.segment.glass_for; }});
  add({"smooth", ParamType::real, cmd_from_photo, "Segmentation", "1",
       "radius of Mould's smoothing disc in lead widths: pieces are eroded by it, what vanishes "
       "is dropped, the rest regrown; nothing thinner than twice the radius survives",
       0.5, 4, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.smooth; }});
  add({"min-tile-area", ParamType::real, cmd_from_photo, "Segmentation", nullptr,
       "smallest piece of glass in square pixels of the photo; default a twelfth of the mean "
       "piece, at least (3*lead width)^2",
       1, 1e9, nullptr, nullptr,
       +[](Params& p) -> std::optional<double>& { return p.segment.min_tile_area; }});
  add({"seed", ParamType::integer, cmd_from_photo, "Segmentation", "1",
       "seed of the glass texture (thickness, tilt, surface, bubbles, streaks): same photo and seed "
       "give the same map",
       0, 4294967295.0, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.segment.seed; }});
  add({"glass-variation", ParamType::real, cmd_from_photo, "Segmentation", "1",
       "scale of the per-piece thickness and surface-normal variation (0: flat, even glass)", 0,
       4, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.glass_variation; }});
  add({"paint", ParamType::real, cmd_from_photo, "Segmentation", "1",
       "strength of the grisaille, the vitreous paint fired on the glass: dark trace lines "
       "along the photo's fine edges inside pieces (eyes, mouths, folds) and a light matting "
       "wash for shading; 0 paints nothing, 2 paints twice as dark",
       0, 2, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.paint; }});
  add({"focus", ParamType::real, cmd_from_photo, "Segmentation", "1",
       "how much the pieces follow the subject: smaller where the photo has form, detail and "
       "faces (down to --min-tile-area), larger in plain background (up to six mean pieces); "
       "0 cuts pieces of about one size everywhere",
       0, 2, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.focus; }});
  add({"bubbles", ParamType::real, cmd_from_photo, "Segmentation", "0",
       "seedy glass: mean number of small air bubbles per piece (more in larger pieces), each a "
       "tiny lens with a dark rim",
       0, 50, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.bubbles; }});
  add({"streaks", ParamType::real, cmd_from_photo, "Segmentation", "0",
       "streaky glass: strength of the bands of lighter and darker, slightly shifted tone and "
       "thickness that run along each piece",
       0, 1, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.streaks; }});
  add({"surface", ParamType::choice, cmd_from_photo, "Segmentation", "ream",
       "texture of the glass surface: ream (the gentle waviness of antique glass), hammered "
       "(dimpled cathedral glass) or rippled (wavy parallel ripples)",
       unbounded_lo, unbounded_hi, "ream|hammered|rippled", nullptr,
       +[](Params& p) -> std::string& { return p.segment.surface; }});
  add({"surface-depth", ParamType::real, cmd_from_photo, "Segmentation", "1",
       "scale of the surface texture's relief (0: smooth faces)", 0, 4, nullptr, nullptr,
       +[](Params& p) -> double& { return p.segment.surface_depth; }});
  add({"blown", ParamType::real, cmd_from_photo, "Segmentation", "0",
       "hand-blown glass: strength of the smooth thickness variation over each piece (a wedge "
       "and a swell or hollow, up to +-40% at 1)",
       0, 1, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.blown; }});
  add({"work-pixels", ParamType::integer, cmd_from_photo, "Segmentation", "480000",
       "the tiling is computed on a copy of at most this many pixels and drawn at full size",
       10000, 50000000, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.segment.work_pixels; }});
  add({"preview", ParamType::path, cmd_segment | cmd_render, "Segmentation", nullptr,
       "also write the flat, unlit window (glass colours and lead) as an sRGB image",
       unbounded_lo, unbounded_hi, nullptr, nullptr,
       +[](Params& p) -> std::string& { return p.segment.preview; }});
  add({"save-map", ParamType::path, cmd_render | cmd_sequence, "Segmentation", nullptr,
       "also keep the map source made from the photo (EXR)", unbounded_lo, unbounded_hi,
       nullptr, nullptr, +[](Params& p) -> std::string& { return p.segment.save_map; }});

  // The cartoon (design.md §9): the window's geometry for the glazier.
  constexpr unsigned cmd_cartoon = cmd_segment | cmd_render;
  add({"pattern", ParamType::path, cmd_cartoon, "Cartoon", nullptr,
       "also write the full-size cartoon: FILE.svg (in millimetres) or FILE.pdf (1:1, tiled over "
       "--page pages with overlaps, registration crosses and a 25 mm check square); each piece is "
       "its cut line, numbered as the map's tiles, with the lead and a key of the glass",
       unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.segment.pattern; }});
  add({"cut-list", ParamType::path, cmd_cartoon, "Cartoon", nullptr,
       "also write the bill of materials as CSV, one row per piece: piece, glass, colour, area_mm2, "
       "perimeter_mm, width_mm, height_mm, min_width_mm (of the cut piece)",
       unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.segment.cut_list; }});
  add({"heart-mm", ParamType::real, cmd_cartoon, "Cartoon", "1.6",
       "width of the came's heart (the web between its flanges) in mm: each cut line is the lead's "
       "centreline moved in by half of it",
       0, 10, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.heart_mm; }});
  add({"min-width-mm", ParamType::real, cmd_cartoon, "Cartoon", "6",
       "narrowest piece a glazier can cut and groze, in mm: a narrower piece, or one with a neck "
       "narrower than this, is listed in --json's pattern.warnings",
       0.5, 100, nullptr, nullptr, +[](Params& p) -> double& { return p.segment.min_width_mm; }});
  add({"page", ParamType::choice, cmd_cartoon, "Cartoon", nullptr,
       "paper that a PDF --pattern is tiled over (a4 when not given; only with --pattern FILE.pdf)", unbounded_lo,
       unbounded_hi, "a4|letter", nullptr,
       +[](Params& p) -> std::string& { return p.segment.page; }});
}

} // namespace vitrail
