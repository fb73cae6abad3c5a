// SPDX-License-Identifier: Apache-2.0
#include "materials/model/area_weights.h"

namespace specula {
namespace {

void split(int lo, int hi, double w, std::vector<double>& out) {
    if (hi - lo <= 1) {  // one or two samples: the corners of the leaf share the weight
        out[lo] += hi == lo ? w : w / 2;
        if (hi != lo) out[hi] += w / 2;
        return;
    }
    const int mid_lo = (lo + hi) / 2;      // floor of the midpoint (indices are >= 0)
    const int mid_hi = (lo + hi + 1) / 2;  // its ceiling
    split(lo, mid_lo, w / 2, out);
    split(mid_hi, hi, w / 2, out);
}

}  // namespace

std::vector<double> area_light_weights(int n) {
    std::vector<double> w(n > 0 ? n : 0, 0.0);
    if (n > 0) split(0, n - 1, 1.0, w);
    return w;
}

}  // namespace specula
