#include "pilepick/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pilepick {

void forEachIndex(std::size_t count, int threads, const std::function<void(std::size_t)>& job) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n = std::min(threads > 0 ? static_cast<std::size_t>(threads) : cores, count);
  if (n <= 1) {
    for (std::size_t k = 0; k < count; ++k) job(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < n; ++t)
    pool.emplace_back([&] {
      for (std::size_t k; (k = next++) < count;) {
        try {
          job(k);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
          next = count;
        }
      }
    });
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace pilepick
