// Work pulled by free servers, with deadlines and fail-over: the splitting and fault logic of
// the learner (pieces of a RevDE batch over sim servers) and of the evolver (newborns over
// learners), kept free of ROS so that it is tested with servers made of plain functions.
//
// A batch of jobs is handed out in pieces: whenever a server has a free call slot, it takes the
// next `jobs_per_call` jobs (for a sim server: as many vectors as it has threads), so a slow or
// busy server holds back only its own piece. Every call has a deadline, `deadline_factor` times
// its expected duration from the measured time per job (never below `deadline_floor`). A piece
// whose server fails or misses its deadline goes back to the front of the queue at once, for
// the next free server; the server is set aside and probed in the background until it answers
// again. Calls go to the servers in turn, one each while they have free slots, so that work
// spreads over them. A server that queues calls of its own (a learner serving fewer requests at
// once than it is sent) can say when it starts a call's work and that it is alive: the deadline
// then runs from the start, and a call waiting in its queue is given up only when the server falls
// silent. With no server left, the batch waits (and says so through the log callback). Results
// are stored by job, so they never depend on which server answered, and the first answer for a
// job wins (a late answer from a server that missed its deadline is just as good).
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace lamarck {

/// The clock of the dispatcher's deadlines, and of what servers report of their calls.
using DispatchClock = std::chrono::steady_clock;

/// Thrown by a server call for a request that is bad in itself: every server would refuse it,
/// so the batch fails with this message instead of trying elsewhere.
class RejectedWork : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a server call when the server computes something other than what was asked (e.g.
/// other settings): it is set aside for good and never probed back.
class IncompatibleServer : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DispatchSettings {
  double deadline_factor = 4.0;   ///< a call's deadline: this many times its expected duration
  double deadline_floor = 10.0;   ///< s: no call's deadline is shorter
  double first_deadline = 600.0;  ///< s: the deadline until three calls have been timed
  double probe_period = 1.0;      ///< s between two probes of a server set aside
  double log_period = 30.0;       ///< s between two "waiting for a server" lines
  int max_in_flight = 0;          ///< calls open at once over all servers; 0: only the servers' own limits
  /// s: a server that reports it is alive (Server::last_heard) and is not heard from for this
  /// long misses the deadlines of all its calls, started or waiting in its queue.
  double silence_limit = 60.0;
};

/// How a server call ended.
enum class CallOutcome : std::uint8_t {
  kDone,          ///< one result per job
  kFailed,        ///< a fault of the server (or a wrong number of results): set aside and probed
  kRejected,      ///< the work is bad in itself (RejectedWork): the batch fails
  kIncompatible,  ///< the server computes something other than asked: set aside for good
};

/// The measured time one job takes on one of a server's call slots, over the recent calls, and
/// the deadlines that follow from it. Not thread-safe: the dispatcher calls it under its lock.
class CallTimes {
 public:
  explicit CallTimes(const DispatchSettings& settings) : settings_(settings) {}
  /// A call of `jobs` jobs to a server taking `jobs_per_call` at once took `seconds`.
  void record(double seconds, std::size_t jobs, int jobs_per_call);
  /// The slowest time per job of the recent calls (0 before any): jobs differ (a learning of a
  /// body without hinges ends at once), and a deadline must hold for the slow ones.
  double secondsPerJob() const;
  /// Seconds a call of `jobs` jobs may take: first_deadline until enough calls were timed.
  double deadlineFor(std::size_t jobs, int jobs_per_call) const;

 private:
  static constexpr std::size_t kRecentCalls = 16;
  // Calls timed before the measured time replaces first_deadline: one quick job (a learning of
  // a body without hinges) alone says little about the others.
  static constexpr std::size_t kMinimumTimedCalls = 3;
  DispatchSettings settings_;
  std::deque<double> recent_seconds_;  // per job, of the last kRecentCalls calls
};

/// A batch's results, one per job in order, and how many of them each server computed.
template <typename Result>
struct BatchResults {
  std::vector<Result> results;
  std::vector<long> jobs_by_server;  ///< in the order of the servers
};

/// What a server did so far (over all batches) and how it stands.
struct ServerReport {
  std::string name;
  long jobs_done = 0;  ///< jobs whose result came from this server
  int failures = 0;    ///< calls that failed or missed their deadline
  bool aside = false;  ///< set aside, being probed
  bool incompatible = false;
};

template <typename Job, typename Result>
class WorkDispatcher {
 public:
  struct Server {
    std::string name;
    int jobs_per_call = 1;     ///< jobs in one call (a sim server: its threads)
    int concurrent_calls = 1;  ///< calls it takes at once
    /// Computes one result per job, in order; throws on failure (RejectedWork,
    /// IncompatibleServer, or anything else for a fault of the server). May block.
    std::function<std::vector<Result>(const std::vector<Job>&)> call;
    /// True when the server answers again. May block (then it stays aside).
    std::function<bool()> probe;
    /// Optional, for a server that queues calls it cannot start yet: when it began the work of
    /// a call's jobs, none while they wait in its queue. The call's deadline then runs from that
    /// moment. Asked under the dispatcher's lock: it must return at once.
    std::function<std::optional<DispatchClock::time_point>(const std::vector<Job>&)> started;
    /// Optional: when the server last showed it is alive, none before it ever did. Once heard
    /// from, a call waiting in its queue has no deadline but the server's silence. Asked under
    /// the dispatcher's lock: it must return at once.
    std::function<std::optional<DispatchClock::time_point>()> last_heard;
  };
  using Log = std::function<void(const std::string&)>;

  /// What run() calls back, in its own thread and outside the dispatcher's lock.
  struct Hooks {
    /// As each job's result comes (once per job).
    std::function<void(std::size_t job, const Result& result)> on_done;
    /// At least once a second while the batch runs (e.g. for progress lines).
    std::function<void()> on_tick;
    /// The batch stops (run() throws) when this turns false.
    std::function<bool()> keep_going;
  };

  WorkDispatcher(std::vector<Server> servers, DispatchSettings settings, Log log = nullptr)
      : state_(std::make_shared<State>(settings)) {
    if (servers.empty()) {
      throw std::invalid_argument("the dispatcher needs at least one server");
    }
    for (auto& s : servers) {
      if (s.jobs_per_call < 1 || s.concurrent_calls < 1 || !s.call) {
        throw std::invalid_argument("server " + s.name + ": jobs_per_call and concurrent_calls must be >= 1");
      }
      ServerState server;
      server.server = std::move(s);
      state_->servers.push_back(std::move(server));
    }
    state_->log = std::move(log);
  }

  WorkDispatcher(const WorkDispatcher&) = delete;
  WorkDispatcher& operator=(const WorkDispatcher&) = delete;

  /// Computes every job's result. Several threads may run batches at once; they share the
  /// servers. Throws RejectedWork when a server refused a job as bad, IncompatibleServer when
  /// every server is incompatible, std::runtime_error when `keep_going` turns false.
  BatchResults<Result> run(const std::vector<Job>& jobs, const Hooks& hooks = Hooks()) {
    auto batch = std::make_shared<Batch>(jobs, state_->servers.size());
    const std::shared_ptr<State> state = state_;
    std::unique_lock<std::mutex> lock(state->mutex);
    Clock::time_point last_log = Clock::now();
    bool waiting = false;  // no server was available at the last look
    while (true) {
      // Hand the finished jobs to the caller, outside the lock.
      while (!batch->finished.empty()) {
        const std::size_t job = batch->finished.front();
        batch->finished.pop_front();
        if (hooks.on_done) {
          lock.unlock();
          hooks.on_done(job, *batch->results[job]);
          lock.lock();
        }
      }
      if (hooks.on_tick) {
        lock.unlock();
        hooks.on_tick();
        lock.lock();
      }
      if (!batch->rejection.empty()) {
        throw RejectedWork(batch->rejection);
      }
      if (batch->done == jobs.size()) {
        break;
      }
      if (hooks.keep_going && !hooks.keep_going()) {
        throw std::runtime_error("stopped with " + std::to_string(jobs.size() - batch->done) + " jobs left");
      }
      const Clock::time_point now = Clock::now();
      expireCalls(*state, now);
      startProbes(state, now);
      dispatch(state, batch, now);
      const bool any_usable = std::any_of(state->servers.begin(), state->servers.end(),
                                          [](const ServerState& s) { return !s.incompatible; });
      if (!any_usable) {
        std::string reasons;
        for (const ServerState& s : state->servers) {
          reasons += (reasons.empty() ? "" : "; ") + s.server.name + ": " + s.reason;
        }
        throw IncompatibleServer("no usable server, every one computes something other than asked (" + reasons + ")");
      }
      Clock::time_point wake = nextWakeUp(*state, now);
      if (!batch->pending.empty() && noServerAvailable(*state)) {
        if (!waiting || secondsBetween(last_log, now) >= state->settings.log_period) {
          last_log = now;
          say(*state, "no server answers: waiting, " + std::to_string(jobs.size() - batch->done) + " jobs left");
        }
        waiting = true;
        wake = std::min(wake, last_log + seconds(state->settings.log_period));
      } else {
        waiting = false;
      }
      state->changed.wait_until(lock, wake);
    }
    BatchResults<Result> done;
    done.jobs_by_server = batch->by_server;
    done.results.reserve(jobs.size());
    for (auto& r : batch->results) {
      done.results.push_back(std::move(*r));
    }
    return done;
  }

  std::vector<ServerReport> reports() const {
    const std::lock_guard<std::mutex> lock(state_->mutex);
    std::vector<ServerReport> out;
    for (const ServerState& s : state_->servers) {
      out.push_back(ServerReport{s.server.name, s.jobs_done, s.failures, s.aside, s.incompatible});
    }
    return out;
  }

  /// Waits until no call or probe of the dispatcher is running any more (calls past their
  /// deadline and probes go on in threads of their own after run() returns), at most `timeout`
  /// seconds. True when none is left. A node calls it before it shuts its middleware down, so
  /// that no call is inside it then.
  bool waitForCalls(double timeout) const {
    std::unique_lock<std::mutex> lock(state_->mutex);
    return state_->changed.wait_for(lock, std::chrono::duration<double>(timeout),
                                    [this]() { return state_->threads == 0; });
  }

  /// The measured seconds one job takes on one of a server's slots (0 before any call).
  double secondsPerJob() const {
    const std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->times.secondsPerJob();
  }

 private:
  using Clock = DispatchClock;

  struct ServerState {
    Server server;
    int busy = 0;  // open calls, including ones past their deadline
    bool aside = false;
    bool incompatible = false;
    std::string reason;  // why it is incompatible
    bool probing = false;
    Clock::time_point next_probe{};
    long jobs_done = 0;
    int failures = 0;
    std::optional<Clock::time_point> last_heard;  // from Server::last_heard
  };

  struct Batch;

  struct Call {
    std::shared_ptr<Batch> batch;
    std::size_t server = 0;
    std::vector<std::size_t> jobs;
    Clock::time_point started;                    // sent
    std::optional<Clock::time_point> work_began;  // from Server::started
    bool expired = false;
  };

  struct Batch {
    Batch(const std::vector<Job>& j, std::size_t servers)
        : jobs(j), results(j.size()), live(j.size(), 0), queued(j.size(), true), by_server(servers, 0) {
      for (std::size_t k = 0; k < j.size(); ++k) {
        pending.push_back(k);
      }
    }
    std::vector<Job> jobs;
    std::vector<std::optional<Result>> results;
    std::vector<int> live;     // open calls holding the job that have not missed their deadline
    std::vector<bool> queued;  // in `pending`
    std::deque<std::size_t> pending;
    std::deque<std::size_t> finished;  // done, not yet handed to on_done
    std::vector<long> by_server;       // jobs each server did
    std::size_t done = 0;
    std::string rejection;
  };

  struct State {
    explicit State(const DispatchSettings& s) : settings(s), times(s) {}
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<ServerState> servers;
    std::vector<std::shared_ptr<Call>> calls;  // open calls of every batch
    DispatchSettings settings;
    Log log;
    CallTimes times;
    std::size_t threads = 0;  // call and probe threads still running
  };

  /// When a call misses its deadline, and in what words; none while it waits in the queue of a
  /// server that is heard from. From what is measured now: calls already open get the benefit of
  /// later measurements too.
  struct Deadline {
    Clock::time_point at;
    std::string why;
  };
  static std::optional<Deadline> deadlineOf(const State& state, const Call& call) {
    const ServerState& s = state.servers[call.server];
    const double allowed = state.times.deadlineFor(call.jobs.size(), s.server.jobs_per_call);
    const auto within = [allowed](Clock::time_point from) {
      return Deadline{from + seconds(allowed), "no answer within its deadline of " + std::to_string(allowed) + " s"};
    };
    if (!s.server.started || !s.last_heard) {
      return within(call.work_began.value_or(call.started));  // what the server says of its queue is unknown
    }
    const Deadline silent{std::max(*s.last_heard, call.started) + seconds(state.settings.silence_limit),
                          "not heard from for " + std::to_string(state.settings.silence_limit) + " s"};
    if (!call.work_began) {
      return silent;
    }
    const Deadline work = within(*call.work_began);
    return work.at < silent.at ? work : silent;
  }

  /// Asks the servers that can say it whether they have started the work of their open calls,
  /// and when they were last heard from.
  static void observe(State& state) {
    for (ServerState& s : state.servers) {
      if (s.server.last_heard) {
        s.last_heard = s.server.last_heard();
      }
    }
    for (const auto& call : state.calls) {
      observeCall(state, *call);
    }
  }

  static void observeCall(const State& state, Call& call) {
    const Server& server = state.servers[call.server].server;
    if (call.work_began || call.expired || !server.started) {
      return;
    }
    std::vector<Job> work;
    for (std::size_t job : call.jobs) {
      work.push_back(call.batch->jobs[job]);
    }
    if (const std::optional<Clock::time_point> began = server.started(work)) {
      call.work_began = std::max(*began, call.started);
    }
  }

  static double secondsBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  static void say(const State& state, const std::string& text) {
    if (state.log) {
      state.log(text);
    }
  }

  static bool noServerAvailable(const State& state) {
    return std::none_of(state.servers.begin(), state.servers.end(),
                        [](const ServerState& s) { return !s.aside && !s.incompatible; });
  }

  /// Puts a job back at the front of the queue unless it is done, queued or still held by a
  /// call within its deadline.
  static void requeue(Batch& batch, std::size_t job) {
    if (!batch.results[job] && !batch.queued[job] && batch.live[job] == 0) {
      batch.pending.push_front(job);
      batch.queued[job] = true;
    }
  }

  static void requeueAll(Batch& batch, const std::vector<std::size_t>& jobs) {
    for (std::size_t job : jobs) {
      requeue(batch, job);
    }
  }

  static void setAside(State& state, std::size_t server, const std::string& why) {
    ServerState& s = state.servers[server];
    ++s.failures;
    if (!s.aside && !s.incompatible) {
      say(state, s.server.name + " set aside: " + why);
    }
    s.aside = true;
    s.next_probe = Clock::now() + seconds(state.settings.probe_period);
  }

  static void expireCalls(State& state, Clock::time_point now) {
    observe(state);
    for (const auto& call : state.calls) {
      if (call->expired) {
        continue;
      }
      const std::optional<Deadline> deadline = deadlineOf(state, *call);
      if (!deadline || now < deadline->at) {
        continue;
      }
      call->expired = true;
      for (std::size_t job : call->jobs) {
        --call->batch->live[job];
        requeue(*call->batch, job);
      }
      setAside(state, call->server, deadline->why);
    }
  }

  static void startProbes(const std::shared_ptr<State>& state, Clock::time_point now) {
    for (std::size_t i = 0; i < state->servers.size(); ++i) {
      ServerState& s = state->servers[i];
      if (!s.aside || s.incompatible || s.probing || now < s.next_probe) {
        continue;
      }
      if (!s.server.probe) {
        s.aside = false;  // nothing to probe with: try it again with work
        continue;
      }
      s.probing = true;
      ++state->threads;
      std::thread([state, i, probe = s.server.probe]() {
        bool answers = false;
        try {
          answers = probe();
        } catch (const std::exception&) {
          answers = false;
        }
        const std::lock_guard<std::mutex> lock(state->mutex);
        ServerState& server = state->servers[i];
        server.probing = false;
        if (answers && server.aside && !server.incompatible) {
          server.aside = false;
          say(*state, server.server.name + " answers again");
        } else {
          server.next_probe = Clock::now() + seconds(state->settings.probe_period);
        }
        --state->threads;
        state->changed.notify_all();
      }).detach();
    }
  }

  static bool takesACall(const State& state, const ServerState& s) {
    return !s.aside && !s.incompatible && s.busy < s.server.concurrent_calls &&
           (state.settings.max_in_flight <= 0 || static_cast<int>(state.calls.size()) < state.settings.max_in_flight);
  }

  /// Hands out the pending jobs, a call to each server with a free slot in turn.
  static void dispatch(const std::shared_ptr<State>& state, const std::shared_ptr<Batch>& batch,
                       Clock::time_point now) {
    bool handed = true;
    while (handed && !batch->pending.empty()) {
      handed = false;
      for (std::size_t i = 0; i < state->servers.size() && !batch->pending.empty(); ++i) {
        if (takesACall(*state, state->servers[i])) {
          startCall(state, batch, i, now);
          handed = true;
        }
      }
    }
  }

  static void startCall(const std::shared_ptr<State>& state, const std::shared_ptr<Batch>& batch, std::size_t i,
                        Clock::time_point now) {
    ServerState& s = state->servers[i];
    auto call = std::make_shared<Call>();
    call->batch = batch;
    call->server = i;
    while (!batch->pending.empty() && static_cast<int>(call->jobs.size()) < s.server.jobs_per_call) {
      const std::size_t job = batch->pending.front();
      batch->pending.pop_front();
      batch->queued[job] = false;
      ++batch->live[job];
      call->jobs.push_back(job);
    }
    call->started = now;
    ++s.busy;
    state->calls.push_back(call);
    std::vector<Job> work;
    work.reserve(call->jobs.size());
    for (std::size_t job : call->jobs) {
      work.push_back(batch->jobs[job]);
    }
    ++state->threads;
    std::thread([state, call, work = std::move(work), fn = s.server.call]() {
      std::vector<Result> results;
      CallOutcome outcome = CallOutcome::kDone;
      std::string failure;
      try {
        results = fn(work);
        if (results.size() != work.size()) {
          outcome = CallOutcome::kFailed;
          failure =
              "answered " + std::to_string(results.size()) + " results for " + std::to_string(work.size()) + " jobs";
        }
      } catch (const RejectedWork& e) {
        outcome = CallOutcome::kRejected;
        failure = e.what();
      } catch (const IncompatibleServer& e) {
        outcome = CallOutcome::kIncompatible;
        failure = e.what();
      } catch (const std::exception& e) {
        outcome = CallOutcome::kFailed;
        failure = e.what();
      }
      finishCall(*state, call, std::move(results), outcome, failure);
    }).detach();
  }

  static void finishCall(State& state, const std::shared_ptr<Call>& call, std::vector<Result> results,
                         CallOutcome outcome, const std::string& failure) {
    const std::lock_guard<std::mutex> lock(state.mutex);
    const Clock::time_point now = Clock::now();
    ServerState& s = state.servers[call->server];
    --s.busy;
    state.calls.erase(std::find(state.calls.begin(), state.calls.end(), call));
    Batch& batch = *call->batch;
    if (!call->expired) {
      for (std::size_t job : call->jobs) {
        --batch.live[job];
      }
    }
    switch (outcome) {
      case CallOutcome::kDone:
        if (!call->expired) {
          // Timed from the start of its work where the server says it (a wait in its queue is
          // not the work's time).
          observeCall(state, *call);
          state.times.record(secondsBetween(call->work_began.value_or(call->started), now), call->jobs.size(),
                             s.server.jobs_per_call);
        }
        for (std::size_t k = 0; k < call->jobs.size(); ++k) {
          const std::size_t job = call->jobs[k];
          if (!batch.results[job]) {
            batch.results[job] = std::move(results[k]);
            ++batch.done;
            ++s.jobs_done;
            ++batch.by_server[call->server];
            batch.finished.push_back(job);
          }
        }
        break;
      case CallOutcome::kRejected:
        batch.rejection = s.server.name + " refused the work: " + failure;
        break;
      case CallOutcome::kIncompatible:
        if (!s.incompatible) {
          say(state, s.server.name + " set aside for good: " + failure);
        }
        s.incompatible = true;
        s.reason = failure;
        requeueAll(batch, call->jobs);
        break;
      case CallOutcome::kFailed:
        if (!call->expired) {
          setAside(state, call->server, failure);
        }
        requeueAll(batch, call->jobs);
        break;
    }
    --state.threads;  // the call's thread ends with this
    state.changed.notify_all();
  }

  static Clock::time_point nextWakeUp(const State& state, Clock::time_point now) {
    Clock::time_point wake = now + std::chrono::seconds(1);
    for (const auto& call : state.calls) {
      if (!call->expired) {
        if (const std::optional<Deadline> deadline = deadlineOf(state, *call)) {
          wake = std::min(wake, deadline->at);
        }
      }
    }
    for (const ServerState& s : state.servers) {
      if (s.aside && !s.probing && !s.incompatible) {
        wake = std::min(wake, s.next_probe);
      }
    }
    return wake;
  }

  std::shared_ptr<State> state_;
};

}  // namespace lamarck
