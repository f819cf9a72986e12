// A process-wide request to stop rendering — set by the SIGINT / SIGTERM handlers
// (app/signals.h) or by a test, read by the tile scheduler (integrator/tile_scheduler.h), which
// then hands out no more tiles. Lock-free atomics only, so requestInterrupt is
// async-signal-safe. The time of the first request is kept (CLOCK_MONOTONIC, the clock of
// std::chrono::steady_clock), so a tile still running long after it can be abandoned.
#pragma once

namespace penumbra {

// Records the first request (later ones are ignored); `signal` names the cause (0 for none is
// not allowed: tests pass SIGINT).
void requestInterrupt(int signal);
// The signal of the pending request, or 0.
int interruptSignal();
inline bool interruptRequested() { return interruptSignal() != 0; }
// Seconds since the pending request (0 when there is none).
double secondsSinceInterrupt();
// Forgets the request (tests, and a library caller that rendered on after one).
void clearInterrupt();

}  // namespace penumbra
