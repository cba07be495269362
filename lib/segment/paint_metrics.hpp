// How the grisaille serves the photo (docs/segmentation.md, "Painted detail"; issue 11):
//   mean_paint       the mean paint P over the glass (coverage >= 0.5);
//   edge_recall      of the photo's Canny edges (lightness smoothed at sigma = 2 px,
//                    hysteresis at 2 and 5 L* per pixel) more than two lead widths from lead,
//                    the share within 2 px of paint >= 0.25 (null when there are none);
//   paint_precision  of the pixels painted >= 0.25 more than two lead widths from lead, the
//                    share within 3 px of such an edge (null when there are none).
// The tests measure the same with code of their own (tests/support/window_measures.hpp).
#pragma once

#include "core/json.hpp"
#include "mapsource/map_source.hpp"
#include "segment/photo.hpp"

namespace vitrail {

// `photo` at the map's size.
Json paint_metrics(const Photo& photo, const MapSource& map, double lead_width);

} // namespace vitrail
