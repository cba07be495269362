// The writers of a sequence: a bounded queue of rendered frames, drained by --jobs threads
// that encode and write them (PNG compression is single-threaded) while the next frame
// renders.  Each frame is committed with its floor and scene, the frame last, so that a frame
// that --resume finds complete has its side outputs too.
#pragma once

#include "core/planes.hpp"
#include "core/result.hpp"
#include "output/output_format.hpp"
#include "output/write_output.hpp"
#include "sequence/frame_plan.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace vitrail {

// A frame's other outputs (--floor, --scene), written and committed with it.
struct ExtraImage {
  std::string path;
  OutputFormat format; // from the path's own extension (room_output_format)
  LinearRGB image;
};

struct WriteJob {
  LinearRGB image;
  std::vector<ExtraImage> extras;
  const PlannedFrame* frame = nullptr;
  Attributes metadata;
  std::chrono::steady_clock::time_point started;
};

// Results come back in completion order; the caller re-orders them for --json.
class WriterPool {
public:
  WriterPool(int workers, std::size_t capacity, WriteOptions options);
  ~WriterPool();
  WriterPool(const WriterPool&) = delete;
  WriterPool& operator=(const WriterPool&) = delete;

  // Blocks while the queue is full.  Returns false once a write has failed.
  bool push(WriteJob job);
  // Waits for every queued frame to be written and the writers to end.
  void finish();
  // Frames written since the last call (index -> milliseconds from render start to file).
  std::vector<std::pair<int, double>> take_done();
  std::optional<Error> error();

private:
  void loop();

  std::size_t capacity_;
  WriteOptions options_;
  std::mutex m_;
  std::condition_variable work_, space_;
  std::deque<WriteJob> queue_;
  std::vector<std::pair<int, double>> done_;
  std::optional<Error> error_;
  bool failed_ = false, closing_ = false;
  std::vector<std::thread> threads_;
};

} // namespace vitrail
