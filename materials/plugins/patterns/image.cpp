// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `image` (pattern): a raster texture, read through OpenImageIO and converted once by
 * OpenColorIO from its declared colour space into the working space, mapped onto the surface
 * and filtered over the pixel's footprint.
 *
 * | parameter  | type   | default | range | doc                                                |
 * |------------|--------|---------|-------|----------------------------------------------------|
 * | file       | string | ""      |       | the image file, relative to the scene file         |
 * | colorspace | string | auto    |       | its colour space; auto: sRGB for PNG/JPEG/TIFF, linear Rec.709 for EXR/HDR |
 * | map_type   | enum   | planar  |       | planar, spherical, cylindrical                     |
 * | once       | bool   | false   |       | one copy, transparent around it, instead of tiles  |
 * | filter     | enum   | nearest |       | nearest, bilinear, bicubic, mipmap, anisotropic, sat |
 * | u_from_st  | vector | [1, 0, 0] |     | a_u, b_u, c_u: u = a_u s + b_u t + c_u             |
 * | v_from_st  | vector | [0, 1, 0] |     | a_v, b_v, c_v: v = a_v s + b_v t + c_v             |
 *
 * The texture-surface transformation of the model: texture space (s, t), the image's unit
 * square, is placed on the surface's (u, v) by the affine map u_from_st, v_from_st; a lookup
 * scans the other way, pixel -> surface point -> (u, v) -> (s, t) -> texel, with the inverse.
 * (u, v) is the pattern point's (x, y): the shape's own uv with `"mapping": "uv"`, else the
 * planar coordinates (the binding's transform places it further). POV-Ray: `matrix` with the
 * same six numbers, written before the binding's transform.
 *
 * Inverse mapping, pixel -> surface point -> pattern point q -> image (x, y), as POV-Ray's
 * image_map computes it (docs/povray-semantics.md 9.1), in POV-Ray's axes (z' = -z,
 * translator/conventions.h) so that both renderers pick the same texel:
 * - planar: (x, y) of q spans the image over [0, 1]^2, repeating with period 1;
 * - spherical: the direction of q from the origin, longitude from +x towards POV-Ray's +z (0 to
 *   1 round the y axis), latitude 0 at the south pole to 1 at the north;
 * - cylindrical: longitude as spherical, height y over [0, 1];
 * - with the binding's `"mapping": "uv"`, q = (u, v, 0) and planar applies: the shape's own
 *   parameterisation.
 * The image's rows grow downwards while v grows upwards (row 0 is the top of the file), and
 * POV-Ray adds 1e-10 to both coordinates before it wraps them.
 *
 * Filters: nearest, bilinear and bicubic are POV-Ray's `interpolate` 0, 2 and 3, matched
 * exactly (docs/povray-semantics.md 9.2). mipmap (trilinear), anisotropic and sat (the summed-area
 * table over the footprint's bounding box) integrate the texture over the pixel's footprint,
 * carried from the camera by ray differentials through the mapping, and have no POV-Ray form: the
 * export writes `interpolate 2` and POV-Ray anti-aliases by supersampling instead.
 *
 * `once`: outside [0, 1] the pattern is white and fully transmitting (POV-Ray returns
 * rgbt <1, 1, 1, 1>), so the surface shows what lies behind it; filters clamp at the edges.
 * RGBA images are refused for now: alpha is not carried (a message says so).
 */
#include <cmath>
#include <memory>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "imaging/error.h"
#include "imaging/texture.h"
#include "imaging/texture_sample.h"
#include "materials/mapping/image_colorspace.h"
#include "materials/mapping/image_mapping.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// POV-Ray's EPSILON, added to both image coordinates before they wrap
// (docs/povray-semantics.md 9.1).
constexpr double kImageNudge = 1e-10;
ImageMapType map_type_of(const std::string& s) {
    if (s == "spherical") return ImageMapType::spherical;
    if (s == "cylindrical") return ImageMapType::cylindrical;
    return ImageMapType::planar;
}

// POV-Ray's wrap: fmod into [0, n), a negative remainder shifted up, a result of n made 0.
double pov_wrap(double v, double n) {
    double r = std::fmod(v, n);
    if (r < 0) r += n;
    if (r >= n) r = 0;
    return r;
}

class ImagePattern final : public Pattern, public RasterHeights {
  public:
    explicit ImagePattern(const ParamSet& p)
        : m_st_from_uv(st_from_uv(p)),
          m_file(p.str("file")),
          m_colorspace(p.str("colorspace")),
          m_map(map_type_of(p.str("map_type"))),
          m_once(p.flag("once")),
          m_filter(texture_filter(p.str("filter"))) {}

    void prepare(const PatternContext& ctx) override {
        if (!ctx.textures)
            throw InputError(ctx.where + "/file: cannot read '" + m_file +
                             "': the renderer was given no texture source "
                             "(RenderOptions::textures, e.g. a TextureCache)");
        const std::string space = image_colorspace(m_file, m_colorspace);
        try {
            // The filter's data is built now, after its memory is checked, not by the first
            // lookup in the middle of the render.
            m_tex = ctx.textures->get_filtered(m_file, space, m_filter);
        } catch (const InputError& e) {
            throw InputError(ctx.where + "/file: " + e.what());
        }
        if (m_tex->has_alpha())
            throw InputError(ctx.where + "/file: " + m_tex->path +
                             ": has an alpha channel; expected an RGB or grey image (alpha, "
                             "POV-Ray's transmit, is not carried yet)");
    }

    double value(const glm::dvec3& q, const SurfaceInteraction& si) const override {
        const PatternColor c = color({q, {}, {}}, si);
        return (c.rgb.x + c.rgb.y + c.rgb.z) / 3.0;
    }

    PatternColor color(const PatternPoint& pp, const SurfaceInteraction&) const override {
        const PatternPoint p = to_texture_space(pp);
        const double w = m_tex->width, h = m_tex->height;
        double u, v;
        if (!image_coordinates(p.q, m_once, u, v)) return {glm::dvec3(1.0), 1.0};
        // map_pos: the nudge, `once`'s bounds, the wrap, and the row flip.
        double x = u + kImageNudge, y = v + kImageNudge;
        if (m_once && (x >= w || y >= h || x < 0.0 || y < 0.0)) return {glm::dvec3(1.0), 1.0};
        TexelFootprint f;
        f.x = pov_wrap(x, w);
        f.y = pov_wrap(-y, h);
        if (integrates_footprint(m_filter)) {
            texel_step(p.q, p.dqdx, f.dxdx, f.dydx);
            texel_step(p.q, p.dqdy, f.dxdy, f.dydy);
        }
        double rgb[3];
        sample_texture(*m_tex, m_filter, f, m_once ? Wrap::clamp : Wrap::repeat, rgb);
        return {glm::dvec3(rgb[0], rgb[1], rgb[2]), 0.0};
    }

    const RasterHeights* raster() const override { return this; }

    // POV-Ray's bump_map: the texel coordinates as for the colour, then one texel left and a
    // row down, then two texels right, each wrapped back into the image by one width or
    // height (docs/povray-semantics.md 10.2).
    bool bump_map_heights(const glm::dvec3& q, double g[3]) const override {
        const PatternPoint p = to_texture_space({q, {}, {}});
        const double w = m_tex->width, h = m_tex->height;
        double u, v;
        if (!image_coordinates(p.q, m_once, u, v)) return false;
        double x = u + kImageNudge, y = v + kImageNudge;
        if (m_once && (x >= w || y >= h || x < 0.0 || y < 0.0)) return false;
        x = pov_wrap(x, w);
        y = pov_wrap(-y, h);
        const auto once_back = [](double c, double n) {
            return c < 0.0 ? c + n : c >= n ? c - n : c;
        };
        const Wrap wrap = m_once ? Wrap::clamp : Wrap::repeat;
        const auto grey = [&](double tx, double ty) {
            TexelFootprint f;
            f.x = tx;
            f.y = ty;
            double rgb[3];
            sample_texture(*m_tex, m_filter, f, wrap, rgb);
            return 0.297 * rgb[0] + 0.589 * rgb[1] + 0.114 * rgb[2];
        };
        g[0] = grey(x, y);
        x = once_back(x - 1.0, w);
        y = once_back(y + 1.0, h);
        g[1] = grey(x, y);
        x = once_back(x + 2.0, w);
        g[2] = grey(x, y);
        return true;
    }

  private:
    // The inverse texture-surface transformation, applied to x and y of the point and of its
    // footprint (z passes unchanged, as POV-Ray's matrix leaves it).
    PatternPoint to_texture_space(const PatternPoint& p) const {
        if (!m_st_from_uv) return p;
        const glm::dmat3& m = *m_st_from_uv;
        const auto point = [&](const glm::dvec3& q) {
            const glm::dvec3 st = m * glm::dvec3(q.x, q.y, 1.0);
            return glm::dvec3(st.x, st.y, q.z);
        };
        const auto step = [&](const glm::dvec3& d) {
            const glm::dvec3 st = m * glm::dvec3(d.x, d.y, 0.0);
            return glm::dvec3(st.x, st.y, d.z);
        };
        return {point(p.q), step(p.dqdx), step(p.dqdy)};
    }

    // (s, t, 1) from (u, v, 1): the inverse of the affine map the parameters give; none for
    // the identity, so the common case costs nothing.
    static std::optional<glm::dmat3> st_from_uv(const ParamSet& p) {
        const glm::dvec3 a = p.vec("u_from_st"), b = p.vec("v_from_st");
        if (a == glm::dvec3(1, 0, 0) && b == glm::dvec3(0, 1, 0)) return std::nullopt;
        // Columns: s, t and the constant's images (glm is column-major).
        const glm::dmat3 uv_from_st(glm::dvec3(a.x, b.x, 0), glm::dvec3(a.y, b.y, 0),
                                    glm::dvec3(a.z, b.z, 1));
        return glm::inverse(uv_from_st);
    }

    // The mapping in texels (u along a row, v up the image), before the nudge and the wrap:
    // planar coordinates reduced by fmod into (-w, w) as POV-Ray's planar mapper does.
    bool image_coordinates(const glm::dvec3& q, bool once, double& u, double& v) const {
        const double w = m_tex->width, h = m_tex->height;
        const ImageCoordinates c = specula::image_coordinates(m_map, q, once);
        if (!c.ok) return false;
        if (m_map == ImageMapType::spherical) {
            u = c.s * w;
            v = c.t * h;
        } else if (m_map == ImageMapType::cylindrical) {
            u = c.s * w;
            v = std::fmod(c.t * h, h);
        } else {
            u = std::fmod(c.s * w, w);
            v = std::fmod(c.t * h, h);
        }
        return true;
    }

    // How far one pixel step `dq` moves the image point, in texels (x along a row, y down
    // the rows). The planar coordinates and the cylinder's height are linear in the point, so
    // their steps are exact however many tiles they span (a difference of wrapped coordinates
    // would lose whole periods, and the horizon's footprints span many). The angles come from
    // a central difference, taken the short way round across the seam. No derivatives: dq = 0,
    // a point.
    void texel_step(const glm::dvec3& q, const glm::dvec3& dq, double& dx, double& dy) const {
        dx = dy = 0.0;
        if (dq == glm::dvec3(0.0)) return;
        const double w = m_tex->width, h = m_tex->height;
        if (m_map == ImageMapType::planar) {
            dx = dq.x * w;
            dy = -dq.y * h;
            return;
        }
        const ImageCoordinates a = specula::image_coordinates(m_map, q - 0.5 * dq, false);
        const ImageCoordinates b = specula::image_coordinates(m_map, q + 0.5 * dq, false);
        if (!a.ok || !b.ok) {
            // Through the mapping's centre or axis: the footprint covers the whole image.
            dx = dy = INFINITY;
            return;
        }
        dx = std::remainder(b.s - a.s, 1.0) * w;
        dy = -(m_map == ImageMapType::cylindrical ? dq.y : b.t - a.t) * h;
    }

    std::optional<glm::dmat3> m_st_from_uv;
    std::string m_file, m_colorspace;
    ImageMapType m_map;
    bool m_once;
    TextureFilter m_filter;
    std::shared_ptr<const Texture> m_tex;
};

Need image_needs(const ParamSet& p) {
    Need n = Need::None;
    if (integrates_footprint(texture_filter(p.str("filter")))) n |= Need::Derivatives;
    // Outside a `once` image the surface transmits, so the ray goes on through it.
    if (p.flag("once")) n |= Need::RefractionRays;
    return n;
}

std::string check_image(const ParamSet& p) {
    if (p.str("file").empty()) return "file: expected the name of an image file";
    const glm::dvec3 a = p.vec("u_from_st"), b = p.vec("v_from_st");
    if (!(std::abs(a.x * b.y - a.y * b.x) > 1e-12))
        return "v_from_st: expected a texture-surface transformation that can be inverted "
               "(a_u b_v - b_u a_v = 0 flattens the image to a line)";
    if (p.str("colorspace").empty())
        return "colorspace: expected a colour space of the OCIO config, or auto";
    return "";
}

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "image",
        .summary = "Raster texture: planar/spherical/cylindrical/uv mapping, filtered",
        .doc = "POV-Ray `image_map { ... map_type interpolate once }`; colour converted by OCIO.",
        .schema = {path("file", "the image file, relative to the scene file"),
                   text("colorspace", "auto",
                        "its colour space; auto: sRGB for PNG/JPEG/TIFF, linear Rec.709 for "
                        "EXR/HDR"),
                   choice("map_type", "planar", {"planar", "spherical", "cylindrical"},
                          "planar, spherical, cylindrical"),
                   flag("once", false, "one copy, transparent around it, instead of tiles"),
                   choice("filter", "nearest",
                          {std::begin(kTextureFilterNames), std::end(kTextureFilterNames)},
                          "nearest, bilinear, bicubic, mipmap, anisotropic, sat"),
                   vector("u_from_st", {1, 0, 0}, "a_u, b_u, c_u: u = a_u s + b_u t + c_u"),
                   vector("v_from_st", {0, 1, 0}, "a_v, b_v, c_v: v = a_v s + b_v t + c_v")},
        .needs = Need::Derivatives | Need::RefractionRays,
        .check = check_image,
        .needs_of = image_needs,
        .pattern = {MapStyle::Direct, 0}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(image, PatternPlugin, ImagePattern, info)
}  // namespace specula
