// The memory-bandwidth floor of a relight: one pass over the 9 prepared planes of a map that
// reads every byte the kernels read and writes every byte they write (3 planes), with the
// same row blocks and threads, and no arithmetic to speak of.  The kernels are measured
// against it (relight_bench, kernel_speed_check).
#pragma once

#include "core/planes.hpp"
#include "model/paper_model.hpp"
#include "relight/prepared_map.hpp"

namespace vitrail::bench {

void bandwidth_floor(const PreparedMap& map, LinearRGB& out, int threads);

// The paper model's arithmetic without SIMD: the shared per-pixel function (model/paper_model.hpp)
// in a plain loop that GCC is told not to vectorise, over the same rows and threads.  A
// compute-bound baseline for a compute-bound kernel: on a machine whose memory a neighbour
// shares, the bandwidth floor slows more than the kernel does and their ratio halves (3.8x on
// a quiet day, 1.7x on a busy one, 2026-12-21), while the kernel's ratio to this stays put.
void scalar_paper_pass(const PreparedMap& map, const FrameConstants& frame, LinearRGB& out, int threads);

} // namespace vitrail::bench
