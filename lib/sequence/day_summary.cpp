#include "sequence/day_summary.hpp"

#include "core/atomic_file.hpp"
#include "core/parallel.hpp"
#include "core/quiet_stderr.hpp"
#include "core/srgb.hpp"
#include "output/encode.hpp"
#include "output/write_output.hpp"
#include "sun/time_zone.hpp"

#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <optional>

namespace vitrail {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string extension_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// A frame file as 8-bit sRGB RGB (float frames are linear: encoded here, clamped).
Result<cv::Mat> read_frame_rgb8(const std::string& path) {
  QuietStderr quiet;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return Error::input(path, "frame is missing or unreadable (render every frame, all shards, first): " +
                                         OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  if (spec.format.basetype == OIIO::TypeDesc::UINT8 && spec.nchannels >= 3) {
    // An 8-bit frame (the PNG and JPEG of most days) is taken as it is: no float and back.
    cv::Mat out(spec.height, spec.width, CV_8UC3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeUInt8, out.data, 3) || in->has_error())
      return Error::input(path, "cannot read frame: " + in->geterror());
    return out;
  }
  const bool linear = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF;
  std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * 3);
  if (!in->read_image(0, 0, 0, std::min(3, spec.nchannels), OIIO::TypeFloat, px.data(), 3 * sizeof(float)) ||
      in->has_error())
    return Error::input(path, "cannot read frame: " + in->geterror());
  cv::Mat out(spec.height, spec.width, CV_8UC3);
  for (int y = 0; y < spec.height; ++y) {
    auto* row = out.ptr<unsigned char>(y);
    for (int x = 0; x < spec.width * 3; ++x) {
      float v = px[static_cast<std::size_t>(y) * spec.width * 3 + x];
      if (spec.nchannels < 3) v = px[static_cast<std::size_t>(y) * spec.width * 3 + (x / 3) * 3];
      v = linear ? encode_srgb(std::clamp(v, 0.0f, 1.0f)) : std::clamp(v, 0.0f, 1.0f);
      row[x] = static_cast<unsigned char>(v * 255.0f + 0.5f);
    }
  }
  return out;
}

// The GIF and MP4 writers (giflib, FFmpeg through OpenCV) do not all report failed writes: on
// a full disk they can leave a truncated file and say nothing.  So the finished temporary
// file is read back before it is renamed into place: it must open and hold every frame.
Status check_animation(const std::string& temp, const std::string& path, std::size_t frames, bool gif) {
  QuietStderr quiet;
  const std::string damaged = "cannot write: the animation came out damaged (is the disk full?)";
  if (gif) {
    auto in = OIIO::ImageInput::open(temp);
    if (!in) return Error::output(path, damaged);
    const int last = static_cast<int>(frames) - 1;
    if (!in->seek_subimage(last, 0)) return Error::output(path, damaged);
    const OIIO::ImageSpec spec = in->spec();
    std::vector<unsigned char> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(last, 0, 0, spec.nchannels, OIIO::TypeUInt8, px.data()) || in->has_error())
      return Error::output(path, damaged);
    return {};
  }
  cv::VideoCapture video(temp, cv::CAP_FFMPEG);
  if (!video.isOpened()) return Error::output(path, damaged);
  const double count = video.get(cv::CAP_PROP_FRAME_COUNT);
  if (!(count >= static_cast<double>(frames))) return Error::output(path, damaged);
  return {};
}

std::string clock_label(const PlannedFrame& f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%02d:%02d  sun %+.1f", f.time.hour, f.time.minute, f.sun.apparent_elevation_deg);
  return buf;
}

// Writes an 8-bit sRGB image through the ordinary output path (exact round trip through
// linear, see tests/unit/encode_test.cpp), so it is atomic and carries metadata.
Status write_rgb8(const cv::Mat& rgb, const std::string& path, const Attributes& metadata) {
  auto format = resolve_output_format(path, "", "8");
  if (!format) return format.error();
  LinearRGB lin(rgb.cols, rgb.rows, 3);
  float lut[256];
  for (int k = 0; k < 256; ++k) lut[k] = static_cast<float>(srgb_to_linear(k / 255.0));
  for (int y = 0; y < rgb.rows; ++y) {
    const auto* row = rgb.ptr<unsigned char>(y);
    for (int x = 0; x < rgb.cols; ++x)
      for (int c = 0; c < 3; ++c) lin.at(c, x, y) = lut[row[x * 3 + c]];
  }
  WriteOptions w;
  w.format = *format;
  w.metadata = metadata;
  return write_output(lin, path, w);
}

} // namespace

