#include "segment/segment.hpp"

#include "cartoon/pattern.hpp"
#include "core/atomic_file.hpp"
#include "core/memory.hpp"
#include "output/output_format.hpp"
#include "core/parallel.hpp"
#include "core/timing.hpp"
#include "core/version.hpp"
#include "model/paper_model.hpp"
#include "output/write_output.hpp"
#include "params/param_table.hpp"
#include "relight/relight.hpp"
#include "relight/room_outputs.hpp"
#include "segment/came_widths.hpp"
#include "segment/faces.hpp"
#include "segment/glass_bodies.hpp"
#include "segment/glass_character.hpp"
#include "segment/lit_glass.hpp"
#include "segment/paint_metrics.hpp"
#include "segment/palette.hpp"
#include "segment/piece_density.hpp"
#include "segment/subject.hpp"
#include "segment/tiling_metrics.hpp"
#include "segment/window_plan.hpp"

#include <opencv2/core.hpp>

#include <cmath>
#include <future>

namespace vitrail {
namespace {

constexpr double map_ref_thickness_mm = 3.0; // d_ref written into the map (docs/map-source.md)

// The window's width that segment writes into the map (and turns --lead-mm into pixels by).
double window_width_m(const Params& params) { return params.map.window_width_m.value_or(1.0); }

Attributes map_attributes(const Params& params, unsigned command, const std::string& input,
                          const SegmentResult& r, const std::string& palette) {
  const TilingTargets& t = r.targets;
  Attributes a;
  a.emplace_back("Software", std::string("vitrail ") + version);
  a.emplace_back("vitrail:version", version);
  a.emplace_back("vitrail:command", "segment");
  a.emplace_back("vitrail:input", input);
  a.emplace_back("vitrail:params", params_json(params, command).dump());
  a.emplace_back("vitrail:palette", palette);
  a.emplace_back("vitrail:glass_for", params.segment.glass_for.empty() ? "paper" : params.segment.glass_for);
  a.emplace_back("vitrail:lead_width_px", format_number(t.lead_width));
  if (r.map.width() > 0)
    a.emplace_back("vitrail:lead_width_mm",
                   format_number(t.lead_width / r.map.width() * 1000.0 * window_width_m(params)));
  a.emplace_back("vitrail:outline_lead_width_px", format_number(t.outline_width));
  a.emplace_back("vitrail:frame_lead_width_px", format_number(t.frame_width));
  a.emplace_back("vitrail:min_tile_area_px", format_number(t.min_area));
  a.emplace_back("vitrail:orientation", orientation_applied(r.orientation));
  return a;
}

// --preview and --save-map: files or streams, but not standard output, which is -o's.
Status check_optional_destination(const std::string& option, const std::string& path) {
  if (path.empty()) return {};
  if (path == "-") return Error::usage(option, "cannot write to standard output (only -o can)");
  return check_destination(path);
}

} // namespace

namespace {

Status check_cartoon_outputs(const SegmentParams& sp) {
  if (!sp.pattern.empty()) {
    auto f = cartoon::pattern_format(sp.pattern);
    if (!f) return f.error();
    VT_TRY(check_optional_destination("--pattern", sp.pattern));
    if (!sp.page.empty() && *f != "pdf")
      return Error::usage("--page", "sets the paper of a PDF cartoon, and --pattern '" + sp.pattern + "' is " + *f +
                                        " (at full size, on one sheet)");
  } else if (!sp.page.empty()) {
    return Error::usage("--page", "sets the paper of the cartoon's PDF, and there is none: give --pattern FILE.pdf");
  }
  return check_optional_destination("--cut-list", sp.cut_list);
}

// The cartoon's files, pending with the map's.
Status write_cartoon(const SegmentResult& r, const SegmentParams& sp, PendingFiles& pending) {
  if (!r.pattern) return {};
  if (!sp.pattern.empty()) {
    if (*cartoon::pattern_format(sp.pattern) == "pdf")
      VT_TRY(cartoon::write_pattern_pdf(*r.pattern, sp.pattern, sp.page.empty() ? "a4" : sp.page, &pending));
    else
      VT_TRY(cartoon::write_pattern_svg(*r.pattern, sp.pattern, &pending));
  }
  if (!sp.cut_list.empty()) VT_TRY(cartoon::write_cut_list(*r.pattern, sp.cut_list, &pending));
  return {};
}

} // namespace

Status check_save_map(const std::string& path) {
  VT_TRY(check_map_extension("--save-map", path));
  return check_optional_destination("--save-map", path);
}

namespace {

// Options that cannot both hold: one would silently win over the other.
Status check_segment_options(const SegmentParams& sp) {
  if (sp.lead_width_px && sp.lead_mm)
    return Error::usage("--lead-mm", "cannot be given with --lead-width: both set the came's width (give one)");
  if (sp.tiles > 0 && sp.tile_size_px)
    return Error::usage("--tile-size", "cannot be given with --tiles: one sets the number of pieces, the other "
                                       "their size (give one)");
  return {};
}


Status write_preview_image(const Planes& image, const std::string& path, const Params& params,
                           const Attributes& meta, PendingFiles* defer_commit) {
  auto format = resolve_output_format(path, "", "auto");
  if (!format) return Error::usage("--preview", format.error().message);
  WriteOptions w;
  w.format = *format;
  w.encode.threads = static_cast<int>(params.run.threads);
  w.metadata = meta;
  w.defer_commit = defer_commit;
  return write_output(image, path, w);
}

} // namespace

Params glass_for_the_model(const Params& params) {
  Params p = params;
  p.segment.glass_for = params.model.model.empty() ? "paper" : params.model.model;
  return p;
}

Json glass_json(const GlassReport& g) {
  Json j = Json::object();
  j.set("for", g.model);
  j.set("pieces", g.pieces);
  j.set("unreachable_pieces", g.unreachable);
  j.set("worst_delta_e", g.worst_delta_e);
  j.set("far_from_palette_pieces", g.far_from_palette);
  j.set("farthest_from_palette_delta_e", g.farthest_delta_e);
  return j;
}

TilingTargets tiling_targets(const SegmentParams& p, int width, int height, std::optional<double> window_width_m) {
  TilingTargets t;
  t.physical = window_width_m.has_value() || p.lead_mm.has_value();
  const double window_m = window_width_m.value_or(1.0);
  const double mm_per_px = t.mm_per_px = window_m * 1000.0 / width;
  if (p.lead_width_px) t.lead_width = *p.lead_width_px;
  else if (p.lead_mm) t.lead_width = *p.lead_mm / mm_per_px;
  else if (t.physical) t.lead_width = physical_came_mm / mm_per_px;
  else t.lead_width = default_lead_width(width, height);
  t.outline_width = p.outline_lead * t.lead_width;
  const double area = static_cast<double>(width) * height;
  // The border came's share of the window: a strip of its face along the four sides.
  auto frame_share = [&](double fw) { return std::min(1.0, (2.0 * (width + height) * fw - 4.0 * fw * fw) / area); };
  t.frame_width = p.frame_lead * t.lead_width;
  if (t.physical && frame_share(t.frame_width) > frame_budget) {
    // A small window's border at 1.6 cames would be most of its lead: drawn narrower, as small
    // panels are leaded, but never narrower than the came inside.
    const double fits = frame_budget * area / (2.0 * (width + height));
    t.frame_width = std::clamp(fits, t.lead_width, t.frame_width);
  }
  const std::string window = format_for_people(window_m, 2) + " m window";
  const double inner_w = std::max(1.0, width - 2 * t.frame_width);
  const double inner_h = std::max(1.0, height - 2 * t.frame_width);
  const double interior = inner_w * inner_h;
  // Automatic count: 150 pieces, fewer when a piece would be under ~300 lead widths squared
  // (then the came alone would cover more than about an eighth of the window).
  double automatic = std::min(150.0, interior / (300.0 * t.lead_width * t.lead_width));
  if (t.physical) {
    // The came between n pieces of a window covers about k w sqrt(n A_in) of it (w the came, A_in
    // the area inside the border; k = 2.2 with the wider outlines, measured 2026-12-21 on the
    // shipped photos at 0.3 to 2 m): at most lead_budget with the border.
    constexpr double k = 2.2;
    t.frame_share = frame_share(t.frame_width);
    const double inner_budget = std::max(0.0, lead_budget - t.frame_share);
    const double n = std::pow(inner_budget * area / (k * t.lead_width), 2) / interior;
    t.max_tiles = static_cast<int>(std::clamp(std::floor(n), 1.0, 100000.0));
    automatic = std::min(automatic, static_cast<double>(t.max_tiles));
    if (t.frame_share >= lead_budget)
      t.notes.push_back("a border came " + format_for_people(t.frame_width * mm_per_px, 1) + " mm wide covers " +
                        format_for_people(100 * t.frame_share, 0) + "% of a " + window + " by itself, more than the " +
                        format_for_people(100 * lead_budget, 0) + "% a window's lead should: one piece is cut (a narrower "
                        "--lead-mm, or a wider --window-width, holds more)");
  }
  double tiles = automatic;
  if (p.tiles > 0) tiles = static_cast<double>(p.tiles);
  if (p.tile_size_px) tiles = area / (*p.tile_size_px * *p.tile_size_px);
  if (p.tiles > 0 || p.tile_size_px) t.asked_tiles = static_cast<int>(std::clamp(std::lround(tiles), 1L, 100000L));
  if (t.physical && t.asked_tiles > t.max_tiles) {
    t.notes.push_back(std::string(p.tiles > 0 ? "--tiles " + std::to_string(p.tiles) : "--tile-size") + ": a " + window +
                      " with " + format_for_people(t.lead_width * mm_per_px, 1) + " mm came holds about " +
                      std::to_string(t.max_tiles) + " pieces with its lead at " + format_for_people(100 * lead_budget, 0) +
                      "% of the window; cutting " + std::to_string(t.max_tiles) + " (a narrower --lead-mm holds more)");
    tiles = t.max_tiles;
  }
  t.tiles = static_cast<int>(std::clamp(std::lround(tiles), 1L, 100000L));
  const double mean = interior / t.tiles;
  // A twelfth of the mean piece: the subject's pieces are smaller than the mean (--focus).
  t.min_area = p.min_tile_area.value_or(std::max(mean / 12.0, 9.0 * t.lead_width * t.lead_width));
  // One piece of the minimum area, and three lead widths across, inside the frame.
  const double side = std::max({16.0, 3.0 * t.lead_width + 2 * t.frame_width, std::sqrt(t.min_area) + 2 * t.frame_width});
  t.min_side = static_cast<int>(std::ceil(side));
  return t;
}

Json targets_json(const TilingTargets& t) {
  const double mm = t.mm_per_px;
  Json j = Json::object();
  j.set("physical", t.physical);
  j.set("pieces", t.tiles);
  j.set("pieces_asked", t.asked_tiles > 0 ? Json(t.asked_tiles) : Json());
  j.set("pieces_max", t.physical ? Json(t.max_tiles) : Json());
  j.set("came_mm", t.lead_width * mm);
  j.set("outline_came_mm", t.outline_width * mm);
  j.set("border_came_mm", t.frame_width * mm);
  j.set("border_share", t.physical ? Json(t.frame_share) : Json());
  j.set("lead_budget", t.physical ? Json(lead_budget) : Json());
  Json notes = Json::array();
  for (const std::string& n : t.notes) notes.push(Json(n));
  j.set("notes", std::move(notes));
  return j;
}

namespace {

// The flat window's rows [y0, y1) from the map's rows: each piece's colour as the default light
// shows it (`shown`, by tile id), times what the coverage and paint let through; lead black.
void flat_rows(const seg::MapRows& map, int y0, int y1, const std::vector<std::array<float, 3>>& shown, Planes& img) {
  for (int y = y0; y < y1; ++y) {
    const float* a = map.row(ch_a, y);
    const float* paint = map.row(ch_paint, y);
    const float* tile = map.row(ch_tile, y);
    float* out[3] = {img.row(0, y), img.row(1, y), img.row(2, y)};
    for (int x = 0; x < img.width(); ++x) {
      const auto t = static_cast<std::size_t>(tile[x]);
      const float through = glsl::glass_coverage(a[x], paint[x]);
      for (int c = 0; c < 3; ++c) out[c][x] = t > 0 && t < shown.size() ? shown[t][c] * through : 0.0f;
    }
  }
}

seg::MapRows rows_of(Planes& planes) {
  seg::MapRows rows;
  rows.width = planes.width();
  for (int c = 0; c < map_channel_count; ++c) rows.ch[c] = planes.plane(c);
  return rows;
}

} // namespace

Planes flat_window(const MapSource& map, const std::vector<std::array<float, 3>>& shown) {
  Planes img(map.width(), map.height(), 3, Planes::Unwritten{});
  flat_rows(rows_of(const_cast<Planes&>(map.planes)), 0, map.height(), shown, img);
  return img;
}

namespace {

// Everything of a segmentation but the full-size map: the result's other fields, the plan the
// map is drawn from, and what drawing and the statistics need besides.
struct PlannedWindow {
  SegmentResult out; // map empty
  seg::WindowPlan plan;
  seg::WorkingCopy wc;
  seg::GlassCharacter character;
  std::uint64_t seed = 0;
  int threads = 1;
};

Result<PlannedWindow> plan_window(const Photo& photo, const Params& params, const Log& log);
Result<SegmentResult> segment_photo_unguarded(const Photo& photo, const Params& params, const Log& log,
                                             bool with_stats);
} // namespace

Result<SegmentResult> segment_photo(const Photo& photo, const Params& params, const Log& log,
                                    bool with_stats) {
  VT_TRY(check_segment_options(params.segment));
  // OpenCV reports failures by throwing; they end here as an Error.
  return without_exceptions("segmentation", [&] { return segment_photo_unguarded(photo, params, log, with_stats); });
}

namespace {
cartoon::PatternSettings pattern_settings(const Params& params, cartoon::CuttabilityCache* cache = nullptr) {
  cartoon::PatternSettings s;
  s.cache = cache;
  s.window_width_m = window_width_m(params);
  s.heart_mm = params.segment.heart_mm;
  s.min_width_mm = params.segment.min_width_mm;
  s.threads = resolve_threads(static_cast<int>(params.run.threads));
  return s;
}

// The cartoon of the plan: each piece's glass by name, its sheet's colour and the colour it
// shows lit.
cartoon::Pattern make_window_pattern(const seg::WindowPlan& plan, const seg::Palette& palette, const Params& params,
                                     cartoon::CuttabilityCache* cache) {
  std::vector<cartoon::PieceGlass> glass(plan.pieces.size());
  for (std::size_t l = 1; l < plan.pieces.size(); ++l) {
    const seg::PieceGlass& g = plan.pieces[l];
    cartoon::PieceGlass& c = glass[l];
    const bool from_palette = g.glass >= 0 && static_cast<std::size_t>(g.glass) < palette.glasses.size();
    for (int k = 0; k < 3; ++k) {
      c.shown[static_cast<std::size_t>(k)] = g.shown[k];
      c.sheet[static_cast<std::size_t>(k)] = from_palette ? palette.glasses[static_cast<std::size_t>(g.glass)].linear[k] : g.rgb[k];
    }
    c.glass = from_palette ? palette.glasses[static_cast<std::size_t>(g.glass)].name : "photo " + cartoon::srgb_hex(c.sheet);
  }
  return cartoon::make_pattern(plan.geometry, glass, pattern_settings(params, cache));
}

Result<PlannedWindow> plan_window(const Photo& photo, const Params& params, const Log& log) {
  const SegmentParams& sp = params.segment;
  auto palette = seg::load_palette(sp.palette);
  if (!palette) return palette.error();
  const int threads = resolve_threads(static_cast<int>(params.run.threads));
  cv::setNumThreads(threads); // OpenCV's own loops; all of them are row-partitioned

  SegmentResult out;
  out.targets = tiling_targets(sp, photo.width, photo.height, params.map.window_width_m);
  const TilingTargets& t = out.targets;
  out.timings = Json::object();

  auto t0 = Clock::now();
  // Faces, for the painter and for the piece density (found only when one of them is on),
  // are searched on the resized photo while it is simplified, when there are two threads.
  const cv::Mat rgb8 = seg::working_rgb(photo, sp.work_pixels);
  const bool want_faces = sp.paint > 0 || sp.focus > 0;
  std::future<seg::FaceSearch> face_search;
  if (want_faces && threads > 1) face_search = std::async(std::launch::async, [&rgb8] { return seg::find_faces(rgb8); });
  const seg::WorkingCopy wc = seg::make_working_copy(rgb8, photo.width);
  out.work_width = wc.rgb8.cols, out.work_height = wc.rgb8.rows;
  out.timings.set("simplify_ms", ms_since(t0));
  const double s = wc.scale, s2 = s * s;
  const double lead = t.lead_width / s; // working pixels from here on
  const double frame = t.frame_width / s;
  const double interior = (wc.rgb8.cols - 2 * frame) * (wc.rgb8.rows - 2 * frame);
  const double mean_area = std::max(1.0, interior / t.tiles);
  const double min_area = t.min_area / s2;
  log.note("segmenting " + std::to_string(photo.width) + "x" + std::to_string(photo.height) +
           " (working copy " + std::to_string(wc.rgb8.cols) + "x" + std::to_string(wc.rgb8.rows) +
           ") into about " + std::to_string(t.tiles) + " pieces, lead " +
           (t.physical ? format_for_people(t.lead_width * t.mm_per_px, 1) + " mm (" + format_for_people(t.lead_width) + " px)"
                       : format_for_people(t.lead_width) + " px"));
  // A request the window's size cannot meet is met as closely as it can be, and said so.
  for (const std::string& n : t.notes) log.warn(n);

  seg::FaceSearch faces;
  if (want_faces) {
    t0 = Clock::now(); // the wait for the search, or the search itself on one thread
    faces = face_search.valid() ? face_search.get() : seg::find_faces(rgb8);
    if (!faces.missing.empty()) log.note(faces.missing + ": faces are cut and painted like any other detail");
    out.timings.set("faces_ms", ms_since(t0));
  }
  out.faces = static_cast<int>(faces.faces.size());

  const auto t_subject = Clock::now();
  // A subject is what could hold a piece of its own: at least a quarter of the mean piece (the
  // smallest that survives the cutting), and 0.2% of the frame.  A window of few pieces (a
  // 0.4 m panel of 8) has no lead to spare for a cat's eye, and spending it there took the
  // lead past its budget.
  const seg::Subject subject =
      sp.focus > 0 ? seg::find_subject(wc, std::max(0.002, 0.25 / std::max(1, t.tiles))) : seg::Subject{};
  out.timings.set("subject_ms", ms_since(t_subject));
  for (const cv::Rect& b : subject.boxes)
    out.subjects.push_back({static_cast<int>(std::lround(b.x * s)), static_cast<int>(std::lround(b.y * s)),
                            static_cast<int>(std::lround(b.width * s)), static_cast<int>(std::lround(b.height * s))});
  // Over-segment finely (superpixels of ~30 px at least), then merge to the target count.
  t0 = Clock::now();
  const int superpixels = static_cast<int>(std::clamp(8.0 * t.tiles, t.tiles + 1.0,
                                                      std::max(t.tiles + 1.0, static_cast<double>(wc.rgb8.total()) / 30.0)));
  const cv::Mat1f density = seg::piece_density(wc, faces.faces, subject, sp.focus);
  cv::Mat1i labels = seg::oversegment(wc, superpixels, density);
  out.timings.set("oversegment_ms", ms_since(t0));
  t0 = Clock::now();
  seg::merge_regions(labels, wc, t.tiles, density);
  out.timings.set("merge_ms", ms_since(t0));

  // Cuttable pieces: split oversized plain areas and deep concavities, smooth the outlines
  // with Mould's disc (which also cuts slivers and necks), then fold away what is too
  // small once the lead has taken its share of each piece.
  t0 = Clock::now();
  seg::split_pieces(labels, 3.0 * mean_area, 0.78, min_area, density, 6.0 * mean_area);
  const double radius = std::max(1.0, sp.smooth * lead);
  seg::mould_smooth(labels, wc.grad, radius, 0.3 * min_area);
  // Regrowth along contours can hollow a piece out again: cut what is still concave.
  seg::split_pieces(labels, 1e300, 0.68, min_area);
  // Where a piece's glass shows: half a came from its boundary and a border came from the
  // image's edge.
  auto glass_weight = [&](const cv::Mat1i& l) {
    const cv::Mat1f bd = seg::boundary_distance(l);
    cv::Mat1f glass(l.size());
    const int w = l.cols, h = l.rows;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        glass(y, x) = bd(y, x) >= 0.5 * lead && seg::frame_distance(x, y, w, h) >= frame ? 1.0f : 0.0f;
      }
    return glass;
  };
  for (int pass = 0; pass < 4; ++pass) {
    const cv::Mat1f glass = glass_weight(labels);
    const int before = seg::relabel(labels);
    seg::absorb_small(labels, wc, glass, min_area);
    if (seg::relabel(labels) == before) break;
  }
  if (!faces.faces.empty()) {
    seg::merge_face_pieces(labels, faces.faces);
    seg::relabel(labels);
  }
  // Splitting for cuttability leaves more pieces than asked for: the cheapest neighbours
  // join again (never across a contour) until the count is back.
  seg::JoinRule join;
  join.target = t.tiles;
  join.max_weight = 2.0 * mean_area;
  join.max_area = 6.0 * mean_area;
  join.contour = seg::contour_field(wc, std::max(1.0, lead));
  seg::join_pieces(labels, wc, density, join);
  out.timings.set("shape_ms", ms_since(t0));

