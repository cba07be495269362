#include "mapsource/map_source.hpp"

#include "core/parallel.hpp"
#include "core/image_input.hpp"
#include "core/quiet_stderr.hpp"
#include "core/srgb.hpp"
#include "mapsource/exr_header_guard.hpp"

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>

namespace vitrail {

const char* const map_channel_names[map_channel_count] = {"R",   "G",   "B",   "A",   "thickness",
                                                          "N.x", "N.y", "N.z", "tile",
                                                          "paint"};

namespace OIIO = OIIO_NAMESPACE;

MapSource make_blank_map(int width, int height, float thickness_mm) {
  MapSource m;
  m.planes = Planes(width, height, map_channel_count, 0.0f);
  const std::size_t n = m.planes.pixels();
  for (int c : {ch_r, ch_g, ch_b, ch_a, ch_nz}) std::fill_n(m.planes.plane(c), n, 1.0f);
  std::fill_n(m.planes.plane(ch_thickness), n, thickness_mm);
  return m;
}

namespace {

int find_channel(const OIIO::ImageSpec& spec, const char* name) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[c] == name) return c;
  return -1;
}

std::optional<double> numeric_attribute(const OIIO::ImageSpec& spec, const char* name) {
  const OIIO::ParamValue* p = spec.find_attribute(name);
  if (!p) return std::nullopt;
  if (p->type() == OIIO::TypeFloat) return p->get_float();
  if (p->type() == OIIO::TypeInt) return p->get_int();
  if (p->type() == OIIO::TypeString) {
    const std::string s = p->get_string();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end && *end == 0 && std::isfinite(v)) return v;
  }
  return std::nullopt;
}

bool is_float_format(OIIO::TypeDesc t) {
  return t.basetype == OIIO::TypeDesc::FLOAT || t.basetype == OIIO::TypeDesc::HALF ||
         t.basetype == OIIO::TypeDesc::DOUBLE;
}

std::string pixel_text(std::size_t i, int width) {
  return "(" + std::to_string(i % static_cast<std::size_t>(width)) + ", " +
         std::to_string(i / static_cast<std::size_t>(width)) + ")";
}

// The file's header and its samples, interleaved: either as float (converted by OIIO), or,
// for half/float files, in the file's own per-channel types, converted a row at a time by
// row().  OIIO converts a file with mixed channel types (the canonical map: half and float)
// one value at a time, which took longer than decompressing it (1.0 s of 1.8 s for a 12 MP
// map); converting here, inside the parallel pass, is a table look-up per half value and
// leaves no whole-image float copy in memory.
struct DecodedFile {
  OIIO::ImageSpec spec;
  std::vector<float> samples;          // float path: every sample, interleaved
  std::vector<unsigned char> native;   // native path: the file's bytes per pixel
  std::vector<unsigned char> is_half;  // native path: per channel, half (else float)
  std::vector<std::size_t> offset;     // native path: byte offset of each channel in a pixel
  std::size_t pixel_bytes = 0;

  // Row y as float, interleaved; `scratch` holds it when it must be converted.
  const float* row(int y, std::vector<float>& scratch) const {
    const std::size_t W = static_cast<std::size_t>(spec.width);
    const int nch = spec.nchannels;
    if (native.empty()) return samples.data() + static_cast<std::size_t>(y) * W * nch;
    scratch.resize(W * nch);
    const unsigned char* src = native.data() + static_cast<std::size_t>(y) * W * pixel_bytes;
    for (int c = 0; c < nch; ++c) {
      const unsigned char* s = src + offset[c];
      float* d = scratch.data() + c;
      if (is_half[c]) {
        for (std::size_t x = 0; x < W; ++x, s += pixel_bytes, d += nch) {
          half h;
          std::memcpy(&h, s, sizeof(half));
          *d = static_cast<float>(h);
        }
      } else {
        for (std::size_t x = 0; x < W; ++x, s += pixel_bytes, d += nch)
          std::memcpy(d, s, sizeof(float));
      }
    }
    return scratch.data();
  }
};

