#include "backend/backend.hpp"
#include "backend/cpu/paper_kernel.hpp"
#include "backend/cpu/physical_kernel.hpp"
#include "core/parallel.hpp"

namespace vitrail {
namespace {

class CpuBackend final : public Backend {
public:
  explicit CpuBackend(int threads) : threads_(resolve_threads(threads)) {}

  std::string name() const override { return "cpu"; }
  std::string description() const override {
    return "CPU, " + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
  }

  Status load(const PreparedMap& map) override {
    map_ = &map;
    return {};
  }

  Status render(const FrameConstants& frame, LinearRGB& out) override {
    if (!map_) return Error::runtime("cpu back end", "render() before load()");
    if (map_->model != ModelKind::paper)
      return Error::runtime("cpu back end", "the map was prepared for the physical model");
    for_each_row(out, [&](const RowIn& rin, const RowOut& rout, int W, int y) {
      paper_kernel_row(rin, rout, 0, W, y, frame);
    });
    return {};
  }

  Status render_physical(const FrameConstants& frame, const PhysicalConstants& constants,
                         LinearRGB& out) override {
    if (!map_) return Error::runtime("cpu back end", "render() before load()");
    if (map_->model != ModelKind::physical)
      return Error::runtime("cpu back end", "the map was prepared for the paper model");
    for_each_row(out, [&](const RowIn& rin, const RowOut& rout, int W, int y) {
      physical_kernel_row(rin, rout, 0, W, y, frame, constants);
    });
    return {};
  }

private:
  // The schedule of both kernels: whole rows in blocks over the threads (core/parallel),
  // each row handed to the kernel as pointers into the prepared planes and the output.
  template <class Kernel> void for_each_row(LinearRGB& out, const Kernel& kernel) {
    const int W = map_->width(), H = map_->height();
    if (out.width() != W || out.height() != H || out.channels() != 3) out = LinearRGB(W, H, 3);
    const Planes& in = map_->planes;
    parallel_rows(H, threads_, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        RowIn rin{};
        for (int c = 0; c < prepared_channel_count; ++c) rin.p[c] = in.row(c, y);
        kernel(rin, RowOut{out.row(0, y), out.row(1, y), out.row(2, y)}, W, y);
      }
    });
  }

  int threads_;
  const PreparedMap* map_ = nullptr;
};

} // namespace

std::unique_ptr<Backend> make_cpu_backend(int threads) {
  return std::make_unique<CpuBackend>(threads);
}

} // namespace vitrail
