#include <posetween/scene/interrupts.hpp>

#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "write/output_files.hpp"

namespace posetween::scene {
namespace {

std::atomic<bool> flag{false};
std::atomic<int> received{0};

void watch(sigset_t set, std::string program) {
  int sig = 0;
  if (sigwait(&set, &sig) != 0) return;
  received = sig;
  flag = true;
  // A run that has planned its outputs is writing frames, and stops at the
  // next frame on its own, reporting as usual; give it the time.
  if (output_set::any_planned()) std::this_thread::sleep_for(std::chrono::milliseconds(400));
  output_set::abandon_all();
  const std::string message = program + ": interrupted by " + signal_name(sig) + "; nothing was written\n";
  [[maybe_unused]] const ssize_t n = ::write(2, message.data(), message.size());
  ::_exit(128 + sig);
}

}  // namespace

void watch_interrupts(const std::string& program) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(watch, set, program).detach();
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
