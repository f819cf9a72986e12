#include "core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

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
    // grainsize 1 with a simple partitioner: each item (a tile) is its own task, which
    // balances tiles of very different cost.
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1),
                      [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t i = r.begin(); i != r.end(); ++i) body(i);
                      },
                      tbb::simple_partitioner());
}

}  // namespace penumbra
