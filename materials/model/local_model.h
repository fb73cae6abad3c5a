// SPDX-License-Identifier: Apache-2.0
// The local illumination model: at each shaded point, the sum of its material's ambient parts
// and, for every light that reaches the point from in front, of their direct parts. Written
// once, over the precision (float on the hot path, double for the reference) and over a batch
// of points; the ray tracer (with its shadow rays as the visibility), its double-precision
// reference, Gouraud's vertex intensities, the scanline rasterizer and the property tests all
// call it, so what the tests prove is what renders.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/geometric.hpp>

#include "materials/model/compiled_material.h"

namespace specula {

/// The parts of the sum a render asks for (its plan may skip either when no term needs it).
struct LocalParts {
    bool ambient = true, direct = true;
};

/// How one light meets each point of a batch (LightCase in `on`): not at all; from in front
/// (N.L > kBacklightEpsilon, N facing the viewer), which every term sums; or from behind, which
/// only the terms lit from behind sum (POV-Ray's backside diffuse) and which is kept only for a
/// material that has one: a light behind any other surface adds nothing, no diffuse and no
/// highlight, as in POV-Ray.
enum LightCase : char { kUnlit = 0, kInFront = 1, kBehind = 2 };

/// For `light`, the scene's light number `index`, at each point of the batch: ls[i] its sample
/// and on[i] its LightCase (kUnlit where mat[i] is null or the light does not reach the point).
template <class SP, class T = typename SP::Scalar>
[[gnu::always_inline]] inline void light_cases(const Light& light, std::uint32_t index,
                                               const SP* sp, const CompiledMaterial* const* mat,
                                               int n, BasicLightSample<T>* ls, char* on) {
    for (int i = 0; i < n; ++i) {
        ls[i] = BasicLightSample<T>{};
        const bool reaches = mat[i] && light.illuminate(sp[i].P, ls[i]);
        ls[i].light = index;
        on[i] = reaches && glm::dot(sp[i].N, ls[i].L) > T(kBacklightEpsilon) ? kInFront
                : reaches && mat[i]->lit_from_behind                         ? kBehind
                                                                             : kUnlit;
    }
}

namespace local_detail {

// A term's part over a run of points, added to out[]: the term's batch hook in float (one
// virtual call per run), the one-point hook per point in double.
// A run of one point (a secondary hit, a vertex, a pixel of the rasterizer) takes the one-point
// hook, which gives the batch hook's value (tests/materials) without its loop.
inline void add_ambient(const ShadingTerm& t, const SurfacePoint* sp, int n, const glm::vec3& Ia,
                        glm::vec3* out) {
    if (n == 1)
        out[0] += t.ambient(sp[0], Ia);
    else
        t.ambient_batch(sp, n, Ia, out);
}
inline void add_ambient(const ShadingTerm& t, const SurfacePointD* sp, int n, const glm::dvec3& Ia,
                        glm::dvec3* out) {
    for (int i = 0; i < n; ++i)
        out[i] += t.ambient(sp[i], Ia);
}
inline void add_direct(const ShadingTerm& t, const SurfacePoint* sp, const LightSample* ls, int n,
                       glm::vec3* out) {
    if (n == 1)
        out[0] += t.direct(sp[0], ls[0]);
    else
        t.direct_batch(sp, ls, n, out);
}
inline void add_direct(const ShadingTerm& t, const SurfacePointD* sp, const LightSampleD* ls, int n,
                       glm::dvec3* out) {
    for (int i = 0; i < n; ++i)
        out[i] += t.direct(sp[i], ls[i]);
}
// A light behind the surface, for the terms lit from behind: rare, so one point at a time.
template <class SP, class T = typename SP::Scalar>
void add_behind(const ShadingTerm& t, const SP* sp, const BasicLightSample<T>* ls, int n,
                Vec3T<T>* out) {
    if (!t.lit_from_behind()) return;
    for (int i = 0; i < n; ++i)
        out[i] += t.direct_behind(sp[i], ls[i]);
}

// One light's direct light at a run of points of an iridescent material, in front of them
// (kInFront) or behind: each point's parts summed first, as POV-Ray sums them, then multiplied
// by the film's factor for that light (materials/model/irid.h), one point at a time. Out of
// line: the loop above it keeps the code it has for every other material.
template <class SP, class T = typename SP::Scalar>
[[gnu::noinline]] void add_iridescent(const CompiledMaterial& m, const SP* sp,
                                      const BasicLightSample<T>* ls, char on, int n,
                                      Vec3T<T>* out) {
    for (int i = 0; i < n; ++i) {
        Vec3T<T> light(T(0));
        for (const auto& t : m.terms)
            if (on == kInFront)
                add_direct(*t, sp + i, ls + i, 1, &light);
            else
                add_behind(*t, sp + i, ls + i, 1, &light);
        const double film = double(sp[i].inputs[m.irid.slot]);
        out[i] += light * m.irid.factor(film, sp[i].N, ls[i].L, sp[i].V);
    }
}

// Calls f(a, b) for each run [a, b) of points of one material and one non-zero key(i).
template <class Key, class F>
[[gnu::always_inline]] inline void runs(const CompiledMaterial* const* mat, int n, Key key, F f) {
    for (int a = 0; a < n;) {
        if (!mat[a] || !key(a)) {
            ++a;
            continue;
        }
        int b = a + 1;
        while (b < n && mat[b] == mat[a] && key(b) == key(a))
            ++b;
        f(a, b);
        a = b;
    }
}

}  // namespace local_detail

/// Adds to result[i] the local illumination of point sp[i] shaded by material mat[i] (nullptr:
/// not shaded here), in the order one point alone takes: its ambient parts term by term, then
/// light by light its direct parts term by term, so that every point's sum is the same to the
/// bit however the batch is cut. Each term is called once per run of neighbouring points of
/// its material. The points' terms must be prepared (CompiledMaterial::prepare).
///
/// `ls` and `on` are scratch for n points. `visible(light, sp, ls, on, n)` runs after
/// each light's samples are found: it scales ls[i].Il by the light's visibility from point i
/// and clears on[i] (to kUnlit) where nothing gets through (the ray tracer traces shadow rays
/// there); it keeps every other value of on[i].
template <class SP, class Lights, class Visibility, class T = typename SP::Scalar>
void shade_local(const SP* sp, const CompiledMaterial* const* mat, int n, const Lights& lights,
                 const Vec3T<T>& Ia, Vec3T<T>* result, BasicLightSample<T>* ls, char* on,
                 Visibility&& visible, LocalParts parts = {}) {
    using local_detail::runs;
    if (parts.ambient)
        runs(
            mat, n, [](int) { return true; },
            [&](int a, int b) {
                for (const auto& t : mat[a]->terms)
                    local_detail::add_ambient(*t, sp + a, b - a, Ia, result + a);
            });
    if (!parts.direct || n == 0) return;
    std::uint32_t index = 0;
    for (const auto& light : lights) {
        light_cases(*light, index++, sp, mat, n, ls, on);
        visible(*light, sp, ls, on, n);
        runs(
            mat, n, [&](int i) { return on[i]; },
            [&](int a, int b) {
                if (mat[a]->irid.on()) [[unlikely]]
                    local_detail::add_iridescent(*mat[a], sp + a, ls + a, on[a], b - a, result + a);
                else if (on[a] == kInFront)
                    for (const auto& t : mat[a]->terms)
                        local_detail::add_direct(*t, sp + a, ls + a, b - a, result + a);
                else
                    for (const auto& t : mat[a]->terms)
                        local_detail::add_behind(*t, sp + a, ls + a, b - a, result + a);
            });
    }
}

/// One point: its material's terms prepared, then the sum above with no shadows (every light
/// that reaches the point lights it fully).
template <class SP, class Lights, class T = typename SP::Scalar>
Vec3T<T> shade_point(const CompiledMaterial& m, SP& sp, const Lights& lights, const Vec3T<T>& Ia) {
    m.prepare(sp);
    Vec3T<T> result(T(0));
    BasicLightSample<T> ls;
    char on = 0;
    const CompiledMaterial* mat = &m;
    const auto unshadowed = [](const Light&, const SP*, BasicLightSample<T>*, char*, int) {};
    shade_local(&sp, &mat, 1, lights, Ia, &result, &ls, &on, unshadowed);
    return result;
}

/// A float hit as the double-precision reference sees it: its point, normal and view
/// direction, its colour and the values its terms' prepare() left (eta, opacity,
/// transmission), all widened exactly, and its `count` inputs copied into `record`, which the
/// result points at. `--precision double` shades from this, so that float and double start
/// from the same numbers and differ by the shading alone.
inline SurfacePointD widened(const SurfacePoint& sp, std::size_t count, double* record) {
    SurfacePointD d;
    for (std::size_t i = 0; i < count; ++i)
        record[i] = double(sp.inputs[i]);
    d.inputs = record;
    d.base = glm::dvec3(sp.base);
    d.eta = double(sp.eta);
    d.opacity = double(sp.opacity);
    d.transmission = glm::dvec3(sp.transmission);
    d.P = glm::dvec3(sp.P);
    d.N = glm::dvec3(sp.N);
    d.V = glm::dvec3(sp.V);
    return d;
}

}  // namespace specula
