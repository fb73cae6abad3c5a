// SPDX-License-Identifier: Apache-2.0
// The ray tracer of one worker: camera rays traced in packets and their hits shaded in a batch
// by the local illumination model (materials/model/local_model.h), then each hit's reflected and
// refracted rays, recorded one batch per depth of the tile's ray tree and folded back up. Its
// methods live in three rooms: tracer.cpp (hits, their set-up and the ray tree),
// secondary_rays.cpp (mirror and refracted rays, the trace limits, what escaping rays see) and
// light_loop.cpp (the local model with shadow rays, transparent blockers, the double
// reference).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "materials/model/local_model.h"
#include "renderer/compile.h"
#include "renderer/differentials.h"
#include "renderer/geometry.h"
#include "renderer/interior.h"
#include "renderer/internal.h"
#include "renderer/light_split.h"
#include "renderer/offsets.h"
#include "renderer/pattern_inputs.h"
#include "renderer/plan.h"
#include "renderer/scratch_vector.h"

namespace specula {

/// The work one camera sample may spawn, and how strongly one path may amplify light. A
/// surface that both reflects and transmits everything doubles its rays at every level, so
/// max_trace_level 256 with adc_bailout 0 asks for 2^255 of them; a transparent colour above 1
/// makes a path's weight grow at every crossing. Rays past either limit are not traced (black,
/// as beyond max_trace_level), and are counted in RayCounters::cut, which `render` reports. No
/// suite case comes near them.
inline constexpr std::uint32_t kSecondaryBudget = 1024;
inline constexpr float kMaxPathWeight = 1e6f;

/// One worker's rays, added to the render's totals when its tiles are done.
struct RayCounters {
    std::uint64_t camera = 0, secondary = 0, shadow = 0, cut = 0, skipped = 0, blocked = 0;
    std::uint32_t budget = kSecondaryBudget;  // secondary rays left for this camera sample
};

class SPECULA_RENDERER_INTERNAL Tracer {
  public:
    Tracer(const CompiledScene& scene, const Geometry& geometry, const RenderPlan& plan,
           const RenderFrame& frame, const RayTolerances& tolerances, RayCounters& count)
        : m_scene(scene),
          m_geometry(geometry),
          m_plan(plan),
          m_tol(tolerances),
          m_fill{plan.object_point, plan.uv, plan.tangents},
          m_frame(frame),
          m_count(count) {}

    /// The camera rays of one sample over a tile, traced in packets and shaded in a batch:
    /// colour[i] for ray i, the same value a ray traced alone gives it, to the bit. `rd`: one
    /// per ray when the plan carries differentials, else empty.
    void trace_camera(const RayBatch& rays, const std::vector<RayDifferential>& rd,
                      const Interior& inside, glm::vec3* colour);

    /// The camera sample the next trace_camera is (its index within its pixel), and the
    /// count every pixel's samples come in multiples of: area lights trace the block of
    /// their grid the sample owns (renderer/light_split.h). base 1: every ray of every light.
    void set_sample(int sample, int base) {
        m_sample = sample;
        m_sample_base = base;
    }

  private:
    // A colour known at once, or (depth >= 1) the colour of deferred hit `index` at that depth
    // of the tile's ray tree, known once its level is shaded and folded (trace_camera).
    struct ColourRef {
        glm::vec3 known{0.0f};
        int depth = 0, index = 0;
    };

    // The lower layers of the layered hits of one batch (materials/model/layers.h): each a
    // surface point of its own, shaded by the light loop like the batch's, then added to its
    // owner's local colour times `weight`, what the layers above it let through.
    struct Layers {
        int n = 0;
        std::vector<SurfacePoint> sp;
        std::vector<float> records;  // kMaxRecord per entry, for layers with patterns
        std::vector<char> bound;     // sp[k].inputs is entry k's record
        std::vector<const CompiledMaterial*> mat;
        std::vector<glm::vec3> result, weight;
        std::vector<float> trans;  // min(1, |grey(weight)|): what weighs the layer's mirror ray
        std::vector<int> owner;    // the index of the hit's local colour in its batch
        // Room for `count` entries; only grows.
        void fit(int count);
        // Entry k, its inputs pointed at its own record again (the arrays may have moved).
        SurfacePoint& at(int k);
    };

