// The only place where vitrail's own loops meet threads.  Kernels are written per row span;
// this splits an image's rows into fixed-size blocks and hands them to worker threads.
// Blocks never split a row, so every pixel runs the same instructions whatever the thread
// count is, and outputs are byte-identical across --threads values.
#pragma once

#include <functional>

namespace vitrail {

// Number of threads to use for a --threads value (0 = all hardware threads).
int resolve_threads(int requested);

// Calls body(y0, y1) for consecutive row ranges covering [0, rows), on up to `threads`
// threads (the calling thread included).  Rows are handed out in blocks of `block` rows.
void parallel_rows(int rows, int threads, const std::function<void(int, int)>& body,
                   int block = 16);

} // namespace vitrail
