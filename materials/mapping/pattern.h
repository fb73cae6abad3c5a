// SPDX-License-Identifier: Apache-2.0
// Patterns: a value at a surface interaction (checker, gradient, noise, marble, wood, granite,
// POV-Ray's geometric patterns, image textures: materials/plugins/patterns/), and the binding
// that makes any number or colour input of a material follow one through a map, as POV-Ray's
// pigment { pattern color_map { ... } } and pbrt's textures bound to parameters.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "materials/mapping/pov_noise.h"
#include "materials/model/interaction.h"
#include "materials/model/transform.h"
#include "materials/params/params.h"

namespace specula {

class TextureSource;
class PovNoiseSource;

/// What a pattern may need from the render it is created for, beyond its parameters.
struct PatternContext {
    TextureSource* textures = nullptr;  // image files, read and converted once per render
    /// Where the pattern's binding was written, for messages: "scene.json: /materials/m/color".
    std::string where;
    PovNoiseSource* pov_noise = nullptr;  // POV-Ray's noise, for the patterns that read it
};

/// The point a pattern reads, in pattern space, and how it moves over the pixel: the pixel's
/// footprint carried into pattern space (zero when the plan computes no derivatives). Filtered
/// patterns (image textures) integrate over it; the others read `q` alone.
struct PatternPoint {
    glm::dvec3 q{0.0};
    glm::dvec3 dqdx{0.0}, dqdy{0.0};
};

/// A pattern's output where it gives a colour of its own (MapStyle::Direct): the colour and
/// the share of light it lets through untinted (POV-Ray's transmit; an image_map `once`
/// outside the image is fully transparent white).
struct PatternColor {
    glm::dvec3 rgb{0.0};
    double transmit = 0.0;
};

/// A raster pattern (an image) used as a bump map: POV-Ray's bump_map samples at q
/// (docs/povray-semantics.md 10.2), the greyscales of the texel at q's image coordinates (g[0]),
/// of the one left of it a row down (g[1]) and right of it a row down (g[2]). False off a
/// `once` image.
class RasterHeights {
  public:
    virtual ~RasterHeights() = default;
    virtual bool bump_map_heights(const glm::dvec3& q, double g[3]) const = 0;
};

/// POV-Ray's own perturbation of a normal, for the patterns whose `normal { name }` is not the
/// slope of their value (bumps, dents, wrinkles, ripples, waves: docs/povray-semantics.md 10.3).
class PovNormalForm {
  public:
    virtual ~PovNormalForm() = default;
    /// The unit normal n, in POV-Ray's axes and pattern space, perturbed with amplitude A at
    /// Specula's pattern-space point q (the pattern warps it as for its value); unnormalised.
    virtual glm::dvec3 perturb(const glm::dvec3& q, const glm::dvec3& n, double A) const = 0;
};

/// The native side of a pattern plugin.
class Pattern {
  public:
    virtual ~Pattern() = default;
    /// Acquires what the pattern needs from the render (an image pattern loads its texture),
    /// once, before any evaluation; throws InputError naming ctx.where for bad input.
    virtual void prepare(const PatternContext& ctx) {}
    /// Direct patterns: the colour at a point. The default is the grey of value().
    virtual PatternColor color(const PatternPoint& p, const SurfaceInteraction& si) const {
        const double v = value(p.q, si);
        return {glm::dvec3(v), 0.0};
    }
    /// The pattern's value at pattern-space point q (the point after every placement, see
    /// PatternBinding), before the map. `si` gives what else the plan filled in.
    virtual double value(const glm::dvec3& q, const SurfaceInteraction& si) const = 0;
    /// The value at q moved by POV-Ray's turbulence warp of the pattern and then by d (in
    /// Specula's pattern axes): POV-Ray's slope method reads a normal's pattern at four points
    /// around the warped point and does not warp them again (docs/povray-semantics.md 10.1).
    /// A pattern without POV-Ray's turbulence warp reads value(q + d).
    virtual double value_around(const glm::dvec3& q, const glm::dvec3& d,
                                const SurfaceInteraction& si) const {
        return value(q + d, si);
    }
    /// What the pattern can do beyond a value, asked once when a material is compiled: null
    /// for patterns that are no raster.
    virtual const RasterHeights* raster() const { return nullptr; }
    /// POV-Ray's dedicated normal perturbation, asked once when a material is compiled: null
    /// for patterns whose POV-Ray normal is the slope of their value.
    virtual const PovNormalForm* pov_normal() const { return nullptr; }
};

/// How a map turns a pattern value into its output.
enum class MapStyle {
    /// A list of entries, one per integer value 0, 1, ... (checker): POV-Ray writes them as
    /// `checker A, B` and any input, linear or not, can follow it exactly.
    List,
    /// A colour_map: piecewise linear between entries (docs/povray-semantics.md 11.7).
    Blend,
    /// No map: the pattern gives the colour itself (an image texture, POV-Ray's image_map).
    Direct,
    /// The weighted mean of every entry, each entry's value its weight (POV-Ray's `average`
    /// with a pigment_map or normal_map): the pattern's own value plays no part.
    Average,
};

/// Where the pattern reads its point.
enum class Mapping {
    Solid,  // the object-space point: the pattern moves with its object (POV-Ray's default)
    UV,     // (u, v, 0) of the surface (POV-Ray's uv_mapping)
};

const char* to_string(Mapping m);

struct PatternBinding;

/// A map entry: its value and output, or a pattern of its own (POV-Ray's pigment_map entry
/// that is a pigment), whose output at the point replaces `out`.
struct MapEntry {
    double value = 0;
    glm::dvec3 out{0.0};  // a number in out.x
    std::shared_ptr<const PatternBinding> sub;
};

/// POV-Ray's `warp { turbulence }` among a pattern's placement steps: the point, as far as
/// the steps written before it have carried it, moves by POV-Ray's DTurbulence times `amount`
/// (per axis of POV-Ray's frame), with the warp's own octaves, omega and lambda
/// (docs/povray-semantics.md 11.1).
struct TurbulenceWarp {
    std::size_t at = 0;  // how many of the placement's steps are written before it
    glm::dvec3 amount{0.0};
    PovTurbulence turbulence;
    bool operator==(const TurbulenceWarp&) const = default;
};

/// A number or colour input that follows a pattern:
///   output = map(pattern(placement^-1(point)))
/// where point is the object-space hit (Solid) or (u, v, 0) (UV), and the placement is the
/// pattern's own transformation relative to its object. Turbulence warps written among the
/// placement's steps act where they are written: the steps after the last warp act first on
/// the point, then that warp, then the steps before it, and so on.
struct PatternBinding {
    PluginUse pattern;  // validated against the pattern plugin's schema
    Transform placement;
    std::vector<TurbulenceWarp> warps;  // in the order written, each after `at` steps
    Mapping mapping = Mapping::Solid;
    ParamType yields = ParamType::Color;  // Number or Color
    MapStyle style = MapStyle::Blend;
    std::vector<MapEntry> map;  // at least one entry, in the order written; empty for Direct
};

/// b's placement steps split at its warps: the steps before each warp (from the one before
/// it), then those after the last; warps.size() + 1 groups, in the order written.
std::vector<std::vector<TransformStep>> placement_groups(const PatternBinding& b);

/// Whether two bindings read the same pattern at the same point through maps of the same values
/// (the colour, filter and transmit of one POV-Ray rgbft colour map): then every point blends
/// the same entries of both with the same weights.
bool parallel(const PatternBinding& a, const PatternBinding& b);

/// Where a value falls in a map: output = out(prev) + f (out(cur) - out(prev)), or out(cur)
/// alone when prev == cur.
struct MapSpan {
    std::size_t prev = 0, cur = 0;
    double f = 0;
};

/// POV-Ray's Search_Blend_Map (docs/povray-semantics.md 11.7): the last entry at or above the
/// last value; else the first at or below the first; else linear between the first entry at
/// or above v and the one before it, an exact match taken as is. Values need not increase.
/// List maps pick the entry of index floor(v), clamped. Inline: it runs for every patterned
/// input of every hit.
inline MapSpan map_span(const std::vector<MapEntry>& map, MapStyle style, double v) {
    if (style == MapStyle::List) {
        const double i = std::floor(v);
        const std::size_t k = i <= 0 ? 0 : std::min(map.size() - 1, std::size_t(i));
        return {k, k, 0.0};
    }
    // POV-Ray's order: the last entry first, which matters for maps whose values do not
    // increase (POV-Ray accepts them, and so does Specula).
    const std::size_t last = map.size() - 1;
    if (v >= map.back().value) return {last, last, 0.0};
    if (v <= map.front().value) return {0, 0, 0.0};
    std::size_t c = 1;
    while (v > map[c].value)
        ++c;
    if (v == map[c].value) return {c, c, 0.0};
    return {c - 1, c, (v - map[c - 1].value) / (map[c].value - map[c - 1].value)};
}

/// The weights sum of an Average map (never 0: resolve_binding refuses it).
double total_weight(const std::vector<MapEntry>& map);

/// The output of a map of constant entries at v (no entry with a sub-pattern); an Average map's
/// weighted mean whatever v.
inline glm::dvec3 lookup(const std::vector<MapEntry>& map, MapStyle style, double v) {
    if (style == MapStyle::Average) {
        glm::dvec3 sum(0.0);
        for (const MapEntry& e : map)
            sum += e.value * e.out;
        return sum / total_weight(map);
    }
    const MapSpan s = map_span(map, style, v);
    if (s.prev == s.cur) return map[s.cur].out;
    const glm::dvec3& a = map[s.prev].out;
    return a + s.f * (map[s.cur].out - a);
}

/// Whether any entry of b's map, at any depth, is a pattern of its own.
bool nested(const PatternBinding& b);

/// Calls f(x) for b and for every sub-pattern of its map, at every depth: a nested map's
/// output is a blend of their constant outputs and Direct colours, so bounds over them hold.
template <class F>
void for_each_binding(const PatternBinding& b, F&& f);

template <class F>
void for_each_binding(const PatternBinding& b, F&& f) {
    f(b);
    for (const MapEntry& e : b.map)
        if (e.sub) for_each_binding(*e.sub, f);
}

}  // namespace specula
