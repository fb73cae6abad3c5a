// SPDX-License-Identifier: Apache-2.0
#include "materials/scene.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "materials/error.h"
#include "materials/format.h"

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

bool colour_ok(const glm::dvec3& c) {
    return finite(c) && c.x >= 0 && c.y >= 0 && c.z >= 0;
}

}  // namespace

void check_scene(const Scene& s) {
    const std::string& src = s.source;
    // 16384 keeps width*height*3 floats far from any overflow and is beyond any sane preview.
    if (s.width < 1 || s.width > 16384 || s.height < 1 || s.height > 16384)
        throw InputError(src + ": /image: expected width and height in [1, 16384], got " +
                         std::to_string(s.width) + "x" + std::to_string(s.height));
    const CameraDesc& c = s.camera;
    if (!(c.angle > 0 && c.angle < 180))
        throw InputError(src + ": /camera/angle: expected a number in (0, 180) degrees, got " +
                         format_number(c.angle));
    if (!finite(c.location) || !finite(c.look_at) || !finite(c.sky))
        throw InputError(src + ": /camera: expected finite vectors");
    const glm::dvec3 d = c.look_at - c.location;
    if (glm::length(d) == 0) throw InputError(src + ": /camera/look_at: must differ from location");
    if (glm::length(c.sky) == 0 || glm::length(glm::cross(glm::normalize(d), c.sky)) < 1e-9)
        throw InputError(src +
                         ": /camera/sky: must be non-zero and not parallel to the view "
                         "direction look_at - location");
    if ((c.right && glm::length(*c.right) == 0) || (c.up && glm::length(*c.up) == 0))
        throw InputError(src + ": /camera: right and up must be non-zero vectors");
    if (s.max_trace_level < 1 || s.max_trace_level > 256)
        throw InputError(src + ": /max_trace_level: expected an integer in [1, 256], got " +
                         std::to_string(s.max_trace_level));
    if (!(s.adc_bailout >= 0 && s.adc_bailout < 1))
        throw InputError(src + ": /adc_bailout: expected a number in [0, 1), got " +
                         format_number(s.adc_bailout));
    if (!colour_ok(s.ambient_light))
        throw InputError(src + ": /ambient_light: expected a colour of finite numbers >= 0");
    if (!colour_ok(s.background))
        throw InputError(src + ": /background: expected a colour of finite numbers >= 0");
    for (const MaterialDesc& m : s.materials) {
        if (!is_valid_name(m.name))
            throw InputError(src + ": /materials: invalid name '" + m.name +
                             "': expected 1-64 characters of [A-Za-z0-9_-] starting with a "
                             "letter or '_'");
        if (!colour_ok(m.color))
            throw InputError(src + ": /materials/" + m.name +
                             "/color: expected a colour of finite numbers >= 0");
        if (!(m.ior >= kMinIor && m.ior <= kMaxIor))
            throw InputError(src + ": /materials/" + m.name + "/ior: expected a number in [" +
                             format_number(kMinIor) + ", " + format_number(kMaxIor) +
                             "] (an index of refraction > 0 that float shading can use), got " +
                             format_number(m.ior));
    }
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const ObjectDesc& o = s.objects[i];
        const std::string at = src + ": /objects/" + std::to_string(i);
        if (o.material < 0 || o.material >= int(s.materials.size()))
            throw InputError(at + "/material: refers to no material");
        if (const Sphere* sp = std::get_if<Sphere>(&o.shape)) {
            if (!finite(sp->center) || !(sp->radius > 0) || !(sp->radius <= kMaxCoordinate))
                throw InputError(at +
                                 ": expected a center within +-1e15 and a radius in (0, 1e15]");
        } else if (const Plane* pl = std::get_if<Plane>(&o.shape)) {
            if (!finite(pl->normal) || glm::length(pl->normal) == 0 ||
                !(std::abs(pl->offset) <= kMaxCoordinate))
                throw InputError(at + ": expected a non-zero normal and an offset within +-1e15");
        } else if (const Box* b = std::get_if<Box>(&o.shape)) {
            if (!finite(b->min) || !finite(b->max) || !(b->min.x < b->max.x) ||
                !(b->min.y < b->max.y) || !(b->min.z < b->max.z))
                throw InputError(at + ": expected min < max on every axis, within +-1e15");
        }
    }
}

}  // namespace specula
