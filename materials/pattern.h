// SPDX-License-Identifier: Apache-2.0
// Patterns: a value at a surface interaction (checker, gradient; noise, marble and image
// textures to come), and the binding that makes any number or colour input of a material
// follow one through a map, as POV-Ray's pigment { pattern color_map { ... } } and pbrt's
// textures bound to parameters.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "materials/interaction.h"
#include "materials/params.h"
#include "materials/transform.h"

namespace specula {

/// The native side of a pattern plugin.
class Pattern {
  public:
    virtual ~Pattern() = default;
    /// The pattern's value at pattern-space point q (the point after every placement, see
    /// PatternBinding), before the map. `si` gives what else the plan filled in.
    virtual double value(const glm::dvec3& q, const SurfaceInteraction& si) const = 0;
    /// A batch of points (a packet of hits); the default loops over value().
    virtual void values(const glm::dvec3* q, const SurfaceInteraction* si, int n,
                        double* out) const {
        for (int i = 0; i < n; ++i)
            out[i] = value(q[i], si[i]);
    }
};

/// How a map turns a pattern value into its output.
enum class MapStyle {
    /// A list of entries, one per integer value 0, 1, ... (checker): POV-Ray writes them as
    /// `checker A, B` and any input, linear or not, can follow it exactly.
    List,
    /// A colour_map: piecewise linear between entries (POVRAY.md 11.7).
    Blend,
};

/// Where the pattern reads its point.
enum class Mapping {
    Solid,  // the object-space point: the pattern moves with its object (POV-Ray's default)
    UV,     // (u, v, 0) of the surface (POV-Ray's uv_mapping)
};

const char* to_string(Mapping m);

struct MapEntry {
    double value = 0;
    glm::dvec3 out{0.0};  // a number in out.x
};

/// A number or colour input that follows a pattern:
///   output = map(pattern(placement^-1(point)))
/// where point is the object-space hit (Solid) or (u, v, 0) (UV), and the placement is the
/// pattern's own transformation relative to its object.
struct PatternBinding {
    PluginUse pattern;  // validated against the pattern plugin's schema
    Transform placement;
    Mapping mapping = Mapping::Solid;
    ParamType yields = ParamType::Color;  // Number or Color
    MapStyle style = MapStyle::Blend;
    std::vector<MapEntry> map;  // sorted by value, at least one entry
};

/// POV-Ray's Search_Blend_Map (POVRAY.md 11.7): the first entry at or below the first value,
/// the last at or above the last; else linear between the neighbours, an exact match taken
/// as is. List maps pick the entry of index floor(v), clamped.
glm::dvec3 lookup(const std::vector<MapEntry>& map, MapStyle style, double v);

}  // namespace specula
