// SPDX-License-Identifier: Apache-2.0
// POV-Ray implementations of the built-in plugins: each one's template from povray_templates/
// and, where POV-Ray wants a derived value, the named conversion from conventions.h.
#include <memory>

#include <glm/geometric.hpp>

#include "translator/pov_impl.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void shadowless(const ParamSet& p, TemplateArgs& a) {
    a.erase("shadows");
    a["shadowless"] = p.flag("shadows") ? "" : "\n  shadowless";
}

std::map<std::string, std::unique_ptr<PovImpl>> make_table() {
    std::map<std::string, std::unique_ptr<PovImpl>> t;
    auto add = [&](const std::string& key, const std::string& path, PovImpl::Derive d = {}) {
        t[key] = std::make_unique<PovImpl>(path, builtin_template(path), std::move(d));
    };
    add("term/ambient", "terms/ambient.pov");
    add("term/lambert", "terms/lambert.pov");
    add("term/phong", "terms/phong.pov", [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
        a.erase("ns");
        a["phong_size"] = sdl_number(phong_size_from_ns(p.number("ns")));
    });
    add("term/blinn_phong", "terms/blinn_phong.pov",
        [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
            a.erase("ns");
            a["roughness"] = sdl_number(roughness_from_blinn_ns(p.number("ns")));
        });
    add("light/point", "lights/point.pov",
        [](const ParamSet& p, const PovContext&, TemplateArgs& a) { shadowless(p, a); });
    add("light/directional", "lights/directional.pov",
        [](const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
            shadowless(p, a);
            const glm::dvec3 dir = p.vec("direction");
            const glm::dvec3 center = parallel_light_center(ctx.bounds, dir);
            a.erase("direction");
            a["center"] = sdl_vector(to_pov(center));
            a["point_at"] = sdl_vector(to_pov(center + glm::normalize(dir)));
        });
    return t;
}

}  // namespace

const PovImpl* builtin_pov_impl(PluginKind kind, const std::string& name) {
    static const auto table = make_table();
    auto it = table.find(std::string(to_string(kind)) + "/" + name);
    return it == table.end() ? nullptr : it->second.get();
}

}  // namespace specula