  t0 = Clock::now();
  seg::WindowPlan plan;
  plan.width = photo.width, plan.height = photo.height;
  plan.scale = s;
  plan.lead_width = t.lead_width;
  plan.ref_thickness_mm = map_ref_thickness_mm;
  plan.labels = labels;
  const auto seed = static_cast<std::uint64_t>(sp.seed);
  // Each time the labels change, the pieces' glass is chosen again, from their new boundary.
  auto refresh_glass = [&] {
    plan.boundary = seg::boundary_distance(plan.labels);
    seg::choose_glass(plan, wc, *palette, seed, sp.glass_variation);
  };
  refresh_glass();
  {
    // Neighbours given the same glass are one sheet unless lead must draw their boundary.
    std::vector<int> sheet(plan.pieces.size(), -1);
    for (std::size_t l = 1; l < plan.pieces.size(); ++l) sheet[l] = plan.pieces[l].glass;
    seg::JoinRule same = join; // the same rules, by glass alone
    same.target = 0;
    same.glass = &sheet;
    if (seg::join_pieces(plan.labels, wc, density, same) > 0) refresh_glass();
  }
  // What a glazier cannot cut as drawn (a bay deeper than half its mouth, a piece round a
  // hole, a neck or a strip too narrow to groze) is mended on the labels: narrow parts go to a
  // neighbour or are split at their necks, bays and holes get relief cuts.
  const double mm_per_working_px = window_width_m(params) * 1000.0 / wc.rgb8.cols;
  // The narrowest cut piece, --min-width-mm, is the centreline's width less the heart.
  // A pixel's distance to the piece's edge is half a pixel more than its distance to the
  // crack between pixels, where the centreline runs.
  const double narrowest = (sp.min_width_mm + sp.heart_mm) / 2 / mm_per_working_px + 0.5;
  seg::ReliefRule relief;
  relief.min_depth = 4.0 / mm_per_working_px;
  relief.min_glass = 1.1 * min_area; // a little above absorb_small's, which frames lower
  relief.min_area = min_area;
  relief.narrow_radius = narrowest;
  relief.lead = lead;
  relief.frame_inset = frame / 2; // where the frame's came runs (planar_tiling)
  // Narrow parts first (a relief cut through a neck would leave slivers), then the cuts, then
  // the narrow parts the cuts left and the crumbs, until nothing changes.  The first pass of
  // each step looks at the pieces in `look` (all of them when null); after it, each step looks
  // again only at the pieces changed since it was last given them (its own changes among
  // them: a tail given away can make its new piece narrow).  Returns the changes made.
  // `rule` is the first look's at each step (a stricter one for the pieces the cartoon flagged);
  // the pieces changed after it, the flagged pieces' neighbours among them, are looked at again
  // with `relief`'s own rule (the strict one spread from neighbour to neighbour: one flagged
  // bay made 34 more pieces of a 194-piece window).
  auto make_cuttable = [&](const seg::ReliefRule& first_rule, const std::vector<char>* look) {
    cv::Mat1i trim_seen, relief_seen;
    const cv::Mat1i entry = look ? plan.labels.clone() : cv::Mat1i();
    auto on_changed = [&](cv::Mat1i& seen, auto&& step) {
      std::vector<char> changed;
      const bool first = seen.empty();
      if (!first) changed = seg::changed_pieces(seen, plan.labels);
      else if (look) changed = seg::carried_over(*look, entry, plan.labels); // renumbered since
      seen = plan.labels.clone();
      return step(first && !look ? nullptr : &changed, first ? first_rule : relief);
    };
    auto trim = [&] {
      return on_changed(trim_seen, [&](const std::vector<char>* only, const seg::ReliefRule& rule) {
        return seg::trim_narrow_parts(plan.labels, rule.narrow_radius, min_area, rule.frame_inset, only, rule.corner);
      });
    };
    auto cut = [&] {
      return on_changed(relief_seen, [&](const std::vector<char>* only, const seg::ReliefRule& rule) {
        return seg::relief_cuts(plan.labels, rule, only);
      });
    };
    int changed = trim();
    for (int round = 0; round < 4; ++round) {
      const int cuts = cut();
      if (cuts > 0) changed += cuts + trim();
      if (changed == 0 || (cuts == 0 && round > 0)) break;
      // A tail given away can leave a crumb of its piece: crumbs join a neighbour, which can
      // leave it with a narrow part.
      seg::absorb_small(plan.labels, wc, glass_weight(plan.labels), min_area);
      seg::relabel(plan.labels);
      const int trimmed = trim();
      if (cuts == 0 && trimmed == 0) break;
      changed += trimmed;
    }
    if (changed > 0) {
      // The last trim can leave a crumb where it gave a tail away.
      seg::absorb_small(plan.labels, wc, glass_weight(plan.labels), min_area);
      seg::relabel(plan.labels);
      refresh_glass();
    }
    return changed;
  };
  make_cuttable(relief, nullptr);
  // The labels are final: their boundaries become the window's one geometry, from which the
  // lead is drawn (and the cartoon).
  const auto t_geometry = Clock::now();
  plan.geometry = seg::planar_tiling(plan.labels, plan.width, plan.height, plan.lead_width, t.frame_width);
  // The drawing and the cartoon have the last word: the labels are measured in working
  // pixels, the pieces drawn and cut from the faired curves, and fairing can shrink a small
  // piece under the smallest piece's glass (a cat's piece of 123 pixels kept a polygon of 73),
  // deepen a bay or pinch a neck.  A piece left too small joins a neighbour; the pieces the cartoon
  // would warn about are mended again, more strictly (a shallower bay, bays within bays, a
  // wider disc, smaller tails); and the geometry is redrawn.
  seg::ReliefRule strict = relief;
  strict.mouth_ratio = 0.3;
  strict.min_depth = 0.75 * relief.min_depth;
  strict.corner = 1.0; // tails larger than a 50-degree corner's loss to the disc go
  strict.nested = true;
  const double too_small = 0.85 * t.min_area;
  cartoon::CuttabilityCache measured; // the cartoon's checks of the pieces, each cut line once
  seg::OutlineRule outline;
  outline.width = t.outline_width;
  outline.min_glass = 1.5 * t.min_area;
  // A stray body's part of its piece: the body widened to the lead's centreline round it (half
  // the widest came between pieces, the thread it hangs by, and a working pixel).
  const double stray_reach = t.outline_width / 2 + 0.5 + s;
  // Five mendings at most (a mending of one kind can make a fault of another: a tail given
  // away to mend a pinch can leave a neck): what is left then is the cartoon's to report, and
  // the glass bodies' (tiling.pinched_pieces).
  constexpr int max_repairs = 5;
  for (int repair = 0;; ++repair) {
    const bool last = repair == max_repairs;
    bool mended = false;
    if (!last) {
      const std::vector<double> drawn = plan.geometry.glass_areas();
      bool small = false;
      for (int l = 1; l <= plan.geometry.pieces; ++l) small |= drawn[static_cast<std::size_t>(l)] < too_small;
      if (small) {
        const cv::Mat1i before = plan.labels.clone();
        cv::Mat1f glass = glass_weight(plan.labels);
        for (int y = 0; y < glass.rows; ++y)
          for (int x = 0; x < glass.cols; ++x)
            if (drawn[static_cast<std::size_t>(plan.labels(y, x))] < too_small) glass(y, x) = 0.0f;
        seg::absorb_small(plan.labels, wc, glass, min_area);
        seg::relabel(plan.labels);
        const std::vector<char> changed = seg::changed_pieces(before, plan.labels);
        if (make_cuttable(relief, &changed) == 0) refresh_glass(); // the small pieces' joining changed them
        mended = true;
      } else {
        const cartoon::Pattern check = cartoon::make_pattern(plan.geometry, {}, pattern_settings(params, &measured));
        std::vector<char> flagged(static_cast<std::size_t>(plan.geometry.pieces) + 1, 0);
        for (const cartoon::Warning& w : check.warnings)
          if (w.piece > 0 && w.piece <= plan.geometry.pieces) flagged[static_cast<std::size_t>(w.piece)] = 1;
        strict.narrow_radius = narrowest + 1.0 + repair; // a pixel wider each time
        mended = !check.warnings.empty() && make_cuttable(strict, &flagged) > 0;
      }
    }
    if (!mended) {
      // The outlines' wider came, then the glass it leaves: a piece whose cames meet over its
      // glass is mended like the others, and the geometry measured again.
      const seg::OutlineReport widened = seg::widen_outlines(plan.geometry, plan.pieces, join.contour, s, outline);
      out.outline_curves = widened.curves, out.outline_length_fraction = widened.length_fraction;
      const seg::GlassBodies bodies = seg::glass_bodies(plan.geometry);
      out.pinched_pieces = bodies.pinched_pieces(), out.threaded_pieces = bodies.threaded_pieces();
      if (bodies.stray.empty() || last) break;
      const cv::Mat1i before = plan.labels.clone();
      seg::mend_stray_glass(plan.labels, bodies, s, stray_reach, min_area);
      seg::relabel(plan.labels);
      const std::vector<char> changed = seg::changed_pieces(before, plan.labels);
      if (make_cuttable(relief, &changed) == 0) refresh_glass();
    }
    plan.geometry = seg::planar_tiling(plan.labels, plan.width, plan.height, plan.lead_width, t.frame_width);
  }
  out.timings.set("geometry_ms", ms_since(t_geometry));
  const auto t_paint = Clock::now();
  plan.paint = seg::design_grisaille(plan, wc, faces.faces, sp.paint);
  {
    // A painted piece passes less light, and so does a piece as a whole through its share of
    // the lead: its glass is chosen that much lighter (as far as glass can be), so that seen
    // from where the eye no longer tells lead from glass, the piece shows its colour on
    // average, paint, lead and all.
    // The lead's share is made up only up to the soft tone map's knee (0.8): a light piece
    // pushed into the shoulder would grey, not brighten, and its glare would flatten.
    std::vector<double> through(plan.pieces.size(), 1.0);
    if (plan.paint.on) through = seg::paint_transmission(plan, plan.paint);
    const std::vector<double> glass = plan.geometry.glass_areas();
    constexpr double headroom = 0.8;
    for (std::size_t l = 1; l < plan.pieces.size() && l < glass.size(); ++l) {
      double whole = 0; // inside its centrelines: the glass and its half of the cames round it
      for (const auto& loop : plan.geometry.outlines[l]) whole += seg::polygon_area(plan.geometry.polygon(loop));
      const double lead_through = whole > 0 ? std::clamp(glass[l] / whole, 0.5, 1.0) : 1.0;
      auto& shown = plan.pieces[l].shown;
      const double painted = 1.0 / std::max(0.5, through[l]);
      const double brightest = painted * std::max({shown[0], shown[1], shown[2]});
      const double made_up = brightest > 0 ? std::clamp(headroom / brightest, 1.0, 1.0 / lead_through) : 1.0;
      for (float& c : shown) c = static_cast<float>(c * painted * made_up);
    }
  }
  out.timings.set("paint_ms", ms_since(t_paint)); // designing it; drawing it is in draw_ms
  const bool physical = sp.glass_for == "physical";
  auto lit = seg::solve_lit_glass(plan, physical ? ModelKind::physical : ModelKind::paper);
  if (!lit) return lit.error();
  out.glass.model = physical ? "physical" : "paper";
  out.glass.pieces = lit->pieces;
  out.glass.unreachable = lit->unreachable;
  out.glass.worst_delta_e = lit->worst_delta_e;
  for (std::size_t l = 1; l < plan.pieces.size(); ++l) {
    const double de = plan.pieces[l].palette_delta_e;
    out.glass.farthest_delta_e = std::max(out.glass.farthest_delta_e, de);
    out.glass.far_from_palette += de > seg::far_from_palette_delta_e;
  }
  if (out.glass.far_from_palette > 0)
    log.warn(std::to_string(out.glass.far_from_palette) + " of " + std::to_string(plan.pieces.size() - 1) +
             " pieces are farther than Delta E " + format_for_people(seg::far_from_palette_delta_e, 0) +
             " from every glass of --palette " + sp.palette + " (the farthest " +
             format_for_people(out.glass.farthest_delta_e, 0) +
             "): the palette cannot show them (add glass of their colour, or use --palette photo)");
  // Pieces brighter than clear glass shows them (clear there, a little darker than chosen) are
  // in --json's glass.unreachable_pieces only: nearly every photo has a few, and there is
  // nothing to do about them (issue 22, item 5).
  out.shown.assign(plan.pieces.size(), {1.0f, 1.0f, 1.0f});
  for (std::size_t l = 1; l < plan.pieces.size(); ++l)
    for (int c = 0; c < 3; ++c) out.shown[l][c] = plan.pieces[l].shown[c];
  const seg::GlassCharacter character = seg::glass_character(sp);
  seg::prepare_surface(plan, character);
  out.timings.set("glass_ms", ms_since(t0));
  if (!sp.pattern.empty() || !sp.cut_list.empty() || params.run.json) {
    t0 = Clock::now();
    out.pattern = std::make_shared<const cartoon::Pattern>(make_window_pattern(plan, *palette, params, &measured));
    out.timings.set("pattern_ms", ms_since(t0));
  }
  PlannedWindow pw{std::move(out), std::move(plan), wc, character, seed, threads};
  return pw;
}

Result<SegmentResult> segment_photo_unguarded(const Photo& photo, const Params& params, const Log& log,
                                             bool with_stats) {
  auto planned = plan_window(photo, params, log);
  if (!planned) return planned.error();
  PlannedWindow& pw = *planned;
  const SegmentParams& sp = params.segment;
  SegmentResult& out = pw.out;
  const seg::WindowPlan& plan = pw.plan;
  const seg::WorkingCopy& wc = pw.wc;
  const seg::GlassCharacter& character = pw.character;
  const TilingTargets& t = out.targets;
  const int threads = pw.threads;
  auto t0 = Clock::now();
  out.map = seg::draw_map(plan, sp.glass_variation, threads);
  out.timings.set("draw_ms", ms_since(t0));
  seg::CharacterReport drawn;
  if (character.draws()) {
    t0 = Clock::now();
    drawn = seg::add_glass_character(out.map, plan, character, pw.seed, threads);
    out.timings.set("character_ms", ms_since(t0));
    if (character.bubbles > 0) log.note("glass with " + std::to_string(drawn.bubbles) + " bubbles");
  }

  if (with_stats) {
    t0 = Clock::now();
    TilingView view;
    view.width = photo.width, view.height = photo.height;
    const std::size_t n = out.map.planes.pixels();
    view.tiles.resize(n);
    const float* tile = out.map.planes.plane(ch_tile);
    for (std::size_t i = 0; i < n; ++i) view.tiles[i] = static_cast<std::int32_t>(tile[i]);
    const float* cov = out.map.planes.plane(ch_a);
    view.coverage.assign(cov, cov + n);
    out.stats = tiling_metrics(wc, view, t.lead_width);
    out.stats.set("target_tiles", t.tiles);
    out.stats.set("targets", targets_json(t));
    out.stats.set("min_tile_area_px", t.min_area);
    // Pieces whose glass the cames still part, or thin to a thread (0 unless five mendings
    // were not enough): the map is drawn from the curves with no fill after it, so they show
    // as specks.
    out.stats.set("pinched_pieces", out.pinched_pieces);
    out.stats.set("threaded_pieces", out.threaded_pieces);
    Json came = Json::object();
    came.set("face_px", t.lead_width);
    came.set("outline_px", t.outline_width);
    came.set("frame_px", t.frame_width);
    came.set("outline_curves", out.outline_curves);
    came.set("outline_length_fraction", out.outline_length_fraction);
    out.stats.set("came", came);
    Json subjects = Json::array();
    for (const auto& b : out.subjects) {
      Json box = Json::array();
      for (int v : b) box.push(v);
      subjects.push(box);
    }
    out.stats.set("subjects", subjects); // each [x, y, width, height], photo pixels
    if (character.bubbles > 0) out.stats.set("bubbles", drawn.bubbles);
    out.paint = paint_metrics(photo, out.map, t.lead_width);
    out.paint.set("strength", sp.paint);
    out.paint.set("faces", out.faces);
    out.timings.set("stats_ms", ms_since(t0));
  }
  return std::move(out);
}

} // namespace