    // One hit being shaded: its surface, and what the stages after the light loop read.
    struct Shade {
        Hit hit;
        SurfacePoint* sp = nullptr;  // its surface (the batch's array, or the caller's)
        float* record = nullptr;     // kMaxRecord floats: sp->inputs when patterns are bound
        // The object's material: its interior, what it transmits; its top() shades sp.
        const CompiledMaterial* m = nullptr;
        // A layered hit's lower layers (add_layers; set only when m is layered).
        Layers* layers = nullptr;
        int layer_first = 0, layer_count = 0;
        glm::vec3 raw_normal{0.0f};  // the normal facing the viewer before the bump map
        float n_here = 1.0f, n_beyond = 1.0f;
        bool entering = true, front = true;
        glm::vec3 result{0.0f};  // the local colour, then the mirror's and refraction's
    };

    // What a hit's secondary rays add to its local colour: the mirror ray's colour tinted by
    // `tint` (an iridescent film's factor, else 1) times `mirror`, and what comes through
    // (times `filter` when `filtered`), each when present; a layered hit's lower layers'
    // mirrors are m_mirrors[extra, extra + extras).
    struct Secondaries {
        bool reflects = false, transmits = false, filtered = false;
        glm::vec3 mirror{0.0f}, filter{0.0f}, tint{1.0f};
        ColourRef reflected, through;
        int extra = 0, extras = 0;
    };
    // A lower layer's mirror ray before it is traced: where it leaves and goes, its weight
    // against adc_bailout, its differentials.
    struct MirrorRay {
        glm::vec3 mirror{0.0f}, dir{0.0f}, tint{1.0f};
        Departure from{};
        float weight = 0.0f, power = 1.0f;
        RayDifferential rd;
    };
    // A lower layer's mirror ray: its colour tinted by `tint`, raised to `power`, times
    // `mirror`.
    struct LayerMirror {
        glm::vec3 mirror{0.0f}, tint{1.0f};
        float power = 1.0f;
        ColourRef reflected;
    };

    // The hits of one depth of a tile's ray tree, recorded for one batch (trace_camera).
    struct Node {
        Shade s;
        Secondaries next;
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
        Layers layers;                             // the layered nodes' lower layers
        // Room for `count` nodes; only grows, so that tiles after the first allocate nothing.
        void fit(int count);
    };

    // tracer.cpp: hits, their set-up, the ray tree.
    ColourRef trace(const Departure& from, const glm::vec3& d, int level, float weight,
                    const Interior& inside, const RayDifferential* rd = nullptr);
    ColourRef deferred(const Hit& hit, int level, float weight, const Interior& inside,
                       const RayDifferential* rd);
    void shade_deferred();
    Level& level_at(int depth);
    glm::vec3 value(const ColourRef& r) const;
    const CompiledMaterial* set_up(const Hit& hit, const Interior& inside,
                                   const RayDifferential* rd, Shade& s, glm::vec3& local) const;
    void add_layers(Shade& s, Layers& into, int owner) const;
    void shade_layers(Layers& layers, glm::vec3* result);
    [[gnu::noinline]] void lower_mirrors(const Shade& s, bool total, int level, float weight,
                                         const Interior& inside, const RayDifferential* rd,
                                         Secondaries& next);
    void begin(const Hit& hit, const Interior& inside, const RayDifferential* rd, Shade& s) const;
    void prepare_surface(const CompiledMaterial& m, SurfacePoint& sp, float* record,
                         float eta) const;
    glm::vec3 finish(Shade& s, int level, float weight, const Interior& inside,
                     const RayDifferential* rd);
    glm::vec3 compose(const Shade& s, const Secondaries& next, bool fogged) const;
    void children(Shade& s, int level, float weight, const Interior& inside,
                  const RayDifferential* rd, Secondaries& next);
    void decode(const Hit& hit, SurfacePoint& sp) const;
    Departure leave(const SurfacePoint& sp, const glm::vec3& dir) const;
    const CompiledMaterial& material(const SurfacePoint& sp) const;
    glm::vec3 missed(const glm::vec3& o, const glm::vec3& d, const Interior& inside,
                     const RayDifferential* rd) const;
    glm::vec3 fog(const glm::vec3& o, const glm::vec3& d, float depth, glm::vec3 c,
                  const Interior& inside) const;
    bool in_atmosphere(const Interior& inside) const { return m_plan.atmosphere && !inside.count; }
    glm::vec3 fog_effect(const glm::vec3& o, const glm::vec3& d, float depth,
                         const glm::vec3& c) const;