// The channel types when every channel is half or float (the EXR map source), else empty.
std::vector<unsigned char> half_or_float_channels(const OIIO::ImageSpec& spec) {
  std::vector<unsigned char> is_half;
  for (int c = 0; c < spec.nchannels; ++c) {
    const OIIO::TypeDesc t = spec.channelformat(c);
    if (t == OIIO::TypeHalf) is_half.push_back(1);
    else if (t == OIIO::TypeFloat) is_half.push_back(0);
    else return {};
  }
  return is_half;
}

Result<DecodedFile> decode_file(const std::string& path, const MapReadOptions& options) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error::input(path, "no such file");
  if (S_ISDIR(st.st_mode)) return Error::input(path, "is a folder, not an image");
  if (st.st_size == 0) return Error::input(path, "is empty (0 bytes)");

  {
    // OpenEXR believes its headers' sizes: look at them first (mapsource/exr_header_guard).
    std::string head(static_cast<std::size_t>(std::min<long long>(st.st_size, 1 << 20)), '\0');
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      head.resize(std::fread(head.data(), 1, head.size(), f));
      std::fclose(f);
      VT_TRY(check_exr_header(head, static_cast<std::uint64_t>(st.st_size), path, options.max_pixels));
    }
  }

  // Keep alpha as stored: coverage is not premultiplied colour (docs/platform-notes.md).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  QuietStderr quiet; // libpng and friends report through OIIO's geterror() instead
  std::string why;
  auto in = open_image_input(path, config, why);
  if (!in) return Error::input(path, "cannot read: " + why);
  // Decoded on this thread alone: OpenImageIO's parallel conversion of a read buds off its
  // own threads and keeps their errors to them, and a rare failure then reached us as a
  // false with no reason (1 in ~300 reads of a small PNG under load).  Decoding itself is
  // serial in every codec vitrail reads; the conversion is ours (native layouts).
  in->threads(1);
  DecodedFile decoded;
  decoded.spec = in->spec();
  const OIIO::ImageSpec& spec = decoded.spec;
  const std::int64_t pixels = static_cast<std::int64_t>(spec.width) * spec.height;
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1)
    return Error::input(path, "has no 2-D image in it");
  if (pixels > options.max_pixels)
    return Error::input(path, "is " + std::to_string(spec.width) + "x" +
                                  std::to_string(spec.height) + " = " + std::to_string(pixels) +
                                  " pixels, more than --max-pixels " +
                                  std::to_string(options.max_pixels));
  if (spec.nchannels < 1 || spec.nchannels > 64)
    return Error::input(path, "has " + std::to_string(spec.nchannels) + " channels");

  const int nch = spec.nchannels;
  decoded.is_half = half_or_float_channels(spec);
  const bool native = !decoded.is_half.empty();
  if (native) {
    for (int c = 0; c < nch; ++c) {
      decoded.offset.push_back(decoded.pixel_bytes);
      decoded.pixel_bytes += decoded.is_half[c] ? sizeof(half) : sizeof(float);
    }
  }
  try {
    if (native) decoded.native.resize(static_cast<std::size_t>(pixels) * decoded.pixel_bytes);
    else decoded.samples.resize(static_cast<std::size_t>(pixels) * nch);
  } catch (const std::bad_alloc&) {
    return Error::input(path, "is too large to hold in memory");
  }
  // read_image() reports success on a truncated JPEG; has_error() tells the truth.
  const bool read_ok =
      native ? in->read_image(0, 0, 0, nch, OIIO::TypeUnknown, decoded.native.data())
             : in->read_image(0, 0, 0, nch, OIIO::TypeFloat, decoded.samples.data());
  if (!read_ok || in->has_error()) {
    why = in->geterror();
    if (why.empty()) why = "the file is damaged or truncated";
    return Error::input(path, "cannot decode: " + why);
  }
  in->close();
  return decoded;
}

} // namespace

