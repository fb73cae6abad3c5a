// SPDX-License-Identifier: Apache-2.0
#include "imaging/image_out.h"

#include <dlfcn.h>

#include <filesystem>

#include "imaging/error.h"
#include "imaging/image_io.h"

namespace specula {

std::string shipped_ocio_config() {
    namespace fs = std::filesystem;
    // This library's own file: an installed one is in <prefix>/lib, its data in
    // <prefix>/share/specula, wherever the prefix was moved.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&shipped_ocio_config), &info) && info.dli_fname) {
        std::error_code ec;
        const fs::path lib = fs::weakly_canonical(info.dli_fname, ec);
        const fs::path installed =
            lib.parent_path().parent_path() / "share" / "specula" / "config.ocio";
        if (!ec && fs::is_regular_file(installed, ec)) return installed.string();
    }
    return SPECULA_SOURCE_OCIO_CONFIG;
}

const ColorManager& default_colors() {
    static const ColorManager colors = ColorManager::from_environment(shipped_ocio_config());
    return colors;
}

void write_png(const std::string& path, const Image& linear) {
    write_png8(path, default_colors().to_display(linear));
}

void write_image(const std::string& path, const Image& linear) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".exr")
        write_exr(path, linear, ExrPixel::Float, "lin_rec709");
    else if (ext == ".png")
        write_png(path, linear);
    else
        throw InputError(path + ": expected an output name ending in .exr or .png");
}

}  // namespace specula
