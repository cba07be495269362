// Planar float images: one contiguous array per channel, rows top to bottom.  Planar
// storage is what lets the per-pixel loops vectorise (unit-stride loads per channel).
#pragma once

#include <cstddef>
#include <vector>

namespace vitrail {

class Planes {
public:
  Planes() = default;
  Planes(int width, int height, int channels, float fill = 0.0f)
      : width_(width), height_(height), channels_(channels),
        data_(static_cast<std::size_t>(width) * height * channels, fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  std::size_t pixels() const { return static_cast<std::size_t>(width_) * height_; }
  bool empty() const { return data_.empty(); }

  float* plane(int c) { return data_.data() + c * pixels(); }
  const float* plane(int c) const { return data_.data() + c * pixels(); }
  float* row(int c, int y) { return plane(c) + static_cast<std::size_t>(y) * width_; }
  const float* row(int c, int y) const { return plane(c) + static_cast<std::size_t>(y) * width_; }
  float& at(int c, int x, int y) { return row(c, y)[x]; }
  float at(int c, int x, int y) const { return row(c, y)[x]; }

private:
  int width_ = 0, height_ = 0, channels_ = 0;
  std::vector<float> data_;
};

// A linear RGB radiance image, planar: what every back end produces and the output stage
// encodes.
using LinearRGB = Planes;

} // namespace vitrail
