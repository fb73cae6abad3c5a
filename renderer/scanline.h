// SPDX-License-Identifier: Apache-2.0
// The classic polygon renderer: a scanline rasterizer with a z-buffer over a scene's triangle
// meshes. Each triangle is projected through the camera, walked scan line by scan line down
// its edges and pixel by pixel along each span with the classic incremental updates
// (renderer/scan_interp.h), and shaded by its mesh's method with the same LocalModel that
// gives the ray tracer's Gouraud intensities (materials/meshes/mesh_shading.h): flat, one intensity
// per triangle at its centroid; Gouraud, the vertex intensities interpolated; Phong, normals
// and points interpolated, the normal renormalised and the model evaluated per pixel. No
// shadows, reflections or fog: the scanline renderer's local model.
#pragma once

#include "imaging/image.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "renderer/render.h"

namespace specula {

/// Renders `scene` with the rasterizer (RenderOptions::renderer = scanline). InputError for
/// what it cannot draw: shapes other than meshes, fog, more than one sample per pixel.
/// Triangles with a vertex at or behind the camera plane are skipped (no near clipping) and
/// counted in stats->triangles_skipped.
Image render_scanline(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
                      const Registry& reg);

}  // namespace specula
