// SPDX-License-Identifier: Apache-2.0
// Environment maps: a direction to the coordinates of the map that surrounds the scene at
// infinity, for each layout, and each map's inverse (coordinates back to the direction), in
// POV-Ray's conventions (docs/povray-semantics.md 8, 9.1) so that the native lookup and the exported
// sky_sphere read the same texel:
// - sphere: image_map map_type 1 on the direction (latitude-longitude);
// - cylinder: image_map map_type 2 on the direction with its height y in [-1, 1] stretched
//   over the image, t = (1 + y) / 2 (the exported pigment is scaled by 2 in y and moved down
//   by 1); the longitude as the sphere's;
// - cube: POV-Ray's `warp { cubic }` cross, 4 x 3 cells, the face chosen by the dominant axis
//   in the order +x, +y, +z, -x, -y, -z of POV-Ray's left-handed axes (the `cubic` pattern's).
// Directions are Specula's right-handed ones; POV-Ray's z' is -z (translator/conventions.h).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "materials/mapping/image_mapping.h"

namespace specula {

enum class EnvironmentLayout { sphere, cylinder, cube };

/// The cube's faces in the order of POV-Ray's `cubic` pattern, named in POV-Ray's axes:
/// +x, +y, +z', -x, -y, -z'. In Specula's axes +z' is -z: the face in front of the default
/// camera (which looks along -z) is `pz_pov`, the centre of the cross.
enum class CubeFace { px = 0, py = 1, pz_pov = 2, nx = 3, ny = 4, nz_pov = 5 };

/// Where a direction lands: (s, t) on the whole image in [0, 1] units (s along a row from the
/// left, t up from the bottom), and for the cube also the face and the face-local (fs, ft) in
/// [0, 1]^2 (the face's cell of the cross scaled to the unit square). `ok` is false where the
/// map has no answer: the zero vector, and the cylinder's axis (x = z = 0), which has no
/// longitude; POV-Ray's cylindrical image_map finds no colour there and the lookup shows the
/// background (as a `once` image off its copy does).
struct EnvironmentCoordinates {
    double s = 0, t = 0;
    CubeFace face = CubeFace::px;
    double fs = 0, ft = 0;
    bool ok = false;
};

namespace environment_detail {
// The cells of the cross, lower-left corners in (s, t), per face in CubeFace order: the
// horizontal strip -x, +z', +x, -z' at t in [1/3, 2/3], +y above +z', -y below it.
constexpr double kCellS[6] = {0.5, 0.25, 0.25, 0.0, 0.25, 0.75};
constexpr double kCellT[6] = {1.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 3.0};
}  // namespace environment_detail

/// The face of POV-Ray's cubic pattern and warp for a direction in POV-Ray's axes: the first
/// of +x, +y, +z, -x, -y, -z whose coordinate is the largest in magnitude (ties go to the
/// earlier face, as POV-Ray's chain of >= tests gives).
inline CubeFace cube_face(double x, double y, double zp) {
    const double ax = std::abs(x), ay = std::abs(y), az = std::abs(zp);
    if (x >= 0 && x >= ay && x >= az) return CubeFace::px;
    if (y >= 0 && y >= ax && y >= az) return CubeFace::py;
    if (zp >= 0 && zp >= ax && zp >= ay) return CubeFace::pz_pov;
    if (x < 0 && x <= -ay && x <= -az) return CubeFace::nx;
    if (y < 0 && y <= -ax && y <= -az) return CubeFace::ny;
    return CubeFace::nz_pov;
}

/// The cross coordinates of a direction (POV-Ray axes) on a given face, continued beyond the
/// face's cell where the direction belongs to another face (used for footprints that straddle
/// an edge): s, t as POV-Ray's warp_cubic computes them.
inline void cube_cross(CubeFace f, double x, double y, double zp, double& s, double& t) {
    switch (f) {
        case CubeFace::px:
            s = 0.75 - 0.25 * (zp / x + 1.0) / 2.0;
            t = 1.0 / 3.0 + (1.0 / 3.0) * (y / x + 1.0) / 2.0;
            return;
        case CubeFace::py:
            s = 0.25 + 0.25 * (x / y + 1.0) / 2.0;
            t = 1.0 - (1.0 / 3.0) * (zp / y + 1.0) / 2.0;
            return;
        case CubeFace::pz_pov:
            s = 0.25 + 0.25 * (x / zp + 1.0) / 2.0;
            t = 1.0 / 3.0 + (1.0 / 3.0) * (y / zp + 1.0) / 2.0;
            return;
        case CubeFace::nx:
            s = 0.25 * (zp / -x + 1.0) / 2.0;
            t = 1.0 / 3.0 + (1.0 / 3.0) * (y / -x + 1.0) / 2.0;
            return;
        case CubeFace::ny:
            s = 0.25 + 0.25 * (x / -y + 1.0) / 2.0;
            t = (1.0 / 3.0) * (zp / -y + 1.0) / 2.0;
            return;
        case CubeFace::nz_pov:
            s = 1.0 - 0.25 * (x / -zp + 1.0) / 2.0;
            t = 1.0 / 3.0 + (1.0 / 3.0) * (y / -zp + 1.0) / 2.0;
            return;
    }
}

/// The face-local coordinates from the cross's: the face's cell scaled to [0, 1]^2, as the
/// exported `scale <1/4, 1/3, 1> translate <cell> warp { cubic }` undoes it.
inline void cube_face_local(CubeFace f, double s, double t, double& fs, double& ft) {
    using namespace environment_detail;
    const int i = int(f);
    fs = (s - kCellS[i]) * 4.0;
    ft = (t - kCellT[i]) * 3.0;
}

/// The unit direction (Specula's axes) through face-local (fs, ft) of a cube face: the inverse
/// of environment_coordinates' (face, fs, ft).
inline glm::dvec3 cube_face_direction(CubeFace f, double fs, double ft) {
    // a, b in [-1, 1] across the face: the ratios warp_cubic divides by the major axis.
    const double a = 2.0 * fs - 1.0, b = 2.0 * ft - 1.0;
    glm::dvec3 p(0.0);  // POV-Ray axes; every face sets it
    switch (f) {
        case CubeFace::px:  // s = 3/4 - (z'/x + 1)/8: fs = (1 - z'/x)/2
            p = {1.0, b, -a};
            break;
        case CubeFace::py:  // fs = (x/y + 1)/2, ft = (1 - z'/y)/2
            p = {a, 1.0, -b};
            break;
        case CubeFace::pz_pov:  // fs = (x/z' + 1)/2, ft = (y/z' + 1)/2
            p = {a, b, 1.0};
            break;
        case CubeFace::nx:  // fs = (z'/-x + 1)/2
            p = {-1.0, b, a};
            break;
        case CubeFace::ny:  // fs = (x/-y + 1)/2, ft = (z'/-y + 1)/2
            p = {a, -1.0, b};
            break;
        case CubeFace::nz_pov:  // fs = 1 - (x/-z' + 1)/2 = (1 - x/-z')/2
            p = {-a, b, -1.0};
            break;
    }
    const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    return {p.x / len, p.y / len, -p.z / len};
}

/// The map coordinates of direction `d` (Specula's axes, any length).
inline EnvironmentCoordinates environment_coordinates(EnvironmentLayout layout,
                                                      const glm::dvec3& d) {
    EnvironmentCoordinates c;
    switch (layout) {
        case EnvironmentLayout::sphere: {
            const ImageCoordinates ic = image_coordinates(ImageMapType::spherical, d, false);
            c.s = ic.s;
            c.t = ic.t;
            c.ok = ic.ok;
            return c;
        }
        case EnvironmentLayout::cylinder: {
            const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
            if (len == 0.0) return c;
            const glm::dvec3 n = d / len;
            const ImageCoordinates ic = image_coordinates(
                ImageMapType::cylindrical, glm::dvec3(n.x, (1.0 + n.y) / 2.0, n.z), false);
            c.s = ic.s;
            c.t = ic.t;
            c.ok = ic.ok;
            return c;
        }
        case EnvironmentLayout::cube: {
            const double x = d.x, y = d.y, zp = -d.z;
            if (x == 0.0 && y == 0.0 && zp == 0.0) return c;
            c.face = cube_face(x, y, zp);
            cube_cross(c.face, x, y, zp, c.s, c.t);
            cube_face_local(c.face, c.s, c.t, c.fs, c.ft);
            c.ok = true;
            return c;
        }
    }
    return c;
}

/// The inverse: the unit direction (Specula's axes) that lands on (s, t) of the whole image.
/// For the cube, (s, t) must lie in one of the six cells (the cross's other six cells are
/// unused; those give the zero vector).
inline glm::dvec3 environment_direction(EnvironmentLayout layout, double s, double t) {
    using namespace image_mapping_detail;
    switch (layout) {
        case EnvironmentLayout::sphere:
            return image_surface_point(ImageMapType::spherical, s, t);
        case EnvironmentLayout::cylinder: {
            const double y = 2.0 * t - 1.0, ring = std::sqrt(std::max(0.0, 1.0 - y * y));
            const double a = kTwoPi * s;
            return {ring * std::cos(a), y, -ring * std::sin(a)};
        }
        case EnvironmentLayout::cube: {
            using namespace environment_detail;
            const int col = std::min(3, int(std::floor(s * 4.0)));
            const int row = std::min(2, int(std::floor(t * 3.0)));
            for (int i = 0; i < 6; ++i)
                if (int(kCellS[i] * 4.0 + 0.5) == col && int(kCellT[i] * 3.0 + 0.5) == row)
                    return cube_face_direction(CubeFace(i), (s - kCellS[i]) * 4.0,
                                               (t - kCellT[i]) * 3.0);
            return glm::dvec3(0.0);
        }
    }
    return {};
}

}  // namespace specula
