// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `blinn_phong` (term): Blinn's highlight with the halfway vector.
 *
 *   I = ks * Il * max(N.H, 0)^ns * M,   H = (L + V) / |L + V|
 *   M = 1 + metallic (1 - F(N.L)) (C - 1)   (1 without metallic)
 *
 * | parameter | type   | default | range    | doc                                   |
 * |-----------|--------|---------|----------|---------------------------------------|
 * | ks        | number | 0.5     | [0, 1e3] | specular coefficient                  |
 * | ns        | number | 40      | > 0      | Blinn exponent                        |
 * | metallic  | number | 0       | [0, 1]   | how far the highlight takes colour C  |
 * | albedo    | bool   | false   |          | ks is an albedo (POV-Ray's rescaling) |
 *
 * POV-Ray: `specular ks roughness 1/ns`. POV stores 1/roughness as the exponent and computes
 * c = H.N/|H| with H = (L - I)/2, the same normalised halfway vector (docs/povray-semantics.md
 * 2.2). The exponent must be > 0 because roughness = 1/ns has to exist. `metallic m` tints
 * the highlight by the surface colour through POV-Ray's empirical Fresnel curve F
 * (materials/model/highlight.h, docs/povray-semantics.md 2.2); POV-Ray accepts any amount,
 * but above 1 the tint turns negative where C < 1, so the range stops at 1. `specular albedo
 * ks` is POV-Ray's parse-time rescaling of ks by (ns + 2) / (4 (2 - 2^(-ns/2))).
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/highlight.h"

namespace specula {
namespace {

// N.H with H = (L + V) / |L + V|, the halfway vector.
struct BlinnCosine {
    template <class SP, class T = typename SP::Scalar>
    T operator()(const SP& sp, const BasicLightSample<T>& ls) const {
        const Vec3T<T> h = ls.L + sp.V;
        const T len = glm::length(h);
        // L = -V cannot pass the N.L > 0 gate together with N.V > 0, but guard the division.
        return len > T(0) ? glm::dot(sp.N, h) / len : T(0);
    }
    // POV-Ray's `specular albedo`: ks (ns + 2) / (4 (2 - 2^(-ns / 2))), the normalisation of
    // its N.H lobe with exponent ns = 1/roughness.
    template <class T>
    static T albedo(T ns) {
        return (ns + T(2)) / (T(4) * (T(2) - std::exp2(-ns / T(2))));
    }
};
using BlinnPhongTerm = Highlight<BlinnCosine>;

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "blinn_phong",
        .summary = "Blinn-Phong highlight: ks * Il * max(N.H, 0)^ns",
        .doc = "POV-Ray finish `specular ks roughness 1/ns` (identical formula).",
        .schema = {number("ks", 0.5, 0.0, kMaxCoefficient, "specular coefficient"),
                   nonlinear(positive("ns", 40.0, "Blinn exponent; POV-Ray roughness = 1/ns")),
                   metallic_param(), albedo_param()},
        .needs = Need::DirectLight,
        .needs_of = highlight_needs};
    return i;
}

}  // namespace
SPECULA_PLUGIN(blinn_phong, TermPlugin, BlinnPhongTerm, info)
}  // namespace specula
