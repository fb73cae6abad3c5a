// SPDX-License-Identifier: Apache-2.0
// ColorManager: OCIO config loading, name checks with helpful errors, and a processor cache.
#include "imaging/color.h"

#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <OpenColorIO/OpenColorIO.h>

#include "materials/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace specula {

struct ColorManager::Impl {
    std::string path;
    OCIO::ConstConfigRcPtr config;
    mutable std::mutex mutex;
    // Key: "from\x1fto" or the display key below. Processors are immutable once built.
    mutable std::map<std::string, OCIO::ConstCPUProcessorRcPtr> cache;

    // Returns the cached processor for `key`, building it with `build` on first use.
    template <class Build>
    OCIO::ConstCPUProcessorRcPtr processor(const std::string& key, Build build) const {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(key);
        if (it == cache.end()) it = cache.emplace(key, build()).first;
        return it->second;
    }

    // The processor from `from` to `to`; InputError naming an unknown space and listing the
    // known ones.
    OCIO::ConstCPUProcessorRcPtr converter(const std::string& from, const std::string& to) const;
};

namespace {

constexpr const char* kDisplayKey =
    "\x1f"
    "display:sRGB/Standard";

std::string known_spaces(const OCIO::Config& cfg) {
    std::string out;
    const int n = cfg.getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL);
    for (int i = 0; i < n; ++i) {
        const char* name =
            cfg.getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL, i);
        if (!out.empty()) out += ", ";
        out += name;
        const auto cs = cfg.getColorSpace(name);
        if (cs && cs->getNumAliases() > 0) {
            out += " (aliases";
            for (size_t a = 0; a < cs->getNumAliases(); ++a)
                out += std::string(" ") + cs->getAlias(a);
            out += ")";
        }
    }
    if (cfg.getNumRoles() > 0) {
        out += "; roles:";
        for (int i = 0; i < cfg.getNumRoles(); ++i)
            out += std::string(" ") + cfg.getRoleName(i);
    }
    return out;
}

void apply_processor(const OCIO::ConstCPUProcessorRcPtr& proc, float* pixels, int width, int height,
                     int channels) {
    if (width <= 0 || height <= 0) return;
    OCIO::PackedImageDesc desc(pixels, width, height, channels);
    proc->apply(desc);
}

void apply_processor(const OCIO::ConstCPUProcessorRcPtr& proc, Image& img) {
    if (img.empty()) return;
    if (img.rgb.size() != std::size_t(3) * img.width * img.height)
        throw std::invalid_argument("ColorManager: image buffer does not match its size");
    apply_processor(proc, img.rgb.data(), img.width, img.height, 3);
}

}  // namespace

ColorManager::ColorManager(const std::string& path) : impl_(std::make_shared<Impl>()) {
    impl_->path = path;
    try {
        auto cfg = OCIO::Config::CreateFromFile(path.c_str());
        cfg->validate();
        impl_->config = cfg;
    } catch (const OCIO::Exception& e) {
        throw InputError(path + ": cannot load OCIO config: " + e.what());
    }
}

ColorManager ColorManager::from_environment(const std::string& default_path) {
    const char* env = std::getenv("OCIO");
    return ColorManager(env && *env ? std::string(env) : default_path);
}

const std::string& ColorManager::config_path() const {
    return impl_->path;
}

bool ColorManager::has_space(const std::string& name) const {
    return !name.empty() && impl_->config->getColorSpace(name.c_str()) != nullptr;
}

std::string ColorManager::canonical_space(const std::string& name) const {
    if (name.empty()) return "";
    const auto cs = impl_->config->getColorSpace(name.c_str());
    return cs ? std::string(cs->getName()) : std::string();
}

std::vector<std::string> ColorManager::space_names() const {
    const OCIO::Config& cfg = *impl_->config;
    std::vector<std::string> names;
    const int n = cfg.getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL);
    for (int i = 0; i < n; ++i)
        names.emplace_back(cfg.getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL,
                                                        OCIO::COLORSPACE_ALL, i));
    return names;
}

OCIO::ConstCPUProcessorRcPtr ColorManager::Impl::converter(const std::string& from,
                                                           const std::string& to) const {
    for (const std::string* name : {&from, &to}) {
        if (!name->empty() && config->getColorSpace(name->c_str())) continue;
        throw InputError(path + ": unknown colour space '" + *name +
                         "'; known: " + known_spaces(*config));
    }
    return processor(from + '\x1f' + to, [&] {
        try {
            return config->getProcessor(from.c_str(), to.c_str())
                ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_LOSSLESS);
        } catch (const OCIO::Exception& e) {
            throw InputError(path + ": cannot convert '" + from + "' to '" + to + "': " + e.what());
        }
    });
}

void ColorManager::convert(Image& img, const std::string& from, const std::string& to) const {
    apply_processor(impl_->converter(from, to), img);
}

void ColorManager::convert(float* pixels, int width, int height, int channels,
                           const std::string& from, const std::string& to) const {
    if (channels != 3 && channels != 4)
        throw std::invalid_argument("ColorManager: expected 3 or 4 channels, got " +
                                    std::to_string(channels));
    apply_processor(impl_->converter(from, to), pixels, width, height, channels);
}

void ColorManager::to_scene_linear(Image& img, const std::string& from) const {
    convert(img, from, OCIO::ROLE_SCENE_LINEAR);
}

void ColorManager::from_scene_linear(Image& img, const std::string& to) const {
    convert(img, OCIO::ROLE_SCENE_LINEAR, to);
}

Image ColorManager::to_display(const Image& linear) const {
    const auto proc = impl_->processor(kDisplayKey, [&] {
        try {
            auto dvt = OCIO::DisplayViewTransform::Create();
            dvt->setSrc(OCIO::ROLE_SCENE_LINEAR);
            dvt->setDisplay("sRGB");
            dvt->setView("Standard");
            return impl_->config->getProcessor(dvt)->getOptimizedCPUProcessor(
                OCIO::OPTIMIZATION_LOSSLESS);
        } catch (const OCIO::Exception& e) {
            throw InputError(impl_->path +
                             ": cannot build display 'sRGB' view 'Standard' (the config must "
                             "define both): " +
                             e.what());
        }
    });
    Image out = linear;
    apply_processor(proc, out);
    return out;
}

}  // namespace specula