Result<MapSource> read_map_source(const std::string& path, const MapReadOptions& options) {
  auto file = decode_file(path, options);
  if (!file) return file.error();
  const OIIO::ImageSpec& spec = file->spec;
  const int W = spec.width, H = spec.height, nch = spec.nchannels;

  // Which stored channel feeds which map channel.
  int src[map_channel_count];
  for (int c = 0; c < map_channel_count; ++c) src[c] = find_channel(spec, map_channel_names[c]);
  if (src[ch_r] < 0 || src[ch_g] < 0 || src[ch_b] < 0) {
    // Not named as the contract names them: a painted map, by position.
    if (nch <= 2) {
      src[ch_r] = src[ch_g] = src[ch_b] = 0; // grey glass
      src[ch_a] = nch == 2 ? 1 : -1;
    } else {
      src[ch_r] = 0, src[ch_g] = 1, src[ch_b] = 2;
      src[ch_a] = spec.alpha_channel >= 0 ? spec.alpha_channel : (nch >= 4 ? 3 : -1);
    }
  }
  if (src[ch_a] < 0 && spec.alpha_channel >= 0) src[ch_a] = spec.alpha_channel;
  const bool has_normals = src[ch_nx] >= 0 && src[ch_ny] >= 0 && src[ch_nz] >= 0;
  if (!has_normals && (src[ch_nx] >= 0 || src[ch_ny] >= 0 || src[ch_nz] >= 0))
    return Error::input(path, "has only some of the channels N.x, N.y, N.z");

  const bool linear = is_float_format(spec.format);
  const double ref_from_file = numeric_attribute(spec, "vitrail:ref_thickness_mm").value_or(3.0);

  // Not make_blank_map: the pass below writes every channel of every pixel, defaults
  // included, so filling 400 MB with defaults first (serially) would be wasted.
  MapSource map;
  map.planes = Planes(W, H, map_channel_count, 0.0f);
  const float default_thickness = static_cast<float>(ref_from_file);
  map.has_thickness = src[ch_thickness] >= 0;
  map.has_normals = has_normals;
  map.has_tiles = src[ch_tile] >= 0;
  map.has_paint = src[ch_paint] >= 0;
  map.ref_thickness_mm = numeric_attribute(spec, "vitrail:ref_thickness_mm");
  map.window_width_m = numeric_attribute(spec, "vitrail:window_width_m");
  if (map.ref_thickness_mm && !(*map.ref_thickness_mm > 0))
    return Error::input(path, "vitrail:ref_thickness_mm must be > 0");
  if (map.window_width_m && !(*map.window_width_m > 0))
    return Error::input(path, "vitrail:window_width_m must be > 0");
  for (const auto& p : spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("vitrail:", 0) == 0 && name != "vitrail:ref_thickness_mm" &&
        name != "vitrail:window_width_m")
      map.attributes.emplace_back(name, p.get_string());
  }

  // Exact sRGB decoding table for 8- and 16-bit files (values arrive as k / (2^bits - 1)).
  std::vector<float> decode;
  double scale = 0;
  if (!linear) {
    const int levels = spec.format.size() == 1 ? 256 : 65536;
    scale = levels - 1;
    decode.resize(levels);
    for (int k = 0; k < levels; ++k) decode[k] = static_cast<float>(srgb_to_linear(k / scale));
  }

  // De-interleave, decode, check.  The first problem found (lowest pixel) is reported.
  struct Problem {
    std::size_t pixel = SIZE_MAX;
    std::string what;
  };
  std::vector<Problem> problems(static_cast<std::size_t>(H));
  std::vector<std::size_t> clamped(static_cast<std::size_t>(H), 0);
  std::vector<std::size_t> clamped_paint(static_cast<std::size_t>(H), 0);
  const double lead_t = options.lead_threshold.value_or(-1.0);

  parallel_rows(H, options.threads, [&](int y0, int y1) {
    std::vector<float> scratch;
    for (int y = y0; y < y1; ++y) {
      Problem& prob = problems[y];
      const float* row = file->row(y, scratch);
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        const float* px = row + static_cast<std::size_t>(x) * nch;
        auto note = [&](const std::string& what) {
          if (prob.pixel == SIZE_MAX) prob = {i, what};
        };
        for (int c = 0; c < nch; ++c)
          if (!std::isfinite(px[c])) {
            note(std::string(std::isnan(px[c]) ? "NaN" : "Inf") + " in channel '" +
                 spec.channelnames[c] + "'");
            break;
          }
        float rgb[3];
        float max_encoded = 0;
        for (int c = 0; c < 3; ++c) {
          float v = px[src[c]];
          max_encoded = std::max(max_encoded, v);
          if (!linear) {
            v = decode[static_cast<std::size_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * scale))];
          } else if (v < 0.0f || v > 1.0f) {
            v = std::clamp(v, 0.0f, 1.0f); // transmittance cannot exceed 1: no energy created
            ++clamped[y];
          }
          rgb[c] = v;
        }
        map.planes.plane(ch_r)[i] = rgb[0];
        map.planes.plane(ch_g)[i] = rgb[1];
        map.planes.plane(ch_b)[i] = rgb[2];
        float a = src[ch_a] >= 0 ? std::clamp(px[src[ch_a]], 0.0f, 1.0f) : 1.0f;
        if (max_encoded <= lead_t) a = 0.0f;
        map.planes.plane(ch_a)[i] = a;
        if (map.has_thickness) {
          const float d = px[src[ch_thickness]];
          if (d < 0.0f || d > 1000.0f) note("thickness " + std::to_string(d) + " mm is outside [0, 1000]");
          map.planes.plane(ch_thickness)[i] = d;
        } else {
          map.planes.plane(ch_thickness)[i] = default_thickness;
        }
        if (has_normals) {
          const float nx = px[src[ch_nx]], ny = px[src[ch_ny]], nz = px[src[ch_nz]];
          const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
          if (!(len > 1e-6f)) {
            note("zero normal");
          } else if (!(nz > 0.0f)) {
            note("normal points out of the room (N.z <= 0)");
          } else {
            // Normal maps need not be exactly unit; the model needs unit vectors.
            map.planes.plane(ch_nx)[i] = nx / len;
            map.planes.plane(ch_ny)[i] = ny / len;
            map.planes.plane(ch_nz)[i] = nz / len;
          }
        } else {
          map.planes.plane(ch_nz)[i] = 1.0f; // flat: (0, 0, 1)
        }
        if (map.has_tiles) map.planes.plane(ch_tile)[i] = px[src[ch_tile]];
        if (map.has_paint) {
          // A fraction of the light stopped: outside [0, 1] it would create light or stop
          // more than all of it.
          const float p = px[src[ch_paint]];
          if (p < 0.0f || p > 1.0f) ++clamped_paint[y];
          map.planes.plane(ch_paint)[i] = std::clamp(p, 0.0f, 1.0f);
        }
      }
    }
  });
  for (const auto& p : problems)
    if (p.pixel != SIZE_MAX) return Error::input(path, p.what + " at pixel " + pixel_text(p.pixel, W));
  std::size_t total_clamped = 0;
  for (auto c : clamped) total_clamped += c;
  if (total_clamped)
    map.warnings.push_back(std::to_string(total_clamped) +
                           " colour values outside [0,1] were clamped (glass cannot amplify light)");
  std::size_t total_paint = 0;
  for (auto c : clamped_paint) total_paint += c;
  if (total_paint)
    map.warnings.push_back(std::to_string(total_paint) +
                           " paint values outside [0,1] were clamped (paint stops a fraction of the light)");
  return map;
}

} // namespace vitrail
