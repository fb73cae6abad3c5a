// SPDX-License-Identifier: Apache-2.0
#include "renderer/rebase.h"

#include <glm/geometric.hpp>

namespace specula {
namespace {

void shift_points(PluginUse& use, const PluginInfo* info, const glm::dvec3& offset) {
    if (!info) return;
    for (const ParamSpec& spec : info->schema.specs())
        if (spec.is_point && use.params.has(spec.name))
            use.params.set_unchecked(spec.name, use.params.vec(spec.name) - offset);
}

}  // namespace

Scene translated(const Scene& scene, const glm::dvec3& offset, const Registry& reg) {
    Scene s = scene;
    s.camera.location -= offset;
    s.camera.look_at -= offset;
    // Shapes keep their object-space parameters; the move joins their placement, composed
    // in double so that a shape far away lands exactly where it should near the camera.
    TransformStep back;
    back.kind = TransformStep::Kind::Translate;
    back.v = -offset;
    for (ObjectDesc& o : s.objects)
        o.transform = o.transform.then(Transform({back}));
    for (PluginUse& l : s.lights)
        shift_points(l, reg.find_info(PluginKind::Light, l.type), offset);
    for (PluginUse& e : s.atmosphere)
        shift_points(e, reg.find_info(PluginKind::Effect, e.type), offset);
    for (MaterialDesc& m : s.materials)
        for (PluginUse& t : m.terms)
            shift_points(t, reg.find_info(PluginKind::Term, t.type), offset);
    // Patterns are placed relative to their object, so they move with it and need nothing.
    return s;
}

}  // namespace specula
