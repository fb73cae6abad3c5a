// SPDX-License-Identifier: Apache-2.0
#include "materials/model/scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/mapping/facets.h"
#include "materials/model/layers.h"
#include "materials/model/scene_schema.h"
#include "materials/params/format.h"

namespace specula {

int Scene::find_material(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == name) return int(i);
    return -1;
}

bool is_valid_name(const std::string& name) {
    if (name.empty() || name.size() > 64) return false;
    const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    if (!alpha(name[0]) && name[0] != '_') return false;
    for (char c : name)
        if (!alpha(c) && !(c >= '0' && c <= '9') && c != '_' && c != '-') return false;
    return true;
}

namespace {

// Finite and within the range the float renderer can resolve (see kMaxCoordinate).
bool finite(const glm::dvec3& v) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i]) || std::abs(v[i]) > kMaxCoordinate) return false;
    return true;
}

// Facets: known materials that shade like the parent's interior, a positive depth, and
// polygons a facet can be (materials/mapping/facets.h).
void check_facets(const Scene& s, const ObjectDesc& o, const std::string& at) {
    for (std::size_t k = 0; k < o.facets.size(); ++k) {
        const FacetSet& f = o.facets[k];
        const std::string fat = at + "/facets/" + std::to_string(k);
        if (f.material < 0 || f.material >= int(s.materials.size()))
            throw InputError(fat + "/material: refers to no material");
        const MaterialDesc &mine = s.materials[f.material], &parent = s.materials[o.material];
        // The interior belongs to the object (POV-Ray's interior is the object's, not its
        // texture's), so a facet cannot change the index of refraction behind it.
        if (mine.fade_distance != parent.fade_distance || mine.fade_power != parent.fade_power ||
            mine.fade_color != parent.fade_color || mine.caustics != parent.caustics)
            throw InputError(fat + "/material: material '" + mine.name +
                             "' fades differently from the object's '" + parent.name +
                             "'; a facet shades the surface, the object's interior stays its "
                             "own, so expected the same fade_distance, fade_power, fade_color "
                             "and caustics");
        if (mine.dispersion != parent.dispersion ||
            mine.dispersion_samples != parent.dispersion_samples)
            throw InputError(fat + "/material: material '" + mine.name + "' disperses as " +
                             format_number(mine.dispersion) + " in " +
                             std::to_string(mine.dispersion_samples) + " bands and the object's '" +
                             parent.name + "' as " + format_number(parent.dispersion) + " in " +
                             std::to_string(parent.dispersion_samples) +
                             "; a facet shades the surface, the object's interior stays its own, "
                             "so expected the same dispersion and dispersion_samples");
        if (mine.ior != parent.ior)
            throw InputError(fat + "/material: material '" + mine.name + "' has ior " +
                             format_number(mine.ior) + " and the object's '" + parent.name + "' " +
                             format_number(parent.ior) +
                             "; a facet shades the surface, the object's interior stays its own, "
                             "so expected the same ior");
        if (!(f.depth > 0 && f.depth <= kMaxCoordinate))
            throw InputError(fat + "/depth: expected a number in (0, 1e15], got " +
                             format_number(f.depth));
        if (f.polygons.empty()) throw InputError(fat + "/polygons: expected at least one polygon");
        for (std::size_t j = 0; j < f.polygons.size(); ++j) {
            const std::string why = facet_polygon_error(f.polygons[j]);
            if (!why.empty()) throw InputError(fat + "/polygons/" + std::to_string(j) + ": " + why);
        }
    }
}

}  // namespace

void check_scene(const Scene& s) {
    const std::string& src = s.source;
    validate_params(image_schema(), image_values(s), src + ": /image/");
    validate_params(camera_schema(), values_of(s.camera), src + ": /camera/");
    validate_params(settings_schema(), settings_values(s), src + ": /");
    const CameraDesc& c = s.camera;
    const glm::dvec3 d = c.look_at - c.location;
    // POV-Ray refuses a view direction whose squared length is below its EPSILON 1e-10
    // ("Camera location and look_at point must be different"), so the exported scene would
    // not parse; a hair of margin keeps the two computations of the square on the same side.
    if (!(glm::dot(d, d) >= kMinViewDistance * kMinViewDistance * (1 + 1e-9)))
        throw InputError(src +
                         ": /camera/look_at: expected a point at least 1e-5 from location "
                         "(POV-Ray refuses nearer ones), got " +
                         format_number(glm::length(d)) + " away");
    if (glm::length(glm::cross(glm::normalize(d), c.sky)) < 1e-9)
        throw InputError(src +
                         ": /camera/sky: expected a direction not parallel to the view "
                         "direction look_at - location");
    // Adjacent pixels' rays must stay apart in float: their spacing along the unit view
    // direction is 2 tan(angle / 2) / pixels, which must span at least two float steps at 1
    // (2^-22). Narrower, the image plane collapses (an angle of 1e-307 made the view direction
    // overflow, and Embree abort on the rays).
    const int pixels = std::max(s.width, s.height);
    const double min_angle = 2 * std::atan(kMinPixelSpacing * pixels / 2) * 180 / M_PI;
    if (!(c.angle >= min_angle))
        throw InputError(src + ": /camera/angle: expected at least " + format_number(min_angle) +
                         " degrees for " + std::to_string(pixels) +
                         " pixels across (narrower, float rays of adjacent pixels coincide), "
                         "got " +
                         format_number(c.angle));
    for (const MaterialDesc& m : s.materials) {
        if (!is_valid_name(m.name))
            throw InputError(src + ": /materials: invalid name '" + m.name +
                             "': expected 1-64 characters of [A-Za-z0-9_-] starting with a "
                             "letter or '_'");
        validate_params(material_schema(), material_values(m),
                        src + ": /materials/" + m.name + "/");
    }
    check_layers(s);
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const ObjectDesc& o = s.objects[i];
        const std::string at = src + ": /objects/" + std::to_string(i);
        if (o.material < 0 || o.material >= int(s.materials.size()))
            throw InputError(at + "/material: refers to no material");
        const glm::dmat4& m = o.transform.matrix();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r)
                if (!std::isfinite(m[c][r]) || std::abs(m[c][r]) > kMaxCoordinate)
                    throw InputError(at +
                                     "/transform: expected a placement whose matrix entries "
                                     "are finite and within +-1e15");
        for (const auto& [name, v] : o.shape.params.values())
            if (const glm::dvec3* p = std::get_if<glm::dvec3>(&v); p && !finite(*p))
                throw InputError(at + "/" + name + ": expected coordinates within +-1e15");
            else if (const double* d = std::get_if<double>(&v); d && std::abs(*d) > kMaxCoordinate)
                throw InputError(at + "/" + name + ": expected a number within +-1e15");
        check_facets(s, o, at);
    }
}

}  // namespace specula
