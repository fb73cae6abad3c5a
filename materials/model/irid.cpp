// SPDX-License-Identifier: Apache-2.0
#include "materials/model/irid.h"

namespace specula {
namespace {

// The film's thickness at the hit's world-space point (materials/model/irid.h).
class IridFilm final : public Pattern {
  public:
    IridFilm(const Irid& irid, std::shared_ptr<const std::vector<glm::dmat4>> world_from_object)
        : m_irid(irid), m_world(std::move(world_from_object)) {}
    PatternColor color(const PatternPoint& p, const SurfaceInteraction& si) const override {
        return {glm::dvec3(value(p.q, si)), 0.0};
    }
    double value(const glm::dvec3& q, const SurfaceInteraction& si) const override {
        const glm::dvec4 world = (*m_world)[std::size_t(si.object)] * glm::dvec4(q, 1.0);
        return m_irid.film_at(glm::dvec3(world));
    }

  private:
    Irid m_irid;
    std::shared_ptr<const std::vector<glm::dmat4>> m_world;
};

}  // namespace

std::unique_ptr<Pattern> make_irid_film(
    const Irid& irid, std::shared_ptr<const std::vector<glm::dmat4>> world_from_object) {
    return std::make_unique<IridFilm>(irid, std::move(world_from_object));
}

}  // namespace specula
