// SPDX-License-Identifier: Apache-2.0
// The summed-area table's build over a 4096^2 16-bit texture, in both storages: the speed
// that tests/imaging/summed_area_test.cpp only prints (a unit test must not time itself).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "imaging/summed_area.h"

namespace {

using specula::SummedAreaTable;

void BM_SummedAreaBuild(benchmark::State& state) {
    const int n = 4096;
    std::vector<float> texels(std::size_t(n) * n);
    std::uint32_t x = 20261216;
    for (float& t : texels) {  // 16-bit codes, as a PNG16 texture holds them
        x = x * 1664525u + 1013904223u;
        t = float((x >> 16) / 65535.0);
    }
    const auto storage = state.range(0) == 0 ? SummedAreaTable::Storage::exact_codes
                                             : SummedAreaTable::Storage::double_offset;
    for (auto _ : state) {
        SummedAreaTable sat(texels.data(), n, n, 1, storage);
        benchmark::DoNotOptimize(sat.bytes());
    }
    state.SetLabel(state.range(0) == 0 ? "exact_codes" : "double_offset");
    state.SetItemsProcessed(state.iterations() * std::int64_t(n) * n);
}
BENCHMARK(BM_SummedAreaBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
