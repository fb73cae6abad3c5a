// SPDX-License-Identifier: Apache-2.0
// The tile loop on TBB (renderer/tiles.h).
//
// Under ThreadSanitizer: Debian's libtbb is not instrumented, so TSan cannot see the
// synchronisation by which TBB hands a task from one thread to another. Left alone it reports
// every steal as a race: on the task objects TBB's templates build in our code (the partitioner,
// the copied range), and on whatever the caller wrote before the loop and a stolen tile reads
// (69 to 198 reports a run on a quiet machine). So the TSan tree compiles this file, and only
// this file, without instrumentation (renderer/CMakeLists.txt): TBB's templates then live with
// the rest of TBB, outside what TSan checks; and the file tells TSan the two orderings TBB
// guarantees, and no more: the caller's work before every block (release `before`, acquire it
// at each block's start), and every block before the call returns (release `after` at each
// block's end, acquire it once the loop is done). Blocks acquire nothing from one another, so a
// race between two tiles is still reported (tests/sanitizers/tsan_tiles.cpp injects one).
#include "renderer/tiles.h"

#include <new>

#include <tbb/blocked_range2d.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#ifdef SPECULA_TSAN_HANDOVERS
#include <sanitizer/tsan_interface.h>
#define SPECULA_TSAN_ACQUIRE(p) __tsan_acquire(p)
#define SPECULA_TSAN_RELEASE(p) __tsan_release(p)
#else
#define SPECULA_TSAN_ACQUIRE(p) ((void)(p))
#define SPECULA_TSAN_RELEASE(p) ((void)(p))
#endif

namespace specula {

void for_tiles(int tiles_x, int tiles_y, int threads,
               const std::function<void(const TileBlock&)>& body) {
    // Addresses TSan keys the two orderings by; nothing is stored in them.
    char before = 0, after = 0;
    const tbb::blocked_range2d<int> range(0, tiles_y, 1, 0, tiles_x, 1);
    auto block = [&](const tbb::blocked_range2d<int>& r) {
        SPECULA_TSAN_ACQUIRE(&before);
        body(TileBlock{r.rows().begin(), r.rows().end(), r.cols().begin(), r.cols().end()});
        SPECULA_TSAN_RELEASE(&after);
    };
    SPECULA_TSAN_RELEASE(&before);
    if (threads > 0) {
        tbb::task_arena arena(threads);
        arena.execute([&] { tbb::parallel_for(range, block); });
    } else {
        tbb::parallel_for(range, block);
    }
    SPECULA_TSAN_ACQUIRE(&after);
}

void for_rows(int height, int threads, const std::function<void(int y)>& row) {
    for_tiles(1, height, threads, [&](const TileBlock& b) {
        for (int y = b.row_begin; y < b.row_end; ++y)
            row(y);
    });
}

struct WorkerThreads::Handle {
    tbb::task_scheduler_handle handle{tbb::attach{}};
};

WorkerThreads::WorkerThreads() : m_handle(std::make_unique<Handle>()) {}

WorkerThreads::~WorkerThreads() {
    // False when something still holds the scheduler (a task_arena kept alive past main, say);
    // the workers then end at exit as they would without this object, which is no worse.
    (void)tbb::finalize(m_handle->handle, std::nothrow);
}

}  // namespace specula
