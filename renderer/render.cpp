// SPDX-License-Identifier: Apache-2.0
#include "renderer/render.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vector_relational.hpp>

#include "imaging/texture.h"
#include "materials/bump.h"
#include "materials/camera.h"
#include "materials/error.h"
#include "materials/facets.h"
#include "materials/local_shading.h"
#include "materials/pattern.h"
#include "renderer/differentials.h"
#include "renderer/environment.h"
#include "renderer/geometry.h"
#include "renderer/image_memory.h"
#include "renderer/mesh_shading.h"
#include "renderer/offsets.h"
#include "renderer/optics.h"
#include "renderer/rebase.h"
#include "renderer/scanline.h"
#include "renderer/scratch_vector.h"
#include "renderer/tiles.h"

namespace specula {
namespace {

constexpr int kTile = 8;
/// The most floats one material's record may hold (its colour and every term input), so the
/// per-hit copy lives on the stack at every recursion level.
constexpr std::size_t kMaxRecord = 64;

// A number or colour input following a pattern, ready to evaluate.
struct CompiledBinding {
    std::uint16_t slot = 0;
    bool colour = true;
    std::unique_ptr<Pattern> pattern;
    glm::dmat4 from_object{1.0};  // the inverse of the pattern's placement
    Mapping mapping = Mapping::Solid;
    bool direct = false;  // the pattern gives the colour itself (MapStyle::Direct)
    MapStyle style = MapStyle::Blend;
    std::vector<MapEntry> map;
};

// A material's bump map, ready to evaluate.
struct CompiledBump {
    std::unique_ptr<Pattern> pattern;
    glm::dmat4 from_object{1.0};  // the inverse of the height pattern's placement
    Mapping mapping = Mapping::Solid;
    bool raster = false;  // an image: POV-Ray's bump_map samples, greyscale heights
    BumpMethod method = BumpMethod::Seed;
    double size = 0.5, step = 0.02;
};

// A material as a flat record of coefficients (materials/params.h) plus its terms.
struct CompiledMaterial {
    std::vector<float> record;  // [C.r, C.g, C.b, term inputs...]; 0 where bound
    std::vector<CompiledBinding> bindings;
    float ior = 1.0f;
    bool reflects = false, transmits = false;
    std::vector<std::unique_ptr<ShadingTerm>> terms;
    std::vector<const ShadingTerm*> preparing;  // the terms whose prepare() does something
    std::unique_ptr<CompiledBump> bump;
};

// The scene bound to native plugin instances, built once per render.
struct Compiled {
    std::vector<CompiledMaterial> materials;
    std::vector<std::unique_ptr<Light>> lights;
    std::vector<std::unique_ptr<Atmosphere>> atmosphere;
    std::vector<std::unique_ptr<Shape>> shapes;
    std::vector<int> object_material;
    /// Per object: render-space directions into its own space (the inverse transformation's
    /// linear part), so that a footprint reaches solid patterns.
    std::vector<glm::dmat3> object_from_render;
    /// Per object, a Gouraud mesh's vertex intensities; empty when no object has them.
    std::vector<VertexColors> vertex_colors;
    /// Per object, its facets (materials/facets.h); empty when no object has any.
    std::vector<FacetLookup> facets;
    glm::vec3 ambient_light, background;
    std::unique_ptr<EnvironmentLookup> environment;  // null: the scene has none
    int max_trace_level = 5;
    float adc_bailout = 1.0f / 255.0f;
};

template <class P>
const P& plugin_of(const Registry& reg, const std::string& type, const Scene& scene) {
    const P* p = reg.find<P>(type);
    if (!p)
        throw InputError(scene.source + ": unknown " + to_string(P::kKind) + " plugin '" + type +
                         "'");
    return *p;
}

CompiledBinding compile_binding(const PatternBinding& b, std::size_t slot, const Registry& reg,
                                const Scene& scene, PatternContext ctx) {
    CompiledBinding c;
    c.slot = std::uint16_t(slot);
    c.colour = b.yields == ParamType::Color;
    c.pattern = plugin_of<PatternPlugin>(reg, b.pattern.type, scene).create(b.pattern.params);
    c.pattern->prepare(ctx);
    c.direct = b.style == MapStyle::Direct;
    c.from_object = b.placement.inverse();
    c.mapping = b.mapping;
    c.style = b.style;
    c.map = b.map;
    return c;
}

CompiledMaterial compile_material(const MaterialDesc& m, const Registry& reg, const Scene& scene,
                                  TextureSource* textures) {
    CompiledMaterial cm;
    cm.ior = float(m.ior);
    const Need needs = material_needs(m, reg);
    cm.reflects = has(needs, Need::ReflectionRays);
    cm.transmits = has(needs, Need::RefractionRays);
    // The colour's record (its three floats at slot 0), then each term's after it; every
    // bound input becomes a binding at its slot.
    // `at`: the JSON path of the inputs' owner, for the messages of patterns that read files.
    const auto append = [&](const ParamSet& params, const std::string& at) {
        for (const auto& [name, slot] : params.slots())
            if (const PatternBinding* b = params.binding(name))
                cm.bindings.push_back(
                    compile_binding(*b, cm.record.size() + slot, reg, scene,
                                    {textures, scene.source + ": " + at + "/" + name}));
        cm.record.insert(cm.record.end(), params.record().begin(), params.record().end());
    };
    const std::string at = "/materials/" + m.name;
    append(validate_params(material_schema(), {{"color", m.color}}, scene.source + ": "), at);
    for (const PluginUse& t : m.terms) {
        ParamSet params = t.params;
        params.set_base(int(cm.record.size()));
        append(params, at + "/" + t.type);
        cm.terms.push_back(plugin_of<TermPlugin>(reg, t.type, scene).create(params));
        if (cm.terms.back()->prepares()) cm.preparing.push_back(cm.terms.back().get());
    }
    if (m.normal) {
        const BumpDesc& bd = *m.normal;
        auto b = std::make_unique<CompiledBump>();
        b->pattern = plugin_of<PatternPlugin>(reg, bd.height.pattern.type, scene)
                         .create(bd.height.pattern.params);
        b->pattern->prepare({textures, scene.source + ": " + at + "/normal"});
        b->from_object = bd.height.placement.inverse();
        b->mapping = bd.height.mapping;
        b->raster = b->pattern->is_raster();
        b->method = bd.method;
        b->size = bd.size;
        b->step = bd.step;
        cm.bump = std::move(b);
    }
    if (cm.record.size() > kMaxRecord)
        throw InputError(scene.source + ": material '" + m.name + "' has " +
                         std::to_string(cm.record.size()) + " number and colour inputs; at most " +
                         std::to_string(kMaxRecord) + " fit the renderer's per-hit record");
    return cm;
}

Compiled compile(const Scene& scene, const Registry& reg, const RenderFrame& frame,
                 TextureSource* textures) {
    Compiled c;
    for (const MaterialDesc& m : scene.materials)
        c.materials.push_back(compile_material(m, reg, scene, textures));
    for (const PluginUse& l : scene.lights)
        c.lights.push_back(plugin_of<LightPlugin>(reg, l.type, scene).create(l.params));
    for (const PluginUse& e : scene.atmosphere)
        c.atmosphere.push_back(plugin_of<EffectPlugin>(reg, e.type, scene).create(e.params));
    for (const ObjectDesc& o : scene.objects) {
        c.shapes.push_back(plugin_of<ShapePlugin>(reg, o.shape.type, scene)
                               .create(o.shape.params, o.transform, frame));
        c.object_material.push_back(o.material);
        c.object_from_render.push_back(glm::dmat3(o.transform.inverse()));
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectDesc& o = scene.objects[i];
        if (o.facets.empty()) continue;
        const std::string why =
            facets_parent_error(o, reg, scene.source + ": /objects/" + std::to_string(i));
        if (!why.empty()) throw InputError(why);
        c.facets.resize(scene.objects.size());
        c.facets[i] = FacetLookup(o.facets);
    }
    c.vertex_colors = gouraud_tables(scene, c.shapes, reg);
    c.ambient_light = glm::vec3(scene.ambient_light);
    c.background = glm::vec3(scene.background);
    if (scene.environment)
        c.environment = std::make_unique<EnvironmentLookup>(*scene.environment, reg, textures,
                                                            scene.background);
    c.max_trace_level = scene.max_trace_level;
    c.adc_bailout = float(scene.adc_bailout);
    return c;
}

// The footprint's (u, v) steps from its render-space step dP: the least-squares solution of
// dP = du dP/du + dv dP/dv (as pbrt's), zero where the tangents are degenerate.
glm::dvec3 uv_step(const SurfaceInteraction& si, const glm::vec3& dP) {
    const glm::dvec3 pu(si.dpdu), pv(si.dpdv), d(dP);
    const double a = glm::dot(pu, pu), b = glm::dot(pu, pv), c = glm::dot(pv, pv);
    const double det = a * c - b * b;
    if (!(std::abs(det) > 0.0)) return glm::dvec3(0.0);
    const double ru = glm::dot(pu, d), rv = glm::dot(pv, d);
    return {(c * ru - b * rv) / det, (a * rv - b * ru) / det, 0.0};
}

// The inputs of a material with patterns at this point: a copy of its record in `buf` with
// every bound input replaced by its pattern's value there. `transmit` receives what Direct
// patterns let through (an image `once` outside its image), 0 elsewhere. Out of line: materials
// without patterns read their record in place (Tracer::inputs), and the hot path stays small.
[[gnu::noinline]] const float* inputs_at(const Compiled& c, const CompiledMaterial& m,
                                         const SurfaceInteraction& si, float* buf,
                                         float& transmit) {
    transmit = 0.0f;
    std::copy(m.record.begin(), m.record.end(), buf);
    for (const CompiledBinding& b : m.bindings) {
        PatternPoint pp;
        const glm::dmat3 placement(b.from_object);
        if (b.mapping == Mapping::UV) {
            pp.q = glm::dvec3(b.from_object * glm::dvec4(si.uv.x, si.uv.y, 0.0, 1.0));
            if (b.direct) {
                pp.dqdx = placement * uv_step(si, si.dpdx);
                pp.dqdy = placement * uv_step(si, si.dpdy);
            }
        } else {
            pp.q = glm::dvec3(b.from_object * glm::dvec4(si.P_object, 1.0));
            if (b.direct) {
                const glm::dmat3 to_pattern = placement * c.object_from_render[si.object];
                pp.dqdx = to_pattern * glm::dvec3(si.dpdx);
                pp.dqdy = to_pattern * glm::dvec3(si.dpdy);
            }
        }
        glm::dvec3 out;
        if (b.direct) {
            const PatternColor pc = b.pattern->color(pp, si);
            out = pc.rgb;
            transmit = std::max(transmit, float(pc.transmit));
        } else {
            out = lookup(b.map, b.style, b.pattern->value(pp.q, si));
        }
        buf[b.slot] = float(out.x);
        if (b.colour) {
            buf[b.slot + 1] = float(out.y);
            buf[b.slot + 2] = float(out.z);
        }
    }
    return buf;
}

// The height pattern's value at pattern-space point q: an image's greyscale, else the value.
double bump_height(const CompiledBump& b, const glm::dvec3& q, const SurfaceInteraction& si) {
    if (b.raster) return bump_greyscale(b.pattern->color({q, {}, {}}, si).rgb);
    return b.pattern->value(q, si);
}

// The perturbed shading normal at si (si.N: the unit normal turned to the viewer), unit. A
// flat height (no change between the samples) leaves si.N as it is, to the last bit.
glm::vec3 bumped_normal(const Compiled& c, const CompiledBump& b, const SurfaceInteraction& si) {
    const glm::dvec3 n(si.N);
    if (b.method == BumpMethod::PovRay) {
        // POVRAY.md 10.1: the normal into pattern space by the inverse transpose of the
        // pattern-to-render map M (that is, by M^T), normalised; perturbed in POV-Ray's axes
        // (z mirrored, translator/conventions.h); back by M^-T and normalised again.
        // uv-mapped, POV-Ray reads the pattern at (u, v, 0) through the normal's own transforms
        // only and perturbs the world normal carried through those same transforms: the
        // object's transformation is never applied (normal.cpp: Perturb_Normal's uv_mapping
        // branch skips the outer warps, where the object's transform lands), and nothing of
        // the uv directions enters the frame, which stays X' = N x y.
        const bool uv = b.mapping == Mapping::UV;
        const glm::dmat3 pattern_from_render =
            uv ? glm::dmat3(b.from_object)
               : glm::dmat3(b.from_object) * c.object_from_render[si.object];
        const glm::dvec3 q = glm::dvec3(b.from_object * (uv ? glm::dvec4(si.uv.x, si.uv.y, 0.0, 1.0)
                                                            : glm::dvec4(si.P_object, 1.0)));
        glm::dvec3 np = glm::normalize(glm::inverse(glm::transpose(pattern_from_render)) * n);
        np.z = -np.z;
        glm::dvec3 out;
        if (b.raster) {
            double g[3];
            // Off a `once` image the normal is not changed.
            if (!b.pattern->bump_map_heights(q, g)) return si.N;
            if (same_height(g[0], g[1]) && same_height(g[1], g[2])) return si.N;
            out = povray_bump_map_normal(np, g[0], g[1], g[2], b.size);
        } else {
            double v[4];
            const glm::dvec3* dir = slope_directions();
            for (int k = 0; k < 4; ++k) {
                const glm::dvec3 dk(dir[k].x, dir[k].y, -dir[k].z);
                v[k] = b.pattern->value(q + b.step * dk, si);
            }
            if (same_height(v[0], v[1]) && same_height(v[1], v[2]) && same_height(v[2], v[3]))
                return si.N;
            out = povray_slope_normal(np, v, b.size, b.step);
        }
        out = glm::normalize(out);
        out.z = -out.z;
        return glm::vec3(glm::normalize(glm::transpose(pattern_from_render) * out));
    }
    // The seed's: b = A h(u, v), differentiated centrally along u and v.
    const glm::dvec3 pu(si.dpdu), pv(si.dpdv);
    const glm::dmat3 to_object = c.object_from_render[si.object];
    const auto height = [&](double du, double dv) {
        glm::dvec3 q;
        if (b.mapping == Mapping::UV)
            q = glm::dvec3(b.from_object * glm::dvec4(si.uv.x + du, si.uv.y + dv, 0.0, 1.0));
        else
            q = glm::dvec3(b.from_object *
                           glm::dvec4(si.P_object + to_object * (du * pu + dv * pv), 1.0));
        return b.size * bump_height(b, q, si);
    };
    const double u0 = height(-b.step, 0.0), u1 = height(b.step, 0.0);
    const double v0 = height(0.0, -b.step), v1 = height(0.0, b.step);
    if (same_height(u0, u1) && same_height(v0, v1)) return si.N;
    const double bu = (u1 - u0) / (2.0 * b.step), bv = (v1 - v0) / (2.0 * b.step);
    const glm::dvec3 out = seed_bump_normal(pu, pv, n, bu, bv);
    const double len = glm::length(out);
    // Degenerate tangents (a sphere's pole): no frame to perturb in.
    if (!(len > 0.0) || !std::isfinite(len)) return si.N;
    return glm::vec3(out / len);
}

// What a Direct pattern lets through replaces that share of the surface: POV-Ray's pigment
// transmit, here only ever 1 (outside a `once` image), where nothing of the surface is left.
void apply_pattern_transmit(SurfacePoint& sp, float t) {
    if (t <= 0.0f) return;
    sp.opacity *= 1.0f - t;
    sp.transmission = sp.transmission * (1.0f - t) + glm::vec3(t);
}

// The work one camera sample may spawn, and how strongly one path may amplify light. A
// surface that both reflects and transmits everything doubles its rays at every level, so
// max_trace_level 256 with adc_bailout 0 asks for 2^255 of them (level 40 took 6 s at 16x12,
// level 60 over a minute); a transparent colour above 1 makes a path's weight grow at every
// crossing. Rays past either limit are not traced (black, as beyond max_trace_level), and
// are counted in RenderStats::cut_rays, which `render` reports. No suite case comes near them.
constexpr std::uint32_t kSecondaryBudget = 1024;
constexpr float kMaxPathWeight = 1e6f;

struct Counters {
    std::uint64_t camera = 0, secondary = 0, shadow = 0, cut = 0, skipped = 0;
    std::uint32_t budget = kSecondaryBudget;  // secondary rays left for this camera sample
};

float max3(const glm::vec3& c) {
    return std::max(c.r, std::max(c.g, c.b));
}
// POV-Ray's greyscale, used for its transparency cut-off (POVRAY.md 2.3).
float grey(const glm::vec3& c) {
    return 0.297f * c.r + 0.589f * c.g + 0.114f * c.b;
}

// The solids a ray is inside, innermost last, for relative indices of refraction.
struct Interior {
    static constexpr int kMax = 16;
    int objects[kMax];
    float iors[kMax];
    int count = 0;

