// SPDX-License-Identifier: Apache-2.0
// The one header a user program includes: scene authoring, native rendering, POV-Ray export
// and image files.
#pragma once

#include "imaging/image.h"
#include "imaging/image_io.h"
#include "imaging/image_out.h"
#include "materials/model/scene.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "renderer/tiles.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
