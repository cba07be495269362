// The CPU kernel of the paper model: one span of one row.  It knows nothing of threads,
// tiles or files; CpuBackend decides which rows run where.
#pragma once

#include "model/paper_model.hpp"
#include "relight/prepared_map.hpp"

namespace vitrail {

struct RowIn {
  const float* p[prepared_channel_count]; // the prepared planes, at the row's first pixel
};
struct RowOut {
  float* r;
  float* g;
  float* b;
};

// Pixels [x0, x1) of row y.
void paper_kernel_row(const RowIn& in, const RowOut& out, int x0, int x1, int y,
                      const FrameConstants& frame);

} // namespace vitrail
