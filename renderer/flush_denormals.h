// SPDX-License-Identifier: Apache-2.0
// Denormals flushed to zero while a worker traces its tiles: pow() of tiny bases would
// otherwise crawl, and Embree asks for it.
#pragma once

#include <pmmintrin.h>
#include <xmmintrin.h>

namespace specula {

// Flushes denormals for the duration of a tile and restores the thread's mode afterwards: the
// calling thread takes part in the parallel loop, and its own later arithmetic must not change.
class FlushDenormals {
  public:
    FlushDenormals() : m_saved(_mm_getcsr()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~FlushDenormals() { _mm_setcsr(m_saved); }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

  private:
    unsigned m_saved;
};

}  // namespace specula