Status check_contact_sheet_path(const std::string& path) {
  auto f = resolve_output_format(path, "", "8");
  if (!f) return Error::usage("--contact-sheet", f.error().what());
  return check_destination(path);
}

Status check_video_path(const std::string& path) {
  const std::string e = extension_of(path);
  if (e != ".mp4" && e != ".gif")
    return Error::usage("--video", "'" + path + "' must end in .mp4 or .gif");
  return check_destination(path);
}

namespace {
Status contact_sheet(const std::vector<PlannedFrame>& frames, const std::string& path, const Params& params,
                     const Log& log) {
  if (frames.empty()) return {};
  auto first = read_frame_rgb8(frames.front().path);
  if (!first) return first.error();
  const int tw = std::min(320, first->cols);
  const int th = std::max(1, static_cast<int>(std::lround(static_cast<double>(first->rows) * tw / first->cols)));
  const int label_h = 22, gap = 6, title_h = 30;
  const int n = static_cast<int>(frames.size());
  const int cols = std::clamp(static_cast<int>(std::ceil(std::sqrt(n * 1.6 * (th + label_h) / tw))), 1, n);
  const int rows = (n + cols - 1) / cols;
  cv::Mat sheet(title_h + rows * (th + label_h + gap) + gap, gap + cols * (tw + gap), CV_8UC3, cv::Scalar(24, 24, 24));
  char title[256];
  // The zone as the plan read it (planning has already checked it).
  const auto tz = time_zone_from_options(params.sequence.tz, params.sequence.utc_offset, "");
  const std::string zone = tz ? tz->label() : "";
  std::snprintf(title, sizeof title, "%s  lat %.4f  lon %.4f  facing %.0f  %s", params.sequence.date.c_str(),
                params.sequence.lat.value_or(0), params.sequence.lon.value_or(0), params.sequence.facing.value_or(180),
                zone.c_str());
  cv::putText(sheet, title, {gap, 21}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  // The frames are read back and shrunk on every thread (reading them is most of the cost).
  std::vector<cv::Mat> thumbs(static_cast<std::size_t>(n));
  std::vector<std::optional<Error>> failed(static_cast<std::size_t>(n));
  parallel_rows(n, static_cast<int>(params.run.threads), [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      auto img = k == 0 ? std::move(first) : read_frame_rgb8(frames[static_cast<std::size_t>(k)].path);
      if (!img) {
        failed[static_cast<std::size_t>(k)] = img.error();
        continue;
      }
      cv::resize(*img, thumbs[static_cast<std::size_t>(k)], {tw, th}, 0, 0, cv::INTER_AREA);
    }
  }, 1);
  for (const auto& e : failed)
    if (e) return *e;
  for (int k = 0; k < n; ++k) {
    const cv::Mat& thumb = thumbs[static_cast<std::size_t>(k)];
    const int x = gap + (k % cols) * (tw + gap), y = title_h + (k / cols) * (th + label_h + gap);
    thumb.copyTo(sheet(cv::Rect(x, y, tw, th)));
    const cv::Scalar colour = frames[k].lit ? cv::Scalar(235, 215, 150) : cv::Scalar(140, 140, 140);
    cv::putText(sheet, clock_label(frames[k]), {x + 2, y + th + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                cv::LINE_AA);
  }
  VT_TRY(write_rgb8(sheet, path, {{"Software", "vitrail"}, {"vitrail:contact_sheet", params.sequence.date}}));
  log.note("wrote contact sheet " + path);
  return {};
}

Status video(const std::vector<PlannedFrame>& frames, const std::string& path, double fps, const Log& log) {
  if (frames.empty()) return {};
  const std::string ext = extension_of(path);
  if (ext == ".gif") {
    // Animated GIF through OIIO: one subimage per frame, at most 640 pixels wide.
    auto first = read_frame_rgb8(frames.front().path);
    if (!first) return first.error();
    const int w = std::min(640, first->cols);
    const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(first->rows) * w / first->cols)));
    AtomicFile file(path);
    VT_TRY(file.status());
    auto out = OIIO::ImageOutput::create("gif");
    if (!out) return Error::output(path, "no GIF writer: " + OIIO::geterror());
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeUInt8);
    const int rate[2] = {static_cast<int>(std::lround(fps * 100)), 100};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("gif:LoopCount", 0);
    std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    if (!out->open(file.temp_path(), static_cast<int>(specs.size()), specs.data()))
      return Error::output(path, "cannot write: " + out->geterror());
    // OpenImageIO's GIF writer chooses a palette for each frame and dithers it, about a tenth
    // of a second a frame on these machines (most of a GIF's time: docs/command-line.md): the
    // next frame is read back and shrunk meanwhile.
    auto shrunk = [&](Result<cv::Mat> img) -> Result<cv::Mat> {
      if (!img) return img.error();
      cv::Mat small;
      cv::resize(*img, small, {w, h}, 0, 0, cv::INTER_AREA);
      return small;
    };
    std::future<Result<cv::Mat>> next = std::async(std::launch::deferred, shrunk, std::move(first));
    for (std::size_t k = 0; k < frames.size(); ++k) {
      auto small = next.get();
      if (k + 1 < frames.size())
        next = std::async(std::launch::async, [&shrunk, &frames, k] { return shrunk(read_frame_rgb8(frames[k + 1].path)); });
      if (!small) {
        if (next.valid()) next.wait();
        return small.error();
      }
      if (k > 0 && !out->open(file.temp_path(), spec, OIIO::ImageOutput::AppendSubimage))
        return Error::output(path, "cannot write: " + out->geterror());
      if (!out->write_image(OIIO::TypeUInt8, small->data)) {
        if (next.valid()) next.wait();
        return Error::output(path, "cannot write: " + out->geterror());
      }
    }
    if (!out->close()) return Error::output(path, "cannot write: " + out->geterror());
    out.reset();
    VT_TRY(check_animation(file.temp_path(), path, frames.size(), true));
    VT_TRY(file.commit());
    log.note("wrote animation " + path);
    return {};
  }

  // MP4: H.264 when FFmpeg has an encoder for it, else MPEG-4 part 2.  Even dimensions.
  auto first = read_frame_rgb8(frames.front().path);
  if (!first) return first.error();
  const cv::Size size(first->cols & ~1, first->rows & ~1);
  AtomicFile file(path, ".tmp.mp4"); // OpenCV picks the container by extension
  VT_TRY(file.status());
  cv::VideoWriter writer;
  {
    QuietStderr quiet; // FFmpeg reports the encoders it does not have on stderr
    for (const char* fourcc : {"avc1", "mp4v"}) {
      if (writer.open(file.temp_path(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]),
                      fps, size))
        break;
    }
  }
  if (!writer.isOpened()) return Error::output(path, "no MP4 video encoder is available (try a .gif)");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    auto img = k == 0 ? std::move(first) : read_frame_rgb8(frames[k].path);
    if (!img) return img.error();
    cv::Mat bgr;
    cv::cvtColor((*img)(cv::Rect(0, 0, size.width, size.height)), bgr, cv::COLOR_RGB2BGR);
    writer.write(bgr);
  }
  writer.release();
  VT_TRY(check_animation(file.temp_path(), path, frames.size(), false));
  VT_TRY(file.commit());
  log.note("wrote video " + path);
  return {};
}

} // namespace

// OpenCV (drawing, resizing, the video writer) reports failures by throwing.
Status write_contact_sheet(const std::vector<PlannedFrame>& frames, const std::string& path, const Params& params,
                           const Log& log) {
  return without_exceptions(path, [&] { return contact_sheet(frames, path, params, log); });
}

Status write_video(const std::vector<PlannedFrame>& frames, const std::string& path, double fps, const Log& log) {
  return without_exceptions(path, [&] { return video(frames, path, fps, log); });
}

} // namespace vitrail
