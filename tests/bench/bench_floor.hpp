// The memory-bandwidth floor of a relight: one pass over the 9 prepared planes of a map that
// reads every byte the kernels read and writes every byte they write (3 planes), with the
// same row blocks and threads, and no arithmetic to speak of.  The kernels are measured
// against it (relight_bench, kernel_speed_check).
#pragma once

#include "core/planes.hpp"
#include "relight/prepared_map.hpp"

namespace vitrail::bench {

void bandwidth_floor(const PreparedMap& map, LinearRGB& out, int threads);

} // namespace vitrail::bench
