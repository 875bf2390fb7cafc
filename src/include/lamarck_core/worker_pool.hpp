// Independent items run over a few worker threads: every worker takes the next index from a
// shared counter until none is left, so each index runs exactly once, on one worker. A caller
// that stores each result by its index gets the same results for any number of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace lamarck {

/// The number of workers that parallelFor(count, threads, ...) runs: `threads` (the machine's
/// cores when threads <= 0), but no more than `count`; 0 for no items.
int workerCount(std::size_t count, int threads);

/// Calls body(index, worker) once for every index in [0, count), over workerCount(count, threads)
/// workers. `worker` (0 to workerCount - 1) names the worker making the call, so that the body can
/// keep per-worker state (e.g. a vector of workerCount slots); calls with the same worker never
/// overlap. Worker 0 is the calling thread, so with one worker no thread is started. When a call
/// throws, the workers take no further index; once every worker has stopped, the first exception
/// thrown is rethrown here.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t index, int worker)>& body);

}  // namespace lamarck