    float here() const { return count ? iors[count - 1] : 1.0f; }
    bool contains(int obj) const {
        for (int i = 0; i < count; ++i)
            if (objects[i] == obj) return true;
        return false;
    }
    // The index beyond the surface of `obj`: its own when entering, else the next one out.
    float beyond(int obj, float ior, bool entering) const {
        if (entering) return ior;
        for (int i = count - 1; i >= 0; --i)
            if (objects[i] != obj) return iors[i];
        return 1.0f;
    }
    Interior crossed(int obj, float ior, bool entering) const {
        Interior n = *this;
        if (entering) {
            if (n.count < kMax) {
                n.objects[n.count] = obj;
                n.iors[n.count++] = ior;
            }
        } else {
            int w = 0;
            for (int i = 0; i < n.count; ++i)
                if (n.objects[i] != obj) {
                    n.objects[w] = n.objects[i];
                    n.iors[w++] = n.iors[i];
                }
            n.count = w;
        }
        return n;
    }
};

/// Threshold on |eta - 1| under which a surface does not bend the ray (POV-Ray's EPSILON).
constexpr float kSameIor = 1e-10f;

// Flushes denormals for the duration of a tile and restores the thread's mode afterwards: the
// calling thread takes part in the parallel loop, and its own later arithmetic must not change.
class FlushDenormals {
  public:
    FlushDenormals() : m_saved(_mm_getcsr()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~FlushDenormals() { _mm_setcsr(m_saved); }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

  private:
    unsigned m_saved;
};

class Tracer {
  public:
    Tracer(const Compiled& c, const Geometry& g, const RenderPlan& p, const RenderFrame& frame,
           const RayTolerances& tol, Counters& n)
        : m_c(c),
          m_geo(g),
          m_plan(p),
          m_tol(tol),
          m_fill{p.object_point, p.uv, p.tangents},
          m_frame(frame),
          m_n(n) {}

