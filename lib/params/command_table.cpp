#include "params/command_table.hpp"

#include "params/param_table.hpp"

namespace vitrail {

const std::vector<CommandDef>& command_table() {
  static const std::vector<CommandDef> table = {
      {"segment", cmd_segment, "cut a photo into pieces of glass with lead came and write the map source (EXR)",
       "PHOTO", "photo(s): any image, 8/16-bit, float, grey, alpha, CMYK", true,
       "map source to write (.exr), or a template like 'maps/{stem}.exr'"},
      {"relight", cmd_relight, "light a map source (EXR from 'segment', or any painted image) and write the window",
       "MAP", "map source(s): multi-channel EXR, or a painted image with black lead lines", true,
       "output image (.png .jpg .tif .exr .webp .hdr), an interactive window (.html), a template, or '-' for stdout"},
      {"render", cmd_render, "segment a photo and light the window, in one go", "PHOTO",
       "photo(s): any image, 8/16-bit, float, grey, alpha, CMYK", true,
       "output image (.png .jpg .tif .exr .webp .hdr), an interactive window (.html), a template, or '-' for stdout"},
      {"sequence", cmd_sequence, "render a day of frames: the window lit by the moving sun, a frame every --every",
       "INPUT", "map source (.exr, or a painted map with --lead-threshold), or a photo (segmented once)", false,
       "frame path template with one frame number, e.g. 'frames/day_%04d.png'"},
      {"sun", cmd_sun,
       "print where the sun is (NOAA solar equations) and, with --facing, the light direction in a window's frame",
       nullptr, nullptr, false, nullptr},
  };
  return table;
}

const char* program_summary() {
  return "turns photos into stained-glass windows and lights them as real glass is lit (Kim, Ming & Kim's "
         "illumination model)";
}

const char* program_footer() {
  return "Exit status: 0 success, 2 bad usage or parameter, 1 any other failure.\n"
         "Run 'vitrail COMMAND --help' for the options of a command.";
}

} // namespace vitrail
