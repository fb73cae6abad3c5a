// SPDX-License-Identifier: Apache-2.0
// A material bound to its native plugin instances: the record its terms read their inputs
// from, the patterns those inputs follow, its bump map and its terms. Compiled once per render
// (and once per Gouraud or scanline model); materials/model/local_model.h sums its terms under a
// scene's lights, the one place the local illumination model is written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/model/dispersion.h"
#include "materials/model/fade.h"
#include "materials/model/irid.h"
#include "materials/model/shading.h"

namespace specula {

class Registry;
struct Scene;
struct MaterialDesc;

/// The most floats one material's record may hold (its colour and every term input), so that a
/// per-hit copy of it fits on the stack at every recursion level.
inline constexpr std::size_t kMaxRecord = 64;

/// A pattern's turbulence warps ready to evaluate (docs/povray-semantics.md 11.1): each
/// displaces the point in POV-Ray's axes (z mirrored) by DTurbulence times its amount, then
/// undoes the placement steps written before it, up to the previous warp.
struct CompiledWarps {
    struct Stage {
        glm::dvec3 amount{0.0};
        PovTurbulence turbulence;
        glm::dmat4 then{1.0};
    };
    std::vector<Stage> stages;        // in the order they act on the point
    const PovNoise* noise = nullptr;  // POV-Ray's noise, when there are stages

    bool empty() const { return stages.empty(); }
    /// The point q (taken through the pattern's from_object) after the warps.
    glm::dvec3 apply(const glm::dvec3& q) const;
    /// The same for a pattern point; its footprint follows the steps' linear parts, the
    /// displacement's own stretch left out.
    void apply(PatternPoint& pp) const;
};

/// b's warps, compiled; `from_object` receives the inverse of the steps after the last warp
/// (with no warps, of the whole placement). Throws as require_pov_noise when there are warps
/// and ctx has no POV-Ray noise.
CompiledWarps compile_warps(const PatternBinding& b, const PatternContext& ctx,
                            glm::dmat4& from_object);

/// A number or colour input following a pattern, ready to evaluate.
struct CompiledBinding {
    std::uint16_t slot = 0;  // where its value goes in the record
    bool colour = true;      // three floats from `slot`, else one
    std::unique_ptr<Pattern> pattern;
    /// The inverse of the pattern's placement; with turbulence warps, of the steps after the
    /// last warp, and `pattern` then takes the point through the warps and the other steps.
    glm::dmat4 from_object{1.0};
    Mapping mapping = Mapping::Solid;
    bool direct = false;  // the pattern gives the colour itself (MapStyle::Direct)
    MapStyle style = MapStyle::Blend;
    std::vector<MapEntry> map;
    /// Per map entry, its own pattern (POV-Ray's pigment_map entry), or null; empty when no
    /// entry has one. Each reads the object-space point through its own placement.
    std::vector<std::unique_ptr<CompiledBinding>> subs;
};

/// A material's bump map, ready to evaluate.
struct CompiledBump {
    std::unique_ptr<Pattern> pattern;
    /// The inverse of the height pattern's placement, as CompiledBinding's (with warps, of
    /// the steps after the last one), and of its whole placement: the normal's frame, which
    /// POV-Ray carries through the placement's steps and not through its warps.
    glm::dmat4 from_object{1.0}, frame{1.0};
    CompiledWarps warps;
    Mapping mapping = Mapping::Solid;
    /// An image's: POV-Ray's bump_map samples, greyscale heights; null for other patterns.
    const RasterHeights* raster = nullptr;
    /// POV-Ray's dedicated perturbation of the pattern (method PovRay only), else null.
    const PovNormalForm* form = nullptr;
    BumpMethod method = BumpMethod::Blinn;
    /// POV-Ray's method reads the bump_size, accuracy and slope_map values in single
    /// precision, as POV-Ray holds them.
    double size = 0.5, step = 0.02;
    std::vector<SlopeEntry> slope_map;  // the slope method's; empty: none
    /// POV-Ray's normal_map: the entries' values (in `value`), looked up by the pattern's map
    /// style, and their normals; empty: the height perturbs.
    MapStyle style = MapStyle::Blend;
    std::vector<MapEntry> entry_values;
    std::vector<std::unique_ptr<CompiledBump>> entries;
};

/// A material as a flat record of coefficients (materials/params/params.h) plus its terms. The record
/// is [C.r, C.g, C.b, the first term's inputs, the second's, ...]; an input bound to a pattern
/// holds 0 there and its binding says where the pattern's value goes.
struct CompiledMaterial {
    std::vector<float> record;
    std::vector<CompiledBinding> bindings;
    float ior = 1.0f;
    Fade fade;              // the solid's interior fade (materials/model/fade.h)
    float caustics = 0.0f;  // the exponent of the fake caustics' gain: kCausticsScale x caustics
    /// The solid's dispersion and its bands (materials/model/dispersion.h); POV-Ray holds the
    /// dispersion as a float too.
    float dispersion = 1.0f;
    int dispersion_samples = kDefaultDispersionSamples;
    bool reflects = false, transmits = false;  // some term asks for mirror / refracted rays
    /// Some reflecting term weighs the mirror ray other than by its reflectivity.
    bool weighs_reflection = false;
    /// The power the mirrored colour is raised to (1 / POV-Ray's reflection exponent): one
    /// per material, as one mirror ray serves every reflecting term.
    float reflection_power = 1.0f;
    /// Some term asks that the transmitted light lose what the surface reflects, and the
    /// material reflects (false otherwise: nothing to lose).
    bool conserves_energy = false;
    /// Some term takes light from behind the surface (ShadingTerm::lit_from_behind): the
    /// lights behind it are then traced and summed too, for those terms alone.
    bool lit_from_behind = false;
    /// The finish's iridescence (materials/model/irid.h): a factor on each light's direct
    /// light and on the mirrored colour; off while its amount is 0.
    Irid irid;
    std::vector<std::unique_ptr<ShadingTerm>> terms;
    std::vector<const ShadingTerm*> preparing;  // the terms whose prepare() does something
    std::unique_ptr<CompiledBump> bump;         // null: no bump map
    /// A layered material's layers, top first (materials/model/layers.h), each a plain
    /// material of the same scene; it has no record, terms or bump of its own, only the
    /// interior (ior, fade, caustics). `reflects` holds when a layer reflects, `transmits` when
    /// every layer transmits. Empty for a plain material.
    std::vector<const CompiledMaterial*> layers;
    const CompiledMaterial* top_layer = nullptr;  // layers.front() of a layered material
    /// What a shadow ray crossing the surface needs beyond its transmission: several layers,
    /// or fake caustics.
    bool shadow_extras = false;
    /// The material whose terms shade the surface's top: the first layer, or itself. Set by
    /// link_layers, for the materials of a compiled scene (which stay where they are); one
    /// load per hit, where a test of top_layer would add a branch.
    const CompiledMaterial* shading = nullptr;