  private:
    // A colour known at once, or (depth >= 1) the colour of deferred hit `idx` at that depth of
    // the tile's ray tree, known once its level is shaded and folded (trace_camera).
    struct Ref {
        glm::vec3 c{0.0f};
        int depth = 0, idx = 0;
    };

  public:
    /// `rd`: the ray's differentials when the plan carries them, else nullptr. `from`: the
    /// ray's origin and nearest hit (RayTolerances::leave). With m_defer set (inside
    /// trace_camera), a hit is recorded for its level's batch instead of shaded.
    Ref trace(const Departure& from, const glm::vec3& d, int level, float weight,
              const Interior& inside, const RayDifferential* rd = nullptr) {
        Hit hit;
        const glm::vec3& o = from.o;
        const bool found =
            m_geo.intersect(o, d, from.tmin, std::numeric_limits<float>::infinity(), hit);
        if (!found) return {missed(o, d, inside, rd)};
        if (m_defer) return deferred(hit, level, weight, inside, rd);
        SurfacePoint sp;
        float record[kMaxRecord];
        Shade s;
        s.sp = &sp;
        s.record = record;
        begin(hit, inside, rd, s);
        if (gouraud(s))
            s.result = gouraud_at(m_c.vertex_colors[hit.object], hit.prim, hit.bary);
        else
            local(&sp, &s.m, &s.result, 1);
        return {finish(s, level, weight, inside, rd)};
    }

    /// The camera rays of one sample over a tile, traced in packets and shaded in a batch:
    /// colour[i] for ray i, the same value trace() gives it to the bit. `rd`: one per ray when
    /// the plan carries differentials, else empty.
    void trace_camera(const RayBatch& rays, const std::vector<RayDifferential>& rd,
                      const Interior& inside, glm::vec3* colour) {
        const int n = rays.size();
        m_geo.intersect(rays, m_hits);
        if (int(m_shades.size()) < n) {
            m_shades.resize(std::size_t(n));
            m_sp.resize(std::size_t(n));
            m_mat.resize(std::size_t(n));
            m_result.resize(std::size_t(n));
            m_of.resize(std::size_t(n));
            m_records.resize(std::size_t(n) * kMaxRecord);
        }
        // Every hit's surface packed at the front of m_sp in ray order, so that neighbouring
        // hits of one material form runs for the terms' batch hooks. A Gouraud mesh's hit has
        // no material there (nullptr): the light loop passes it by.
        int lit = 0;
        for (int i = 0; i < n; ++i) {
            const RayDifferential* r = rd.empty() ? nullptr : &rd[std::size_t(i)];
            if (!m_hits.found[std::size_t(i)]) continue;
            Shade& s = m_shades[std::size_t(i)];
            const std::size_t j = std::size_t(lit++);
            s.sp = &m_sp[j];
            s.record = &m_records[j * kMaxRecord];
            begin(m_hits.hit[std::size_t(i)], inside, r, s);
            m_of[j] = i;
            m_result[j] = glm::vec3(0.0f);
            if (gouraud(s)) {
                m_result[j] = gouraud_at(m_c.vertex_colors[s.hit.object], s.hit.prim, s.hit.bary);
                m_mat[j] = nullptr;
            } else {
                m_mat[j] = s.m;
            }
        }
        local(m_sp.data(), m_mat.data(), m_result.data(), lit);
        for (int j = 0; j < lit; ++j)
            m_shades[std::size_t(m_of[std::size_t(j)])].result = m_result[std::size_t(j)];
        if (!m_plan.specialized || !(m_plan.reflection || m_plan.refraction)) {
            // The reference: each pixel's reflected and refracted rays traced and shaded one by
            // one, depth first (and the whole of a scene that has none).
            for (int i = 0; i < n; ++i) {
                const RayDifferential* r = rd.empty() ? nullptr : &rd[std::size_t(i)];
                m_n.budget = kSecondaryBudget;  // each camera sample's own
                colour[i] = m_hits.found[std::size_t(i)]
                                ? finish(m_shades[std::size_t(i)], 1, 1.0f, inside, r)
                                : missed(rays.o[std::size_t(i)], rays.d[std::size_t(i)], inside, r);
            }
            return;
        }
        // The secondary rays go out in the same order (depth first, pixel by pixel), so every
        // gate (trace level, bailout, the sample's budget) decides as above. Their hits are
        // only recorded, one batch per depth of the tile's ray tree; each batch is then shaded
        // together (its shadow rays in packets), and the tree folded bottom-up with the
        // recursion's own expressions: the image is the same to the bit.
        if (int(m_slots.size()) < n) m_slots.resize(std::size_t(n));
        m_defer = true;
        for (int i = 0; i < n; ++i) {
            const RayDifferential* r = rd.empty() ? nullptr : &rd[std::size_t(i)];
            m_n.budget = kSecondaryBudget;
            m_depth = 0;
            if (m_hits.found[std::size_t(i)])
                children(m_shades[std::size_t(i)], 1, 1.0f, inside, r, m_slots[std::size_t(i)]);
            else
                colour[i] = missed(rays.o[std::size_t(i)], rays.d[std::size_t(i)], inside, r);
        }
        m_defer = false;
        shade_deferred();
        const bool fogged = in_atmosphere(inside);
        for (int i = 0; i < n; ++i)
            if (m_hits.found[std::size_t(i)])
                colour[i] = compose(m_shades[std::size_t(i)], m_slots[std::size_t(i)], fogged);
    }

  private:
    // One hit being shaded: its surface, and what the stages after the light loop read.
    struct Shade {
        Hit hit;
        SurfacePoint* sp = nullptr;  // its surface (the batch's array, or the caller's)
        float* record = nullptr;     // kMaxRecord floats: sp->inputs when patterns are bound
        const CompiledMaterial* m = nullptr;
        glm::vec3 raw_normal{0.0f};  // the normal facing the viewer before the bump map
        float n_here = 1.0f, n_beyond = 1.0f;
        bool entering = true, front = true;
        glm::vec3 result{0.0f};  // the local colour, then the mirror's and refraction's
    };

    // What finish adds to a hit's local colour: the mirror ray's colour times r, and what
    // comes through (times the filter when `scaled`), each only when present.
    struct Slots {
        bool reflect = false, transmit = false, scaled = false;
        glm::vec3 r{0.0f}, filter{0.0f};
        Ref R, T;
    };

