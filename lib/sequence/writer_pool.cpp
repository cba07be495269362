#include "sequence/writer_pool.hpp"

#include "core/timing.hpp"

namespace vitrail {

WriterPool::WriterPool(int workers, std::size_t capacity, WriteOptions options)
    : capacity_(capacity), options_(std::move(options)) {
  for (int k = 0; k < workers; ++k) threads_.emplace_back([this] { loop(); });
}

WriterPool::~WriterPool() { finish(); }

bool WriterPool::push(WriteJob job) {
  std::unique_lock<std::mutex> lock(m_);
  space_.wait(lock, [&] { return queue_.size() < capacity_ || failed_; });
  if (failed_) return false;
  queue_.push_back(std::move(job));
  work_.notify_one();
  return true;
}

void WriterPool::finish() {
  {
    std::lock_guard<std::mutex> lock(m_);
    closing_ = true;
  }
  work_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

std::vector<std::pair<int, double>> WriterPool::take_done() {
  std::lock_guard<std::mutex> lock(m_);
  std::vector<std::pair<int, double>> out;
  out.swap(done_);
  return out;
}

std::optional<Error> WriterPool::error() {
  std::lock_guard<std::mutex> lock(m_);
  return error_;
}

void WriterPool::loop() {
  for (;;) {
    WriteJob job;
    {
      std::unique_lock<std::mutex> lock(m_);
      work_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      space_.notify_one();
    }
    WriteOptions o = options_;
    o.metadata = std::move(job.metadata);
    o.encode.threads = 1; // each writer is one thread; several frames are written at once
    // The floor and scene first, then the frame, all renamed into place at the end, the
    // frame last: a frame that --resume finds complete has its floor and scene too.
    PendingFiles pending;
    Status s;
    for (const ExtraImage& e : job.extras) {
      WriteOptions eo = o;
      eo.format = e.format;
      eo.defer_commit = &pending;
      s = write_output(e.image, e.path, eo);
      if (!s.ok()) break;
    }
    if (s.ok()) {
      if (!job.extras.empty()) o.defer_commit = &pending;
      s = write_output(job.image, job.frame->path, o);
    }
    if (s.ok()) s = commit_all(pending);
    std::lock_guard<std::mutex> lock(m_);
    if (!s.ok()) {
      if (!error_) error_ = s.error();
      failed_ = true;
      space_.notify_all();
    } else {
      done_.emplace_back(job.frame->index, ms_since(job.started));
    }
  }
}

} // namespace vitrail
