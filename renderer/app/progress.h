// ProgressReporter: watches a RenderProgress from its own thread and draws a bar on stderr
// (tiles done, elapsed, ETA) when stderr is a terminal, or prints a plain line at every 10%
// when it is not (logs, CI). Silent when disabled. Stops and joins in stop()/destructor.
#pragma once

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "integrator/renderer.h"

namespace penumbra {

class ProgressReporter {
  public:
    ProgressReporter(const RenderProgress& progress, std::string label, bool enabled);
    ~ProgressReporter();
    void stop();

  private:
    void run();
    void draw(bool final);

    const RenderProgress& progress_;
    std::string label_;
    bool terminal_;
    std::atomic<bool> done_{false};
    int lastDecile_ = -1;
    std::chrono::steady_clock::time_point start_;
    std::thread thread_;
};

}  // namespace penumbra
