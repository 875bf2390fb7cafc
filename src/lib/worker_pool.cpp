#include "lamarck_core/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lamarck {

int workerCount(std::size_t count, int threads) {
  if (threads <= 0) {
    threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  }
  return static_cast<int>(std::min(count, static_cast<std::size_t>(threads)));
}

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t index, int worker)>& body) {
  const int workers = workerCount(count, threads);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto work = [&](int worker) {
    while (!failed.load()) {
      const std::size_t k = next++;
      if (k >= count) {
        return;
      }
      try {
        body(k, worker);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) {
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(std::max(0, workers - 1)));
  const auto joinAll = [&pool]() {
    for (auto& t : pool) {
      t.join();
    }
  };
  try {
    for (int w = 1; w < workers; ++w) {
      pool.emplace_back(work, w);
    }
  } catch (...) {
    // A thread could not be started: the ones that were stop after their current item.
    failed = true;
    joinAll();
    throw;
  }
  if (workers > 0) {
    work(0);
  }
  joinAll();
  if (error) {
    std::rethrow_exception(error);
  }
}

}  // namespace lamarck
