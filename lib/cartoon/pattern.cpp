#include "cartoon/pattern.hpp"

#include "cartoon/cuttability.hpp"
#include "core/parallel.hpp"
#include "core/srgb.hpp"

#include "segment/clipper_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace vitrail::cartoon {
namespace {

constexpr double um_per_mm = 1000.0; // Clipper works in integers: micrometres

// The outlines moved inward by `inset` mm (mitred corners, as a came's heart follows them).
ClipperLib::Paths inset_paths(const std::vector<std::vector<Pt>>& outlines, double inset) {
  ClipperLib::ClipperOffset off(3.0, 0.25 * um_per_mm / 100);
  for (const auto& o : outlines) off.AddPath(seg::to_clipper(o, um_per_mm), ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  off.Execute(out, -inset * um_per_mm);
  return out;
}

double area_mm2(const ClipperLib::Paths& paths) { return seg::clipper_area(paths, um_per_mm); }

// The cut line and the width asked for, hashed (FNV-1a over their bits): the key of a
// measurement in a CuttabilityCache.
std::uint64_t cut_key(const std::vector<std::vector<Pt>>& cut, double min_width_mm) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  mix(min_width_mm);
  for (const auto& path : cut) {
    mix(static_cast<double>(path.size()));
    for (const Pt& q : path) mix(q.x), mix(q.y);
  }
  return h;
}

} // namespace

std::string srgb_hex(const std::array<float, 3>& linear) {
  char buf[8];
  int c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<int>(std::lround(255.0 * linear_to_srgb(std::clamp(static_cast<double>(linear[k]), 0.0, 1.0))));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

Pattern make_pattern(const seg::PlanarTiling& t, const std::vector<PieceGlass>& glass, const PatternSettings& s) {
  Pattern p;
  p.mm_per_px = s.window_width_m * 1000.0 / t.width;
  p.width_mm = t.width * p.mm_per_px, p.height_mm = t.height * p.mm_per_px;
  p.face_mm = t.lead_width * p.mm_per_px;
  p.heart_mm = s.heart_mm, p.min_width_mm = s.min_width_mm;
  auto to_mm = [&](const std::vector<Pt>& px) {
    std::vector<Pt> out(px.size());
    for (std::size_t i = 0; i < px.size(); ++i) out[i] = {px[i].x * p.mm_per_px, px[i].y * p.mm_per_px};
    return out;
  };
  for (const seg::Curve& c : t.curves) {
    p.lead.push_back({to_mm(c.pts), c.width * p.mm_per_px});
    const double length_m = seg::polyline_length(c.pts) * p.mm_per_px / 1000.0;
    p.lead_length_m += length_m;
    const char* use = c.frame() ? "border" : c.width > t.lead_width ? "outline" : "inside";
    auto it = std::find_if(p.cames.begin(), p.cames.end(), [&](const Came& k) { return k.use == use; });
    if (it == p.cames.end()) it = p.cames.insert(p.cames.end(), Came{use, c.width * p.mm_per_px, 0.0});
    it->length_m += length_m;
  }
  // Inside, outline, border: narrowest first.
  std::stable_sort(p.cames.begin(), p.cames.end(), [](const Came& a, const Came& b) { return a.face_mm < b.face_mm; });
  std::vector<seg::Pt> joints;
  for (const seg::Junction& j : t.junctions)
    if (j.degree >= 3) {
      ++p.solder_joints;
      p.most_cames_at_a_joint = std::max(p.most_cames_at_a_joint, j.degree);
      joints.push_back(j.p);
    }
  // Squared distances, one root at the end: the pattern is made again at each mending.
  double closest2 = -1;
  for (std::size_t a = 0; a < joints.size(); ++a)
    for (std::size_t b = a + 1; b < joints.size(); ++b) {
      const double dx = joints[a].x - joints[b].x, dy = joints[a].y - joints[b].y;
      if (closest2 < 0 || dx * dx + dy * dy < closest2) closest2 = dx * dx + dy * dy;
    }
  p.closest_joints_mm = closest2 < 0 ? 0.0 : std::sqrt(closest2) * p.mm_per_px;

  // Each piece's cut line and measures, in parallel (each is its own); the warnings and the
  // key after, in piece order.
  p.pieces.resize(static_cast<std::size_t>(t.pieces));
  std::vector<Cuttability> measured(p.pieces.size());
  parallel_rows(t.pieces, s.threads, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const int id = i + 1;
      CutPiece& piece = p.pieces[static_cast<std::size_t>(i)];
      piece.id = id;
      const PieceGlass& g = static_cast<std::size_t>(id) < glass.size() ? glass[static_cast<std::size_t>(id)] : PieceGlass{};
      piece.glass = g.glass;
      piece.colour = srgb_hex(g.shown);
      for (const auto& outline : t.outlines[static_cast<std::size_t>(id)]) piece.centreline.push_back(to_mm(t.polygon(outline)));
      for (const auto& o : piece.centreline) piece.centreline_mm2 += seg::polygon_area(o);
      const ClipperLib::Paths cut = inset_paths(piece.centreline, s.heart_mm / 2);
      piece.area_mm2 = area_mm2(cut);
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const auto& path : cut) {
        std::vector<Pt> q = seg::from_clipper(path, um_per_mm);
        for (std::size_t k = 0; k < q.size(); ++k) {
          piece.perimeter_mm += std::hypot(q[(k + 1) % q.size()].x - q[k].x, q[(k + 1) % q.size()].y - q[k].y);
          x0 = std::min(x0, q[k].x), x1 = std::max(x1, q[k].x), y0 = std::min(y0, q[k].y), y1 = std::max(y1, q[k].y);
        }
        piece.cut.push_back(std::move(q));
      }
      if (!piece.cut.empty()) piece.width_mm = x1 - x0, piece.height_mm = y1 - y0;
    }
  }, 1);
  // Each cut line measured once: a piece the segmenter's mending left as it was is looked up.
  std::vector<std::uint64_t> keys(p.pieces.size());
  std::vector<char> known(p.pieces.size(), 0);
  for (std::size_t i = 0; i < p.pieces.size(); ++i) {
    keys[i] = cut_key(p.pieces[i].cut, s.min_width_mm);
    if (s.cache) {
      const auto hit = s.cache->find(keys[i]);
      if (hit != s.cache->end()) measured[i] = hit->second, known[i] = 1;
    }
  }
  parallel_rows(t.pieces, s.threads, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i)
      if (!known[static_cast<std::size_t>(i)])
        measured[static_cast<std::size_t>(i)] = measure_cuttability(p.pieces[static_cast<std::size_t>(i)].cut, s.min_width_mm);
  }, 1);
  for (std::size_t i = 0; i < p.pieces.size(); ++i) {
    CutPiece& piece = p.pieces[i];
    const Cuttability& c = measured[i];
    if (s.cache && !known[i]) s.cache->emplace(keys[i], c);
    piece.min_width_mm = c.min_width_mm;
    piece.label = c.label;
    if (piece.cut.empty()) piece.label = piece.centreline.empty() || piece.centreline[0].empty() ? Pt{} : piece.centreline[0][0];
  }
  std::map<std::string, std::size_t> total_of;
  for (CutPiece& piece : p.pieces) {
    const int id = piece.id;
    const Cuttability& c = measured[static_cast<std::size_t>(id - 1)];
    const PieceGlass& g = static_cast<std::size_t>(id) < glass.size() ? glass[static_cast<std::size_t>(id)] : PieceGlass{};
    for (Warning& w : cut_warnings(id, piece.cut, piece.centreline.size() > 0 ? piece.centreline.size() - 1 : 0, c,
                                   s.heart_mm, s.min_width_mm))
      p.warnings.push_back(std::move(w));
    auto it = total_of.find(piece.glass);
    if (it == total_of.end()) {
      it = total_of.emplace(piece.glass, p.glasses.size()).first;
      p.glasses.push_back({piece.glass, srgb_hex(g.sheet), 0, 0});
    }
    ++p.glasses[it->second].pieces;
    p.glasses[it->second].area_mm2 += piece.area_mm2;
  }
  std::stable_sort(p.glasses.begin(), p.glasses.end(),
                   [](const GlassTotal& a, const GlassTotal& b) { return a.pieces > b.pieces; });
  return p;
}