    // The hits of one depth of a tile's ray tree, recorded for one batch (trace_camera).
    struct Node {
        Shade s;
        Slots k;
        bool fogged = false;  // fog applies along the ray that found it
    };
    struct Level {
        int n = 0;
        std::vector<Node> nodes;
        std::vector<SurfacePoint> sp;
        std::vector<float> records;  // kMaxRecord per node, for materials with patterns
        std::vector<char> bound;     // sp[j].inputs is node j's record
        std::vector<const CompiledMaterial*> mat;  // nullptr: a Gouraud mesh's, not lit
        std::vector<glm::vec3> result, colour;     // local colour; the folded one
        // Room for `count` nodes; only grows, so that tiles after the first allocate nothing.
        void fit(int count) {
            if (count <= int(nodes.size())) return;
            const std::size_t c = std::size_t(std::max(16, 2 * count));
            nodes.resize(c);
            sp.resize(c);
            records.resize(c * kMaxRecord);
            bound.resize(c);
            mat.resize(c);
            result.resize(c);
            colour.resize(c);
        }
    };

    Level& level_at(int depth) {
        while (int(m_levels.size()) <= depth)
            m_levels.push_back(std::make_unique<Level>());
        return *m_levels[std::size_t(depth)];
    }

    glm::vec3 value(const Ref& r) const {
        return r.depth ? m_levels[std::size_t(r.depth)]->colour[std::size_t(r.idx)] : r.c;
    }

    // A secondary hit recorded at the next depth, its own rays followed at once (depth first).
    Ref deferred(const Hit& hit, int level, float weight, const Interior& inside,
                 const RayDifferential* rd) {
        const int depth = m_depth + 1;
        Level& L = level_at(depth);
        const int j = L.n++;
        L.fit(L.n);  // only this depth grows here: the nodes being finished are shallower
        const std::size_t u = std::size_t(j);
        Shade& s = L.nodes[u].s;
        s.sp = &L.sp[u];
        s.record = &L.records[u * kMaxRecord];
        begin(hit, inside, rd, s);
        L.bound[u] = s.sp->inputs == s.record;
        if (gouraud(s)) {
            L.result[u] = gouraud_at(m_c.vertex_colors[hit.object], hit.prim, hit.bary);
            L.mat[u] = nullptr;
        } else {
            L.result[u] = glm::vec3(0.0f);
            L.mat[u] = s.m;
        }
        L.nodes[u].fogged = in_atmosphere(inside);
        m_depth = depth;
        children(s, level, weight, inside, rd, L.nodes[u].k);  // deeper levels grow only
        m_depth = depth - 1;
        return {glm::vec3(0.0f), depth, j};
    }

    // Shades every recorded depth as one batch, then folds the colours from the deepest up.
    void shade_deferred() {
        int top = 0;
        for (std::size_t depth = 1; depth < m_levels.size() && m_levels[depth]->n; ++depth) {
            Level& L = *m_levels[depth];
            // The arrays may have moved since a node was recorded: point it at its own again.
            for (std::size_t j = 0; j < std::size_t(L.n); ++j) {
                Shade& s = L.nodes[j].s;
                s.sp = &L.sp[j];
                s.record = &L.records[j * kMaxRecord];
                if (L.bound[j]) L.sp[j].inputs = s.record;
            }
            local(L.sp.data(), L.mat.data(), L.result.data(), L.n);
            top = int(depth);
        }
        for (int depth = top; depth >= 1; --depth) {
            Level& L = *m_levels[std::size_t(depth)];
            for (std::size_t j = 0; j < std::size_t(L.n); ++j) {
                Node& node = L.nodes[j];
                node.s.result = L.result[j];
                L.colour[j] = compose(node.s, node.k, node.fogged);
            }
        }
        for (int depth = 1; depth <= top; ++depth)
            m_levels[std::size_t(depth)]->n = 0;
    }

    glm::vec3 missed(const glm::vec3& o, const glm::vec3& d, const Interior& inside,
                     const RayDifferential* rd) const {
        return fog(o, d, kMissDistance, escaped(d, rd, m_reflected > 0), inside);
    }

    bool gouraud(const Shade& s) const {
        return m_plan.vertex_shading && !m_c.vertex_colors.empty() &&
               !m_c.vertex_colors[s.hit.object].empty();
    }

    // The surface at `hit` and the material's inputs there, up to the light loop.
    void begin(const Hit& hit, const Interior& inside, const RayDifferential* rd, Shade& s) const {
        s.hit = hit;
        s.result = glm::vec3(0.0f);
        const glm::vec3& d = hit.d;
        SurfacePoint& sp = *s.sp;
        sp = SurfacePoint{};
        // Entering or leaving follows the ray's interiors, not the normal: a plane whose normal
        // points away from the camera has the camera inside it (POVRAY.md 6).
        s.entering = !inside.contains(hit.object);
        decode(hit, sp);
        const CompiledMaterial& m = material(sp);
        s.m = &m;
        sp.V = -d;
        // Back faces shade like front faces: the normal turns towards the viewer (POVRAY.md 2.1).
        s.front = glm::dot(sp.Ng, d) < 0.0f;
        sp.N = s.front ? sp.Ng : -sp.Ng;
        if (m_plan.shading_normals) turn_shading_normal(sp, d);
        // The bump map perturbs that normal, which every term, the mirror and the refracted ray
        // then use (POVRAY.md 2.1, 5); shadow rays start from the same point regardless. A
        // perturbed normal that turns away from the viewer is kept as it is, as POV-Ray keeps it.
        s.raw_normal = sp.N;
        if (m.bump && m_plan.patterns) sp.N = bumped_normal(m_c, *m.bump, sp);
        // The footprint first: filtered patterns read it.
        if (rd) {
            sp.dpdx = transfer(rd->dOdx, rd->dDdx, d, hit.t, sp.Ng);
            sp.dpdy = transfer(rd->dOdy, rd->dDdy, d, hit.t, sp.Ng);
        }
        const float pattern_transmit = inputs(m, sp, s.record);
        s.n_here = inside.here();
        s.n_beyond = inside.beyond(hit.object, m.ior, s.entering);
        sp.eta = s.n_beyond / s.n_here;
        for (const ShadingTerm* t : m.preparing)
            t->prepare(sp);
        apply_pattern_transmit(sp, pattern_transmit);
    }

    // After the light loop: the mirror, the refracted ray and fog, added to s.result.
    glm::vec3 finish(Shade& s, int level, float weight, const Interior& inside,
                     const RayDifferential* rd) {
        // A scene with neither: compose's sum, with nothing to add.
        if (!(m_plan.reflection || m_plan.refraction))
            return fog(s.hit.o, s.hit.d, s.hit.t, s.result, inside);
        Slots k;
        children(s, level, weight, inside, rd, k);
        return compose(s, k, in_atmosphere(inside));
    }

    // The local colour, then the mirror's and what comes through, then fog: the sum's order.
    glm::vec3 compose(const Shade& s, const Slots& k, bool fogged) const {
        glm::vec3 result = s.result;
        if (k.reflect) result += k.r * value(k.R);
        if (k.transmit) result += k.scaled ? k.filter * value(k.T) : value(k.T);
        return fogged ? fog_effect(s.hit.o, s.hit.d, s.hit.t, result) : result;
    }

    // The mirror ray and the refracted one of a shaded hit, traced (or recorded) in that order.
    void children(Shade& s, int level, float weight, const Interior& inside,
                  const RayDifferential* rd, Slots& k) {
        const CompiledMaterial& m = *s.m;
        SurfacePoint& sp = *s.sp;
        const glm::vec3& d = s.hit.d;
        k.reflect = k.transmit = k.scaled = false;
        const bool transmits = m_plan.refraction && m.transmits &&
                               std::min(1.0f, std::abs(grey(sp.transmission))) > m_c.adc_bailout;
        const float eta = s.n_here / s.n_beyond;
        // Total internal reflection is known before the surface's own reflection, because it
        // replaces it: POV-Ray traces the totally reflected ray and then skips the reflection of
        // every layer whose normal is the top layer's, so a Fresnel mirror (1 under total
        // reflection) is not added a second time (trace.cpp: ComputeLightedTexture).
        const bool total = transmits && std::abs(eta - 1.0f) >= kSameIor &&
                           totally_reflects(d, facing(d, sp.N), eta);
        if (m_plan.reflection && m.reflects && !total) {
            glm::vec3 r(0.0f);
            for (const auto& t : m.terms)
                r += t->reflectivity(sp);
            if (max3(r) > 0.0f) {
                const RayDifferential next =
                    rd ? reflected(sp, d, s.front, *rd) : RayDifferential{};
                k.reflect = true;
                k.r = r;
                const glm::vec3 R = mirror_dir(d, sp, m.bump != nullptr, s.raw_normal);
                k.R = mirrored(leave(sp, R), R, level + 1, weight * max3(r), inside,
                               rd ? &next : nullptr);
            }
        }
        if (transmits) {
            k.transmit = true;
            transmitted(sp, d, s.hit.object, m.ior, s.entering, eta, total, level, weight, inside,
                        rd, s.front, m.bump ? &s.raw_normal : nullptr, k);
        }
    }

