#pragma once
// SIGINT and SIGTERM, for the whole run: whatever phase the run is in
// (reading a file that a library parses without looking up, solving,
// writing), the process ends within a second with the shell's status,
// 128 + the signal (130 for SIGINT, 143 for SIGTERM), and leaves no output.
//
// How: the signals are blocked in every thread and a watcher thread waits
// for them (sigwait). On a signal it raises the flag that the frame writers
// poll between frames, so that a run that is writing stops in order (the
// output_set rolls back, the run reports, exit 128 + signal). If nothing
// has been planned for output yet, or if the run has not stopped within
// 0.4 s (a reader deep inside a file), the watcher itself rolls every
// output set back (output_set::abandon_all), prints the message and ends
// the process with _exit.

#include <atomic>
#include <string>

namespace posetween::scene {

/// Starts watching; call once, first thing in main, before any thread is
/// created (the blocked signal mask is inherited by every later thread).
void watch_interrupts(const std::string& program);

/// Raised by the signal watcher: what the writers poll.
const std::atomic<bool>& interrupt_flag();

/// The signal that arrived (SIGINT or SIGTERM), or 0.
int interrupt_signal();

/// "SIGINT", "SIGTERM".
std::string signal_name(int signal);

}  // namespace posetween::scene
