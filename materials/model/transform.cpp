// SPDX-License-Identifier: Apache-2.0
#include "materials/model/transform.h"

#include "materials/params/format.h"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace specula {

const char* to_string(TransformStep::Kind k) {
    switch (k) {
        case TransformStep::Kind::Translate:
            return "translate";
        case TransformStep::Kind::Rotate:
            return "rotate";
        case TransformStep::Kind::Scale:
            return "scale";
        case TransformStep::Kind::Matrix:
            return "matrix";
    }
    return "?";
}

glm::dmat4 step_matrix(const TransformStep& s) {
    using K = TransformStep::Kind;
    const glm::dmat4 I(1.0);
    switch (s.kind) {
        case K::Translate:
            return glm::translate(I, s.v);
        case K::Scale:
            return glm::scale(I, s.v);
        case K::Rotate: {
            // x first, then y, then z: R = Rz * Ry * Rx acting on column vectors.
            const double d = M_PI / 180.0;
            const glm::dmat4 rx = glm::rotate(I, s.v.x * d, glm::dvec3(1, 0, 0));
            const glm::dmat4 ry = glm::rotate(I, s.v.y * d, glm::dvec3(0, 1, 0));
            const glm::dmat4 rz = glm::rotate(I, s.v.z * d, glm::dvec3(0, 0, 1));
            return rz * ry * rx;
        }
        case K::Matrix: {
            // Row-vector rows r_i = m[3i..3i+2]: p' = x r0 + y r1 + z r2 + r3, so column i of the
            // column-vector matrix is row i of POV-Ray's.
            glm::dmat4 M(1.0);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r)
                    M[c][r] = s.m[3 * c + r];
            return M;
        }
    }
    return I;
}

Transform::Transform(std::vector<TransformStep> steps) : m_steps(std::move(steps)) {
    for (const TransformStep& s : m_steps)
        m_m = step_matrix(s) * m_m;
    m_identity = m_m == glm::dmat4(1.0);
    const double det = glm::determinant(glm::dmat3(m_m));
    if (!(std::abs(det) > 1e-300) || !std::isfinite(det))
        throw std::invalid_argument("the transformation is singular (its determinant is " +
                                    format_number(det) + "): it flattens the object");
    m_inv = glm::inverse(m_m);
}

glm::dvec3 Transform::normal(const glm::dvec3& n) const {
    const glm::dvec3 t = glm::transpose(glm::dmat3(m_inv)) * n;
    return t / std::sqrt(glm::dot(t, t));
}

bool Transform::is_similarity(double* scale) const {
    const glm::dmat3 A(m_m);
    const double l0 = glm::length(A[0]), l1 = glm::length(A[1]), l2 = glm::length(A[2]);
    // Relative tolerances far below anything visible, far above double round-off of the
    // compositions (a rotation by 30 degrees then its inverse leaves ~1e-16).
    const double tol = 1e-12 * l0;
    const bool ok = std::abs(l0 - l1) <= tol && std::abs(l0 - l2) <= tol &&
                    std::abs(glm::dot(A[0], A[1])) <= tol * l0 &&
                    std::abs(glm::dot(A[0], A[2])) <= tol * l0 &&
                    std::abs(glm::dot(A[1], A[2])) <= tol * l0;
    if (ok && scale) *scale = l0;
    return ok;
}

double Transform::least_stretch() const {
    double s = 1.0;
    if (is_similarity(&s)) return s;
    const glm::dmat3 inv(m_inv);
    double f2 = 0.0;
    for (int c = 0; c < 3; ++c)
        f2 += glm::dot(inv[c], inv[c]);
    return 1.0 / std::sqrt(f2);
}

Transform Transform::then(const Transform& outer) const {
    std::vector<TransformStep> steps = m_steps;
    steps.insert(steps.end(), outer.m_steps.begin(), outer.m_steps.end());
    return Transform(std::move(steps));
}

}  // namespace specula
