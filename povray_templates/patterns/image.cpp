// SPDX-License-Identifier: Apache-2.0
// The `image` pattern's POV-Ray side: image_map's file, decoding and options.
#include <filesystem>

#include "imaging/error.h"
#include "imaging/texture_sample.h"
#include "materials/mapping/image_colorspace.h"
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// The file type keyword POV-Ray reads the image with, from its extension.
std::string image_format(const std::string& file, const PovContext& ctx) {
    const std::string ext = lower_extension(file);
    if (ext == ".png") return "png";
    if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
    if (ext == ".exr") return "exr";
    if (ext == ".tif" || ext == ".tiff") return "tiff";
    throw InputError(ctx.where + "/file: " + file +
                     ": expected a PNG, JPEG, OpenEXR or TIFF file for POV-Ray's image_map");
}

// image_map's decoding and options. POV-Ray decodes exactly two of the spaces a texture can
// declare: the sRGB curve (`gamma srgb`) and linear (`gamma 1.0`), both on Rec.709 primaries.
// Everything else (ACEScg, Radiance HDR, whose mantissa POV-Ray decodes half a step above
// OpenImageIO, docs/povray-semantics.md 9.3) is read from a linear copy converted by OCIO,
// baked beside the .pov.
void image_map(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    std::string file = p.str("file");
    const std::string space = image_colorspace(file, p.str("colorspace"));
    const std::string ext = lower_extension(file);
    const bool srgb = space == "srgb_tx" || space == "sRGB" || space == "srgb_texture";
    // Raw data (a height map) is read as stored, which `gamma 1.0` gives: value / 255.
    const bool linear = space == "lin_rec709" || space == "linear" || space == "lin_srgb" ||
                        space == "scene_linear_rec709" || space == "raw" || space == "data";
    const bool baked = ext == ".hdr" || !(srgb || linear);
    if (baked) {
        if (!ctx.bakes)
            throw InputError(ctx.where + "/file: " + file + " (" + space +
                             ") needs a linear copy POV-Ray can read; `specula export` and "
                             "`specula validate` write it beside the .pov");
        const std::filesystem::path target = std::filesystem::path(ctx.bake_dir) /
                                             ("texture" + std::to_string(ctx.bakes->size()) + "_" +
                                              std::filesystem::path(file).stem().string() + ".exr");
        ctx.bakes->push_back({file, space, target.string(), ctx.where});
        file = target.string();
        a["gamma"] = "1.0";
    } else {
        a["gamma"] = srgb ? "srgb" : "1.0";
    }
    const std::string named = std::filesystem::absolute(file).lexically_normal().string();
    a["file"] = sdl_file_name(named, ctx.where + "/file");
    a["format"] = image_format(file, ctx);
    // A bake is read (and so checked) when it is written; a file named as it is, by the caller.
    if (ctx.images && !baked) ctx.images->push_back({named, space, a["format"], ctx.where});
    const std::string map = p.str("map_type");
    std::string options = " map_type " + std::string(map == "spherical"     ? "1"
                                                     : map == "cylindrical" ? "2"
                                                                            : "0");
    const TextureFilter filter = texture_filter(p.str("filter"));
    if (filter == TextureFilter::bilinear) options += " interpolate 2";
    if (filter == TextureFilter::bicubic) options += " interpolate 3";
    // POV-Ray has no footprint filter: it anti-aliases by supersampling the pixel instead. The
    // remark is a block comment: a line comment would swallow the block's closing braces.
    if (integrates_footprint(filter))
        options += " interpolate 2 /* Specula's " + std::string(to_string(filter)) +
                   " filter: no POV-Ray form */";
    if (p.flag("once")) options += " once";
    a["options"] = options;
    // The texture-surface transformation: POV-Ray's matrix rows are the images of x, y, z and
    // the translation, so (s, t) -> (a_u s + b_u t + c_u, a_v s + b_v t + c_v) reads directly;
    // z is left alone, which makes the z mirror between the frames irrelevant.
    const glm::dvec3 u = p.vec("u_from_st"), v = p.vec("v_from_st");
    a["surface"] = u == glm::dvec3(1, 0, 0) && v == glm::dvec3(0, 1, 0)
                       ? ""
                       : " matrix <" + sdl_number(u.x) + ", " + sdl_number(v.x) + ", 0, " +
                             sdl_number(u.y) + ", " + sdl_number(v.y) + ", 0, 0, 0, 1, " +
                             sdl_number(u.z) + ", " + sdl_number(v.z) + ", 0>";
    for (const char* k : {"colorspace", "map_type", "filter", "once", "u_from_st", "v_from_st"})
        a.erase(k);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "image", image_map);

}  // namespace specula
