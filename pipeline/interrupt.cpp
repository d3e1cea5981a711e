#include "pipeline/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>

namespace sp {

namespace {
std::atomic<bool> gStop{false};

void onSignal(int signo) {
  if (gStop.exchange(true)) _exit(128 + signo);  // second signal: leave now
}
}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interruptRequested() { return gStop.load(std::memory_order_relaxed); }
void requestInterrupt() { gStop.store(true); }
void clearInterrupt() { gStop.store(false); }

}  // namespace sp
