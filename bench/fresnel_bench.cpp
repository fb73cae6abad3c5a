// SPDX-License-Identifier: Apache-2.0
// Fresnel: the exact dielectric form against Schlick's approximation, cost per evaluation
// and Schlick's error over [0, 90) degrees (counters max_abs_error and at_degrees).
#include <cmath>

#include <benchmark/benchmark.h>

#include "materials/model/fresnel.h"

namespace specula {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSteps = 9000;  // 0.01 degree

template <double (*F)(double, double)>
void BM_Fresnel(benchmark::State& state) {
    const double eta = state.range(0) / 100.0;
    double worst = 0, at = 0;
    for (int i = 0; i < kSteps; ++i) {
        const double c = std::cos(i / 100.0 * kPi / 180);
        const double e = std::abs(fresnel_schlick(c, eta) - fresnel_dielectric(c, eta));
        if (e > worst) worst = e, at = i / 100.0;
    }
    for (auto _ : state)
        for (int i = 0; i < kSteps; ++i)
            benchmark::DoNotOptimize(F(std::cos(i * (kPi / 2 / kSteps)), eta));
    state.SetItemsProcessed(state.iterations() * kSteps);
    state.counters["schlick_max_abs_error"] = worst;
    state.counters["at_degrees"] = at;
}

BENCHMARK(BM_Fresnel<fresnel_dielectric>)->Name("BM_FresnelExact")->Arg(133)->Arg(150)->Arg(240);
BENCHMARK(BM_Fresnel<fresnel_schlick>)->Name("BM_FresnelSchlick")->Arg(133)->Arg(150)->Arg(240);

}  // namespace
}  // namespace specula
