// A sim server's simulation threads, shared by every request it serves at once: the vectors of
// all requests wait in one queue, first come first served, and each thread takes the next as
// soon as it is free. A server with several requests open (a learner keeps the next piece there
// while the current one runs) thus never waits between two pieces, nor runs more threads than
// it has.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "lamarck_core/simulator.hpp"

namespace lamarck {

class EvaluationQueue {
 public:
  /// Starts `threads` workers (the machine's cores when threads <= 0).
  explicit EvaluationQueue(int threads);
  /// Lets the workers finish what is queued, then stops them.
  ~EvaluationQueue();
  EvaluationQueue(const EvaluationQueue&) = delete;
  EvaluationQueue& operator=(const EvaluationQueue&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }

  /// Evaluates every vector of the batch on the workers and returns their results in order;
  /// several threads may call at once. Throws std::invalid_argument (from checkBatch) before
  /// queueing anything, or the first exception an evaluation threw.
  std::vector<EvaluationResult> evaluate(std::shared_ptr<const Simulator> simulator,
                                         const std::vector<std::vector<double>>& batch, const TaskConfig& task,
                                         double motion_rate = 0.0);

 private:
  struct Request {
    std::shared_ptr<const Simulator> simulator;
    const std::vector<std::vector<double>>* batch = nullptr;
    TaskConfig task;
    double motion_rate = 0.0;
    std::vector<EvaluationResult> results;
    std::size_t remaining = 0;
    std::exception_ptr error;
  };
  struct Item {
    std::shared_ptr<Request> request;
    std::size_t index = 0;
  };

  void work();

  std::mutex mutex_;
  std::condition_variable queued_;  // an item was queued, or the queue stops
  std::condition_variable done_;    // a request's last item finished
  std::deque<Item> items_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace lamarck
