#pragma once
// A fixed set of worker threads that run one job at a time over contiguous chunks of
// an index range. Chunk t of T always covers [n t / T, n (t+1) / T), so each chunk's
// output (and so the result) never depends on which thread ran it or when.
// A step runs about ten short jobs back to back, and waking a blocked thread takes
// 0.1 ms on a VM: between jobs the workers (and the caller waiting for them) spin
// for a while before they block.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sidestep {

class ThreadPool {
 public:
  // fn(chunk, begin, end) for one chunk of [0, n).
  using ChunkFn = std::function<void(int, std::size_t, std::size_t)>;

  explicit ThreadPool(int threads);  // threads >= 1; the caller runs chunk 0 itself
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return threads_; }

  // Split [0, n) into chunks(n) chunks and run fn on each; returns when all are done.
  // Ranges shorter than min_chunk per thread run as fewer chunks.
  void for_chunks(std::size_t n, const ChunkFn& fn, std::size_t min_chunk = 1024);

  // How many chunks for_chunks(n, ..., min_chunk) uses: 1 to size().
  int chunks(std::size_t n, std::size_t min_chunk = 1024) const;

 private:
  void work(int id);

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const ChunkFn* job_ = nullptr;
  std::size_t n_ = 0;
  int job_chunks_ = 0;
  std::atomic<unsigned long> generation_{0};  // counts jobs; written under mutex_
  std::atomic<int> pending_{0};               // chunks of the job not done yet
  std::atomic<bool> stop_{false};
};

// Chunk t of T over [0, n): [n t / T, n (t+1) / T).
inline std::size_t chunk_begin(std::size_t n, int t, int chunks) {
  return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(chunks);
}

// How many chunks for_chunks(pool, n, min_chunk, ...) uses; 1 without a pool.
inline int chunk_count(const ThreadPool* pool, std::size_t n, std::size_t min_chunk) {
  return pool ? pool->chunks(n, min_chunk) : 1;
}

// fn(chunk, begin, end) over [0, n): on the pool's threads when it splits n into
// several chunks, else at once on the calling thread (pool may be null).
template <class Fn>
void for_chunks(ThreadPool* pool, std::size_t n, std::size_t min_chunk, const Fn& fn) {
  if (chunk_count(pool, n, min_chunk) > 1) pool->for_chunks(n, fn, min_chunk);
  else fn(0, std::size_t{0}, n);
}

}  // namespace sidestep
