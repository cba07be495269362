#include "segment/photo.hpp"

#include "core/image_input.hpp"
#include "core/quiet_stderr.hpp"
#include "core/srgb.hpp"

#include <OpenImageIO/imageio.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sys/stat.h>

namespace vitrail {

namespace OIIO = OIIO_NAMESPACE;

namespace {

Result<std::unique_ptr<OIIO::ImageInput>> open_photo(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error::input(path, "no such file");
  if (S_ISDIR(st.st_mode)) return Error::input(path, "is a folder, not an image");
  if (st.st_size == 0) return Error::input(path, "is empty (0 bytes)");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1); // composite ourselves, from raw values
  std::string why;
  auto in = open_image_input(path, config, why);
  if (!in) return Error::input(path, "cannot read: " + one_line(why));
  in->threads(1); // see read_map.cpp
  const auto& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1)
    return Error::input(path, "has no 2-D image in it");
  if (spec.nchannels < 1 || spec.nchannels > 64)
    return Error::input(path, "has " + std::to_string(spec.nchannels) + " channels");
  return in;
}

int channel_named(const OIIO::ImageSpec& spec, const char* name) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[c] == name) return c;
  return -1;
}

// EXIF orientation, read as OIIO reports it (the "Orientation" attribute, 1 to 8).
int orientation_of(const OIIO::ImageSpec& spec) {
  const int o = spec.get_int_attribute("Orientation", 1);
  return o >= 1 && o <= 8 ? o : 1;
}

bool turns(int orientation) { return orientation >= 5; } // width and height swap

// Brings the stored pixels upright: the inverse of how the camera stored them (EXIF 2.3,
// tag 0x0112; the same operations as OIIO's ImageBufAlgo::reorient).
void make_upright(Photo& photo) {
  if (photo.orientation == 1) return;
  cv::Mat stored(photo.height, photo.width, CV_8UC3, photo.rgb.data()), upright;
  switch (photo.orientation) {
  case 2: cv::flip(stored, upright, 1); break;  // mirrored left-right
  case 3: cv::rotate(stored, upright, cv::ROTATE_180); break;
  case 4: cv::flip(stored, upright, 0); break;  // mirrored top-bottom
  case 5: cv::transpose(stored, upright); break; // mirrored along the main diagonal
  case 6: cv::rotate(stored, upright, cv::ROTATE_90_CLOCKWISE); break;
  case 7: // mirrored along the other diagonal
    cv::transpose(stored, upright);
    cv::rotate(upright, upright, cv::ROTATE_180);
    break;
  case 8: cv::rotate(stored, upright, cv::ROTATE_90_COUNTERCLOCKWISE); break;
  default: return;
  }
  photo.width = upright.cols;
  photo.height = upright.rows;
  std::memcpy(photo.rgb.data(), upright.data, photo.rgb.size());
}

} // namespace

const char* orientation_applied(int orientation) {
  switch (orientation) {
  case 2: return "EXIF orientation 2: mirrored left-right";
  case 3: return "EXIF orientation 3: turned 180 degrees";
  case 4: return "EXIF orientation 4: mirrored top-bottom";
  case 5: return "EXIF orientation 5: mirrored along the main diagonal";
  case 6: return "EXIF orientation 6: turned 90 degrees clockwise";
  case 7: return "EXIF orientation 7: mirrored along the other diagonal";
  case 8: return "EXIF orientation 8: turned 90 degrees anticlockwise";
  default: return "none";
  }
}

// Decoding runs inside a QuietStderr scope: libpng and libtiff print their own diagnostics
// ("libpng error: ...") on stderr, on top of the message that OIIO hands back to us, and a
// failure must be one line.

Result<std::pair<int, int>> photo_size(const std::string& path) {
  QuietStderr quiet;
  auto in = open_photo(path);
  if (!in) return in.error();
  const auto& spec = (*in)->spec();
  if (turns(orientation_of(spec))) return std::make_pair(spec.height, spec.width);
  return std::make_pair(spec.width, spec.height);
}