    // The surface interaction of `hit` as far as the plan needs.
    void decode(const Hit& hit, SurfacePoint& sp) const {
        sp.P = hit.o + hit.t * hit.d;
        sp.P_error = hit_error(hit.o, hit.t, m_geo.error_scale(hit.object));
        sp.object = hit.object;
        sp.prim = hit.prim;
        m_geo.shape(hit.object).decode(hit, sp, m_fill);
    }

    // Where a reflected or refracted ray along `dir` leaves the decoded hit (renderer/offsets.h).
    Departure leave(const SurfacePoint& sp, const glm::vec3& dir) const {
        return RayTolerances::leave(sp.P, sp.Ng, sp.P_error, dir, m_tol.hit);
    }

    // The material shading a decoded hit: its object's, or a facet's that holds the point.
    const CompiledMaterial& material(const SurfacePoint& sp) const {
        const int own = m_c.object_material[sp.object];
        if (!m_plan.facets || m_c.facets.empty() || m_c.facets[sp.object].empty())
            return m_c.materials[own];
        return m_c.materials[m_c.facets[sp.object].material_at(sp.P_object, own)];
    }

    // The material's inputs there (sp.inputs points at its record, or at `record` when a
    // pattern is bound); returns what Direct patterns let through.
    float inputs(const CompiledMaterial& m, SurfacePoint& sp, float* record) const {
        float transmit = 0.0f;
        // Constant inputs, the common case, read the record in place, with no call at all.
        sp.inputs = m.bindings.empty() ? m.record.data() : inputs_at(m_c, m, sp, record, transmit);
        sp.base = glm::vec3(sp.inputs[0], sp.inputs[1], sp.inputs[2]);
        return transmit;
    }

    // A reflected or refracted ray: black beyond max_trace_level or below adc_bailout, as
    // POV-Ray's (POVRAY.md 5).
    Ref secondary(const Departure& from, const glm::vec3& d, int level, float weight,
                  const Interior& inside, const RayDifferential* rd) {
        if (!admitted(level, weight, true)) return {};
        return trace(from, d, level, weight, inside, rd);
    }

    // The gate of every reflected or refracted ray: within max_trace_level and above
    // adc_bailout (POVRAY.md 5), and within the sample's budget; a ray to be `traced` into the
    // scene must also stay under the path weight cap (what it spawns could amplify further; an
    // environment read spawns nothing). Counts the secondary ray it lets through.
    bool admitted(int level, float weight, bool traced) {
        if (level > m_c.max_trace_level || weight < m_c.adc_bailout) return false;
        if (traced && !(weight <= kMaxPathWeight)) {
            ++m_n.cut;
            return false;
        }
        if (!spend()) return false;
        ++m_n.secondary;
        return true;
    }

    // One secondary ray out of the sample's budget; false (and counted) once it is used up.
    bool spend() {
        if (m_n.budget == 0) {
            ++m_n.cut;
            return false;
        }
        --m_n.budget;
        return true;
    }

    // What a ray that leaves the scene sees: the environment map, filtered over the footprint
    // of its direction, or the background colour. Rays never reflected (camera rays, and those
    // only refracted or continued) see the map only when it is the background too; once
    // reflected, a ray and all it spawns see the map (POV-Ray's reflection-ray flag, which its
    // refracted descendants keep).
    glm::vec3 escaped(const glm::vec3& d, const RayDifferential* rd, bool reflected) const {
        const EnvironmentLookup* env = m_c.environment.get();
        if (!env || (!reflected && !env->seen_by_camera())) return m_c.background;
        return rd ? env->radiance(d, rd->dDdx, rd->dDdy)
                  : env->radiance(d, glm::vec3(0.0f), glm::vec3(0.0f));
    }

    // A mirror ray (reflection, or total internal reflection). Traced; with an environment map
    // in classic mode it reads the map at once, no object in its way (POV-Ray: `no_reflection`
    // on every object, which its reflection rays, TIR's included, skip), within the same trace
    // limits as a traced ray.
    Ref mirrored(const Departure& from, const glm::vec3& d, int level, float weight,
                 const Interior& inside, const RayDifferential* rd) {
        if (!m_c.environment) return secondary(from, d, level, weight, inside, rd);
        if (m_c.environment->classic()) {
            if (!admitted(level, weight, false)) return {};
            return {fog(from.o, d, kMissDistance, escaped(d, rd, true), inside)};
        }
        ++m_reflected;
        const Ref c = secondary(from, d, level, weight, inside, rd);
        --m_reflected;
        return c;
    }

    // The viewer-facing normal's change across the footprint: the shape's outward one, turned.
    glm::vec3 facing_dn(const SurfacePoint& sp, const glm::vec3& dP, bool front) const {
        const glm::vec3 dn = m_geo.shape(sp.object).normal_derivative(sp, dP);
        return front ? dn : -dn;
    }

    // The differentials of a ray leaving the hit: its origin moves with the footprint, and
    // `bend` (dD, dN) -> the new direction's change, for each pixel axis.
    template <class Bend>
    RayDifferential leaving(const SurfacePoint& sp, bool front, const RayDifferential& in,
                            Bend bend) const {
        return {sp.dpdx, sp.dpdy, bend(in.dDdx, facing_dn(sp, sp.dpdx, front)),
                bend(in.dDdy, facing_dn(sp, sp.dpdy, front))};
    }

    // Of the mirror ray (and of a totally reflected one).
    RayDifferential reflected(const SurfacePoint& sp, const glm::vec3& d, bool front,
                              const RayDifferential& in) const {
        return leaving(sp, front, in, [&](const glm::vec3& dD, const glm::vec3& dN) {
            return reflect_differential(d, sp.N, dD, dN);
        });
    }

    // The mirror direction at sp: about the perturbed normal, folded back over the surface
    // about `raw` where it would dive below it, as POV-Ray's ComputeReflection, when the
    // surface is bumped; plain reflection about sp.N otherwise.
    static glm::vec3 mirror_dir(const glm::vec3& d, const SurfacePoint& sp, bool bumped,
                                const glm::vec3& raw) {
        return bumped
                   ? glm::vec3(bumped_reflection(glm::dvec3(d), glm::dvec3(sp.N), glm::dvec3(raw)))
                   : reflect_dir(d, sp.N);
    }

