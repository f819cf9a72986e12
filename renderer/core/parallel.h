// Parallel loops behind one small interface, so TBB appears in exactly one file.
// ThreadLimit caps the worker count for its lifetime (0 = all hardware threads);
// parallelFor calls body(i) for i in [0, count) in any order and on any thread, one index
// per task (callers pass coarse work items such as tiles).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace penumbra {

class ThreadLimit {
  public:
    explicit ThreadLimit(int threads);
    ~ThreadLimit();
    int threads() const { return threads_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int threads_;
};

int hardwareThreads();
// The worker limit now in force (for tests and the summary).
int activeThreadLimit();
void parallelFor(size_t count, const std::function<void(size_t)>& body);

}  // namespace penumbra
