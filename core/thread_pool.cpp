#include "thread_pool.h"

#include <algorithm>

namespace sidestep {

ThreadPool::ThreadPool(int threads) : threads_(std::max(1, threads)) {
  for (int id = 1; id < threads_; ++id) workers_.emplace_back([this, id] { work(id); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int ThreadPool::chunks(std::size_t n, std::size_t min_chunk) const {
  const std::size_t most = std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk));
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), most));
}

void ThreadPool::for_chunks(std::size_t n, const ChunkFn& fn, std::size_t min_chunk) {
  const int c = chunks(n, min_chunk);
  if (c == 1) {
    fn(0, 0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn, n_ = n, job_chunks_ = c, pending_ = c - 1;
    ++generation_;
  }
  start_.notify_all();
  fn(0, 0, chunk_begin(n, 1, c));
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void ThreadPool::work(int id) {
  unsigned long seen = 0;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (id >= job_chunks_) continue;  // this job has fewer chunks than threads
    const ChunkFn* fn = job_;
    const std::size_t n = n_;
    const int c = job_chunks_;
    lock.unlock();
    (*fn)(id, chunk_begin(n, id, c), chunk_begin(n, id + 1, c));
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace sidestep
