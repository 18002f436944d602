#include "coupling/stop_signal.h"

#include <atomic>
#include <csignal>

namespace floatsph {
namespace {

std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_stop_signal(int sig) {
  g_stop_signal.store(sig, std::memory_order_relaxed);
  std::signal(sig, SIG_DFL);  // a second one stops at once
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int stop_signal() {
  return g_stop_signal.load(std::memory_order_relaxed);
}

}  // namespace floatsph
