#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <utility>

#include "lamarck_core/work_dispatcher.hpp"

using lamarck::DispatchSettings;
using Dispatcher = lamarck::WorkDispatcher<int, long>;

namespace {

/// What the servers compute: every server the same, as sim servers do.
long square(int job) { return static_cast<long>(job) * job; }

std::vector<int> jobs(int n) {
  std::vector<int> out;
  for (int k = 0; k < n; ++k) {
    out.push_back(k);
  }
  return out;
}

std::vector<long> expected(int n) {
  std::vector<long> out;
  for (int k = 0; k < n; ++k) {
    out.push_back(square(k));
  }
  return out;
}

/// A fake server: a delay per call, and switches for faults.
struct FakeServer {
  explicit FakeServer(std::string n) : name(std::move(n)) {}
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;

  std::string name;
  std::chrono::milliseconds delay{1};
  std::atomic<bool> down{false};    // calls fail (as a killed server's do) and probes say no
  std::atomic<bool> frozen{false};  // calls and probes block until released
  std::atomic<int> fail_after{-1};  // calls after this many fail (-1: never)
  std::atomic<int> calls{0};
  std::mutex mutex;
  std::vector<std::size_t> piece_sizes;
  std::promise<void> release;
  std::shared_future<void> released{release.get_future().share()};

  std::vector<long> call(const std::vector<int>& work) {
    const int index = calls++;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      piece_sizes.push_back(work.size());
    }
    if (frozen) {
      released.wait();
    }
    if (down || (fail_after >= 0 && index >= fail_after)) {
      throw std::runtime_error(name + " is gone");
    }
    std::this_thread::sleep_for(delay);
    std::vector<long> out;
    for (int job : work) {
      out.push_back(square(job));
    }
    return out;
  }

  bool probe() {
    if (frozen) {
      released.wait();
    }
    // A killed server does not answer probes either.
    return !down && !(fail_after >= 0 && calls >= fail_after);
  }

  Dispatcher::Server server(int jobs_per_call) {
    Dispatcher::Server s;
    s.name = name;
    s.jobs_per_call = jobs_per_call;
    s.call = [this](const std::vector<int>& work) { return call(work); };
    s.probe = [this]() { return probe(); };
    return s;
  }

  ~FakeServer() {
    try {
      release.set_value();  // let blocked calls end before the server goes
    } catch (const std::future_error&) {
    }
    // Detached call and probe threads may still touch this object: wait until they are out.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
};

DispatchSettings quickSettings() {
  DispatchSettings s;
  s.first_deadline = 2.0;
  s.deadline_floor = 0.2;
  s.deadline_factor = 4.0;
  s.probe_period = 0.02;
  s.log_period = 0.05;
  return s;
}

long jobsDoneBy(const Dispatcher& d, const std::string& name) {
  for (const auto& r : d.reports()) {
    if (r.name == name) {
      return r.jobs_done;
    }
  }
  return -1;
}

lamarck::ServerReport reportOf(const Dispatcher& d, const std::string& name) {
  for (const auto& r : d.reports()) {
    if (r.name == name) {
      return r;
    }
  }
  return {};
}

}  // namespace

TEST(WorkDispatcher, EveryJobGetsItsResultInPiecesOfEachServersSize) {
  FakeServer a{"a"};
  FakeServer b{"b"};
  Dispatcher d({a.server(3), b.server(2)}, quickSettings());
  EXPECT_EQ(d.run(jobs(50)).results, expected(50));
  EXPECT_EQ(jobsDoneBy(d, "a") + jobsDoneBy(d, "b"), 50);
  EXPECT_GT(jobsDoneBy(d, "a"), 0);
  EXPECT_GT(jobsDoneBy(d, "b"), 0);
  for (std::size_t size : a.piece_sizes) {
    EXPECT_LE(size, 3U);
  }
  for (std::size_t size : b.piece_sizes) {
    EXPECT_LE(size, 2U);
  }
  EXPECT_GT(d.secondsPerJob(), 0.0);
}

TEST(WorkDispatcher, ASlowServerHoldsBackOnlyItsOwnPieces) {
  FakeServer fast{"fast"};
  FakeServer slow{"slow"};
  slow.delay = std::chrono::milliseconds(150);
  Dispatcher d({fast.server(2), slow.server(2)}, quickSettings());
  EXPECT_EQ(d.run(jobs(60)).results, expected(60));
  // Free servers pull work: the slow one gets a piece or two while the fast one does the rest.
  EXPECT_GT(jobsDoneBy(d, "fast"), 5 * jobsDoneBy(d, "slow"));
}