    // secondary_rays.cpp: the mirror and refracted rays, their gates, what escaping rays see.
    ColourRef secondary(const Departure& from, const glm::vec3& d, int level, float weight,
                        const Interior& inside, const RayDifferential* rd);
    bool admitted(float weight, bool traced);
    bool spend();
    glm::vec3 escaped(const glm::vec3& d, const RayDifferential* rd, bool reflected) const;
    ColourRef mirrored(const Departure& from, const glm::vec3& d, int level, float weight,
                       const Interior& inside, const RayDifferential* rd);
    glm::vec3 facing_dn(const SurfacePoint& sp, const glm::vec3& dP, bool front) const;
    template <class Bend>
    RayDifferential leaving(const SurfacePoint& sp, bool front, const RayDifferential& in,
                            Bend bend) const;
    RayDifferential reflected(const SurfacePoint& sp, const glm::vec3& d, bool front,
                              const RayDifferential& in) const;
    void transmitted(const Shade& s, float eta, bool total, int level, float weight,
                     const Interior& inside, const RayDifferential* rd, Secondaries& next);
    void continued(const Shade& s, float w, const Interior& beyond, int level,
                   const RayDifferential* rd, Secondaries& next);
    void totally_reflected(const Shade& s, float w, int level, const Interior& inside,
                           const RayDifferential* rd, Secondaries& next);
    ColourRef reflected_inside(const Shade& s, float w, int level, const Interior& inside,
                               const RayDifferential* rd, glm::vec3& tint);
    // What an iridescent film of material m at sp does to the colour a mirror ray along R
    // brings back (materials/model/irid.h); 1 for any other material, without a call.
    static glm::vec3 mirror_tint(const CompiledMaterial& m, const SurfacePoint& sp,
                                 const glm::vec3& R) {
        return m.irid.on() ? irid_tint(m, sp, R) : glm::vec3(1.0f);
    }
    [[gnu::noinline]] static glm::vec3 irid_tint(const CompiledMaterial& m, const SurfacePoint& sp,
                                                 const glm::vec3& R);
    ColourRef refracted(const Shade& s, const glm::vec3& Nl, float e, float w, int level,
                        const Interior& to, const RayDifferential* rd);
    [[gnu::noinline]] void transmitted_bands(const Shade& s, float eta, bool total, int level,
                                             float weight, const Interior& inside,
                                             const RayDifferential* rd, Secondaries& next);
    [[gnu::noinline]] bool totally_reflects_dispersed(const Shade& s, float eta,
                                                      const Interior& inside) const;

