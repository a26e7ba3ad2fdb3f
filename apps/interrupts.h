#pragma once
/// \file
/// SIGINT and SIGTERM, the command line's business alone (no library touches signals). main
/// blocks both in every thread and waits for them on a thread of its own, which then stops the
/// running plot script (its own process group), undoes the output folder being written (its
/// staged files, its lock, a folder the run created) and exits with 128 + the signal. A signal
/// that arrives while outputs are committed (SignalsDeferred) waits until they are: the folder
/// holds the old study or the complete new one.

#include <sys/types.h>

#include <functional>
#include <mutex>
#include <string>

namespace limbic::app {

/// Call first in main, before any thread starts (threads inherit the blocked signals).
void handleInterruptsOnOwnThread();

/// While one lives, a SIGINT or SIGTERM waits (the commit of outputs, a short step).
class SignalsDeferred {
 public:
  SignalsDeferred();
 private:
  std::unique_lock<std::recursive_mutex> lock_;
};

/// What an interrupt undoes before the process exits (an output folder's staged files and
/// lock); empty for nothing.
void setCleanupOnInterrupt(std::function<void()> cleanup);
/// The plot script an interrupt stops (the process and its group); 0 for none.
void setPlotProcessToStop(pid_t pid);

}  // namespace limbic::app