    // Light through the surface (POVRAY.md 6): straight on when the index does not change,
    // else Heckbert's refraction about the normal turned to the incoming ray (a perturbed one
    // may face away; POV-Ray's ComputeRefraction turns it), or, under total internal
    // reflection (`total`), the mirror ray, whose colour is not filtered. `raw`: the
    // unperturbed normal facing the viewer of a bumped surface, else nullptr.
    // Fills k.T (and k.scaled, k.filter).
    void transmitted(const SurfacePoint& sp, const glm::vec3& d, int obj, float ior, bool entering,
                     float eta, bool total, int level, float weight, const Interior& inside,
                     const RayDifferential* rd, bool front, const glm::vec3* raw, Slots& k) {
        const glm::vec3& filter = sp.transmission;
        k.T = Ref{};  // what a ray the gates stop brings: nothing, unfiltered
        const float w = weight * max3(glm::abs(filter));
        const Interior next = inside.crossed(obj, ior, entering);
        if (std::abs(eta - 1.0f) < kSameIor) {
            // A "continued" ray: it does not use up a trace level.
            if (w < m_c.adc_bailout) return;
            if (!(w <= kMaxPathWeight)) {
                ++m_n.cut;
                return;
            }
            if (!spend()) return;
            ++m_n.secondary;
            // Straight on: only the origin moves (no normal derivative needed).
            const RayDifferential on =
                rd ? RayDifferential{sp.dpdx, sp.dpdy, rd->dDdx, rd->dDdy} : RayDifferential{};
            k.scaled = true;
            k.filter = filter;
            k.T = trace(leave(sp, d), d, level, w, next, rd ? &on : nullptr);
            return;
        }
        if (total) {  // reflected inside: unfiltered, and about the bumped normal as a mirror's
            const RayDifferential r = rd ? reflected(sp, d, front, *rd) : RayDifferential{};
            const glm::vec3 R = mirror_dir(d, sp, raw != nullptr, raw ? *raw : sp.N);
            k.T = mirrored(leave(sp, R), R, level + 1, w, inside, rd ? &r : nullptr);
            return;
        }
        // Against the turned normal the shape's normal derivative turns too.
        const glm::vec3 Nl = facing(d, sp.N);
        const float turn = Nl == sp.N ? 1.0f : -1.0f;
        glm::vec3 T;
        refract_dir(d, Nl, eta, T);
        const RayDifferential r =
            rd ? leaving(sp, front, *rd,
                         [&](const glm::vec3& dD, const glm::vec3& dN) {
                             return refract_differential(d, Nl, eta, dD, turn * dN);
                         })
               : RayDifferential{};
        k.scaled = true;
        k.filter = filter;
        k.T = secondary(leave(sp, T), T, level + 1, w, next, rd ? &r : nullptr);
    }

    // The local colour of a batch of hits, added to result[i] in the order one hit alone
    // takes (its ambient terms, then each light's terms, light by light), so that every hit's
    // sum is the same to the bit; the shadow rays of each light go out together, and each
    // term is called once per run of neighbouring hits of its material (its batch hooks).
    // mat[i] nullptr: not shaded here.
    void local(const SurfacePoint* sp, const CompiledMaterial* const* mat, glm::vec3* result,
               int n) {
        if (m_plan.double_shading) return local_reference(sp, mat, result, n);
        // Calls f(a, b) for each run [a, b) of one material where on(i) holds.
        const auto runs = [&](auto on, auto f) {
            for (int a = 0; a < n;) {
                if (!mat[a] || !on(a)) {
                    ++a;
                    continue;
                }
                int b = a + 1;
                while (b < n && mat[b] == mat[a] && on(b))
                    ++b;
                f(a, b);
                a = b;
            }
        };
        if (m_plan.ambient)
            runs([](int) { return true; },
                 [&](int a, int b) {
                     for (const auto& t : mat[a]->terms)
                         t->ambient_batch(sp + a, b - a, m_c.ambient_light, result + a);
                 });
        if (!m_plan.direct || n == 0) return;
        for (const auto& light : m_c.lights) {
            in_front(*light, sp, mat, n);  // sizes m_ls: read its data only after
            const LightSample* ls = m_ls.data();
            if (m_plan.shadows && light->casts_shadows()) shadow(*light, sp, n);
            runs([&](int i) { return m_on[std::size_t(i)] != 0; },
                 [&](int a, int b) {
                     for (const auto& t : mat[a]->terms)
                         t->direct_batch(sp + a, ls + a, b - a, result + a);
                 });
        }
    }

    // m_ls[i] and m_on[i] for `light` at each hit of the batch: on where the hit is shaded
    // here (mat[i]) and the light reaches it from in front.
    void in_front(const Light& light, const SurfacePoint* sp, const CompiledMaterial* const* mat,
                  int n) {
        if (int(m_ls.size()) < n) {
            m_ls.resize(std::size_t(n));
            m_on.resize(std::size_t(n));
        }
        LightSample* ls = m_ls.data();
        for (int i = 0; i < n; ++i) {
            ls[i] = LightSample{};
            // Not lit at all, or the light behind the surface.
            m_on[std::size_t(i)] = mat[i] && light.illuminate(sp[i].P, ls[i]) &&
                                   glm::dot(sp[i].N, ls[i].L) > kBacklightEpsilon;
        }
    }

    // local() with every term and light in double (ShadingPrecision::Double, the reference):
    // the same hits, the same lights found in front by float (which traced their shadow rays)
    // and in double, the same shadow visibility, each hit's sum in double, rounded once.
    void local_reference(const SurfacePoint* sp, const CompiledMaterial* const* mat,
                         glm::vec3* result, int n) {
        if (int(m_ref_sp.size()) < n) {
            m_ref_sp.resize(std::size_t(n));
            m_ref_records.resize(std::size_t(n) * kMaxRecord);
            m_ref_sum.resize(std::size_t(n));
            m_visible.resize(std::size_t(n));
        }
        const glm::dvec3 Ia(m_c.ambient_light);
        for (int i = 0; i < n; ++i) {
            const std::size_t u = std::size_t(i);
            m_ref_sum[u] = glm::dvec3(0.0);
            if (!mat[i]) continue;
            m_ref_sp[u] = widened(sp[i], mat[i]->record.size(), &m_ref_records[u * kMaxRecord]);
            if (m_plan.ambient)
                for (const auto& t : mat[i]->terms)
                    m_ref_sum[u] += t->ambient(m_ref_sp[u], Ia);
        }
        if (m_plan.direct)
            for (const auto& light : m_c.lights) {
                in_front(*light, sp, mat, n);
                std::fill_n(m_visible.begin(), n, glm::vec3(1.0f));
                if (m_plan.shadows && light->casts_shadows())
                    shadow<true>(*light, sp, n, m_visible.data());
                for (int i = 0; i < n; ++i) {
                    const std::size_t u = std::size_t(i);
                    LightSampleD ls;
                    if (!m_on[u] || !light->illuminate(m_ref_sp[u].P, ls) ||
                        !(glm::dot(m_ref_sp[u].N, ls.L) > double(kBacklightEpsilon)))
                        continue;
                    ls.Il *= glm::dvec3(m_visible[u]);
                    for (const auto& t : mat[i]->terms)
                        m_ref_sum[u] += t->direct(m_ref_sp[u], ls);
                }
            }
        for (int i = 0; i < n; ++i)
            result[i] += glm::vec3(m_ref_sum[std::size_t(i)]);
    }

    // The shadow rays of `light` from every lit hit of the batch, traced together: each lit
    // hit's light is scaled by what gets through, and switched off where nothing does.
    // With `Seen`, also what gets through per hit, into seen[i] (the double reference's
    // shadow factor); a template, so that the float path's code stays as it was.
    template <bool Seen = false>
    [[gnu::noinline]] void shadow(const Light& light, const SurfacePoint* sp, int n,
                                  glm::vec3* seen = nullptr) {
        const int count = light.shadow_ray_count();
        // Sized for every hit lit, filled by index, then cut to the rays written.
        m_shadow.resize(n * count);
        m_weight.resize(std::size_t(n * count));
        m_distance.resize(std::size_t(n * count));
        int rays = 0;
        for (int i = 0; i < n; ++i) {
            if (!m_on[std::size_t(i)]) continue;
            const SurfacePoint& at = sp[i];
            // Above this |Ng.dir| the ray is POV-Ray's (RayTolerances::leave's first case),
            // found once per hit rather than per ray.
            const float cut = at.P_error / m_tol.shadow;
            for (int k = 0; k < count; ++k, ++rays) {
                const ShadowRay r = light.shadow_ray(at.P, m_ls[std::size_t(i)], k);
                const float tmax = m_tol.shadow_end(r.distance, at.P_error);
                if (std::abs(glm::dot(at.Ng, r.dir)) > cut) [[likely]]
                    m_shadow.set(rays, at.P, r.dir, m_tol.shadow, tmax);
                else
                    set_leaving(rays, at, r.dir, tmax);
                m_weight[std::size_t(rays)] = r.weight;
                m_distance[std::size_t(rays)] = r.distance;
            }
        }
        m_shadow.resize(rays);
        if (m_shadow.size() == 0) return;
        // An exact skip: when no bounded shape can meet any of these rays (a tile whose
        // frustum towards the light holds no object's box), only the planes are asked.
        const bool bounded = !m_plan.specialized || m_geo.may_block(m_shadow);
        if (!bounded) m_n.skipped += std::uint64_t(m_shadow.size());
        // Every ray first asks whether anything is in its way, in packets. Through transparent
        // blockers only the rays that met something follow their crossings one by one: a ray
        // that meets nothing lets everything through, as that search's first step finds.
        m_n.shadow += std::uint64_t(m_shadow.size());
        m_geo.occluded(m_shadow, m_blocked, bounded);
        int ray = 0;
        for (int i = 0; i < n; ++i) {
            if (!m_on[std::size_t(i)]) continue;
            glm::vec3 visible(0.0f);
            for (int k = 0; k < count; ++k, ++ray) {
                const std::size_t j = std::size_t(ray);
                const glm::vec3 through =
                    !m_blocked[j] ? glm::vec3(1.0f)
                    : m_plan.transparent_shadows
                        ? transmittance({m_shadow.o[j], m_shadow.tmin[j]}, m_shadow.d[j],
                                        m_distance[j], sp[i].P_error, bounded)
                        : glm::vec3(0.0f);
                visible += m_weight[j] * through;
            }
            if (!(max3(visible) > 0.0f))
                m_on[std::size_t(i)] = false;
            else
                m_ls[std::size_t(i)].Il *= visible;
            if constexpr (Seen) seen[i] = visible;
        }
    }

