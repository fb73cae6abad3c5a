// SPDX-License-Identifier: Apache-2.0
// What the property tests know of each plugin: the bound its model puts on its result (the
// energy it may give at most), how far float may stray from the double reference, and how
// fast the result may change under a small perturbation. Each plugin declares its model in a
// file of its own, tests/precision/models/<kind>s/<plugin file>, found by glob; the tests fail
// for any registered plugin without one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "materials/model/shading.h"
#include "plugincheck/cases.h"

namespace specula::props {

struct TermModel {
    /// Per channel, the most each hook may give (0 when nullptr).
    glm::dvec3 (*ambient)(const TermCase&) = nullptr;
    glm::dvec3 (*direct)(const TermCase&) = nullptr;
    glm::dvec3 (*reflect)(const TermCase&) = nullptr;
    /// Per channel, how far below zero the direct part may go (0 when nullptr: never).
    glm::dvec3 (*below)(const TermCase&) = nullptr;
    /// |float - double| allowed, as a multiple of FLT_EPSILON times the case's scale (the
    /// largest channel of the bounds above, or 1 for prepare's opacity and transmission).
    double (*error_ulps)(const TermCase&) = nullptr;
    const char* error_text = "";  // the same bound in words, for the docs and messages
    /// The change allowed when N, V and L turn by at most `delta` radians, per unit of scale;
    /// a negative value: the case is next to a discontinuity of the model, not checked.
    double (*continuity)(const TermCase&, double delta) = nullptr;
};

struct LightModel {
    /// The most the light's colour may reach at any point: colour x attenuation's maximum.
    glm::dvec3 (*max_il)(const LightCase&) = nullptr;
    /// |float - double| of Il over FLT_EPSILON x max_il (largest channel).
    double (*error_ulps)(const LightCase&) = nullptr;
    const char* error_text = "";
    /// The change of Il / max_il allowed when P moves by `delta` times its distance to the
    /// light (in a random direction); negative: next to a discontinuity.
    double (*continuity)(const LightCase&, double delta) = nullptr;
};

struct FogModel {
    /// |float - double| of attenuation and added light, over FLT_EPSILON x max(1, fog colour).
    double (*error_ulps)(const FogCase&) = nullptr;
    const char* error_text = "";
};

const std::map<std::string, TermModel>& term_models();
const std::map<std::string, LightModel>& light_models();
const std::map<std::string, FogModel>& fog_models();

/// Adds a plugin's model to its table; called at static initialisation from the plugin's model
/// file (`const bool declared = declare_term_model("phong", ...);`). Declaring a name twice is
/// a test-build error (std::logic_error at start-up).
bool declare_term_model(const std::string& name, const TermModel& model);
bool declare_light_model(const std::string& name, const LightModel& model);
bool declare_fog_model(const std::string& name, const FogModel& model);

}  // namespace specula::props
