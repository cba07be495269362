// Planar float images: one contiguous array per channel, rows top to bottom.  Planar
// storage is what lets the per-pixel loops vectorise (unit-stride loads per channel).
#pragma once

#include <cstddef>
#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

namespace vitrail {

class Planes {
public:
  Planes() = default;
  Planes(int width, int height, int channels, float fill = 0.0f)
      : width_(width), height_(height), channels_(channels),
        data_(static_cast<std::size_t>(width) * height * channels) {
    std::fill(data_.begin(), data_.end(), fill);
  }
  // Storage left unwritten, for a producer that writes every sample itself (in parallel,
  // so that the pages are first touched by the threads that fill them): a 12 MP map is
  // 480 MB that would otherwise be filled once for nothing.
  struct Unwritten {};
  Planes(int width, int height, int channels, Unwritten)
      : width_(width), height_(height), channels_(channels),
        data_(static_cast<std::size_t>(width) * height * channels) {}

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
  // An allocator that default-initialises (leaves floats unwritten) instead of zeroing.
  template <class T> struct DefaultInit : std::allocator<T> {
    template <class U> struct rebind { using other = DefaultInit<U>; };
    using std::allocator<T>::allocator;
    template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <class U, class... A> void construct(U* p, A&&... a) { ::new (static_cast<void*>(p)) U(std::forward<A>(a)...); }
  };
  std::vector<float, DefaultInit<float>> data_;
};

// A linear RGB radiance image, planar: what every back end produces and the output stage
// encodes.
using LinearRGB = Planes;

} // namespace vitrail
