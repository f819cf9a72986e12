// Flush-to-zero and denormals-are-zero for the scope of a render task, as Embree asks of
// every thread that traces rays; the previous MXCSR state is restored on exit.
#pragma once

#include <pmmintrin.h>
#include <xmmintrin.h>

namespace penumbra {

class ScopedFlushDenormals {
  public:
    ScopedFlushDenormals() : saved_(_mm_getcsr()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
    ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
    ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

  private:
    unsigned saved_;
};

}  // namespace penumbra
