// SPDX-License-Identifier: Apache-2.0
#include "validation/pov_bakes.h"

#include "imaging/error.h"

namespace specula {

void write_pov_bakes(TextureCache& cache, const std::vector<PovTextureBake>& bakes) {
    for (const PovTextureBake& b : bakes) {
        try {
            write_working_copy(cache, b.source, b.colorspace, b.target);
        } catch (const InputError& e) {
            throw InputError(b.where + "/file: " + e.what());
        }
    }
}

}  // namespace specula
