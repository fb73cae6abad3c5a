// SPDX-License-Identifier: Apache-2.0
// Inverse mapping for image textures: a pattern-space point to image coordinates, and the
// forward maps back to the surface, as POV-Ray's image_map computes them (docs/povray-semantics.md 9.1). Kept
// apart from the image pattern so that every formula, its inverse, the seam and the poles are
// tested on their own.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

namespace specula {

enum class ImageMapType { planar, spherical, cylindrical };

/// Image coordinates in [0, 1) units (s along a row from the left edge, t up the image from
/// the bottom edge), before any wrapping: planar repeats with period 1, the angles are within
/// [0, 1]. `ok` is false where the mapping has no answer: the origin for the angular maps, the
/// axis of the cylinder, and, with `once`, points off the single copy.
struct ImageCoordinates {
    double s = 0, t = 0;
    bool ok = false;
};

namespace image_mapping_detail {
constexpr double kPi = 3.1415926535897932384626433832795;
constexpr double kTwoPi = 2 * kPi;

// The angle round the y axis from +x towards POV-Ray's +z (our -z; translator/conventions.h),
// as a fraction of the circle, POV-Ray's way: acos of the normalised x, mirrored where z' < 0,
// exact 0 or 1/2 on the x axis. `ring` = sqrt(x^2 + zp^2) > 0.
inline double longitude(double x, double zp, double ring) {
    double theta;
    if (zp == 0.0)
        theta = x > 0 ? 0.0 : kPi;
    else {
        theta = std::acos(x / ring);
        if (zp < 0.0) theta = kTwoPi - theta;
    }
    return theta / kTwoPi;
}
}  // namespace image_mapping_detail

/// The inverse map: pattern-space point q (Specula's right-handed axes) to image coordinates.
/// - planar: s = x, t = y (the image spans the unit square of the z = 0 plane);
/// - spherical: the direction of q: s the longitude (0 on +x, a quarter on POV-Ray's +z, which
///   is Specula's -z),
///   t = 1/2 + asin(y / |q|) / pi (0 at the south pole, 1 at the north; s = 0 at the poles);
/// - cylindrical: s the longitude as spherical (of the direction of q, POV-Ray normalises by
///   the 3D length first, which the angle ignores), t = y.
/// `once` rejects planar points off [0, 1]^2 and cylindrical heights off [0, 1].
inline ImageCoordinates image_coordinates(ImageMapType type, const glm::dvec3& q, bool once) {
    using namespace image_mapping_detail;
    const double x = q.x, y = q.y, zp = -q.z;  // POV-Ray's z
    ImageCoordinates c;
    switch (type) {
        case ImageMapType::planar:
            if (once && (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0)) return c;
            c.s = x;
            c.t = y;
            c.ok = true;
            return c;
        case ImageMapType::spherical: {
            const double len = std::sqrt(x * x + y * y + zp * zp);
            if (len == 0.0) return c;
            const double nx = x / len, ny = y / len, nz = zp / len;
            const double ring = std::sqrt(nx * nx + nz * nz);
            c.s = ring == 0.0 ? 0.0 : longitude(nx, nz, ring);
            c.t = 0.5 + std::asin(ny) / kPi;
            c.ok = true;
            return c;
        }
        case ImageMapType::cylindrical: {
            if (once && (y < 0.0 || y > 1.0)) return c;
            const double len = std::sqrt(x * x + y * y + zp * zp);
            if (len == 0.0) return c;
            const double nx = x / len, nz = zp / len;
            const double ring = std::sqrt(nx * nx + nz * nz);
            if (ring == 0.0) return c;
            c.s = longitude(nx, nz, ring);
            c.t = y;
            c.ok = true;
            return c;
        }
    }
    return c;
}

/// The forward maps of the unit surfaces, for tests and for placing things on a texture:
/// (s, t) -> the point of the unit sphere (spherical), of the unit cylinder round y
/// (cylindrical: x = cos(2 pi s), z' = sin(2 pi s), y = t: the textbook x = r cos u, y = r sin u,
/// z = v with POV-Ray's axes, the cylinder's axis named y), or of the z = 0 plane (planar).
inline glm::dvec3 image_surface_point(ImageMapType type, double s, double t) {
    using namespace image_mapping_detail;
    const double a = kTwoPi * s;
    switch (type) {
        case ImageMapType::planar:
            return {s, t, 0.0};
        case ImageMapType::spherical: {
            const double lat = kPi * (t - 0.5);
            // z' = cos(lat) sin(a) in POV-Ray's axes, so Specula's z is its negation.
            return {std::cos(lat) * std::cos(a), std::sin(lat), -std::cos(lat) * std::sin(a)};
        }
        case ImageMapType::cylindrical:
            return {std::cos(a), t, -std::sin(a)};
    }
    return {};
}

}  // namespace specula
