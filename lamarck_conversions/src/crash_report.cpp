#include "lamarck_conversions/crash_report.hpp"

#include <execinfo.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

namespace lamarck_conversions {
namespace {

constexpr int kFatalSignals[] = {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
constexpr int kMaxFrames = 64;

const char* g_program = "node";

void writeText(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  static_cast<void>(ignored);
}

// Only async-signal-safe calls here (backtrace was called once at installation, so that it does
// not load libgcc, and allocate, inside the handler).
void reportAndDie(int signal_number) {
  char digits[12];
  char* number = digits + sizeof(digits) - 1;
  *number = '\0';
  for (int n = signal_number; n > 0 || number == digits + sizeof(digits) - 1; n /= 10) {
    *--number = static_cast<char>('0' + n % 10);
  }
  writeText(g_program);
  writeText(": fatal signal ");
  writeText(number);
  writeText(" (");
  writeText(sigabbrev_np(signal_number) != nullptr ? sigabbrev_np(signal_number) : "?");
  writeText("); its stack:\n");
  void* frames[kMaxFrames];
  const int count = ::backtrace(frames, kMaxFrames);
  ::backtrace_symbols_fd(frames, count, STDERR_FILENO);
  // SA_RESETHAND restored the default action: the same signal now ends the process as it would
  // have (a core dump where they are enabled, the same status for a supervisor).
  ::raise(signal_number);
}

}  // namespace

void installCrashReport(const char* program) {
  g_program = program;
  void* warm_up[1];
  ::backtrace(warm_up, 1);
  struct sigaction action {};
  action.sa_handler = reportAndDie;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (const int signal_number : kFatalSignals) {
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace lamarck_conversions
