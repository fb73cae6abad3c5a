// SPDX-License-Identifier: Apache-2.0
// The tile grid's parallel loop: the one place the renderer meets TBB's scheduler, shared by the
// render and the visibility baseline so that both are parallel in the same way.
#pragma once

#include <functional>
#include <memory>

namespace specula {

// A block of tiles, as TBB's partitioner cut the grid: rows [row_begin, row_end) and columns
// [col_begin, col_end), in tiles.
struct TileBlock {
    int row_begin, row_end, col_begin, col_end;
};

// Runs body over every block of the tiles_x x tiles_y grid on `threads` workers (0: TBB's
// default, every core). Everything the caller did before the call happens before every block,
// and every block happens before the call returns; blocks are unordered among themselves, so a
// body must write only what belongs to its own tiles (or atomics).
void for_tiles(int tiles_x, int tiles_y, int threads,
               const std::function<void(const TileBlock&)>& body);

// Runs row(y) for every y in [0, height) on `threads` workers, with for_tiles' orderings: a
// row must write only what belongs to it (per-pixel passes over an image).
void for_rows(int height, int threads, const std::function<void(int y)>& row);

// Held by a program's main(): when it goes out of scope, it waits until TBB's worker threads
// have ended. TBB's workers otherwise outlive main() and end while the process exits; a leak
// checker that stops every thread at exit (LeakSanitizer) can then find one half torn down and
// crash on it ("Tracer caught signal 11"), failing a run that has no leak. With the workers
// joined, only the main thread is left when the checker runs.
class WorkerThreads {
  public:
    WorkerThreads();
    ~WorkerThreads();
    WorkerThreads(const WorkerThreads&) = delete;
    WorkerThreads& operator=(const WorkerThreads&) = delete;

  private:
    struct Handle;
    std::unique_ptr<Handle> m_handle;
};

}  // namespace specula
