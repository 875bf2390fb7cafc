// The evolver, started again whenever it crashes: what the launch files run as the node
// "evolver", so that a study runs unattended. It runs the evolver beside it with its own
// arguments; an evolver that dies on a signal this program did not send it (an abort, a
// segmentation fault, a kill -9) is started again after a second and resumes its run from the
// bag, up to ~max_restarts times (default 20, counted over the run); an evolver that exits
// (0: its run is complete; otherwise an error it would only repeat) ends this program with
// its status. SIGINT and SIGTERM are passed on to the evolver, which then ends for good.
// No ROS here: ~max_restarts is read from the command line only (_max_restarts:=N).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr int kDefaultMaxRestarts = 20;
constexpr unsigned kRestartPauseSeconds = 1;

volatile std::sig_atomic_t g_stopping = 0;
volatile pid_t g_child = -1;

void passOn(int signal_number) {
  g_stopping = 1;
  if (g_child > 0) {
    ::kill(g_child, signal_number);
  }
}

/// The evolver binary: beside this one.
std::string evolverPath() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    return "evolver";
  }
  return (self.parent_path() / "evolver").string();
}

/// _max_restarts:=N among the arguments (kDefaultMaxRestarts without); -1 when malformed.
int maxRestarts(const std::vector<std::string>& args) {
  const std::string key = "_max_restarts:=";
  for (const std::string& a : args) {
    if (a.rfind(key, 0) == 0) {
      char* end = nullptr;
      const long n = std::strtol(a.c_str() + key.size(), &end, 10);
      return (end != nullptr && *end == '\0' && end != a.c_str() + key.size() && n >= 0 && n < 1000000)
                 ? static_cast<int>(n)
                 : -1;
    }
  }
  return kDefaultMaxRestarts;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const int max_restarts = maxRestarts(args);
  if (max_restarts < 0) {
    std::cerr << "supervised_evolver: ~max_restarts must be a whole number >= 0\n";
    return 2;
  }
  const std::string program = evolverPath();
  struct sigaction action {};
  action.sa_handler = passOn;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  for (int restarts = 0;; ++restarts) {
    std::vector<char*> child_argv{const_cast<char*>(program.c_str())};
    for (std::string& a : args) {
      child_argv.push_back(a.data());
    }
    child_argv.push_back(nullptr);
    const pid_t child = ::fork();
    if (child < 0) {
      std::cerr << "supervised_evolver: cannot start the evolver: " << std::strerror(errno) << "\n";
      return 1;
    }
    if (child == 0) {
      ::execv(program.c_str(), child_argv.data());
      std::cerr << "supervised_evolver: cannot run " << program << ": " << std::strerror(errno) << "\n";
      ::_exit(127);
    }
    g_child = child;
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    g_child = -1;
    if (WIFEXITED(status)) {
      return WEXITSTATUS(status);
    }
    const int signal_number = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (g_stopping) {
      return 128 + signal_number;
    }
    if (restarts >= max_restarts) {
      std::cerr << "supervised_evolver: the evolver died on signal " << signal_number << " ("
                << strsignal(signal_number) << ") after " << restarts << " restarts (~max_restarts); giving up\n";
      return 128 + signal_number;
    }
    std::cerr << "supervised_evolver: the evolver died on signal " << signal_number << " (" << strsignal(signal_number)
              << "); starting it again to resume its run from the bag (restart " << restarts + 1 << " of at most "
              << max_restarts << ")\n";
    ::sleep(kRestartPauseSeconds);
    if (g_stopping) {
      return 128 + signal_number;
    }
  }
}