    // light_loop.cpp: the local model with its shadow rays, and its double reference.
    void local(const SurfacePoint* sp, const CompiledMaterial* const* mat, glm::vec3* result,
               int n);
    void local_reference(const SurfacePoint* sp, const CompiledMaterial* const* mat,
                         glm::vec3* result, int n);
    void fit_light_scratch(int n);
    template <bool Seen = false>
    [[gnu::noinline]] void shadow(const Light& light, const SurfacePoint* sp, LightSample* ls,
                                  char* lit, int n, glm::vec3* seen = nullptr);
    template <class RayOf, class Share>
    int fill_shadow_rays(const Light& light, const SurfacePoint* sp, const LightSample* ls,
                         const char* lit, int n, int count, RayOf ray_of, Share share);
    [[gnu::noinline]] int fill_block_rays(const Light& light, const SurfacePoint* sp,
                                          const LightSample* ls, const char* lit, int n,
                                          const std::vector<int>& block, float share);
    [[gnu::noinline]] void set_leaving(int ray, const SurfacePoint& at, const glm::vec3& dir,
                                       float tmax);
    [[gnu::noinline]] int prove_hits(const Light& light, const SurfacePoint* sp, const char* lit,
                                     int n, int count);
    const std::vector<char>& planes_only(int n, int count);
    [[gnu::noinline]] bool crosses_own(const SurfacePoint& at, const LeavingSurface& from,
                                       const Pyramid& p, glm::vec3& through) const;
    [[gnu::noinline]] glm::vec3 through_own(const Light& light, const LightBlock& block,
                                            const glm::vec3& through) const;
    template <bool Seen>
    void take_rays(const SurfacePoint* sp, LightSample* ls, char* lit, const char* traced, int n,
                   int count, bool bounded, glm::vec3* seen);
    template <bool Seen>
    [[gnu::noinline]] bool shadow_proven(const Light& light, const LightBlock& block, int count,
                                         const SurfacePoint* sp, LightSample* ls, char* lit, int n,
                                         glm::vec3* seen);
    template <bool Seen>
    [[gnu::noinline]] void settle_proven(const Light& light, const LightBlock& block,
                                         LightSample* ls, char* lit, int n, int count,
                                         glm::vec3* seen);
    [[gnu::noinline]] glm::vec3 transmittance(Departure from, const glm::vec3& dir, float distance,
                                              float err, bool bounded);
    [[gnu::noinline]] glm::vec3 let_through(int ray, float err, bool bounded);
    glm::vec3 walk_crossings(Departure from, const glm::vec3& dir, float distance, float err,
                             bool bounded);
    glm::vec3 transmittance_stepwise(Departure from, const glm::vec3& dir, float distance,
                                     float err, bool bounded);
    bool cross(const Hit& hit, const glm::vec3& dir, float run, SurfacePoint& sp,
               glm::vec3& through) const;
    [[gnu::noinline]] float caustic_gain(const CompiledMaterial& m, const CompiledMaterial& shading,
                                         SurfacePoint& sp, const glm::vec3& dir) const;
    [[gnu::noinline]] glm::vec3 layers_let_through(const CompiledMaterial& m,
                                                   const SurfacePoint& at,
                                                   const glm::vec3& dir) const;

