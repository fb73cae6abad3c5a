// SPDX-License-Identifier: Apache-2.0
// ColorManager: the public face of one OCIO config, whose loading, name checks and processors
// live in the imaging module (module_api.h), loaded with the first config.
#include "imaging/color.h"

#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "imaging/module_api.h"

namespace specula {

namespace {

// OCIO's ROLE_SCENE_LINEAR, spelt here so this side needs no OCIO header.
constexpr const char* kSceneLinear = "scene_linear";

// A buffer that does not match its size; the caller has already had the names checked, as the
// processor is built before any pixel is touched.
void check_image(const Image& img) {
    if (img.rgb.size() != std::size_t(3) * img.width * img.height)
        throw std::invalid_argument("ColorManager: image buffer does not match its size");
}

}  // namespace

struct ColorManager::Impl {
    std::string path;
    std::shared_ptr<const detail::ColorConfig> config;
};

ColorManager::ColorManager(const std::string& path) : impl_(std::make_shared<Impl>()) {
    impl_->path = path;
    impl_->config = detail::imaging_module().load_config(path);
}

ColorManager ColorManager::from_environment(const std::string& default_path) {
    const char* env = std::getenv("OCIO");
    return ColorManager(env && *env ? std::string(env) : default_path);
}

const std::string& ColorManager::config_path() const {
    return impl_->path;
}

bool ColorManager::has_space(const std::string& name) const {
    return impl_->config->has_space(name);
}

std::string ColorManager::canonical_space(const std::string& name) const {
    return impl_->config->canonical_space(name);
}

std::vector<std::string> ColorManager::space_names() const {
    return impl_->config->space_names();
}

void ColorManager::convert(Image& img, const std::string& from, const std::string& to) const {
    if (img.empty() || img.rgb.size() != std::size_t(3) * img.width * img.height) {
        impl_->config->convert(nullptr, 0, 0, 3, from, to);  // unknown names still reported
        if (!img.empty()) check_image(img);
        return;
    }
    impl_->config->convert(img.rgb.data(), img.width, img.height, 3, from, to);
}

void ColorManager::convert(float* pixels, int width, int height, int channels,
                           const std::string& from, const std::string& to) const {
    if (channels != 3 && channels != 4)
        throw std::invalid_argument("ColorManager: expected 3 or 4 channels, got " +
                                    std::to_string(channels));
    impl_->config->convert(pixels, width, height, channels, from, to);
}

void ColorManager::to_scene_linear(Image& img, const std::string& from) const {
    convert(img, from, kSceneLinear);
}

void ColorManager::from_scene_linear(Image& img, const std::string& to) const {
    convert(img, kSceneLinear, to);
}

Image ColorManager::to_display(const Image& linear) const {
    Image out = linear;
    const bool usable = !out.empty() && out.rgb.size() == std::size_t(3) * out.width * out.height;
    // Without pixels the processor is still built, so a config lacking the display fails alike.
    impl_->config->to_display(usable ? out.rgb.data() : nullptr, usable ? out.width : 0,
                              usable ? out.height : 0);
    if (!out.empty()) check_image(out);
    return out;
}

}  // namespace specula