    const CompiledMaterial& top() const { return *shading; }

    /// Binds `m` of `scene` to the plugins of `reg`. Pattern inputs and the bump map read image
    /// files through `textures` and POV-Ray's noise through `pov_noise` (either may be null
    /// when the material needs none). Throws InputError for an unknown plugin or a record over
    /// kMaxRecord.
    /// `origin`: where the scene's render space sits in the world (RenderFrame::origin), for
    /// a turbulent iridescent film, which reads the world-space point.
    static CompiledMaterial compile(const MaterialDesc& m, const Registry& reg, const Scene& scene,
                                    TextureSource* textures, PovNoiseSource* pov_noise = nullptr,
                                    const glm::dvec3& origin = glm::dvec3(0.0));

    /// Points each layered material of `all` (compiled from `scene`'s materials, in order) at
    /// its layers there; `all` must not move afterwards.
    static void link_layers(std::vector<CompiledMaterial>& all, const Scene& scene);

    /// A material of these terms alone, with no record of its own: the caller's surface point
    /// brings the inputs (the property tests, which build terms from random parameters).
    static CompiledMaterial of_terms(std::vector<std::unique_ptr<ShadingTerm>> terms);

    /// Runs the prepare() hook of every term that has one, in the terms' order: what makes the
    /// surface transparent (opacity, transmission) before any term is summed.
    template <class SP>
    void prepare(SP& sp) const {
        for (const ShadingTerm* t : preparing)
            t->prepare(sp);
    }
};

}  // namespace specula