    const CompiledScene& m_scene;
    const Geometry& m_geometry;
    const RenderPlan& m_plan;
    const RayTolerances m_tol;  // this render's (renderer/offsets.h)
    Fill m_fill;                // what each hit's decode fills, from the plan
    // Scratch of the batched paths, kept across tiles so that the hot path allocates nothing.
    HitBatch m_hits;
    std::vector<Shade> m_shades;
    std::vector<SurfacePoint> m_points;  // the camera hits lit by the model, packed
    std::vector<const CompiledMaterial*> m_materials;
    std::vector<glm::vec3> m_local;
    std::vector<int> m_ray_of;  // m_points[j] is the hit of camera ray m_ray_of[j]
    std::vector<float> m_records;
    std::vector<LightSample> m_samples;  // one light's sample at each point of a batch
    std::vector<char> m_lit, m_blocked;  // whether that light lights it; each shadow ray's
    // What is proven of a hit's shadow rays towards an area light before they are written.
    // kThroughOwn: every ray crosses the hit's own see-through surface once, and nothing else.
    enum HitProof : char { kUnproven, kPlanesOnly, kClear, kBlocked, kThroughOwn };
    std::vector<char> m_proof;         // per hit of the batch, a HitProof (prove_hits)
    std::vector<glm::vec3> m_through;  // per hit proven kThroughOwn, what its surface passes
    bool m_through_own = false;        // whether any hit of the batch is
    std::vector<char> m_traced;        // per hit, whether its rays are written
    std::vector<char> m_planes_only;   // per ray written, its hit's kPlanesOnly
    // The double reference's scratch (local_reference).
    std::vector<SurfacePointD> m_ref_points;
    std::vector<double> m_ref_records;
    std::vector<glm::dvec3> m_ref_sum;
    std::vector<LightSampleD> m_ref_samples;
    std::vector<char> m_ref_lit;
    std::vector<glm::vec3> m_visible;
    RayBatch m_shadow;
    Crossings m_crossings;  // one blocked shadow ray's (transmittance)
    CrossingBatch m_kept;   // what the batch's shadow rays crossed (occluded_crossings)
    ScratchVector<float> m_weight, m_distance;
    int m_reflected = 0;  // mirror reflections on the path being traced (environment maps)
    // The deferred secondary hits (trace_camera): on while a tile's ray tree is walked; the
    // depth of the hit whose rays are being followed; the hits per depth (index 0 unused);
    // each camera hit's secondary rays.
    bool m_defer = false;
    int m_depth = 0;
    std::vector<std::unique_ptr<Level>> m_levels;
    std::vector<Secondaries> m_camera_next;
    Layers m_camera_layers, m_trace_layers;  // the camera batch's; one traced hit's
    std::vector<LayerMirror> m_mirrors;      // lower layers' mirrors (Secondaries::extra)
    RenderFrame m_frame;                     // where render space sits in the world
    RayCounters& m_count;
    int m_sample = 0, m_sample_base = 1;  // set_sample
    LightSplits m_splits;                 // how area lights share their rays
};

// The steps of a hit the tracer's rooms share, inline in each.

// The material's inputs at the decoded hit (sp.inputs points at its record, or at `record`
// when a pattern is bound), the index ratio `eta` across it, and its terms prepared: what
// they leave (opacity, transmission), with what Direct patterns let through.
inline void Tracer::prepare_surface(const CompiledMaterial& m, SurfacePoint& sp, float* record,
                                    float eta) const {
    float transmit = 0.0f;
    // Constant inputs, the common case, read the record in place, with no call at all.
    sp.inputs = m.bindings.empty()
                    ? m.record.data()
                    : bound_inputs(m, sp, m_scene.object_from_render[std::size_t(sp.object)],
                                   record, transmit);
    sp.base = glm::vec3(sp.inputs[0], sp.inputs[1], sp.inputs[2]);
    sp.eta = eta;
    m.prepare(sp);
    apply_pattern_transmit(sp, transmit);
}

// The surface interaction of `hit` as far as the plan needs.
inline void Tracer::decode(const Hit& hit, SurfacePoint& sp) const {
    sp.P = hit.o + hit.t * hit.d;
    sp.P_error = hit_error(hit.o, hit.t, m_geometry.error_scale(hit.object));
    sp.object = hit.object;
    sp.prim = hit.prim;
    m_geometry.shape(hit.object).decode(hit, sp, m_fill);
}

// Where a reflected or refracted ray along `dir` leaves the decoded hit (renderer/offsets.h).
inline Departure Tracer::leave(const SurfacePoint& sp, const glm::vec3& dir) const {
    return RayTolerances::leave(sp.P, sp.Ng, sp.P_error, dir, m_tol.hit);
}

// The material shading a decoded hit: its object's, or a facet's that holds the point.
inline const CompiledMaterial& Tracer::material(const SurfacePoint& sp) const {
    const int own = m_scene.object_material[std::size_t(sp.object)];
    if (!m_plan.facets || !m_scene.faceted(sp.object)) return m_scene.materials[std::size_t(own)];
    return m_scene.materials[std::size_t(
        m_scene.facets[std::size_t(sp.object)].material_at(sp.P_object, own))];
}

// Fog acts on rays travelling in the atmosphere, not inside solids (docs/povray-semantics.md 7).
inline glm::vec3 Tracer::fog(const glm::vec3& o, const glm::vec3& d, float depth, glm::vec3 c,
                             const Interior& inside) const {
    return in_atmosphere(inside) ? fog_effect(o, d, depth, c) : c;
}

// What a ray that leaves the scene sees: the environment map, filtered over the footprint of
// its direction, or the background colour. Rays never reflected (camera rays, and those only
// refracted or continued) see the map only when it is the background too; once reflected, a
// ray and all it spawns see the map (POV-Ray's reflection-ray flag, which its refracted
// descendants keep).
inline glm::vec3 Tracer::escaped(const glm::vec3& d, const RayDifferential* rd,
                                 bool reflected) const {
    const EnvironmentLookup* env = m_scene.environment.get();
    if (!env || (!reflected && !env->seen_by_camera())) return m_scene.background;
    return rd ? env->radiance(d, rd->dDdx, rd->dDdy)
              : env->radiance(d, glm::vec3(0.0f), glm::vec3(0.0f));
}

inline void Tracer::Layers::fit(int count) {
    if (count <= int(sp.size())) return;
    const std::size_t c = std::size_t(std::max(16, 2 * count));
    sp.resize(c);
    records.resize(c * kMaxRecord);
    bound.resize(c);
    mat.resize(c);
    result.resize(c);
    weight.resize(c);
    trans.resize(c);
    owner.resize(c);
}

inline SurfacePoint& Tracer::Layers::at(int k) {
    const std::size_t u = std::size_t(k);
    if (bound[u]) sp[u].inputs = &records[u * kMaxRecord];
    return sp[u];
}

inline void Tracer::Level::fit(int count) {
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

inline Tracer::Level& Tracer::level_at(int depth) {
    while (int(m_levels.size()) <= depth)
        m_levels.push_back(std::make_unique<Level>());
    return *m_levels[std::size_t(depth)];
}

inline glm::vec3 Tracer::fog_effect(const glm::vec3& o, const glm::vec3& d, float depth,
                                    const glm::vec3& c) const {
    glm::vec3 attenuation(1.0f), added(0.0f);
    for (const auto& a : m_scene.atmosphere) {
        const Atmosphere::Effect e = a->effect(m_frame.world(o), d, depth);
        attenuation *= e.attenuation;
        added += e.added;
    }
    return added + attenuation * c;
}

/// The largest channel, and POV-Ray's greyscale (its transparency cut-off reads it).
inline float max3(const glm::vec3& c) {
    return std::max(c.r, std::max(c.g, c.b));
}
inline float grey(const glm::vec3& c) {
    return 0.297f * c.r + 0.589f * c.g + 0.114f * c.b;
}

/// The mirror reflectivity of material m's terms at sp: the mirror ray is traced where it is
/// non-zero.
inline glm::vec3 mirror_reflectivity(const CompiledMaterial& m, const SurfacePoint& sp) {
    glm::vec3 r(0.0f);
    for (const auto& t : m.terms)
        r += t->reflectivity(sp);
    return r;
}

// Off the hot path: the few materials that conserve energy or weigh their mirror ray pay here.
[[gnu::noinline]] inline void conserve_energy(const CompiledMaterial& m, SurfacePoint& sp) {
    const glm::vec3 r = mirror_reflectivity(m, sp);
    sp.transmission *= glm::min(glm::vec3(1.0f), glm::vec3(1.0f) - r);
}

[[gnu::noinline]] inline glm::vec3 reflection_weight(const CompiledMaterial& m,
                                                     const SurfacePoint& sp) {
    glm::vec3 w(0.0f);
    for (const auto& t : m.terms)
        w += t->reflection_weight(sp);
    return w;
}

/// What weighs the mirror ray of reflectivity r against adc_bailout: r, unless a term says.
inline float mirror_weight(const CompiledMaterial& m, const SurfacePoint& sp, const glm::vec3& r) {
    return m.weighs_reflection ? max3(reflection_weight(m, sp)) : max3(r);
}

}  // namespace specula
