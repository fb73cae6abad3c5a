// SPDX-License-Identifier: Apache-2.0
// The scene made ready to trace, shared by the render and the visibility baseline.
#pragma once

#include <algorithm>
#include <vector>

#include "materials/model/camera.h"
#include "renderer/compile.h"
#include "renderer/geometry.h"
#include "renderer/offsets.h"
#include "renderer/rebase.h"
#include "renderer/render.h"

namespace specula {

inline std::vector<const Shape*> shape_list(const CompiledScene& c) {
    std::vector<const Shape*> shapes;
    for (const auto& s : c.shapes)
        shapes.push_back(s.get());
    return shapes;
}

// The scene as the renderer and the visibility baseline both trace it, so the baseline's rays
// are the render's: camera-relative (renderer/rebase.h; fog gets world positions), compiled
// (image textures from the caller's source: the CLI and validation pass a TextureCache, one
// read per file; the renderer itself links no image library), in Embree, and the camera.
struct PreparedScene {
    RenderFrame frame;
    Scene local;
    CompiledScene compiled;
    Geometry geo;
    CameraFrame cam;
    RayTolerances tol;  // from the scene's extent in render space (renderer/offsets.h)
    PreparedScene(const Scene& scene, const RenderOptions& opts, const Registry& reg)
        : frame{scene.camera.location},
          local(translated(scene, frame.origin, reg)),
          compiled(compile_scene(local, reg, frame, opts.textures, opts.pov_noise)),
          geo(shape_list(compiled), scene.source),
          cam(camera_frame(local.camera, local.width, local.height)),
          tol(RayTolerances::for_extent(scene_extent(local, geo, reg))) {}
};

/// The 8x8 pixel tiles both trace, each a batch of camera rays per sample.
inline constexpr int kTile = 8;

/// How many tiles cover `pixels` pixels along one axis.
inline int tiles_across(int pixels) {
    return (pixels + kTile - 1) / kTile;
}

/// The pixels [x0, x1) x [y0, y1) of tile (tx, ty) of a width x height image.
struct TilePixels {
    int x0, x1, y0, y1;
};
inline TilePixels tile_pixels(int tx, int ty, int width, int height) {
    return {tx * kTile, std::min(width, (tx + 1) * kTile), ty * kTile,
            std::min(height, (ty + 1) * kTile)};
}

}  // namespace specula
