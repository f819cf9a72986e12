#include "core/interrupt.h"

#include <time.h>

#include <atomic>
#include <cstdint>

namespace penumbra {

namespace {

std::atomic<int> gSignal{0};
std::atomic<int64_t> gRequestedNs{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<int64_t>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

int64_t monotonicNs() {
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe (POSIX.1-2008)
    return int64_t(now.tv_sec) * 1000000000 + now.tv_nsec;
}

}  // namespace

void requestInterrupt(int signal) {
    int none = 0;
    // The time first, so a reader that sees the signal also sees when it came.
    if (gSignal.load() == 0) gRequestedNs.store(monotonicNs());
    gSignal.compare_exchange_strong(none, signal);
}

int interruptSignal() { return gSignal.load(std::memory_order_relaxed); }

double secondsSinceInterrupt() {
    if (interruptSignal() == 0) return 0;
    return double(monotonicNs() - gRequestedNs.load()) * 1e-9;
}

void clearInterrupt() {
    gSignal.store(0);
    gRequestedNs.store(0);
}

}  // namespace penumbra