TEST(WorkDispatcher, AKilledServersPieceGoesElsewhereAtOnceAndTheServerIsSetAside) {
  FakeServer alive{"alive"};
  FakeServer killed{"killed"};
  killed.fail_after = 1;  // answers one call, then every call fails
  std::vector<std::string> log;
  std::mutex log_mutex;
  Dispatcher d({killed.server(4), alive.server(4)}, quickSettings(), [&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(log_mutex);
    log.push_back(line);
  });
  EXPECT_EQ(d.run(jobs(80)).results, expected(80));
  const auto report = reportOf(d, "killed");
  EXPECT_GE(report.failures, 1);
  EXPECT_TRUE(report.aside);
  EXPECT_LE(report.jobs_done, 4);
  bool said = false;
  for (const auto& line : log) {
    said = said || line.find("killed set aside: killed is gone") != std::string::npos;
  }
  EXPECT_TRUE(said);
}

TEST(WorkDispatcher, AFrozenServerMissesItsDeadlineAndItsPieceIsDoneElsewhere) {
  FakeServer alive{"alive"};
  FakeServer frozen{"frozen"};
  frozen.frozen = true;
  DispatchSettings settings = quickSettings();
  settings.first_deadline = 0.3;
  Dispatcher d({frozen.server(3), alive.server(3)}, settings);
  EXPECT_EQ(d.run(jobs(30)).results, expected(30));
  EXPECT_EQ(jobsDoneBy(d, "frozen"), 0);
  EXPECT_EQ(jobsDoneBy(d, "alive"), 30);
  EXPECT_TRUE(reportOf(d, "frozen").aside);
  EXPECT_EQ(frozen.calls, 1);  // set aside after its one piece: no more work sent to it
  // A second batch runs on the live server only, without waiting for the frozen one.
  EXPECT_EQ(d.run(jobs(12)).results, expected(12));
  EXPECT_EQ(frozen.calls, 1);
}

TEST(WorkDispatcher, CallsLeftOpenAfterABatchAreWaitedFor) {
  FakeServer alive{"alive"};
  FakeServer frozen{"frozen"};
  frozen.frozen = true;
  DispatchSettings settings = quickSettings();
  settings.first_deadline = 0.2;
  Dispatcher d({frozen.server(2), alive.server(2)}, settings);
  EXPECT_EQ(d.run(jobs(8)).results, expected(8));
  // The frozen server's call (and its probe) are still open after the batch.
  EXPECT_FALSE(d.waitForCalls(0.1));
  frozen.release.set_value();
  EXPECT_TRUE(d.waitForCalls(5.0));
}

TEST(WorkDispatcher, AServerSetAsideIsProbedAndComesBack) {
  FakeServer steady{"steady"};
  FakeServer flaky{"flaky"};
  flaky.down = true;
  Dispatcher d({flaky.server(2), steady.server(2)}, quickSettings());
  EXPECT_EQ(d.run(jobs(20)).results, expected(20));
  EXPECT_TRUE(reportOf(d, "flaky").aside);
  flaky.down = false;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  steady.delay = std::chrono::milliseconds(20);
  EXPECT_EQ(d.run(jobs(40)).results, expected(40));
  EXPECT_FALSE(reportOf(d, "flaky").aside);
  EXPECT_GT(jobsDoneBy(d, "flaky"), 0);
}

TEST(WorkDispatcher, WithNoServerLeftTheBatchWaitsAndSaysSo) {
  FakeServer only{"only"};
  only.down = true;
  std::atomic<int> waiting_lines{0};
  Dispatcher d({only.server(5)}, quickSettings(), [&](const std::string& line) {
    if (line.find("waiting") != std::string::npos) {
      ++waiting_lines;
    }
  });
  std::thread revive([&]() {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    only.down = false;
  });
  EXPECT_EQ(d.run(jobs(15)).results, expected(15));
  revive.join();
  EXPECT_GE(waiting_lines, 2);
}

