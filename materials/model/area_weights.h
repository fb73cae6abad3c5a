// SPDX-License-Identifier: Apache-2.0
// The weights POV-Ray gives to the samples of an area light when it subdivides fully (its
// default): not uniform, but the recursive halving of docs/povray-semantics.md 3.1, restated here.
#pragma once

#include <vector>

namespace specula {

/// Weights of samples 0..n-1 along one axis; they sum to 1. An interval of more than two
/// samples splits into [lo, floor(mid)] and [ceil(mid), hi], each taking half its weight; two
/// samples share it equally; one takes it all. n = 3 gives 1/4, 1/2, 1/4; n = 5 gives 1/8,
/// 1/4, 1/4, 1/4, 1/8. The 2-D weight of sample (u, v) is the product of the axes' weights.
std::vector<double> area_light_weights(int n);

}  // namespace specula
