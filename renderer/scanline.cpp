// SPDX-License-Identifier: Apache-2.0
#include "renderer/scanline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "imaging/error.h"
#include "materials/meshes/mesh.h"
#include "materials/meshes/mesh_shading.h"
#include "materials/model/camera.h"
#include "materials/model/plugin.h"
#include "renderer/rebase.h"
#include "renderer/scan_interp.h"

namespace specula {
namespace {

// What is interpolated over a triangle: [0] is 1/w (exactly linear in screen space, the
// z-buffer's depth), [1..3] a colour or a normal, [4..6] a render-space point.
struct Vary {
    double v[7] = {};
};
Vary operator+(const Vary& a, const Vary& b) {
    Vary r;
    for (int k = 0; k < 7; ++k)
        r.v[k] = a.v[k] + b.v[k];
    return r;
}
Vary operator-(const Vary& a, const Vary& b) {
    Vary r;
    for (int k = 0; k < 7; ++k)
        r.v[k] = a.v[k] - b.v[k];
    return r;
}
Vary operator*(const Vary& a, double s) {
    Vary r;
    for (int k = 0; k < 7; ++k)
        r.v[k] = a.v[k] * s;
    return r;
}

struct Projected {
    double x, y, w;  // pixel position and depth along the view direction (w > 0 in front)
};

// The inverse of camera_ray: P = w (direction + x0 right + y0 up), the three orthogonal.
Projected project(const CameraFrame& c, const glm::dvec3& P, int width, int height) {
    const double w = glm::dot(P, c.direction) / glm::dot(c.direction, c.direction);
    const double x0 = glm::dot(P, c.right) / (glm::dot(c.right, c.right) * w);
    const double y0 = glm::dot(P, c.up) / (glm::dot(c.up, c.up) * w);
    return {(x0 + 0.5) * width, (0.5 - y0) * height, w};
}

// Scan-converts one triangle: pixel (x, y) is covered when its centre (x + 0.5, y + 0.5) lies
// in the triangle (half-open spans, so shared edges are drawn once). `plot(x, y, vary)`.
template <class Plot>
void raster(const Projected p[3], const Vary a[3], int width, int height, Plot&& plot) {
    int i[3] = {0, 1, 2};
    std::sort(i, i + 3, [&](int l, int r) { return p[l].y < p[r].y; });
    const Projected &t = p[i[0]], &m = p[i[1]], &b = p[i[2]];
    const Vary &at = a[i[0]], &am = a[i[1]], &ab = a[i[2]];
    if (!(b.y > t.y)) return;
    const int ys = std::max(0, int(std::ceil(t.y - 0.5))),
              ye = std::min(height, int(std::ceil(b.y - 0.5)));
    if (ys >= ye) return;
    // The long edge top -> bottom, and the short edge in use (top -> middle, then middle ->
    // bottom), each an incremental stepper started directly at its first scan line.
    Stepper<double> xl = edge_stepper(ys + 0.5, t.y, t.x, b.y, b.x);
    Stepper<Vary> vl = edge_stepper(ys + 0.5, t.y, at, b.y, ab);
    Stepper<double> xs{0, 0};
    Stepper<Vary> vs{};
    bool lower = false, started = false;
    for (int y = ys; y < ye; ++y) {
        const double yc = y + 0.5;
        if (yc >= m.y && !lower) {
            lower = true;
            started = false;
        }
        if (!started) {
            if (lower) {
                xs = edge_stepper(yc, m.y, m.x, b.y, b.x);
                vs = edge_stepper(yc, m.y, am, b.y, ab);
            } else {
                xs = edge_stepper(yc, t.y, t.x, m.y, m.x);
                vs = edge_stepper(yc, t.y, at, m.y, am);
            }
            started = true;
        }
        double xa = xl.value, xb = xs.value;
        Vary va = vl.value, vb = vs.value;
        if (xa > xb) {
            std::swap(xa, xb);
            std::swap(va, vb);
        }
        const int x0 = std::max(0, int(std::ceil(xa - 0.5))),
                  x1 = std::min(width, int(std::ceil(xb - 0.5)));
        if (x0 < x1) {
            Stepper<Vary> span = edge_stepper(x0 + 0.5, xa, va, xb, vb);
            for (int x = x0; x < x1; ++x, span.next())
                plot(x, y, span.value);
        }
        xl.next();
        vl.next();
        xs.next();
        vs.next();
    }
}

}  // namespace

Image render_scanline(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
                      const Registry& reg) {
    const auto t0 = std::chrono::steady_clock::now();
    if (opts.spp != 1)
        throw InputError("--spp: the scanline rasterizer samples pixel centres only (1), got " +
                         std::to_string(opts.spp));
    if (!scene.atmosphere.empty())
        throw InputError(scene.source + ": /atmosphere: the scanline rasterizer has no fog");
    const int W = scene.width, H = scene.height;
    // Camera-relative, as the ray tracer (renderer/rebase.h).
    const Scene local = translated(scene, scene.camera.location, reg);
    const RenderFrame frame{scene.camera.location};
    const CameraFrame cam = camera_frame(local.camera, W, H);
    Image img(W, H);
    const glm::vec3 background(scene.background);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            img.set(x, y, background);
    std::vector<double> depth(std::size_t(W) * H, 0.0);  // 1/w, larger is nearer
    const bool pc = opts.perspective_correct;
    std::uint64_t drawn = 0, skipped = 0;

    for (std::size_t o = 0; o < local.objects.size(); ++o) {
        const ObjectDesc& od = local.objects[o];
        const std::string where = scene.source + ": /objects/" + std::to_string(o);
        const ShapePlugin* plugin = reg.find<ShapePlugin>(od.shape.type);
        if (!plugin) throw InputError(where + ": unknown shape '" + od.shape.type + "'");
        if (!od.facets.empty())
            throw InputError(where +
                             "/facets: the scanline rasterizer has no facets (render the scene "
                             "with the ray tracer)");
        const auto shape = plugin->create(od.shape.params, od.transform, frame);
        const MeshSurface* surface = shape->as_mesh();
        if (!surface)
            throw InputError(where + ": the scanline rasterizer draws meshes only, not a '" +
                             od.shape.type + "' (render it with the ray tracer)");
        const MeshData* mesh = &surface->mesh();
        const MeshShading method = surface->shading();
        const LocalModel model(local, o, reg, "shading", "the scanline rasterizer");
        const VertexColors vc = method == MeshShading::Gouraud
                                    ? gouraud_vertex_colors(local, o, *shape, reg)
                                    : VertexColors{};
        const Transform& to_render = shape->to_render();
        const glm::dmat3 A = glm::transpose(glm::inverse(glm::dmat3(to_render.matrix())));
        std::vector<glm::dvec3> P;
        std::vector<Projected> S;
        for (const glm::dvec3& q : mesh->positions) {
            P.push_back(to_render.point(q));
            S.push_back(project(cam, P.back(), W, H));
        }
        for (std::size_t f = 0; f < mesh->faces.size(); ++f) {
            const glm::uvec3 face = mesh->faces[f];
            Projected s[3];
            Vary a[3];
            bool behind = false;
            for (int c = 0; c < 3; ++c) {
                s[c] = S[face[c]];
                behind = behind || !(s[c].w > 1e-9);
                Vary& v = a[c];
                v.v[0] = 1.0 / s[c].w;
                glm::dvec3 first(0.0), second(0.0);
                if (method == MeshShading::Gouraud) {
                    first = glm::dvec3(vc.color[vc.index[f][c]]);
                } else if (method == MeshShading::Phong) {
                    first = A * mesh->normals[mesh->normal_index[f][c]];
                    second = P[face[c]];
                }
                // Perspective-correct: attributes over w are linear in screen space.
                const double k = pc ? v.v[0] : 1.0;
                for (int j = 0; j < 3; ++j) {
                    v.v[1 + j] = first[j] * k;
                    v.v[4 + j] = second[j] * k;
                }
            }
            if (behind) {
                ++skipped;
                continue;
            }
            const glm::dvec3 n = face_normal(P[face.x], P[face.y], P[face.z]);
            if (n == glm::dvec3(0.0)) continue;  // zero area: nothing to draw
            ++drawn;
            glm::vec3 flat(0.0f);
            if (method == MeshShading::Flat)
                flat = model.at((P[face.x] + P[face.y] + P[face.z]) / 3.0, glm::vec3(n));
            raster(s, a, W, H, [&](int x, int y, const Vary& v) {
                double& z = depth[std::size_t(y) * W + x];
                if (!(v.v[0] > z)) return;
                z = v.v[0];
                const double k = pc ? 1.0 / v.v[0] : 1.0;
                const glm::dvec3 first(v.v[1] * k, v.v[2] * k, v.v[3] * k);
                if (method == MeshShading::Flat) {
                    img.set(x, y, flat);
                } else if (method == MeshShading::Gouraud) {
                    img.set(x, y, glm::vec3(first));
                } else {
                    const double len = glm::length(first);
                    const glm::vec3 N = len > 0 ? glm::vec3(first / len) : glm::vec3(n);
                    const glm::dvec3 point(v.v[4] * k, v.v[5] * k, v.v[6] * k);
                    img.set(x, y, model.at(point, N));
                }
            });
        }
    }
    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->triangles = drawn;
        stats->triangles_skipped = skipped;
    }
    return img;
}

}  // namespace specula