Result<Photo> read_photo(const std::string& path, const PhotoLimits& limits) {
  QuietStderr quiet;
  auto opened = open_photo(path);
  if (!opened) return opened.error();
  OIIO::ImageInput& in = **opened;
  const OIIO::ImageSpec spec = in.spec();
  const int W = spec.width, H = spec.height, nch = spec.nchannels;
  const std::int64_t pixels = static_cast<std::int64_t>(W) * H;
  if (pixels > limits.max_pixels)
    return Error::input(path, "is " + std::to_string(W) + "x" + std::to_string(H) + " = " +
                                  std::to_string(pixels) + " pixels, more than --max-pixels " +
                                  std::to_string(limits.max_pixels));
  const int orientation = orientation_of(spec);
  const int upright_w = turns(orientation) ? H : W, upright_h = turns(orientation) ? W : H;
  if (upright_w < limits.min_width || upright_h < limits.min_height)
    return Error::input(path, "is " + std::to_string(upright_w) + "x" + std::to_string(upright_h) +
                                  " pixels, too small: " + limits.too_small_reason);

  // Which channels hold what.  OIIO already turns CMYK JPEGs into RGB; TIFF and others may
  // hand CMYK over as it is stored.
  const int c = channel_named(spec, "C"), m = channel_named(spec, "M"), y = channel_named(spec, "Y"),
            k = channel_named(spec, "K");
  const bool cmyk = c >= 0 && m >= 0 && y >= 0 && k >= 0;
  int alpha = spec.alpha_channel;
  if (alpha < 0 && (nch == 2 || (nch == 4 && !cmyk))) alpha = nch - 1;
  if (cmyk && alpha == k) alpha = -1;
  const bool grey = !cmyk && nch <= 2;
  const bool linear = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                      spec.format.basetype == OIIO::TypeDesc::HALF ||
                      spec.format.basetype == OIIO::TypeDesc::DOUBLE;

  // read_image() reports success on a truncated JPEG; has_error() tells the truth.
  auto decoded = [&](bool ok) -> Status {
    if (!ok || in.has_error()) {
      std::string why = in.geterror();
      if (why.empty()) why = "the file is damaged or truncated";
      return Error::input(path, "cannot decode: " + one_line(why));
    }
    in.close();
    return {};
  };
  Photo photo;
  photo.width = W;
  photo.height = H;
  photo.orientation = orientation;
  // The common case, an 8-bit RGB photo (a JPEG), is read straight into the photo's own
  // bytes: the same values the float path below gives (v/255, then back), without a float
  // copy of 12 bytes per pixel and a conversion pass (0.15 s at 12 MP).
  if (spec.format.basetype == OIIO::TypeDesc::UINT8 && nch == 3 && !cmyk && alpha < 0) {
    try {
      photo.rgb.resize(static_cast<std::size_t>(pixels) * 3);
    } catch (const std::bad_alloc&) {
      return Error::input(path, "is too large to hold in memory");
    }
    VT_TRY(decoded(in.read_image(0, 0, 0, 3, OIIO::TypeUInt8, photo.rgb.data())));
    make_upright(photo);
    return photo;
  }

  std::vector<float> raw;
  try {
    raw.resize(static_cast<std::size_t>(pixels) * nch);
  } catch (const std::bad_alloc&) {
    return Error::input(path, "is too large to hold in memory");
  }
  VT_TRY(decoded(in.read_image(0, 0, 0, nch, OIIO::TypeFloat, raw.data())));

  photo.rgb.resize(static_cast<std::size_t>(pixels) * 3);
  auto to8 = [](double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  // The channels that make the colour; a NaN or Inf in one of them has no colour to give.
  std::vector<int> used;
  if (cmyk) used = {c, m, y, k};
  else if (grey) used = {0};
  else used = {0, 1, 2};
  if (alpha >= 0) used.push_back(alpha);
  for (std::size_t i = 0; i < static_cast<std::size_t>(pixels); ++i) {
    const float* px = raw.data() + i * nch;
    for (int q : used)
      if (!std::isfinite(px[q]))
        return Error::input(path, std::string(std::isnan(px[q]) ? "NaN" : "Inf") + " in channel '" +
                                      spec.channelnames[q] + "' at pixel (" + std::to_string(i % W) + ", " +
                                      std::to_string(i / W) + "): a photo's samples must be finite numbers");
    double rgb[3];
    if (cmyk) {
      for (int q = 0; q < 3; ++q) rgb[q] = (1.0 - px[(q == 0 ? c : q == 1 ? m : y)]) * (1.0 - px[k]);
    } else if (grey) {
      rgb[0] = rgb[1] = rgb[2] = px[0];
    } else {
      for (int q = 0; q < 3; ++q) rgb[q] = px[q];
    }
    for (double& v : rgb) {
      if (linear) v = linear_to_srgb(std::clamp(v, 0.0, 1.0));
    }
    if (alpha >= 0) {
      // Transparent parts of a photo become clear glass (white), as a glazier would leave them.
      const double a = std::clamp(static_cast<double>(px[alpha]), 0.0, 1.0);
      for (double& v : rgb) v = v * a + (1.0 - a);
    }
    for (int q = 0; q < 3; ++q) photo.rgb[i * 3 + q] = to8(rgb[q]);
  }
  make_upright(photo);
  return photo;
}

} // namespace vitrail
