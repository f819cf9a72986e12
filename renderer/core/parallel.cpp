#include "core/parallel.h"

#include <pthread.h>
#include <sched.h>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/version.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <optional>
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

void setAffinity(const std::vector<int>& cpus) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int c : cpus) CPU_SET(c, &set);
    pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

// Pins each thread of one loop to the CPU of its arena slot the first time it takes an index
// there. Not a tbb::task_scheduler_observer: tearing an observer down while a worker is still
// leaving the arena leaks TBB's proxy of it in Debian's oneTBB 2021.8 (LeakSanitizer found it in
// CI), and nothing else tells a worker it is leaving. So the caller gets its mask back when the
// loop ends, and a worker stays on its CPU until a later pinned loop moves it: the workers of one
// arena sit on distinct CPUs (while there are as many CPUs as slots), so TBB work after the loop
// still spreads over them.
class CpuPinning {
  public:
    CpuPinning() : cpus_(allowedCpuList()), loop_(nextLoop_.fetch_add(1, std::memory_order_relaxed) + 1) {}
    ~CpuPinning() {
        if (!cpus_.empty()) setAffinity(cpus_);
    }

    void pinThisThread(int slot) const {
        thread_local uint64_t pinnedLoop = 0;
        thread_local int pinnedSlot = -1;
        if (cpus_.empty() || (pinnedLoop == loop_ && pinnedSlot == slot)) return;
        setAffinity({cpus_[size_t(slot) % cpus_.size()]});
        pinnedLoop = loop_;
        pinnedSlot = slot;
    }

  private:
    static inline std::atomic<uint64_t> nextLoop_{0};
    std::vector<int> cpus_;
    uint64_t loop_;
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
    std::optional<CpuPinning> pinning;
    if (options.pinThreads) pinning.emplace();
    // Unpinned loops call the body directly, without a second call per index.
    const std::function<void(size_t, int)> pinned = [&](size_t i, int worker) {
        pinning->pinThisThread(worker);
        body(i, worker);
    };
    const std::function<void(size_t, int)>& run = pinning ? pinned : body;
    arena.execute([&] {
        switch (options.partitioner) {
            case Partitioner::Simple: tbbFor(count, run, tbb::simple_partitioner()); break;
            case Partitioner::Auto: tbbFor(count, run, tbb::auto_partitioner()); break;
            case Partitioner::Static: tbbFor(count, run, tbb::static_partitioner()); break;
            case Partitioner::Queue: {
                std::atomic<size_t> next{0};
                // One task per worker (simple partitioner, grain 1), each taking indices until none are left.
                tbb::parallel_for(tbb::blocked_range<int>(0, workers, 1),
                                  [&](const tbb::blocked_range<int>&) {
                                      const int worker = tbb::this_task_arena::current_thread_index();
                                      for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < count;)
                                          run(i, worker);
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