    // A shadow ray that may meet its own surface beyond the tolerance: out of line, as it is
    // rare (grazing light, or far from the camera), so that the common path stays short.
    [[gnu::noinline]] void set_leaving(int ray, const SurfacePoint& at, const glm::vec3& dir,
                                       float tmax) {
        const Departure from = RayTolerances::leave(at.P, at.Ng, at.P_error, dir, m_tol.shadow);
        m_shadow.set(ray, from.o, dir, from.tmin, tmax);
    }

    // How much light gets from the light to P along `dir`. Shadow rays start at the hit point
    // itself, as POV-Ray's; the tolerance at both ends keeps the surface and the light's own
    // position from counting as blockers. Transparent blockers filter the light at every
    // surface crossing and the search goes on from there, unrefracted (POVRAY.md 4).
    // `bounded` false: no bounded shape can be in the way (Geometry::may_block), only planes.
    // `from` is the shadow ray's start and `err` its error bound (renderer/offsets.h); each
    // crossing's search goes on from that crossing with its own.
    [[gnu::noinline]] glm::vec3 transmittance(Departure from, const glm::vec3& dir, float distance,
                                              float err, bool bounded) {
        glm::vec3 through(1.0f);
        for (int crossings = 0; crossings < 64; ++crossings) {
            Hit hit;
            if (!m_geo.intersect(from.o, dir, from.tmin, m_tol.shadow_end(distance, err), hit,
                                 bounded))
                return through;
            // Facets may make an opaque object's point transparent, or the reverse.
            const bool faceted =
                m_plan.facets && !m_c.facets.empty() && !m_c.facets[hit.object].empty();
            if (!faceted && !m_c.materials[m_c.object_material[hit.object]].transmits)
                return glm::vec3(0.0f);
            // The blocker's own inputs at the crossing: its colour and filter may follow
            // patterns. However small filter + transmit are, they pass their share: POV-Ray's
            // bailout test there reads channels that never fall below it (POVRAY.md 4 erred).
            SurfacePoint sp;
            float record[kMaxRecord];
            decode(hit, sp);
            const CompiledMaterial& m = material(sp);
            if (!m.transmits) return glm::vec3(0.0f);
            const float pattern_transmit = inputs(m, sp, record);
            for (const ShadingTerm* t : m.preparing)
                t->prepare(sp);
            apply_pattern_transmit(sp, pattern_transmit);
            through *= sp.transmission;
            from = RayTolerances::leave(sp.P, sp.Ng, sp.P_error, dir, m_tol.shadow);
            err = sp.P_error;
            distance -= hit.t;
        }
        return glm::vec3(0.0f);  // a pathological stack of surfaces: treat as opaque
    }

    // Fog acts on rays travelling in the atmosphere, not inside solids (POVRAY.md 7).
    glm::vec3 fog(const glm::vec3& o, const glm::vec3& d, float depth, glm::vec3 c,
                  const Interior& inside) const {
        return in_atmosphere(inside) ? fog_effect(o, d, depth, c) : c;
    }
    bool in_atmosphere(const Interior& inside) const { return m_plan.atmosphere && !inside.count; }
    glm::vec3 fog_effect(const glm::vec3& o, const glm::vec3& d, float depth,
                         const glm::vec3& c) const {
        glm::vec3 attenuation(1.0f), added(0.0f);
        for (const auto& a : m_c.atmosphere) {
            const Atmosphere::Effect e = a->effect(m_frame.world(o), d, depth);
            attenuation *= e.attenuation;
            added += e.added;
        }
        return added + attenuation * c;
    }

