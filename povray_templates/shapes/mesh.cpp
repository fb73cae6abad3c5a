// SPDX-License-Identifier: Apache-2.0
// The `mesh` shape's POV-Ray side: mesh2 (translator/mesh_sdl.h).
#include "translator/mesh_sdl.h"
#include "translator/pov_derive.h"

namespace specula {

SPECULA_POV_DERIVE(Shape, "mesh", pov_mesh_args);

}  // namespace specula
