// SPDX-License-Identifier: Apache-2.0
#include "renderer/compile.h"

#include "imaging/error.h"
#include "materials/model/plugin.h"
#include "renderer/mesh_shading.h"

namespace specula {

CompiledScene compile_scene(const Scene& scene, const Registry& reg, const RenderFrame& frame,
                            TextureSource* textures, PovNoiseSource* pov_noise) {
    CompiledScene c;
    for (const MaterialDesc& m : scene.materials)
        c.materials.push_back(
            CompiledMaterial::compile(m, reg, scene, textures, pov_noise, frame.origin));
    CompiledMaterial::link_layers(c.materials, scene);
    for (const PluginUse& l : scene.lights)
        c.lights.push_back(reg.require<LightPlugin>(l.type, scene.source).create(l.params));
    for (const PluginUse& e : scene.atmosphere)
        c.atmosphere.push_back(reg.require<EffectPlugin>(e.type, scene.source).create(e.params));
    for (const ObjectDesc& o : scene.objects) {
        c.shapes.push_back(reg.require<ShapePlugin>(o.shape.type, scene.source)
                               .create(o.shape.params, o.transform, frame));
        c.object_material.push_back(o.material);
        c.object_from_render.push_back(glm::dmat3(o.transform.inverse()));
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectDesc& o = scene.objects[i];
        if (o.facets.empty()) continue;
        const std::string why =
            facets_parent_error(o, reg, scene.source + ": /objects/" + std::to_string(i));
        if (!why.empty()) throw InputError(why);
        c.facets.resize(scene.objects.size());
        c.facets[i] = FacetLookup(o.facets);
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        c.shadow_opaque.push_back(!c.faceted(int(i)) &&
                                  !c.materials[std::size_t(c.object_material[i])].transmits);
    c.vertex_colors = gouraud_tables(scene, c.shapes, reg);
    c.ambient_light = glm::vec3(scene.ambient_light);
    c.background = glm::vec3(scene.background);
    if (scene.environment)
        c.environment = std::make_unique<EnvironmentLookup>(*scene.environment, reg, textures,
                                                            scene.background);
    c.max_trace_level = scene.max_trace_level;
    c.adc_bailout = float(scene.adc_bailout);
    return c;
}

}  // namespace specula
