// SPDX-License-Identifier: Apache-2.0
// One random configuration of a term, a light or a medium, drawn from the plugin's own schema
// (plugincheck/generate.h) with the rest of its inputs (shaded point, light sample, ray) at
// their edges, in float and the same numbers in double. Shared by Specula's property tests
// (tests/precision) and `specula check-plugin`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "materials/model/shading.h"
#include "plugincheck/generate.h"

namespace specula::props {

/// One configuration of a term: its parameters and a shaded point with one light, in float
/// and the same numbers in double.
struct TermCase {
    std::map<std::string, ParamValue> given;
    ParamSet params;
    std::vector<double> record_d;
    SurfacePoint f;
    SurfacePointD d;
    LightSample lf;
    LightSampleD ld;
    glm::vec3 Ia{1.0f};
    double number(const char* name) const { return params.number(name); }
};

/// One configuration of a light: its parameters and a point to illuminate.
struct LightCase {
    std::map<std::string, ParamValue> given;
    ParamSet params;
    glm::vec3 Pf{0.0f};
    glm::dvec3 Pd{0.0};
    double number(const char* name) const { return params.number(name); }
};

/// One configuration of a medium: its parameters and a ray segment.
struct FogCase {
    std::map<std::string, ParamValue> given;
    ParamSet params;
    glm::dvec3 origin{0.0};
    glm::vec3 dir{0.0f};
    float distance = 0;
};

/// A shaded point and a light for a term: N.L and N.V at their edges, L = -V, zero and
/// denormal vectors, colours and light up to their largest accepted values. `f.inputs` and
/// `d.inputs` point into the case's parameter records.
TermCase make_term_case(const PluginInfo& info, Rng& r);
/// A point for a light: near the scene, on the light itself (distance 0), or up to 1e30 away.
LightCase make_light_case(const PluginInfo& info, Rng& r);
/// A ray segment for a medium, from the ground plane or anywhere, of any length up to 1e30.
FogCase make_fog_case(const PluginInfo& info, Rng& r);

std::string describe_case(const TermCase& c);
std::string describe_case(const LightCase& c);
std::string describe_case(const FogCase& c);

/// What the float or the double path of one term gave for one case.
struct TermResult {
    glm::dvec3 ambient{0}, direct{0}, reflect{0}, transmission{0};
    double opacity = 1;
};
/// How the renderer's local model meets a light for this term (local_model.h light_cases).
char light_case(const ShadingTerm& t, const glm::vec3& N, const glm::vec3& L);
/// The term's hooks at the point, as the renderer calls them for the light case `lit`.
TermResult eval(const ShadingTerm& t, SurfacePoint sp, const LightSample& ls, const glm::vec3& Ia,
                char lit);
TermResult eval(const ShadingTerm& t, SurfacePointD sp, const LightSampleD& ls,
                const glm::dvec3& Ia, char lit);

}  // namespace specula::props
