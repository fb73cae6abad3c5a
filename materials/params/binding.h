// SPDX-License-Identifier: Apache-2.0
// Building a PatternBinding from what a scene file or the C++ builder says, with the same
// checks and messages for both: the pattern and its parameters, the map against the input it
// feeds, the placement.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/model/registry.h"
#include "materials/model/transform.h"
#include "materials/params/args.h"

namespace specula {

/// A binding as written, before validation.
/// The largest map value accepted (POV-Ray accepts any; usual maps lie in [0, 1]).
inline constexpr double kMaxMapValue = 1e6;

struct BindingRequest {
    std::string pattern;                       // pattern plugin name
    std::map<std::string, ParamValue> params;  // the pattern's own parameters
    std::vector<TransformStep> placement;      // the pattern's placement in object space
    /// POV-Ray's `warp { turbulence }` among the placement's steps: each after `at` of them,
    /// with the parameters of Turbulence::params() (turbulence, octaves, omega, lambda).
    struct Warp {
        std::size_t at = 0;
        std::map<std::string, ParamValue> params;
    };
    std::vector<Warp> warps;
    Mapping mapping = Mapping::Solid;
    /// List patterns: one output per entry, in order (value ignored). Blend patterns: value
    /// and output per entry, in the order written (values need not increase: POV-Ray's
    /// lookup, materials/mapping/pattern.h). Numbers are in out.x.
    std::vector<MapEntry> map;
    /// Per map entry, a pattern of its own in place of its output (POV-Ray's pigment_map entry
    /// that is a pigment), or null; empty when no entry has one. Each is validated for the
    /// same input as its parent, in object space like it (its placement is its own).
    std::vector<std::shared_ptr<const BindingRequest>> subs;
    /// Where each entry was written, for messages: its JSON entry and the positions of its
    /// value and output there (a range entry [a, b, out_a, out_b] gives two entries, at 0 and
    /// 2, and at 1 and 3). Empty: entry i at "/map/<i>", value at 0 and output at 1.
    struct Source {
        std::size_t entry = 0;
        int value = 0, output = 1;
    };
    std::vector<Source> map_where;
};

/// The pattern plugin `name`, or InputError "<where>/pattern: unknown pattern ..." listing the
/// known ones (the JSON reader needs it before the map, to read the map by its style).
const PatternPlugin& find_pattern(const Registry& reg, const std::string& name,
                                  const std::string& where);

/// Validates `req` for the input `target` (a number or colour parameter): InputError naming
/// `where` ("scene.json: /materials/m/lambert/kd") and what was expected.
BindingPtr resolve_binding(const Registry& reg, const ParamSpec& target, const BindingRequest& req,
                           const std::string& where);

/// A bump map as written: its height pattern (no map), amplitude, method and step.
struct BumpRequest {
    BindingRequest height;
    double size = 0.5;
    BumpMethod method = BumpMethod::Blinn;
    double step = 0.02;
    std::vector<SlopeEntry> slope_map;
    /// POV-Ray's normal_map: [value, normal] entries (a list pattern's normals, value unused).
    std::vector<std::pair<double, std::shared_ptr<const BumpRequest>>> normal_map;
};

/// Validates `req` as a material's "normal": InputError naming `where`
/// ("scene.json: /materials/m/normal"). An image's colour space defaults to raw (a height map
/// is data, as POV-Ray reads bump_map files without gamma).
BumpPtr resolve_bump(const Registry& reg, const BumpRequest& req, const std::string& where);

/// A fluent form of BindingRequest for C++ scenes:
///   bind("checker").scale({0.5, 0.5, 0.5}).colors({{1, 1, 1}, {0, 0, 0}})
class PatternRef {
  public:
    explicit PatternRef(std::string pattern) { m_req.pattern = std::move(pattern); }
    PatternRef& param(const std::string& name, Arg v);
    PatternRef& translate(const glm::dvec3& v);
    PatternRef& rotate(const glm::dvec3& degrees);
    PatternRef& scale(const glm::dvec3& v);
    /// POV-Ray's `warp { turbulence amount octaves omega lambda }` after the steps so far; the
    /// steps added after it act before it on the point (docs/scene-format.md).
    PatternRef& turbulence_warp(Arg amount, int octaves = 6, double omega = 0.5,
                                double lambda = 2.0);
    PatternRef& uv_mapping();
    /// List entries (checker), for a colour input or a number input.
    PatternRef& colors(const std::vector<glm::dvec3>& outputs);
    PatternRef& values(const std::vector<double>& outputs);
    /// Blend entries (value, output), for a colour input or a number input.
    PatternRef& color_map(const std::vector<std::pair<double, glm::dvec3>>& entries);
    PatternRef& value_map(const std::vector<std::pair<double, double>>& entries);
    /// One more entry whose output is a pattern of its own (POV-Ray's pigment_map entry): for
    /// list patterns the value is ignored. Mixes with the entries above, in the order called.
    PatternRef& entry(double value, const PatternRef& sub);
    PatternRef& entry(double value, const glm::dvec3& output);
    PatternRef& entry(double value, double output) {
        return entry(value, glm::dvec3(output, 0, 0));
    }
    const BindingRequest& request() const { return m_req; }

  private:
    BindingRequest m_req;
};

inline PatternRef bind(const std::string& pattern) {
    return PatternRef(pattern);
}

}  // namespace specula
