// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7's crackle: the distances from a point to the nearest three of a field of random
// points, one in every unit cube, combined by a form (docs/povray-semantics.md 11.5).
// Reimplemented from the algorithm, in double, with POV-Ray's order of operations, so that the
// value equals POV-Ray's at every point away from a tie between two nearest points.
#pragma once

#include <glm/vec3.hpp>

#include "materials/mapping/pov_noise.h"

namespace specula {

struct PovCrackle {
    /// The exponent of the distance: 2 Euclidean, 1 the sum of the axes' distances, any other
    /// m the m-th root of the sum of their m-th powers.
    double metric = 2;
    /// The weights of the nearest, second and third distance.
    glm::dvec3 form{-1, 1, 0};
    /// Added to every distance (as its m-th power, before the root).
    double offset = 0;
    /// The noise at the nearest random point in place of the distances: flat cells.
    bool solid = false;

    /// The value at POV-Ray's pattern-space point p, clamped to [0, 1]. `noise` and
    /// `generator` are read only when solid.
    double value(const glm::dvec3& p, const PovNoise* noise, int generator) const;
};

/// The random point POV-Ray places in the unit cube whose low corner is (x, y, z): the corner
/// plus three entries of its pattern random sequence at the cube's hash.
glm::dvec3 pov_cube_point(int x, int y, int z);

/// POV-Ray's (int) of a floor: the integer, or INT_MIN where it does not fit (the x86
/// conversion's answer), which keeps far-away points defined.
int pov_floor_int(double v);

}  // namespace specula
