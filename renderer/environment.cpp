// SPDX-License-Identifier: Apache-2.0
#include "renderer/environment.h"

#include <glm/mat3x3.hpp>

#include <algorithm>

#include "imaging/error.h"
#include "imaging/texture.h"
#include "materials/mapping/image_colorspace.h"
#include "materials/model/interaction.h"

namespace specula {
namespace {

// The cross coordinates of a POV-Ray-axes direction on face f, as a point of the planar image.
glm::dvec3 cross_point(CubeFace f, const glm::dvec3& pov) {
    double s, t;
    cube_cross(f, pov.x, pov.y, pov.z, s, t);
    return {s, t, 0.0};
}

glm::dvec3 to_pov(const glm::dvec3& v) {
    return {v.x, v.y, -v.z};
}

}  // namespace

void check_cube_cross(const EnvironmentDesc& env, TextureSource& textures) {
    if (env.layout != EnvironmentLayout::cube || env.cube_faces() || env.images.empty()) return;
    const ParamSet& p = env.images[0].params;
    const std::string file = p.str("file");
    const std::string where = env.where + "/file: ";
    std::shared_ptr<const Texture> tex;
    try {
        tex = textures.get(file, image_colorspace(file, p.str("colorspace")));
    } catch (const InputError& e) {
        throw InputError(where + e.what());
    }
    const long long w = tex->width, h = tex->height;
    if (w * 3 == h * 4) return;
    // The nearest 4:3 sizes, to say what would do.
    const long long cell = std::max(1LL, (w / 4 + h / 3) / 2);
    throw InputError(where + file + ": a cube cross is 4 x 3 square cells (POV-Ray's warp " +
                     "{ cubic }); the image is " + std::to_string(w) + "x" + std::to_string(h) +
                     ", expected a width:height of 4:3 (e.g. " + std::to_string(4 * cell) + "x" +
                     std::to_string(3 * cell) + "), or six \"faces\"");
}

EnvironmentLookup::EnvironmentLookup(const EnvironmentDesc& env, const Registry& reg,
                                     TextureSource* textures, const glm::dvec3& background)
    : m_layout(env.layout),
      m_faces(env.cube_faces()),
      m_classic(env.mode == EnvironmentMode::classic),
      m_camera(env.background),
      m_identity(env.transform.identity()),
      m_inverse(env.transform.inverse()),
      m_background(background) {
    const PatternPlugin* image = reg.find<PatternPlugin>("image");
    if (!image) throw InputError(env.where + ": the image pattern plugin is not registered");
    if (textures) check_cube_cross(env, *textures);
    for (std::size_t i = 0; i < env.images.size(); ++i) {
        m_images.push_back(image->create(env.images[i].params));
        const std::string at =
            env.where + (m_faces ? std::string("/faces/") + kCubeFaceKeys[i] : std::string());
        m_images.back()->prepare({textures, at});
    }
}

PatternPoint EnvironmentLookup::image_point(const glm::dvec3& d, const glm::dvec3& dDdx,
                                            const glm::dvec3& dDdy, int& image) const {
    // The direction as a point of map space (POV-Ray's MInvTransPoint on the sky_sphere).
    const glm::dvec3 p = m_identity ? d : glm::dvec3(m_inverse * glm::dvec4(d, 1.0));
    const glm::dmat3 lin(m_inverse);
    const glm::dvec3 px = m_identity ? dDdx : lin * dDdx, py = m_identity ? dDdy : lin * dDdy;
    image = 0;
    switch (m_layout) {
        case EnvironmentLayout::sphere:
            return {p, px, py};
        case EnvironmentLayout::cylinder:
            // The height y in [-1, 1] over the image's [0, 1] (exported: scale 2, translate -1).
            return {glm::dvec3(p.x, (p.y + 1.0) * 0.5, p.z), glm::dvec3(px.x, px.y * 0.5, px.z),
                    glm::dvec3(py.x, py.y * 0.5, py.z)};
        case EnvironmentLayout::cube: {
            const glm::dvec3 q = to_pov(p);
            const CubeFace f = cube_face(q.x, q.y, q.z);
            PatternPoint pp{cross_point(f, q), {}, {}};
            // The footprint by a central difference on the centre's face, whose projective
            // formula continues smoothly past its edges.
            const auto step = [&](const glm::dvec3& dp) {
                if (dp == glm::dvec3(0.0)) return glm::dvec3(0.0);
                const glm::dvec3 h = 0.5 * to_pov(dp);
                return cross_point(f, q + h) - cross_point(f, q - h);
            };
            pp.dqdx = step(px);
            pp.dqdy = step(py);
            if (m_faces) {
                image = int(f);
                double fs, ft;
                cube_face_local(f, pp.q.x, pp.q.y, fs, ft);
                pp.q = {fs, ft, 0.0};
                pp.dqdx *= glm::dvec3(4.0, 3.0, 0.0);
                pp.dqdy *= glm::dvec3(4.0, 3.0, 0.0);
            }
            return pp;
        }
    }
    return {};
}

glm::vec3 EnvironmentLookup::radiance(const glm::vec3& d, const glm::vec3& dDdx,
                                      const glm::vec3& dDdy) const {
    static const SurfaceInteraction none{};
    int image = 0;
    const PatternPoint pp = image_point(glm::dvec3(d), glm::dvec3(dDdx), glm::dvec3(dDdy), image);
    const PatternColor c = m_images[std::size_t(image)]->color(pp, none);
    // What the map lets through shows the background (POV-Ray's sky_sphere compositing).
    return glm::vec3(c.rgb * (1.0 - c.transmit) + m_background * c.transmit);
}

}  // namespace specula
