// SPDX-License-Identifier: Apache-2.0
// One comparison's thresholds in case.json (docs/validation.md) and the judgement of a
// comparison against them: pixel-wise limits, statistical limits for scenes whose pixels are
// random around one expected value, or both.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "imaging/color.h"
#include "imaging/image.h"
#include "report/report.h"

namespace specula {

/// Reads a thresholds object of case.json (`ptr` is its JSON pointer, `file` names the file):
/// "reason" (required, non-empty) and one or both pairs of numbers >= 0, "max_mean_abs" with
/// "max_frac_over_1_255" (pixel-wise) and "max_mean_difference" with "max_std_ratio_error"
/// (statistical). InputError "<file>: <pointer>: <what was expected>" for an unknown key, a
/// wrong value, half a pair (naming the missing key) or no pair at all.
Thresholds read_thresholds(const nlohmann::json& j, const std::string& file,
                           const std::string& ptr);

/// Measures native (`a`) against `other` into `cmp`: the metrics, and the statistics when
/// cmp.thresholds asks for them. Both images scene-linear and of one size (else InputError).
void measure_comparison(Comparison& cmp, const Image& a, const Image& other,
                        const ColorManager& cm);

/// Sets cmp.pass: no non-finite pixel and every limit cmp.thresholds gives holds. Returns ""
/// when it passes, else the sentence for the case's messages: `what`, then each checked
/// value with its limit ("native vs POV-Ray: mean_abs 0.02 (max 0.001), ...").
std::string judge_comparison(Comparison& cmp, const std::string& what);

}  // namespace specula
