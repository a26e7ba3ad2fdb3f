#include "apps/interrupts.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <thread>

namespace limbic::app {
namespace {

std::recursive_mutex& commitMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

// Guarded by commitMutex().
std::function<void()> cleanup_on_interrupt;
pid_t plot_process = 0;

sigset_t interruptSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  return signals;
}

[[noreturn]] void stopForSignal(int signal) {
  std::lock_guard<std::recursive_mutex> lock(commitMutex());
  if (plot_process > 0) {
    ::kill(-plot_process, signal);
    ::waitpid(plot_process, nullptr, 0);  // or already reaped by the main thread: either way gone
  }
  // Moved out first: the cleanup may clear its own registration.
  const std::function<void()> cleanup = std::move(cleanup_on_interrupt);
  cleanup_on_interrupt = nullptr;
  if (cleanup) cleanup();
  const std::string note = std::string("limbic: stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") + "\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, note.data(), note.size());
  ::_exit(128 + signal);
}

}  // namespace

void handleInterruptsOnOwnThread() {
  const sigset_t signals = interruptSignals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread([signals] {
    int signal = 0;
    while (sigwait(&signals, &signal) != 0) {
    }
    stopForSignal(signal);
  }).detach();
}

SignalsDeferred::SignalsDeferred() : lock_(commitMutex()) {}

void setCleanupOnInterrupt(std::function<void()> cleanup) {
  std::lock_guard<std::recursive_mutex> lock(commitMutex());
  cleanup_on_interrupt = std::move(cleanup);
}

void setPlotProcessToStop(pid_t pid) {
  std::lock_guard<std::recursive_mutex> lock(commitMutex());
  plot_process = pid;
}

}  // namespace limbic::app
