#include "core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace vitrail {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallel_rows(int rows, int threads, const std::function<void(int, int)>& body,
                   int block) {
  if (rows <= 0) return;
  block = std::max(1, block);
  const int blocks = (rows + block - 1) / block;
  const int workers = std::clamp(resolve_threads(threads), 1, blocks);
  if (workers == 1) {
    body(0, rows);
    return;
  }
  // Dynamic hand-out of blocks: balances uneven rows (lead is cheaper than glass) and
  // leaves results independent of which thread ran which block.
  std::atomic<int> next{0};
  auto work = [&] {
    for (int b = next.fetch_add(1); b < blocks; b = next.fetch_add(1)) {
      const int y0 = b * block;
      body(y0, std::min(rows, y0 + block));
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

} // namespace vitrail
