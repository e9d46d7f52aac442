#pragma once
// Independent jobs, up to a given number at a time, each on its own thread (the caller's
// among them): the runs of `sweep`, `map` and `crowds --jobs`. A job that throws stops
// any job from starting; the exception is rethrown here once the running ones have
// finished.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sidestep {

// fn(0), fn(1), ..., fn(count - 1), started in that order, at most at_once (>= 1) at a time.
template <class Fn>
void run_at_once(std::size_t count, int at_once, const Fn& fn) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < count;) {
      try {
        fn(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(count);
      }
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(at_once, 1)), std::max<std::size_t>(count, 1));
  std::vector<std::thread> others;
  for (std::size_t t = 1; t < threads; ++t) others.emplace_back(worker);
  worker();
  for (std::thread& t : others) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace sidestep