namespace {

struct ReadPhoto {
  Photo photo;
  double read_ms = 0;
};

// Memory a job takes per full-size pixel, measured (README, "Memory"): segment drawing and
// writing the map strip by strip holds the pieces' ids and coverage (8 bytes), 5 more while
// it checks them, and the photo until it is planned (3); --preview adds its float image (12);
// the whole map with --json's statistics, or render's map and its lit image, several times
// that.  Plus a fixed share (the libraries, the working copy).
struct MemoryUse {
  double bytes_per_pixel;
  std::uint64_t fixed_bytes;
  const char* doing;
};
constexpr std::uint64_t MB = 1ull << 20;
MemoryUse streamed_segment(bool preview) { return {preview ? 28.0 : 16.0, 250 * MB, "segment"}; }
constexpr MemoryUse whole_map_segment{110, 150 * MB, "segment with --json"};
constexpr MemoryUse segment_and_light{85, 150 * MB, "segment and light"};

// The photo, with the options, the palette, the size and the memory it needs checked before
// it is decoded.
Result<ReadPhoto> read_segment_photo(const std::string& photo_path, const Params& params, const MemoryUse& use) {
  VT_TRY(check_segment_options(params.segment));
  auto palette = seg::load_palette(params.segment.palette);
  if (!palette) return palette.error();
  auto size = photo_size(photo_path);
  if (!size) return size.error();
  const double window_m = window_width_m(params);
  const TilingTargets t = tiling_targets(params.segment, size->first, size->second, params.map.window_width_m);
  if (params.segment.lead_mm && t.lead_width < 1.0)
    return Error::usage("--lead-mm", format_for_people(*params.segment.lead_mm) + " mm of a " +
                                         format_for_people(window_m, 3) + " m window is " +
                                         format_for_people(t.lead_width, 2) + " px of this " + std::to_string(size->first) +
                                         " px wide photo, under the 1 px a came needs (give a wider came, or a narrower "
                                         "--window-width)");
  if (static_cast<std::int64_t>(size->first) * size->second <= params.map.max_pixels)
    VT_TRY(check_fits_in_memory(photo_path, size->first, size->second, use.bytes_per_pixel, use.fixed_bytes, use.doing,
                                params.map.max_pixels));
  PhotoLimits limits;
  limits.max_pixels = params.map.max_pixels;
  limits.min_width = limits.min_height = t.min_side;
  limits.too_small_reason = "needs at least " + std::to_string(t.min_side) + "x" +
                            std::to_string(t.min_side) + " to hold one piece of glass of " +
                            format_for_people(t.min_area, 0) + " px inside lead of width " +
                            format_for_people(t.lead_width) + " px (--lead-width, --min-tile-area)";
  const auto t0 = Clock::now();
  auto photo = read_photo(photo_path, limits);
  if (!photo) return photo.error();
  return ReadPhoto{std::move(*photo), ms_since(t0)};
}

} // namespace

