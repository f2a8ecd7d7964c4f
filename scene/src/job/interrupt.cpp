#include <posetween/scene/interrupts.hpp>

#ifdef _WIN32
#include <io.h>
#include <windows.h>
#else
#include <pthread.h>
#include <unistd.h>
#endif

#include <chrono>
#include <csignal>
#include <thread>

#include "write/output_files.hpp"

namespace posetween::scene {
namespace {

std::atomic<bool> flag{false};
std::atomic<int> received{0};

/// What every platform does on SIGINT/SIGTERM (Ctrl-C, Ctrl-Break, closing
/// the console on Windows): the flag, the rollback, the message, the exit.
[[noreturn]] void stop(int sig, const std::string& program) {
  received = sig;
  flag = true;
  // A run that has planned its outputs is writing frames, and stops at the
  // next frame on its own, reporting as usual; give it the time.
  if (output_set::any_planned()) std::this_thread::sleep_for(std::chrono::milliseconds(400));
  output_set::abandon_all();
  const std::string message = program + ": interrupted by " + signal_name(sig) + "; nothing was written\n";
#ifdef _WIN32
  [[maybe_unused]] const int n = ::_write(2, message.data(), unsigned(message.size()));
#else
  [[maybe_unused]] const ssize_t n = ::write(2, message.data(), message.size());
#endif
  ::_exit(128 + sig);
}

#ifdef _WIN32
std::string& program_name() {
  static std::string name;
  return name;
}

/// Windows calls this on a thread of its own.
BOOL WINAPI on_console_event(DWORD event) {
  if (event != CTRL_C_EVENT && event != CTRL_BREAK_EVENT && event != CTRL_CLOSE_EVENT) return FALSE;
  stop(event == CTRL_C_EVENT ? SIGINT : SIGTERM, program_name());
}
#else
void watch(sigset_t set, std::string program) {
  int sig = 0;
  if (sigwait(&set, &sig) != 0) return;
  stop(sig, program);
}
#endif

}  // namespace

void watch_interrupts(const std::string& program) {
#ifdef _WIN32
  program_name() = program;
  ::SetConsoleCtrlHandler(on_console_event, TRUE);
#else
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(watch, set, program).detach();
#endif
}

const std::atomic<bool>& interrupt_flag() { return flag; }

int interrupt_signal() { return received; }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace posetween::scene
