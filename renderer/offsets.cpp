// SPDX-License-Identifier: Apache-2.0
#include "renderer/offsets.h"

namespace specula {

double scene_extent(const Scene& local, const Geometry& geo, const Registry& reg) {
    double S = geo.extent();
    // Every light parameter declared as a point (a position, a spotlight's target), as
    // renderer/rebase.h moves them.
    for (const PluginUse& l : local.lights)
        if (const PluginInfo* info = reg.find_info(PluginKind::Light, l.type))
            for (const ParamSpec& spec : info->schema.specs())
                if (spec.is_point && l.params.has(spec.name))
                    S = std::max(S, glm::length(l.params.vec(spec.name)));
    return S;
}

}  // namespace specula