Json pattern_json(const Pattern& p) {
  Json j = Json::object();
  j.set("pieces", static_cast<int>(p.pieces.size()));
  j.set("width_mm", p.width_mm);
  j.set("height_mm", p.height_mm);
  j.set("face_mm", p.face_mm);
  j.set("heart_mm", p.heart_mm);
  j.set("lead_length_m", p.lead_length_m);
  Json cames = Json::array();
  for (const Came& c : p.cames) {
    Json o = Json::object();
    o.set("use", c.use);
    o.set("face_mm", c.face_mm);
    o.set("length_m", c.length_m);
    cames.push(std::move(o));
  }
  j.set("cames", std::move(cames));
  j.set("solder_joints", p.solder_joints);
  j.set("most_cames_at_a_joint", p.most_cames_at_a_joint);
  j.set("closest_joints_mm", p.closest_joints_mm);
  Json glasses = Json::array();
  for (const GlassTotal& g : p.glasses) {
    Json o = Json::object();
    o.set("glass", g.glass);
    o.set("colour", g.colour);
    o.set("pieces", g.pieces);
    o.set("area_m2", g.area_mm2 / 1e6);
    glasses.push(std::move(o));
  }
  j.set("glass", std::move(glasses));
  const CutPiece* smallest = nullptr;
  const CutPiece* narrowest = nullptr;
  for (const CutPiece& c : p.pieces) {
    if (!smallest || c.area_mm2 < smallest->area_mm2) smallest = &c;
    if (!narrowest || c.min_width_mm < narrowest->min_width_mm) narrowest = &c;
  }
  if (smallest) {
    Json o = Json::object();
    o.set("piece", smallest->id);
    o.set("area_mm2", smallest->area_mm2);
    j.set("smallest_piece", std::move(o));
  }
  if (narrowest) {
    Json o = Json::object();
    o.set("piece", narrowest->id);
    o.set("min_width_mm", narrowest->min_width_mm);
    j.set("narrowest_piece", std::move(o));
  }
  j.set("min_width_mm", p.min_width_mm);
  Json warnings = Json::array();
  for (const Warning& w : p.warnings) {
    Json o = Json::object();
    o.set("piece", w.piece);
    o.set("kind", w.kind);
    o.set("message", w.message);
    warnings.push(std::move(o));
  }
  j.set("warnings", std::move(warnings));
  return j;
}

Result<std::string> pattern_format(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "svg" || ext == "pdf") return ext;
  return Error::usage("--pattern", "'" + path + "' must end in .svg or .pdf (the cartoon's format)");
}

} // namespace vitrail::cartoon
