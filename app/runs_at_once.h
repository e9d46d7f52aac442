#pragma once
// Independent jobs, up to a given number at a time, each on its own thread (the caller's
// among them): `crowds --jobs`. A job that throws stops any job from starting; the
// exception is rethrown here once the running ones have finished.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sidestep::app {

// fn(order[0]), fn(order[1]), ... started in that order, at most at_once (>= 1) at a time.
template <class Fn>
void run_at_once(const std::vector<std::size_t>& order, int at_once, const Fn& fn) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
      try {
        fn(order[k]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(order.size());
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(at_once, 1)),
                                                    std::max<std::size_t>(order.size(), 1));
  std::vector<std::thread> others;
  for (std::size_t t = 1; t < threads; ++t) others.emplace_back(worker);
  worker();
  for (std::thread& t : others) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace sidestep::app
