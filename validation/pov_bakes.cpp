// SPDX-License-Identifier: Apache-2.0
#include "validation/pov_bakes.h"

#include <filesystem>
#include <map>

#include "imaging/error.h"
#include "imaging/image_io.h"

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

void check_pov_images(TextureCache& cache, const std::vector<PovImageFile>& images,
                      const std::vector<PovTextureBake>& bakes) {
    // OpenImageIO's name of each format an SDL keyword reads.
    static const std::map<std::string, std::string> keyword = {
        {"png", "png"}, {"jpeg", "jpeg"}, {"openexr", "exr"}, {"tiff", "tiff"}};
    for (const PovImageFile& im : images) {
        try {
            cache.get(im.file, im.colorspace);
            const ImageFileFormat f = image_file_format(im.file);
            const auto it = keyword.find(f.name);
            const std::string content = it == keyword.end() ? f.name : it->second;
            if (content != im.format)
                throw InputError(im.file + ": its content is " + f.name + ", but its name says " +
                                 im.format + ", and POV-Ray reads it by that keyword; give it " +
                                 "the extension of its format");
            if (content == "tiff" && f.floating_point)
                throw InputError(im.file +
                                 ": a floating-point TIFF, which POV-Ray 3.7 cannot read; "
                                 "convert it to OpenEXR");
        } catch (const InputError& e) {
            throw InputError(im.where + "/file: " + e.what());
        }
    }
    namespace fs = std::filesystem;
    for (const PovTextureBake& b : bakes) {
        std::error_code ec;
        for (const PovImageFile& im : images)
            if (fs::equivalent(b.target, im.file, ec))
                throw InputError(im.where + "/file: " + im.file + " is where the linear copy of " +
                                 b.source + " goes; export the scene into another folder");
        for (const PovTextureBake& other : bakes)
            if (fs::equivalent(b.target, other.source, ec))
                throw InputError(other.where + "/file: " + other.source +
                                 " is where the linear copy of " + b.source +
                                 " goes; export the scene into another folder");
    }
}

}  // namespace specula
