// SPDX-License-Identifier: Apache-2.0
// What the two highlight terms (Phong's V.R and Blinn's N.H) share: the inputs ks and ns,
// the rule that shadowless lights give none, the clamp of the cosine, and their needs. Each
// term supplies only its cosine.
#pragma once

#include <algorithm>
#include <cmath>

#include "materials/model/shading.h"
#include "materials/params/plugin_helpers.h"

namespace specula {

/// ks * Il * c^ns for the cosine that `Cosine` computes (in either precision), 0 where it is not positive or the
/// light is shadowless (POV-Ray gives such lights no highlights, docs/povray-semantics.md 3).
template <class Cosine>
class HighlightTerm final : public TermOf<HighlightTerm<Cosine>> {
  public:
    explicit HighlightTerm(const ParamSet& p) : m_ks(p.input("ks")), m_ns(p.input("ns")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        if (!ls.highlights) return Vec3T<T>(T(0));
        // Clamped to 1: rounding can push a unit dot just above it, and c^ns then explodes.
        const T c = std::min(Cosine()(sp, ls), T(1));
        return c > T(0) ? sp.input(m_ks) * std::pow(c, sp.input(m_ns)) * ls.Il : Vec3T<T>(T(0));
    }

  private:
    NumberInput m_ks, m_ns;
};

/// A highlight with ks = 0 needs nothing.
inline Need highlight_needs(const ParamSet& p) {
    return is_zero(p, "ks") ? Need::None : Need::DirectLight;
}

}  // namespace specula
