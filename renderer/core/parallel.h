// Parallel loops behind one small interface, so TBB appears in exactly one file.
// ThreadLimit caps the worker count for its lifetime (0 = all hardware threads).
// parallelFor calls body(i) for i in [0, count) in any order and on any thread, one index per
// task (callers pass coarse work items such as tiles). parallelForWorkers also says which worker
// runs each index: worker ∈ [0, parallelWorkers()), 0 being the calling thread, fixed for the
// thread during the call — the lane of a trace and the slot of per-thread counters — and lets
// the caller choose how indices are handed out (Partitioner) and pin the workers to CPUs.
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

// How indices reach the workers. Simple: TBB's parallel_for with grain 1 and its
// simple_partitioner (every index a task; a range is split in halves and idle workers steal
// halves, so an order is followed only within each worker's run of indices). Auto: TBB's
// auto_partitioner (chunks sized by demand for stealing). Static: TBB's static_partitioner
// (one contiguous block per worker, no stealing). Queue: every worker takes the next index from
// one shared counter — indices start exactly in order, each on the first worker free (greedy
// dynamic assignment; one atomic increment per index).
enum class Partitioner { Simple, Auto, Static, Queue };

struct ParallelOptions {
    Partitioner partitioner = Partitioner::Simple;
    bool pinThreads = false;  // worker w runs on the w-th CPU this process may use (modulo their count)
};

// Workers a parallelForWorkers started now would use: the thread limit in force.
int parallelWorkers();
void parallelForWorkers(size_t count, const std::function<void(size_t index, int worker)>& body,
                        const ParallelOptions& options = {});
// TBB's version and the number of CPUs this process may run on (its affinity mask).
const char* tbbVersion();
int allowedCpus();

}  // namespace penumbra