Result<SegmentResult> segment_photo_file(const std::string& photo_path, const Params& params,
                                         const Log& log, bool with_stats) {
  auto photo = read_segment_photo(photo_path, params, with_stats ? whole_map_segment : segment_and_light);
  if (!photo) return photo.error();
  auto r = segment_photo(photo->photo, params, log, with_stats);
  if (r) {
    r->timings.set("read_ms", photo->read_ms);
    r->orientation = photo->photo.orientation;
    if (r->orientation != 1) log.note(photo_path + ": " + orientation_applied(r->orientation));
  }
  return r;
}

namespace {

// segment without --json: the map is drawn strip by strip and each strip written at once, so
// that the full-size map (44 bytes a pixel) is never held whole; the photo goes as soon as
// the plan is made.  Peak memory is about 13 bytes a full-size pixel while the pieces are
// drawn, 8 after, plus 12 for --preview: a 100 MP photo in about 1.6 GB (README).  The bytes
// are those of the whole-map path (tests/segment/segment_cli_test.cpp).
Result<SegmentResult> segment_streamed(const std::string& photo_path, const std::string& map_path, const Params& params,
                                       const Log& log, PendingFiles& pending, Planes& preview, Attributes& meta) {
  auto photo = read_segment_photo(photo_path, params, streamed_segment(!params.segment.preview.empty()));
  if (!photo) return photo.error();
  auto planned = without_exceptions("segmentation", [&] { return plan_window(photo->photo, params, log); });
  if (!planned) return planned.error();
  PlannedWindow& pw = *planned;
  SegmentResult& out = pw.out;
  out.timings.set("read_ms", photo->read_ms);
  out.orientation = photo->photo.orientation;
  if (out.orientation != 1) log.note(photo_path + ": " + orientation_applied(out.orientation));
  photo->photo = Photo{}; // nothing reads it again
  const seg::WindowPlan& plan = pw.plan;
  const int W = plan.width, H = plan.height, threads = pw.threads;
  out.map.planes = Planes(W, H, 0); // the size, for the header and the report; the samples go to disk
  meta = map_attributes(params, cmd_segment, photo_path, out, params.segment.palette);
  return without_exceptions("segmentation", [&]() -> Result<SegmentResult> {
    auto t0 = Clock::now();
    const seg::MapDrawing drawing(plan, params.segment.glass_variation, threads);
    const seg::CharacterDrawing character(plan, pw.character, pw.seed);
    if (pw.character.bubbles > 0) log.note("glass with " + std::to_string(character.report().bubbles) + " bubbles");
    MapStripWriter writer;
    VT_TRY(writer.open(map_path, W, H, plan.paint.on, map_ref_thickness_mm, window_width_m(params),
                       meta, &pending));
    if (!params.segment.preview.empty()) preview = Planes(W, H, 3, Planes::Unwritten{});
    Planes strip(W, std::min(H, MapStripWriter::rows_per_strip), map_channel_count, Planes::Unwritten{});
    for (int y0 = 0; y0 < H; y0 += MapStripWriter::rows_per_strip) {
      const int y1 = std::min(H, y0 + MapStripWriter::rows_per_strip);
      seg::MapRows rows = rows_of(strip);
      rows.y0 = y0;
      drawing.draw_rows(y0, y1, rows, threads);
      character.apply(rows, y0, y1, threads);
      VT_TRY(writer.write(y0, y1, [&](int c, int y) -> const float* { return rows.row(c, y); }));
      if (!params.segment.preview.empty()) flat_rows(rows, y0, y1, out.shown, preview);
    }
    VT_TRY(writer.close());
    out.timings.set("draw_and_write_ms", ms_since(t0));
    return std::move(out);
  });
}

} // namespace