TEST(WorkDispatcher, ARejectedRequestFailsTheBatchWithoutTryingElsewhere) {
  FakeServer other{"other"};
  Dispatcher::Server picky;
  picky.name = "picky";
  picky.call = [](const std::vector<int>&) -> std::vector<long> {
    throw lamarck::RejectedWork("vector 0 is too long");
  };
  Dispatcher d({picky, other.server(1)}, quickSettings());
  try {
    d.run(jobs(3));
    ADD_FAILURE() << "no exception";
  } catch (const lamarck::RejectedWork& e) {
    EXPECT_NE(std::string(e.what()).find("picky refused the work: vector 0 is too long"), std::string::npos);
  }
}

TEST(WorkDispatcher, AnIncompatibleServerIsSetAsideForGood) {
  FakeServer good{"good"};
  Dispatcher::Server other;
  other.name = "other_physics";
  other.call = [](const std::vector<int>&) -> std::vector<long> {
    throw lamarck::IncompatibleServer("it simulates other physics");
  };
  other.probe = []() { return true; };
  Dispatcher d({other, good.server(2)}, quickSettings());
  EXPECT_EQ(d.run(jobs(10)).results, expected(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(d.run(jobs(10)).results, expected(10));
  EXPECT_TRUE(reportOf(d, "other_physics").incompatible);
  EXPECT_EQ(jobsDoneBy(d, "other_physics"), 0);

  Dispatcher alone({other}, quickSettings());
  try {
    alone.run(jobs(2));
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("other_physics: it simulates other physics"), std::string::npos) << e.what();
  }
}

TEST(WorkDispatcher, ConcurrentBatchesShareTheServersAndTheCapOnCallsHolds) {
  std::atomic<int> open{0};
  std::atomic<int> most{0};
  std::vector<Dispatcher::Server> servers;
  for (int i = 0; i < 3; ++i) {
    Dispatcher::Server s;
    s.name = "s" + std::to_string(i);
    s.concurrent_calls = 4;
    s.call = [&](const std::vector<int>& work) {
      const int now = ++open;
      int seen = most;
      while (now > seen && !most.compare_exchange_weak(seen, now)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      --open;
      std::vector<long> out;
      for (int job : work) {
        out.push_back(square(job));
      }
      return out;
    };
    servers.push_back(s);
  }
  DispatchSettings settings = quickSettings();
  settings.max_in_flight = 5;
  Dispatcher d(servers, settings);
  std::vector<long> first;
  std::vector<long> second;
  std::thread other([&]() { second = d.run(jobs(70)).results; });
  first = d.run(jobs(90)).results;
  other.join();
  EXPECT_EQ(first, expected(90));
  EXPECT_EQ(second, expected(70));
  EXPECT_LE(most, 5);
  EXPECT_GE(most, 2);
}

TEST(WorkDispatcher, EachResultIsHandedOverOnceInTheCallersThread) {
  FakeServer a{"a"};
  FakeServer b{"b"};
  b.fail_after = 2;
  Dispatcher d({a.server(2), b.server(2)}, quickSettings());
  std::map<std::size_t, long> seen;
  const std::thread::id caller = std::this_thread::get_id();
  bool other_thread = false;
  int ticks = 0;
  Dispatcher::Hooks hooks;
  hooks.on_done = [&](std::size_t job, const long& result) {
    other_thread = other_thread || std::this_thread::get_id() != caller;
    EXPECT_TRUE(seen.emplace(job, result).second) << "job " << job << " handed over twice";
  };
  hooks.on_tick = [&]() { ++ticks; };
  const std::vector<long> by_server = d.run(jobs(25), hooks).jobs_by_server;
  EXPECT_FALSE(other_thread);
  EXPECT_GT(ticks, 0);
  ASSERT_EQ(by_server.size(), 2U);
  EXPECT_EQ(by_server[0] + by_server[1], 25);
  EXPECT_EQ(by_server[1], jobsDoneBy(d, "b"));
  ASSERT_EQ(seen.size(), 25U);
  for (const auto& [job, result] : seen) {
    EXPECT_EQ(result, square(static_cast<int>(job)));
  }
}

TEST(WorkDispatcher, StopsWhenToldAndRefusesBadServers) {
  FakeServer only{"only"};
  only.down = true;
  Dispatcher d({only.server(1)}, quickSettings());
  const auto start = std::chrono::steady_clock::now();
  Dispatcher::Hooks hooks;
  hooks.keep_going = [&]() { return std::chrono::steady_clock::now() - start < std::chrono::milliseconds(100); };
  EXPECT_THROW(d.run(jobs(3), hooks), std::runtime_error);
  EXPECT_THROW(Dispatcher({}, quickSettings()), std::invalid_argument);
  Dispatcher::Server bad = only.server(0);
  EXPECT_THROW(Dispatcher({bad}, quickSettings()), std::invalid_argument);
  EXPECT_EQ(Dispatcher({only.server(1)}, quickSettings()).run({}).results, std::vector<long>{});
}

TEST(WorkDispatcher, QuickJobsDoNotShortenTheDeadlinesOfSlowOnes) {
  // Like the learning of a body without hinges among real learnings: job 0 ends at once.
  Dispatcher::Server mixed;
  mixed.name = "mixed";
  mixed.concurrent_calls = 4;
  mixed.call = [](const std::vector<int>& work) {
    if (work.front() != 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
    }
    return std::vector<long>{square(work.front())};
  };
  mixed.probe = []() { return true; };
  DispatchSettings settings = quickSettings();
  settings.deadline_floor = 0.01;
  settings.deadline_factor = 2.0;
  Dispatcher d({mixed}, settings);
  EXPECT_EQ(d.run(jobs(12)).results, expected(12));
  EXPECT_EQ(reportOf(d, "mixed").failures, 0);
  EXPECT_GE(d.secondsPerJob(), 0.1);  // the slow jobs' time, not the quick one's
}

TEST(CallTimes, TheFirstDeadlineHoldsUntilThreeCallsAreTimed) {
  lamarck::DispatchSettings settings;
  settings.first_deadline = 500.0;
  settings.deadline_floor = 2.0;
  settings.deadline_factor = 4.0;
  lamarck::CallTimes times(settings);
  EXPECT_EQ(times.secondsPerJob(), 0.0);
  EXPECT_EQ(times.deadlineFor(8, 4), 500.0);
  times.record(3.0, 4, 4);  // one round of 4 jobs: 3 s a job on a slot
  times.record(1.0, 4, 4);
  EXPECT_EQ(times.deadlineFor(8, 4), 500.0);
  times.record(2.0, 4, 4);
  // The slowest recent job sets the pace: 3 s; 8 jobs on 4 slots are 2 rounds.
  EXPECT_EQ(times.secondsPerJob(), 3.0);
  EXPECT_EQ(times.deadlineFor(8, 4), 4.0 * 3.0 * 2.0);
  EXPECT_EQ(times.deadlineFor(1, 4), 4.0 * 3.0);
}

TEST(CallTimes, ADeadlineIsNeverBelowTheFloorAndOnlyRecentCallsCount) {
  lamarck::DispatchSettings settings;
  settings.deadline_floor = 10.0;
  settings.deadline_factor = 4.0;
  lamarck::CallTimes times(settings);
  times.record(90.0, 3, 1);  // 3 rounds of one job: 30 s a job
  for (int k = 0; k < 16; ++k) {
    times.record(0.3, 3, 1);  // 0.1 s a job, sixteen times: the slow call is forgotten
  }
  EXPECT_DOUBLE_EQ(times.secondsPerJob(), 0.1);
  EXPECT_EQ(times.deadlineFor(5, 1), 10.0);
  times.record(90.0, 3, 1);
  EXPECT_DOUBLE_EQ(times.deadlineFor(5, 1), 4.0 * 30.0 * 5.0);
}

namespace {

/// A server with a queue of its own, as a learner serving one request at a time: calls are
/// accepted at once and wait for its one worker. Jobs below kQuickJobs end at once, as the
/// learnings of bodies without hinges do, the others take `work`. It reports when each job's work began and that
/// it is alive, unless it is frozen (then neither its work nor its heartbeat goes on).
constexpr int kQuickJobs = 4;

struct QueueingServer {
  std::chrono::milliseconds work{80};
  std::mutex worker;  // one job at a time
  std::mutex mutex;   // the fields below
  std::map<int, lamarck::DispatchClock::time_point> began;
  std::map<int, int> computed;  // job -> how often its work was done
  std::atomic<bool> frozen{false};
  std::optional<lamarck::DispatchClock::time_point> silent_since;

  std::vector<long> call(const std::vector<int>& work_of_call) {
    const std::lock_guard<std::mutex> one_at_a_time(worker);
    while (frozen) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    {
      const std::lock_guard<std::mutex> lock(mutex);
      began[work_of_call.front()] = lamarck::DispatchClock::now();
      ++computed[work_of_call.front()];
    }
    if (work_of_call.front() >= kQuickJobs) {
      std::this_thread::sleep_for(work);
    }
    return {square(work_of_call.front())};
  }

  Dispatcher::Server server(bool reports) {
    Dispatcher::Server s;
    s.name = "queueing";
    s.concurrent_calls = 8;  // sent more than it serves at once
    s.call = [this](const std::vector<int>& w) { return call(w); };
    s.probe = []() { return true; };
    if (reports) {
      s.started = [this](const std::vector<int>& w) -> std::optional<lamarck::DispatchClock::time_point> {
        const std::lock_guard<std::mutex> lock(mutex);
        const auto found = began.find(w.front());
        if (found == began.end()) {
          return std::nullopt;
        }
        return found->second;
      };
      s.last_heard = [this]() -> std::optional<lamarck::DispatchClock::time_point> {
        const std::lock_guard<std::mutex> lock(mutex);
        if (frozen) {
          if (!silent_since) {
            silent_since = lamarck::DispatchClock::now();
          }
          return silent_since;
        }
        return lamarck::DispatchClock::now();
      };
    }
    return s;
  }

  int mostComputed() {
    const std::lock_guard<std::mutex> lock(mutex);
    int most = 0;
    for (const auto& [job, count] : computed) {
      most = std::max(most, count);
    }
    return most;
  }
};

DispatchSettings queueSettings() {
  DispatchSettings s = quickSettings();
  // Longer than a slow job's work (80 ms), shorter than the wait of the last of the four slow
  // jobs in the queue (at least 3 x 80 ms). Timed from when a call is sent, a queued job takes
  // longer than the one before it, so a deadline of 1 times the slowest time measured is missed
  // by the next queued one.
  s.first_deadline = 0.2;
  s.deadline_floor = 0.2;
  s.deadline_factor = 1.0;
  s.silence_limit = 0.3;
  return s;
}

}  // namespace

TEST(WorkDispatcher, WithoutReportsAWaitInTheServersQueueIsTakenForAFault) {
  // What the reports below prevent: the queued calls miss deadlines meant for the work alone,
  // and their jobs are sent and done again.
  QueueingServer queueing;
  Dispatcher d({queueing.server(false)}, queueSettings());
  EXPECT_EQ(d.run(jobs(8)).results, expected(8));
  EXPECT_GT(reportOf(d, "queueing").failures, 0);
  EXPECT_TRUE(d.waitForCalls(10.0));
  EXPECT_GT(queueing.mostComputed(), 1);
}

TEST(WorkDispatcher, AQueuedCallHasNoDeadlineWhileItsServerIsHeardFrom) {
  QueueingServer queueing;
  Dispatcher d({queueing.server(true)}, queueSettings());
  EXPECT_EQ(d.run(jobs(8)).results, expected(8));
  EXPECT_EQ(reportOf(d, "queueing").failures, 0);
  EXPECT_EQ(queueing.mostComputed(), 1);  // no job sent twice
  // Timed from the start of each job's work, not from when it was sent: about one job's time.
  EXPECT_LT(d.secondsPerJob(), 0.3);
}

TEST(WorkDispatcher, ASilentServerMissesTheDeadlinesOfAllItsCalls) {
  QueueingServer queueing;
  queueing.frozen = true;  // as a learner stopped with SIGSTOP: no work, no heartbeat
  FakeServer other{"other"};
  DispatchSettings settings = queueSettings();
  settings.first_deadline = 600.0;  // only its silence can end its calls
  Dispatcher d({queueing.server(true), other.server(1)}, settings);
  EXPECT_EQ(d.run(jobs(6)).results, expected(6));
  EXPECT_TRUE(reportOf(d, "queueing").aside);
  EXPECT_EQ(jobsDoneBy(d, "other"), 6);
  queueing.frozen = false;
  EXPECT_TRUE(d.waitForCalls(10.0));
}

TEST(WorkDispatcher, CallsGoToTheServersInTurn) {
  FakeServer a{"a"};
  FakeServer b{"b"};
  a.delay = b.delay = std::chrono::milliseconds(50);
  Dispatcher::Server sa = a.server(1);
  Dispatcher::Server sb = b.server(1);
  sa.concurrent_calls = sb.concurrent_calls = 4;
  Dispatcher d({sa, sb}, quickSettings());
  EXPECT_EQ(d.run(jobs(4)).results, expected(4));
  EXPECT_EQ(a.calls, 2);
  EXPECT_EQ(b.calls, 2);
}
