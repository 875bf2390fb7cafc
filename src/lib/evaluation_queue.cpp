#include "lamarck_core/evaluation_queue.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace lamarck {

EvaluationQueue::EvaluationQueue(int threads) {
  const int count = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (int t = 0; t < count; ++t) {
    workers_.emplace_back([this]() { work(); });
  }
}

EvaluationQueue::~EvaluationQueue() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  queued_.notify_all();
  for (auto& worker : workers_) {
    worker.join();
  }
}

std::vector<EvaluationResult> EvaluationQueue::evaluate(std::shared_ptr<const Simulator> simulator,
                                                        const std::vector<std::vector<double>>& batch,
                                                        const TaskConfig& task, double motion_rate) {
  const std::string problem = simulator->checkBatch(batch, task, motion_rate);
  if (!problem.empty()) {
    throw std::invalid_argument(problem);
  }
  auto request = std::make_shared<Request>();
  request->simulator = std::move(simulator);
  request->batch = &batch;
  request->task = task;
  request->motion_rate = motion_rate;
  request->results.resize(batch.size());
  request->remaining = batch.size();
  std::unique_lock<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    items_.push_back(Item{request, k});
  }
  queued_.notify_all();
  done_.wait(lock, [&request]() { return request->remaining == 0; });
  if (request->error) {
    std::rethrow_exception(request->error);
  }
  return std::move(request->results);
}

void EvaluationQueue::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    queued_.wait(lock, [this]() { return stopping_ || !items_.empty(); });
    if (items_.empty()) {
      return;  // stopping, and nothing left
    }
    const Item item = items_.front();
    items_.pop_front();
    lock.unlock();
    Request& r = *item.request;
    EvaluationResult result;
    std::exception_ptr error;
    try {
      result = r.simulator->evaluateOne((*r.batch)[item.index], r.task, nullptr, 0.0, r.motion_rate);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    r.results[item.index] = std::move(result);
    if (error && !r.error) {
      r.error = error;
    }
    if (--r.remaining == 0) {
      done_.notify_all();
    }
  }
}

}  // namespace lamarck
