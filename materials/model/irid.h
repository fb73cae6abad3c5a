// SPDX-License-Identifier: Apache-2.0
// POV-Ray's iridescence, `finish { irid { amount thickness t turbulence u } }` with the scene's
// `irid_wavelength` (docs/povray-semantics.md 2.2.1): a thin film on the surface whose
// interference tints the light it returns. It is not a term of the sum but a factor on parts of
// it: each light's direct light (every term's part for that light, diffuse and highlights
// together) and the mirrored colour are multiplied, channel by channel, by
//
//   f_c = 1 + amount * cos(2 pi d (|N.L| + |N.E|) / w_c)
//
// with N the shading normal, E the viewing direction, L the light's direction (the mirror ray's
// for the mirrored colour), w_c the channel's wavelength and d the film's thickness. A
// turbulence u varies the thickness over the surface: d = t (1 + u (2 T(P) - 1)), T POV-Ray's
// Turbulence at the world-space point (5 octaves, omega 0.5, lambda 2, the scene's
// noise_generator), which does not move with the object. The ambient part is not tinted.
//
// The thickness at the hit is one of the material's inputs (its record's slot `slot`): the
// constant, or, for a turbulent film, what make_irid_film's pattern gives there, evaluated
// with the material's other pattern inputs.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "materials/mapping/noise.h"
#include "materials/mapping/pattern.h"
#include "materials/mapping/pov_noise.h"
#include "materials/model/precision.h"

namespace specula {

/// POV-Ray's default irid_wavelength: its dominant wavelengths of red, green and blue in
/// micrometres, as the film's thickness is measured.
inline constexpr double kDefaultIridWavelength[3] = {0.70, 0.52, 0.48};

/// A material's iridescence as the renderer holds it: POV-Ray keeps the amount, thickness,
/// turbulence and wavelengths in single precision, and so does this.
struct Irid {
    float amount = 0.0f;  // none while 0
    float thickness = 0.0f, turbulence = 0.0f;
    glm::vec3 wavelength{0.70f, 0.52f, 0.48f};
    int noise_generator = 2;
    const PovNoise* noise = nullptr;  // for a turbulence; null while turbulence is 0
    std::uint16_t slot = 0;           // the film's thickness in the material's record

    bool on() const { return amount > 0.0f; }
    bool turbulent() const { return on() && turbulence != 0.0f; }

    /// The film's thickness at world-space point p: the thickness, varied by the turbulence,
    /// which reads the point in POV-Ray's axes (z mirrored), where POV-Ray reads it.
    double film_at(const glm::dvec3& p) const {
        if (!turbulent()) return thickness;
        const double t =
            noise->turbulence(pov_axes(p), PovTurbulence{5, 0.5, 2.0}, noise_generator);
        return double(thickness) * (1.0 + double(turbulence) * (2.0 * t - 1.0));
    }

    /// The factor f per channel for a film `film` thick, shading normal N, direction L (towards
    /// the light, or along the mirror ray) and viewing direction V, all unit. The phase is
    /// taken in double, as POV-Ray takes it; the float path rounds the factor once.
    template <class T>
    Vec3T<T> factor(double film, const Vec3T<T>& N, const Vec3T<T>& L, const Vec3T<T>& V) const {
        const glm::dvec3 n(N);
        const double phase =
            2.0 * std::numbers::pi * film *
            (std::abs(glm::dot(n, glm::dvec3(L))) + std::abs(glm::dot(n, glm::dvec3(V))));
        const double a = amount;
        return Vec3T<T>(T(1.0 + a * std::cos(phase / double(wavelength.x))),
                        T(1.0 + a * std::cos(phase / double(wavelength.y))),
                        T(1.0 + a * std::cos(phase / double(wavelength.z))));
    }
};

/// A turbulent film's thickness as a pattern of the hit: bound Direct to the film's slot with
/// no placement, it reads the object-space point and carries it to the world through the
/// object's own transformation (`world_from_object`, per object of the scene). Defined out of
/// sight of the renderer's pattern calls, which it would otherwise make guess at it.
std::unique_ptr<Pattern> make_irid_film(
    const Irid& irid, std::shared_ptr<const std::vector<glm::dmat4>> world_from_object);

}  // namespace specula
