#include "kinonav/bridge/SignalStop.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kinonav::bridge {

namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "signal handlers may only touch lock-free atomics");

extern "C" void onStopSignal(int sig) {
  g_signal.store(sig, std::memory_order_relaxed);
  g_requested.store(true, std::memory_order_relaxed);
}

void setHandler(int sig, void (*handler)(int), int flags) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = handler;
  sa.sa_flags = flags;
  sigemptyset(&sa.sa_mask);
  if (sigaction(sig, &sa, nullptr) != 0)
    throw std::runtime_error("sigaction(" + std::to_string(sig) + ") failed: " + std::strerror(errno));
}

}  // namespace

void SignalStop::install() {
  // No SA_RESTART: a blocking call in the main thread returns EINTR and the program notices.
  setHandler(SIGINT, onStopSignal, SA_RESETHAND);
  setHandler(SIGTERM, onStopSignal, SA_RESETHAND);
}

void SignalStop::uninstall() {
  setHandler(SIGINT, SIG_DFL, 0);
  setHandler(SIGTERM, SIG_DFL, 0);
}

const std::atomic<bool>& SignalStop::flag() { return g_requested; }

int SignalStop::signalNumber() { return g_signal.load(std::memory_order_relaxed); }

void SignalStop::reset() {
  g_requested.store(false, std::memory_order_relaxed);
  g_signal.store(0, std::memory_order_relaxed);
}

}  // namespace kinonav::bridge
