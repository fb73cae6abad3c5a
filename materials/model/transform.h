// SPDX-License-Identifier: Apache-2.0
// Object and pattern placement: a list of translate / rotate / scale / matrix steps applied in
// the order written (the first listed acts first on the object), as POV-Ray applies its
// transformations, composed once into an affine matrix and its inverse, in double.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace specula {

/// One step of a placement, in Specula's right-handed frame.
struct TransformStep {
    enum class Kind { Translate, Rotate, Scale, Matrix };
    Kind kind = Kind::Translate;
    /// Translate: the offset. Rotate: degrees about x, then y, then z (right-hand rule).
    /// Scale: the factor per axis (non-zero).
    glm::dvec3 v{0.0};
    /// Matrix: POV-Ray's 12 numbers, rows of a 4x3 matrix acting on row vectors: the point
    /// (x, y, z) goes to (x, y, z, 1) * M, so m[9..11] is the translation.
    std::array<double, 12> m{};
    bool operator==(const TransformStep&) const = default;
};

const char* to_string(TransformStep::Kind k);

/// A composed placement: object (or pattern) space -> the space it is placed in.
class Transform {
  public:
    Transform() = default;
    /// Composes `steps` in order; std::invalid_argument if the result is singular.
    explicit Transform(std::vector<TransformStep> steps);

    const std::vector<TransformStep>& steps() const { return m_steps; }
    bool identity() const { return m_identity; }
    const glm::dmat4& matrix() const { return m_m; }
    const glm::dmat4& inverse() const { return m_inv; }

    glm::dvec3 point(const glm::dvec3& p) const { return glm::dvec3(m_m * glm::dvec4(p, 1.0)); }
    glm::dvec3 vector(const glm::dvec3& v) const { return glm::dmat3(m_m) * v; }
    glm::dvec3 inverse_point(const glm::dvec3& p) const {
        return glm::dvec3(m_inv * glm::dvec4(p, 1.0));
    }
    /// A surface normal carried into the placed space: the inverse transpose, normalised.
    glm::dvec3 normal(const glm::dvec3& n) const;
    /// True when the linear part is a rotation times one uniform scale (spheres stay spheres).
    bool is_similarity(double* scale = nullptr) const;
    /// A lower bound on |L v| / |v| over every vector v, L the linear part: the scale of a
    /// similarity, else 1 / |L^-1| in the Frobenius norm (which bounds the spectral norm).
    double least_stretch() const;

    /// `outer` applied after this one (outer o this).
    Transform then(const Transform& outer) const;

  private:
    std::vector<TransformStep> m_steps;
    glm::dmat4 m_m{1.0}, m_inv{1.0};
    bool m_identity = true;
};

/// The matrix of one step, column-vector convention (p' = M p).
glm::dmat4 step_matrix(const TransformStep& s);

}  // namespace specula

namespace specula {

/// A fluent list of placement steps for C++ scenes, applied in the order written:
///   Placement().scale({2, 1, 1}).rotate({0, 30, 0}).translate({1, 0, 0})
class Placement {
  public:
    Placement& translate(const glm::dvec3& v) { return add(TransformStep::Kind::Translate, v); }
    Placement& rotate(const glm::dvec3& degrees) {
        return add(TransformStep::Kind::Rotate, degrees);
    }
    Placement& scale(const glm::dvec3& v) { return add(TransformStep::Kind::Scale, v); }
    Placement& scale(double s) { return scale({s, s, s}); }
    /// POV-Ray's 12-number matrix (TransformStep::m).
    Placement& matrix(const std::array<double, 12>& m) {
        TransformStep s;
        s.kind = TransformStep::Kind::Matrix;
        s.m = m;
        m_steps.push_back(s);
        return *this;
    }
    const std::vector<TransformStep>& steps() const { return m_steps; }

  private:
    Placement& add(TransformStep::Kind k, const glm::dvec3& v) {
        TransformStep s;
        s.kind = k;
        s.v = v;
        m_steps.push_back(s);
        return *this;
    }
    std::vector<TransformStep> m_steps;
};

}  // namespace specula