    const Compiled& m_c;
    const Geometry& m_geo;
    const RenderPlan& m_plan;
    const RayTolerances m_tol;  // this render's (renderer/offsets.h)
    Fill m_fill;                // what each hit's decode fills, from the plan
    // Scratch of the batched paths, kept across tiles so that the hot path allocates nothing.
    HitBatch m_hits;
    std::vector<Shade> m_shades;
    std::vector<SurfacePoint> m_sp;
    std::vector<const CompiledMaterial*> m_mat;
    std::vector<glm::vec3> m_result;
    std::vector<int> m_of;  // m_sp[j] is the hit of ray m_of[j]
    std::vector<float> m_records;
    std::vector<LightSample> m_ls;
    std::vector<char> m_on, m_blocked;
    // The double reference's scratch (local_reference).
    std::vector<SurfacePointD> m_ref_sp;
    std::vector<double> m_ref_records;
    std::vector<glm::dvec3> m_ref_sum;
    std::vector<glm::vec3> m_visible;
    RayBatch m_shadow;
    ScratchVector<float> m_weight, m_distance;
    int m_reflected = 0;  // mirror reflections on the path being traced (environment maps)
    // The deferred secondary hits (trace_camera): on while a tile's ray tree is walked; the
    // depth of the hit whose rays are being followed; the hits per depth (index 0 unused);
    // each camera hit's slots.
    bool m_defer = false;
    int m_depth = 0;
    std::vector<std::unique_ptr<Level>> m_levels;
    std::vector<Slots> m_slots;
    RenderFrame m_frame;  // where render space sits in the world
    Counters& m_n;
};

std::vector<const Shape*> shape_list(const Compiled& c) {
    std::vector<const Shape*> shapes;
    for (const auto& s : c.shapes)
        shapes.push_back(s.get());
    return shapes;
}

// The scene as the renderer and the visibility baseline both trace it, so the baseline's rays
// are the render's: camera-relative (renderer/rebase.h; fog gets world positions), compiled
// (image textures from the caller's source: the CLI and validation pass a TextureCache, one
// read per file; the renderer itself links no image library), in Embree, and the camera.
struct Prepared {
    RenderFrame frame;
    Scene local;
    Compiled compiled;
    Geometry geo;
    CameraFrame cam;
    RayTolerances tol;  // from the scene's extent in render space (renderer/offsets.h)
    Prepared(const Scene& scene, const RenderOptions& opts, const Registry& reg)
        : frame{scene.camera.location},
          local(translated(scene, frame.origin, reg)),
          compiled(compile(local, reg, frame, opts.textures)),
          geo(shape_list(compiled), scene.source),
          cam(camera_frame(local.camera, local.width, local.height)),
          tol(RayTolerances::for_extent(scene_extent(local, geo, reg))) {}
};

}  // namespace

Image render(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
             const Registry& reg) {
    if (opts.spp < 1 || opts.spp > 65536)
        throw InputError("--spp: expected an integer in [1, 65536], got " +
                         std::to_string(opts.spp));
    if (opts.threads < 0 || opts.threads > 1024)
        throw InputError("--threads: expected an integer in [0, 1024], got " +
                         std::to_string(opts.threads));
    check_image_fits(scene.source, scene.width, scene.height);
    if (opts.renderer == RendererKind::Scanline) {
        if (opts.precision == ShadingPrecision::Double)
            throw InputError(
                "--precision double: the ray tracer's shading reference; the "
                "scanline rasterizer shades in float only");
        return render_scanline(scene, opts, stats, reg);
    }
    const auto t0 = std::chrono::steady_clock::now();
    RenderPlan plan = make_plan(scene, reg, opts.specialize);
    if (opts.precision == ShadingPrecision::Double) {
        plan.double_shading = true;
        plan.log.push_back("local shading: in double, the reference (--precision double)");
    }
    const Prepared prep(scene, opts, reg);
    const RenderFrame& frame = prep.frame;
    const Scene& local = prep.local;
    const Compiled& compiled = prep.compiled;
    const Geometry& geo = prep.geo;
    const CameraFrame& cam = prep.cam;
    const glm::vec3 origin(cam.origin);
    const float camera_tmin = prep.tol.hit;

    // The solids around the camera, as POV-Ray's initial interior list (local origin = camera).
    Interior camera_interior{};
    for (std::size_t i = 0; i < local.objects.size(); ++i)
        if (compiled.shapes[i]->inside(glm::dvec3(0.0)))
            camera_interior = camera_interior.crossed(
                int(i), compiled.materials[compiled.object_material[i]].ior, true);
    const auto traced_from = std::chrono::steady_clock::now();

    // Every pixel is set by its tile below.
    Image img = Image::unfilled(scene.width, scene.height);
    const int tiles_x = (scene.width + kTile - 1) / kTile,
              tiles_y = (scene.height + kTile - 1) / kTile;
    std::atomic<int> tiles_done{0};
    std::atomic<std::uint64_t> camera_rays{0}, secondary_rays{0}, shadow_rays{0}, cut_rays{0},
        skipped_rays{0};

    auto body = [&](const TileBlock& r) {
        // Flush denormals: pow() of tiny bases would otherwise crawl, and Embree asks for it.
        const FlushDenormals ftz;
        Counters n;
        Tracer tracer(compiled, geo, plan, frame, prep.tol, n);
        const Interior& at_camera = camera_interior;
        RayBatch rays;
        std::vector<RayDifferential> rds;
        ScratchVector<glm::vec3> colour, sum;
        for (int ty = r.row_begin; ty < r.row_end; ++ty)
            for (int tx = r.col_begin; tx < r.col_end; ++tx) {
                const int x0 = tx * kTile, x1 = std::min(scene.width, (tx + 1) * kTile);
                const int y0 = ty * kTile, y1 = std::min(scene.height, (ty + 1) * kTile);
                const std::size_t pixels = std::size_t((x1 - x0) * (y1 - y0));
                sum.resize(pixels);
                colour.resize(pixels);
                // One batch per sample: the tile's camera rays, row by row.
                for (int k = 0; k < opts.spp; ++k) {
                    rays.resize(int(pixels));
                    rds.clear();
                    int ray = 0;
                    for (int y = y0; y < y1; ++y)
                        for (int x = x0; x < x1; ++x) {
                            const std::uint32_t pixel = std::uint32_t(y) * scene.width + x;
                            const glm::vec2 s = sample_position(k, opts.spp, pixel);
                            // The ray is built in double, as POV-Ray does, then handed over.
                            const glm::dvec3 dd =
                                camera_ray(cam, x + s.x, y + s.y, scene.width, scene.height);
                            rays.set(ray++, origin, glm::vec3(glm::normalize(dd)), camera_tmin,
                                     std::numeric_limits<float>::infinity());
                            if (plan.derivatives)
                                rds.push_back(camera_differential(
                                    glm::vec3(dd), glm::vec3(cam.right), glm::vec3(cam.up),
                                    scene.width, scene.height));
                        }
                    n.camera += pixels;
                    // The first sample lands in the sum itself: no zeroing, no adding.
                    tracer.trace_camera(rays, rds, at_camera, k ? colour.data() : sum.data());
                    if (k)
                        for (std::size_t i = 0; i < pixels; ++i)
                            sum[i] += colour[i];
                }
                std::size_t i = 0;
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x)
                        img.set(x, y, sum[i++] / float(opts.spp));
                const int done = ++tiles_done;
                if (opts.progress) opts.progress(done, tiles_x * tiles_y);
            }
        camera_rays += n.camera;
        secondary_rays += n.secondary;
        shadow_rays += n.shadow;
        cut_rays += n.cut;
        skipped_rays += n.skipped;
    };
    for_tiles(tiles_x, tiles_y, opts.threads, body);
    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->setup_seconds = std::chrono::duration<double>(traced_from - t0).count();
        stats->camera_rays = camera_rays;
        stats->shadow_rays = shadow_rays;
        stats->secondary_rays = secondary_rays;
        stats->cut_rays = cut_rays;
        stats->shadow_rays_skipped = skipped_rays;
        stats->plan = plan;
        if (opts.textures) {
            stats->textures = opts.textures->count();
            stats->texture_bytes = opts.textures->memory_bytes();
        }
    }
    return img;
}

void trace_visibility(const Scene& scene, const RenderOptions& opts, bool packets,
                      RenderStats& stats, const Registry& reg) {
    const Prepared prep(scene, opts, reg);
    const Compiled& compiled = prep.compiled;
    const Geometry& geo = prep.geo;
    const CameraFrame& cam = prep.cam;
    const RayTolerances& tol = prep.tol;
    const glm::vec3 origin(cam.origin);
    const int tiles_x = (scene.width + kTile - 1) / kTile,
              tiles_y = (scene.height + kTile - 1) / kTile;
    std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0};
    const auto t0 = std::chrono::steady_clock::now();
    auto body = [&](const TileBlock& r) {
        const FlushDenormals ftz;
        RayBatch rays, shadow;
        HitBatch hits;
        std::vector<char> blocked;
        std::uint64_t n_camera = 0, n_shadow = 0;
        for (int ty = r.row_begin; ty < r.row_end; ++ty)
            for (int tx = r.col_begin; tx < r.col_end; ++tx) {
                rays.clear();
                for (int y = ty * kTile; y < std::min(scene.height, (ty + 1) * kTile); ++y)
                    for (int x = tx * kTile; x < std::min(scene.width, (tx + 1) * kTile); ++x)
                        for (int k = 0; k < opts.spp; ++k) {
                            const glm::vec2 s =
                                sample_position(k, opts.spp, std::uint32_t(y) * scene.width + x);
                            rays.push(origin,
                                      glm::vec3(glm::normalize(camera_ray(
                                          cam, x + s.x, y + s.y, scene.width, scene.height))),
                                      tol.hit, std::numeric_limits<float>::infinity());
                        }
                n_camera += std::uint64_t(rays.size());
                hits.hit.resize(std::size_t(rays.size()));
                hits.found.resize(std::size_t(rays.size()));
                if (packets) {
                    geo.intersect(rays, hits);
                } else {
                    for (int i = 0; i < rays.size(); ++i) {
                        const std::size_t j = std::size_t(i);
                        hits.found[j] = geo.intersect(rays.o[j], rays.d[j], rays.tmin[j],
                                                      rays.tmax[j], hits.hit[j]);
                    }
                }
                shadow.clear();
                for (int i = 0; i < rays.size(); ++i) {
                    if (!hits.found[std::size_t(i)]) continue;
                    const Hit& h = hits.hit[std::size_t(i)];
                    const glm::vec3 P = h.o + h.t * h.d;
                    const float err = hit_error(h.o, h.t, geo.error_scale(h.object));
                    const glm::vec3 Ng = glm::normalize(h.Ng);
                    const glm::vec3 N = glm::dot(Ng, h.d) > 0.0f ? -Ng : Ng;
                    for (const auto& light : compiled.lights) {
                        LightSample ls;
                        if (!light->casts_shadows() || !light->illuminate(P, ls) ||
                            !(glm::dot(N, ls.L) > kBacklightEpsilon))
                            continue;
                        for (int k = 0; k < light->shadow_ray_count(); ++k) {
                            const ShadowRay sr = light->shadow_ray(P, ls, k);
                            const Departure from =
                                RayTolerances::leave(P, Ng, err, sr.dir, tol.shadow);
                            shadow.push(from.o, sr.dir, from.tmin,
                                        tol.shadow_end(sr.distance, err));
                        }
                    }
                }
                n_shadow += std::uint64_t(shadow.size());
                if (packets) {
                    geo.occluded(shadow, blocked);
                } else {
                    blocked.resize(std::size_t(shadow.size()));
                    for (int i = 0; i < shadow.size(); ++i) {
                        const std::size_t j = std::size_t(i);
                        blocked[j] =
                            geo.occluded(shadow.o[j], shadow.d[j], shadow.tmin[j], shadow.tmax[j]);
                    }
                }
            }
        camera_rays += n_camera;
        shadow_rays += n_shadow;
    };
    for_tiles(tiles_x, tiles_y, opts.threads, body);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.camera_rays = camera_rays;
    stats.shadow_rays = shadow_rays;
}

}  // namespace specula
