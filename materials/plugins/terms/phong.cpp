// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `phong` (term): Phong's specular highlight.
 *
 *   I = ks * Il * max(V.R, 0)^ns * M,   R = 2 (N.L) N - L
 *   M = 1 + metallic (1 - F(N.L)) (C - 1)   (1 without metallic)
 *
 * | parameter | type   | default | range    | doc                                  |
 * |-----------|--------|---------|----------|--------------------------------------|
 * | ks        | number | 0.5     | [0, 1e3] | specular coefficient                 |
 * | ns        | number | 40      | >= 0     | Phong exponent (shininess)           |
 * | metallic  | number | 0       | [0, 1]   | how far the highlight takes colour C |
 * | albedo    | bool   | false   |          | ks is an albedo: times (ns + 1) / 2  |
 *
 * The highlight is the light's colour (with metallic, tinted towards C) and vanishes when the
 * light is behind the surface (N.L <= 1e-10) or the light is shadowless.
 *
 * POV-Ray: `phong ks phong_size ns`. POV reflects the view ray I = -V about N instead of L,
 * but (I - 2(I.N)N).L = 2(N.L)(N.V) - V.L = V.R, so the two agree exactly. POV also zeroes
 * the term when ns >= 60 and V.R <= 0.0008; there V.R^ns < 1e-186, so we do not copy that.
 * `metallic m` is POV-Ray's tint through its empirical Fresnel curve F (materials/model/
 * highlight.h, docs/povray-semantics.md 2.2); above 1 it would turn negative where C < 1.
 * `phong albedo ks` is POV-Ray's parse-time rescaling of ks by (phong_size + 1) / 2.
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/highlight.h"

namespace specula {
namespace {

// V.R with R = 2 (N.L) N - L, the light reflected about the normal.
struct PhongCosine {
    template <class SP, class T = typename SP::Scalar>
    T operator()(const SP& sp, const BasicLightSample<T>& ls) const {
        const Vec3T<T> R = T(2) * glm::dot(sp.N, ls.L) * sp.N - ls.L;
        return glm::dot(sp.V, R);
    }
    // POV-Ray's `phong albedo`: ks (ns + 1) / 2.
    template <class T>
    static T albedo(T ns) {
        return (ns + T(1)) / T(2);
    }
};
using PhongTerm = Highlight<PhongCosine>;

const PluginInfo& info() {
    static const double inf = std::numeric_limits<double>::infinity();
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "phong",
        .summary = "Phong highlight: ks * Il * max(V.R, 0)^ns",
        .doc = "POV-Ray finish `phong ks phong_size ns` (identical formula).",
        .schema = {number("ks", 0.5, 0.0, kMaxCoefficient, "specular coefficient"),
                   nonlinear(number("ns", 40.0, 0.0, inf, "Phong exponent (shininess)")),
                   metallic_param(), albedo_param()},
        .needs = Need::DirectLight,
        .needs_of = highlight_needs};
    return i;
}

}  // namespace
SPECULA_PLUGIN(phong, TermPlugin, PhongTerm, info)
}  // namespace specula
