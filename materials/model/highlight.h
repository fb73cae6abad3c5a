// SPDX-License-Identifier: Apache-2.0
// What the two highlight terms (Phong's V.R and Blinn's N.H) share: the inputs ks, ns and
// metallic, the rule that shadowless lights give none, the clamp of the cosine, POV-Ray's
// metallic tint, and their needs. Each term supplies only its cosine.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "materials/model/metallic.h"
#include "materials/model/shading.h"
#include "materials/params/plugin_helpers.h"

namespace specula {

/// ks * Il * c^ns for the cosine that `Cosine` computes (in either precision), 0 where it is
/// not positive or the light is shadowless (POV-Ray gives such lights no highlights,
/// docs/povray-semantics.md 3); with kMetallic, tinted by metallic_tint at N.L; with kAlbedo,
/// ks scaled by Cosine::albedo(ns), POV-Ray's `albedo` rescaling for that highlight.
template <class Cosine, bool kMetallic, bool kAlbedo = false>
class HighlightTerm final : public TermOf<HighlightTerm<Cosine, kMetallic, kAlbedo>> {
  public:
    explicit HighlightTerm(const ParamSet& p)
        : m_ks(p.input("ks")), m_ns(p.input("ns")), m_metallic(p.input("metallic")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        if (!ls.highlights) return Vec3T<T>(T(0));
        // Clamped to 1: rounding can push a unit dot just above it, and c^ns then explodes.
        const T c = std::min(Cosine()(sp, ls), T(1));
        if (!(c > T(0))) return Vec3T<T>(T(0));
        const T ns = sp.input(m_ns);
        T ks = sp.input(m_ks);
        if constexpr (kAlbedo) ks *= Cosine::albedo(ns);
        const Vec3T<T> I = ks * std::pow(c, ns) * ls.Il;
        if constexpr (kMetallic)
            return I * metallic_tint(T(glm::dot(sp.N, ls.L)), sp.input(m_metallic), sp.base);
        return I;
    }

  private:
    NumberInput m_ks, m_ns, m_metallic;
};

/// The plugin's product: the plain highlight while metallic is the constant 0 and ks is not
/// an albedo.
template <class Cosine>
struct Highlight {
    static std::unique_ptr<ShadingTerm> create(const ParamSet& p) {
        const bool metallic = !is_constant(p, "metallic", 0.0);
        if (p.flag("albedo")) return metallic ? make<true, true>(p) : make<false, true>(p);
        return metallic ? make<true, false>(p) : make<false, false>(p);
    }
    template <bool kMetallic, bool kAlbedo>
    static std::unique_ptr<ShadingTerm> make(const ParamSet& p) {
        return std::make_unique<HighlightTerm<Cosine, kMetallic, kAlbedo>>(p);
    }
};

/// A highlight's albedo flag, the same for Phong's and Blinn's.
inline ParamSpec albedo_param() {
    return flag("albedo", false,
                "ks is an albedo: scaled so that 1 reflects all the light (POV-Ray's albedo)");
}

/// A highlight's metallic parameter, the same for Phong's and Blinn's.
inline ParamSpec metallic_param() {
    return number("metallic", 0.0, 0.0, 1.0,
                  "how far the highlight takes the surface colour (POV-Ray's metallic)");
}

/// A highlight with ks = 0 needs nothing.
inline Need highlight_needs(const ParamSet& p) {
    return is_zero(p, "ks") ? Need::None : Need::DirectLight;
}

}  // namespace specula
