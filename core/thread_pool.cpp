#include "thread_pool.h"

#include <algorithm>
#include <chrono>

namespace sidestep {

namespace {

// How long a waiting thread spins before it blocks: a few jobs' gaps, 50 us.
constexpr std::chrono::microseconds kSpin{50};

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until done() or kSpin has passed; returns done().
template <class Done>
bool spin_until(const Done& done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 0;; ++k) {
    if (done()) return true;
    relax();
    if (k % 64 == 63 && std::chrono::steady_clock::now() > until) return done();
  }
}

}  // namespace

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
    job_ = &fn, n_ = n, job_chunks_ = c;
    pending_.store(c - 1);
    generation_.fetch_add(1);
  }
  start_.notify_all();
  fn(0, 0, chunk_begin(n, 1, c));
  if (!spin_until([this] { return pending_.load(std::memory_order_acquire) == 0; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_.load() == 0; });
  }
  std::lock_guard<std::mutex> lock(mutex_);
  job_ = nullptr;
}

void ThreadPool::work(int id) {
  unsigned long seen = 0;
  for (;;) {
    spin_until([&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; });
    std::unique_lock<std::mutex> lock(mutex_);
    start_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
    if (stop_) return;
    seen = generation_.load();
    if (id >= job_chunks_) continue;  // this job has fewer chunks than threads
    const ChunkFn* fn = job_;
    const std::size_t n = n_;
    const int c = job_chunks_;
    lock.unlock();
    (*fn)(id, chunk_begin(n, id, c), chunk_begin(n, id + 1, c));
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> done_lock(mutex_);  // the caller may be about to wait
      done_.notify_one();
    }
  }
}

}  // namespace sidestep