Result<Json> segment_file(const std::string& photo_path, const std::string& map_path,
                          const Params& params, const Log& log) {
  // Fail on the outputs before spending time on the input.
  VT_TRY(check_distinct_outputs({{"-o", map_path}, {"--preview", params.segment.preview},
                                 {"--pattern", params.segment.pattern}, {"--cut-list", params.segment.cut_list}}));
  VT_TRY(check_map_extension("-o", map_path));
  VT_TRY(check_cartoon_outputs(params.segment));
  if (map_path == "-" && params.run.json)
    return Error::usage("--json", "cannot be combined with -o - (both would write to standard output)");
  VT_TRY(check_destination(map_path));
  VT_TRY(check_optional_destination("--preview", params.segment.preview));
  if (!params.segment.preview.empty()) {
    auto f = resolve_output_format(params.segment.preview, "", "auto");
    if (!f) return Error::usage("--preview", f.error().message);
  }
  // The map and the preview are committed together: a failure leaves neither.
  PendingFiles pending;
  Planes preview;
  Attributes meta;
  // --json's statistics measure the whole map; otherwise it is drawn and written in strips.
  auto r = !params.run.json ? segment_streamed(photo_path, map_path, params, log, pending, preview, meta)
                            : segment_photo_file(photo_path, params, log, true);
  if (!r) return r.error();
  auto t0 = Clock::now();
  if (params.run.json) {
    meta = map_attributes(params, cmd_segment, photo_path, *r, params.segment.palette);
    VT_TRY(write_map_source(r->map, map_path, map_ref_thickness_mm, window_width_m(params), meta,
                            &pending));
    r->timings.set("write_ms", ms_since(t0));
    if (!params.segment.preview.empty()) preview = flat_window(r->map, r->shown);
  }
  if (!params.segment.preview.empty()) {
    t0 = Clock::now();
    VT_TRY(write_preview_image(preview, params.segment.preview, params, meta, &pending));
    r->timings.set("preview_ms", ms_since(t0));
  }
  VT_TRY(write_cartoon(*r, params.segment, pending));
  VT_TRY(commit_all(pending));
  Json j = Json::object();
  j.set("command", "segment");
  j.set("input", photo_path);
  j.set("output", map_path);
  if (!params.segment.preview.empty()) j.set("preview", params.segment.preview);
  if (!params.segment.pattern.empty()) j.set("pattern_file", params.segment.pattern);
  if (!params.segment.cut_list.empty()) j.set("cut_list", params.segment.cut_list);
  j.set("width", r->map.width());
  j.set("height", r->map.height());
  j.set("work_width", r->work_width);
  j.set("work_height", r->work_height);
  j.set("orientation", orientation_applied(r->orientation));
  j.set("params", params_json(params, cmd_segment));
  j.set("timings", r->timings);
  j.set("tiling", r->stats); // the same key as render's
  j.set("glass", glass_json(r->glass));
  j.set("paint", r->paint);
  if (r->pattern) j.set("pattern", cartoon::pattern_json(*r->pattern));
  return j;
}

