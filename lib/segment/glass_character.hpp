// Glass with character: the things a glazier chooses a sheet for, drawn into the map source
// after the plain glass (draw_map).  Seeds (small air bubbles), streaky glass, a rolled
// surface (hammered or rippled instead of the ream of antique glass) and the uneven
// thickness of hand-blown sheet.  Each one changes only the glass channels R,G,B,
// thickness and N.* -- never the coverage or the tile ids -- so relighting shows them with
// nothing new.  All of them are off by default, and off they leave the map exactly as it
// was; each draws its random numbers from its own seeded streams (uniform() with stream
// ids far from those of choose_glass), so switching one on changes nothing of the others
// or of the plain glass, and the result is the same at any thread count.
#pragma once

#include "mapsource/map_source.hpp"
#include "params/segment_params.hpp"
#include "segment/window_plan.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace vitrail::seg {

enum class Surface { ream, hammered, rippled };

struct GlassCharacter {
  double bubbles = 0;       // --bubbles: mean number of seeds per piece (more in larger pieces)
  double streaks = 0;       // --streaks: 0..1
  Surface surface = Surface::ream; // --surface
  double surface_depth = 1; // --surface-depth: relief scale of the surface (ream included)
  double blown = 0;         // --blown: 0..1, thickness +-40% at 1

  // Whether add_glass_character has anything to draw.
  bool draws() const { return bubbles > 0 || streaks > 0 || blown > 0 || surface != Surface::ream; }
};

GlassCharacter glass_character(const SegmentParams& p);
Surface surface_from_name(const std::string& name); // ream|hammered|rippled (table-checked)

// Before draw_map: a rolled surface replaces the ream (the plan's ream fields are zeroed);
// --surface-depth scales the ream.  Nothing changes for the defaults.
void prepare_surface(WindowPlan& plan, const GlassCharacter& c);

struct CharacterReport {
  int bubbles = 0; // seeds placed
};

// After draw_map: streaks, blown thickness and the rolled surface per pixel, then the seeds,
// each kept inside its piece, clear of the lead.  Nothing changes when !c.draws().
CharacterReport add_glass_character(MapSource& map, const WindowPlan& plan, const GlassCharacter& c,
                                    std::uint64_t seed, int threads);

// The same for a map drawn strip by strip (MapDrawing): everything but the pixels is planned
// once (every seed's place included), then apply() draws into any rows that draw_rows has
// drawn.  add_glass_character is this over all the rows at once.
class CharacterDrawing {
public:
  CharacterDrawing(const WindowPlan& plan, const GlassCharacter& c, std::uint64_t seed);
  ~CharacterDrawing();
  CharacterDrawing(const CharacterDrawing&) = delete;
  CharacterDrawing& operator=(const CharacterDrawing&) = delete;

  void apply(const MapRows& rows, int y0, int y1, int threads) const;
  CharacterReport report() const;
  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace vitrail::seg
