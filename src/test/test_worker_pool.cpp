#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "lamarck_core/worker_pool.hpp"

namespace {

TEST(WorkerPool, EveryIndexRunsExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    SCOPED_TRACE(threads);
    const std::size_t count = 1000;
    std::vector<std::atomic<int>> calls(count);
    lamarck::parallelFor(count, threads, [&](std::size_t k, int /*worker*/) { ++calls[k]; });
    for (std::size_t k = 0; k < count; ++k) {
      EXPECT_EQ(calls[k].load(), 1) << "index " << k;
    }
  }
}

TEST(WorkerPool, WorkerIndicesAreInRangeAndNeverOverlap) {
  const std::size_t count = 200;
  const int threads = 4;
  const int workers = lamarck::workerCount(count, threads);
  ASSERT_EQ(workers, 4);
  std::vector<std::atomic<int>> busy(static_cast<std::size_t>(workers));
  std::atomic<bool> out_of_range{false};
  std::atomic<bool> overlap{false};
  std::mutex seen_mutex;
  std::set<std::thread::id> threads_of_worker_0;
  lamarck::parallelFor(count, threads, [&](std::size_t /*k*/, int worker) {
    if (worker < 0 || worker >= workers) {
      out_of_range = true;
      return;
    }
    if (++busy[static_cast<std::size_t>(worker)] != 1) {
      overlap = true;
    }
    if (worker == 0) {
      const std::lock_guard<std::mutex> lock(seen_mutex);
      threads_of_worker_0.insert(std::this_thread::get_id());
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
    --busy[static_cast<std::size_t>(worker)];
  });
  EXPECT_FALSE(out_of_range);
  EXPECT_FALSE(overlap);
  // Worker 0 is the calling thread.
  EXPECT_EQ(threads_of_worker_0, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(WorkerPool, OneWorkerRunsInTheCallingThreadInOrder) {
  std::vector<std::size_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  lamarck::parallelFor(5, 1, [&](std::size_t k, int worker) {
    EXPECT_EQ(worker, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(k);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(WorkerPool, ThreadsAreClamped) {
  EXPECT_EQ(lamarck::workerCount(3, 8), 3);  // no more workers than items
  EXPECT_EQ(lamarck::workerCount(100, 2), 2);
  EXPECT_EQ(lamarck::workerCount(0, 4), 0);
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  EXPECT_EQ(lamarck::workerCount(1000, 0), std::min(1000, cores));  // 0 and below: the machine's cores
  EXPECT_EQ(lamarck::workerCount(1000, -3), std::min(1000, cores));
  EXPECT_EQ(lamarck::workerCount(1, 0), 1);

  std::atomic<int> highest{-1};
  lamarck::parallelFor(3, 8, [&](std::size_t /*k*/, int worker) {
    int seen = highest.load();
    while (worker > seen && !highest.compare_exchange_weak(seen, worker)) {
    }
  });
  EXPECT_LT(highest.load(), 3);
}

TEST(WorkerPool, NoItemsCallNothing) {
  for (int threads : {-1, 0, 1, 4}) {
    bool called = false;
    lamarck::parallelFor(0, threads, [&](std::size_t /*k*/, int /*worker*/) { called = true; });
    EXPECT_FALSE(called);
  }
}

TEST(WorkerPool, AnExceptionIsRethrownAfterEveryWorkerStopped) {
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(threads);
    std::atomic<int> running{0};
    std::atomic<std::size_t> calls{0};
    const std::size_t count = 10000;
    try {
      lamarck::parallelFor(count, threads, [&](std::size_t k, int /*worker*/) {
        ++running;
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(20));
        --running;
        if (k == 7) {
          throw std::runtime_error("item 7");
        }
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 7");
      EXPECT_EQ(running.load(), 0);  // every worker had stopped
    }
    // The workers take no new index once an item has thrown.
    EXPECT_LT(calls.load(), count);
  }
}

TEST(WorkerPool, TheFirstExceptionWins) {
  // Every item throws; one worker: the first item's exception is the one rethrown.
  try {
    lamarck::parallelFor(5, 1, [](std::size_t k, int /*worker*/) { throw std::runtime_error(std::to_string(k)); });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "0");
  }
  // Several workers: one exception, from one of the items that threw.
  try {
    lamarck::parallelFor(50, 4, [](std::size_t k, int /*worker*/) {
      if (k % 2 == 1) {
        throw std::invalid_argument("odd");
      }
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "odd");
  }
}

TEST(WorkerPool, ResultsStoredByIndexDoNotDependOnThreads) {
  const auto compute = [](int threads) {
    std::vector<double> results(500);
    lamarck::parallelFor(results.size(), threads, [&](std::size_t k, int /*worker*/) {
      double x = static_cast<double>(k);
      for (int i = 0; i < 100; ++i) {
        x = x * 0.5 + 1.0 / (1.0 + x);
      }
      results[k] = x;
    });
    return results;
  };
  const std::vector<double> one = compute(1);
  EXPECT_EQ(compute(2), one);
  EXPECT_EQ(compute(7), one);
}

}  // namespace
