// SPDX-License-Identifier: Apache-2.0
// The environment map as the renderer reads it: what a ray that leaves the scene sees along
// its direction, filtered over the footprint its differentials give. Kept out of the tracer so
// that the tracer only asks "what does this escaped ray see".
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "materials/mapping/pattern.h"
#include "materials/model/environment.h"
#include "materials/model/registry.h"

namespace specula {

class TextureSource;

/// A cube map given as one cross image must be POV-Ray's cross of 4 x 3 square cells: an image
/// of another aspect would stretch every face (and a 6:1 strip or a 3:4 cross would put the
/// faces where the lookup does not look). InputError "WHERE/file: FILE: ... is WxH; expected
/// a width:height of 4:3 ..." otherwise; nothing for the other layouts or six faces. The image
/// is read through `textures` (a render's or export's cache: read once either way).
void check_cube_cross(const EnvironmentDesc& env, TextureSource& textures);

class EnvironmentLookup {
  public:
    /// Binds the map's images (the `image` pattern, prepared through `textures`). `background`:
    /// what shows where the map has no colour (the cylinder's axis, a cube face's far edge),
    /// as POV-Ray composites the background behind a transparent sky_sphere (docs/povray-semantics.md 8).
    EnvironmentLookup(const EnvironmentDesc& env, const Registry& reg, TextureSource* textures,
                      const glm::dvec3& background);

    /// The colour seen along unit direction `d`, whose changes per pixel step are dDdx, dDdy
    /// (zero: a point lookup). Directions are the world's (render space only translates it).
    glm::vec3 radiance(const glm::vec3& d, const glm::vec3& dDdx, const glm::vec3& dDdy) const;

    /// The map's coordinates and footprint in the pattern space of its image: the point the
    /// image pattern reads (exposed for the tests and the benchmark).
    PatternPoint image_point(const glm::dvec3& d, const glm::dvec3& dDdx, const glm::dvec3& dDdy,
                             int& image) const;

    bool classic() const { return m_classic; }
    /// Whether camera rays that leave the scene see the map (else the background colour).
    bool seen_by_camera() const { return m_camera; }

  private:
    EnvironmentLayout m_layout;
    bool m_faces, m_classic, m_camera, m_identity;
    glm::dmat4 m_inverse;
    std::vector<std::unique_ptr<Pattern>> m_images;
    glm::dvec3 m_background;
};

}  // namespace specula
