// SPDX-License-Identifier: Apache-2.0
// Shows that the tile loop's TSan annotations (renderer/tiles.cpp) hide only TBB's hand-overs:
// `clean` reads what the caller wrote and writes one slot per tile, which TSan must accept;
// `race` also has every block bump one plain counter, which TSan must report (the ctest
// expects its report). Both run on four threads over a grid large enough for TBB to split it.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include <tbb/global_control.h>

#include "renderer/tiles.h"

int main(int argc, char** argv) {
    const bool race = argc > 1 && std::strcmp(argv[1], "race") == 0;
    // Four threads even on two cores (TBB would cap its workers at the cores less one).
    const tbb::global_control workers(tbb::global_control::max_allowed_parallelism, 4);
    const int tiles_x = 16, tiles_y = 16;
    std::vector<int> input(tiles_x * tiles_y), output(tiles_x * tiles_y, 0);
    for (std::size_t i = 0; i < input.size(); ++i)
        input[i] = int(i) * 3;
    long unguarded = 0;
    for (int pass = 0; pass < 20; ++pass)
        specula::for_tiles(tiles_x, tiles_y, 4, [&](const specula::TileBlock& b) {
            for (int ty = b.row_begin; ty < b.row_end; ++ty)
                for (int tx = b.col_begin; tx < b.col_end; ++tx) {
                    const int i = ty * tiles_x + tx;
                    output[i] += input[i];
                }
            // Long enough a block that the other workers are running blocks of their own.
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            if (race) ++unguarded;
        });
    for (std::size_t i = 0; i < output.size(); ++i)
        if (output[i] != 20 * input[i]) {
            std::fprintf(stderr, "tile %zu: %d, expected %d\n", i, output[i], 20 * input[i]);
            return 1;
        }
    std::printf("%s: %zu tiles, 20 passes on four threads%s\n", race ? "race" : "clean",
                output.size(), race ? ", one unguarded counter" : "");
    return race && unguarded == 0 ? 1 : 0;
}
