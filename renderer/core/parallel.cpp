#include "core/parallel.h"

#include <pthread.h>
#include <sched.h>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>
#include <tbb/version.h>

#include <algorithm>
#include <atomic>
#include <vector>

namespace penumbra {

// The control must be constructed in place: a global_control registers its limit in its
// constructor and releases it in its destructor, so a moved-from temporary would lift the
// limit at once (tests/render/determinism_test.cpp checks the limit is in force).
struct ThreadLimit::Impl {
    explicit Impl(size_t threads) : control(tbb::global_control::max_allowed_parallelism, threads) {}
    tbb::global_control control;
};

ThreadLimit::ThreadLimit(int threads)
    : impl_(std::make_unique<Impl>(size_t(threads > 0 ? threads : hardwareThreads()))),
      threads_(threads > 0 ? threads : hardwareThreads()) {}

int activeThreadLimit() { return int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)); }

ThreadLimit::~ThreadLimit() = default;

int hardwareThreads() { return tbb::info::default_concurrency(); }

void parallelFor(size_t count, const std::function<void(size_t)>& body) {
    parallelForWorkers(count, [&](size_t i, int) { body(i); });
}

int parallelWorkers() { return std::max(1, std::min(activeThreadLimit(), hardwareThreads())); }

namespace {

std::vector<int> allowedCpuList() {
    cpu_set_t set;
    CPU_ZERO(&set);
    std::vector<int> cpus;
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        for (int c = 0; c < CPU_SETSIZE; ++c)
            if (CPU_ISSET(c, &set)) cpus.push_back(c);
    return cpus;
}

// Pins each thread entering the arena to the CPU of its slot and gives it its old mask back on
// leaving (TBB's workers serve other arenas afterwards).
class CpuPinning : public tbb::task_scheduler_observer {
  public:
    explicit CpuPinning(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena), cpus_(allowedCpuList()) {
        observe(true);
    }
    ~CpuPinning() override { observe(false); }

    void on_scheduler_entry(bool) override {
        if (cpus_.empty()) return;
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpus_[size_t(tbb::this_task_arena::current_thread_index()) % cpus_.size()], &one);
        pthread_setaffinity_np(pthread_self(), sizeof one, &one);
    }
    void on_scheduler_exit(bool) override {
        cpu_set_t all;
        CPU_ZERO(&all);
        for (int c : cpus_) CPU_SET(c, &all);
        pthread_setaffinity_np(pthread_self(), sizeof all, &all);
    }

  private:
    std::vector<int> cpus_;
};

template <typename Partition>
void tbbFor(size_t count, const std::function<void(size_t, int)>& body, Partition partition) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1),
                      [&](const tbb::blocked_range<size_t>& r) {
                          const int worker = tbb::this_task_arena::current_thread_index();
                          for (size_t i = r.begin(); i != r.end(); ++i) body(i, worker);
                      },
                      partition);
}

}  // namespace

void parallelForWorkers(size_t count, const std::function<void(size_t, int)>& body, const ParallelOptions& options) {
    // An arena of exactly `workers` slots numbers its threads 0 … workers-1, the caller 0.
    const int workers = parallelWorkers();
    tbb::task_arena arena(workers);
    std::unique_ptr<CpuPinning> pinning;
    if (options.pinThreads) {
        arena.initialize();
        pinning = std::make_unique<CpuPinning>(arena);
    }
    arena.execute([&] {
        switch (options.partitioner) {
            case Partitioner::Simple: tbbFor(count, body, tbb::simple_partitioner()); break;
            case Partitioner::Auto: tbbFor(count, body, tbb::auto_partitioner()); break;
            case Partitioner::Static: tbbFor(count, body, tbb::static_partitioner()); break;
            case Partitioner::Queue: {
                std::atomic<size_t> next{0};
                // One task per worker (simple partitioner, grain 1), each taking indices until none are left.
                tbb::parallel_for(tbb::blocked_range<int>(0, workers, 1),
                                  [&](const tbb::blocked_range<int>&) {
                                      const int worker = tbb::this_task_arena::current_thread_index();
                                      for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < count;)
                                          body(i, worker);
                                  },
                                  tbb::simple_partitioner());
                break;
            }
        }
    });
}

const char* tbbVersion() { return TBB_runtime_version(); }

int allowedCpus() { return std::max<int>(1, int(allowedCpuList().size())); }

}  // namespace penumbra
