// A photo rendered at vitrail's defaults, as a new user would (`render PHOTO -o lit.png
// --preview flat.png --save-map map.exr --json`), with what the window is judged by: the map,
// the photo at the map's size, the preview, the lit window and --json's report.  And issue
// 11's judgement of items 2 and 3 on it, shared by the shipped photos' tests and the sample
// ones'.
#pragma once

#include "mapsource/map_source.hpp"
#include "support/json_reader.hpp"
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <string>

namespace vitrail::test {

struct DefaultWindow {
  bool ok = false;
  std::string error; // what failed, when !ok
  MapSource map;
  RgbImage photo, flat, lit; // all at the map's size
  JsonValue json;
};

// Renders `photo_path` at the defaults into `dir`.
DefaultWindow render_at_defaults(const std::string& photo_path, const TempDir& dir);

// The preview and the lit window true to the photo, the lit window as light as the photo
// (gtest expectations, each naming `what`): 24-block median ΔE at most 12 for both, the lit
// window's within 2.5 of the preview's, the lit glass's mean L* within 6 of the photo's, at
// most 1% of the glass clipped.  Prints the figures.
void expect_true_and_luminous(const DefaultWindow& w, const std::string& what);

} // namespace vitrail::test