Result<Json> render_file(const std::string& photo_path, const std::string& out_path,
                         const Params& params, const Log& log) {
  auto wopt = lit_output_options(params, out_path);
  if (!wopt) return wopt.error();
  VT_TRY(check_distinct_outputs({{"-o", out_path}, {"--save-map", params.segment.save_map},
                                 {"--preview", params.segment.preview}, {"--pattern", params.segment.pattern},
                                 {"--cut-list", params.segment.cut_list}}));
  VT_TRY(check_cartoon_outputs(params.segment));
  VT_TRY(check_room_paths(params, params.room.floor, params.room.scene, out_path));
  VT_TRY(check_save_map(params.segment.save_map));
  VT_TRY(check_optional_destination("--preview", params.segment.preview));
  const Params for_model = glass_for_the_model(params);
  auto r = segment_photo_file(photo_path, for_model, log, params.run.json);
  if (!r) return r.error();
  // The map and the preview are written first but committed only once the lit window is
  // written too: a failure anywhere leaves none of the three (their temporary files go).
  PendingFiles pending;
  const Attributes meta = map_attributes(for_model, cmd_render, photo_path, *r, params.segment.palette);
  if (!params.segment.save_map.empty()) {
    const MapSettings ms = resolve_map_settings(params, r->map);
    VT_TRY(write_map_source(r->map, params.segment.save_map, ms.ref_thickness_mm, ms.window_width_m, meta, &pending));
  }
  if (!params.segment.preview.empty())
    VT_TRY(write_preview_image(flat_window(r->map, r->shown), params.segment.preview, params, meta, &pending));
  VT_TRY(write_cartoon(*r, params.segment, pending));
  r->map.attributes.emplace_back("vitrail:orientation", orientation_applied(r->orientation));
  // Nothing needs the map once it is prepared: the relight releases it (430 MB at 12 MP).
  auto j = relight_map(std::move(r->map), photo_path, out_path, params, log, "render", cmd_render, r->timings);
  if (!j) return j.error();
  VT_TRY(commit_all(pending));
  if (!params.segment.save_map.empty()) j->set("map", params.segment.save_map);
  if (!params.segment.preview.empty()) j->set("preview", params.segment.preview);
  j->set("tiling", r->stats);
  j->set("orientation", orientation_applied(r->orientation));
  j->set("glass", glass_json(r->glass));
  j->set("paint", r->paint);
  if (r->pattern) {
    if (!params.segment.pattern.empty()) j->set("pattern_file", params.segment.pattern);
    if (!params.segment.cut_list.empty()) j->set("cut_list", params.segment.cut_list);
    j->set("pattern", cartoon::pattern_json(*r->pattern));
  }
  return j;
}

} // namespace vitrail
