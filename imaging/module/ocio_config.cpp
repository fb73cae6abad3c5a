// SPDX-License-Identifier: Apache-2.0
// OcioConfig: OCIO config loading, name checks with helpful errors, and a processor cache.
#include "imaging/module/ocio_config.h"

#include <map>
#include <mutex>
#include <utility>

#include <OpenColorIO/OpenColorIO.h>

#include "imaging/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace specula::detail {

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

class OcioConfig final : public ColorConfig {
  public:
    OcioConfig(std::string path, OCIO::ConstConfigRcPtr config)
        : path_(std::move(path)), config_(std::move(config)) {}

    bool has_space(const std::string& name) const override {
        return !name.empty() && config_->getColorSpace(name.c_str()) != nullptr;
    }

    std::string canonical_space(const std::string& name) const override {
        if (name.empty()) return "";
        const auto cs = config_->getColorSpace(name.c_str());
        return cs ? std::string(cs->getName()) : std::string();
    }

    std::vector<std::string> space_names() const override {
        std::vector<std::string> names;
        const int n =
            config_->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL);
        for (int i = 0; i < n; ++i)
            names.emplace_back(config_->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL,
                                                                 OCIO::COLORSPACE_ALL, i));
        return names;
    }

    void convert(float* pixels, int width, int height, int channels, const std::string& from,
                 const std::string& to) const override {
        apply_processor(converter(from, to), pixels, width, height, channels);
    }

    void to_display(float* rgb, int width, int height) const override {
        const auto proc = processor(kDisplayKey, [&] {
            try {
                auto dvt = OCIO::DisplayViewTransform::Create();
                dvt->setSrc(OCIO::ROLE_SCENE_LINEAR);
                dvt->setDisplay("sRGB");
                dvt->setView("Standard");
                return config_->getProcessor(dvt)->getOptimizedCPUProcessor(
                    OCIO::OPTIMIZATION_LOSSLESS);
            } catch (const OCIO::Exception& e) {
                throw InputError(path_ +
                                 ": cannot build display 'sRGB' view 'Standard' (the config must "
                                 "define both): " +
                                 e.what());
            }
        });
        apply_processor(proc, rgb, width, height, 3);
    }

  private:
    // Returns the cached processor for `key`, building it with `build` on first use.
    template <class Build>
    OCIO::ConstCPUProcessorRcPtr processor(const std::string& key, Build build) const {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = cache_.find(key);
        if (it == cache_.end()) it = cache_.emplace(key, build()).first;
        return it->second;
    }

    // The processor from `from` to `to`; InputError naming an unknown space and listing the
    // known ones.
    OCIO::ConstCPUProcessorRcPtr converter(const std::string& from, const std::string& to) const {
        for (const std::string* name : {&from, &to}) {
            if (!name->empty() && config_->getColorSpace(name->c_str())) continue;
            throw InputError(path_ + ": unknown colour space '" + *name +
                             "'; known: " + known_spaces(*config_));
        }
        return processor(from + '\x1f' + to, [&] {
            try {
                return config_->getProcessor(from.c_str(), to.c_str())
                    ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_LOSSLESS);
            } catch (const OCIO::Exception& e) {
                throw InputError(path_ + ": cannot convert '" + from + "' to '" + to +
                                 "': " + e.what());
            }
        });
    }

    std::string path_;
    OCIO::ConstConfigRcPtr config_;
    mutable std::mutex mutex_;
    // Key: "from\x1fto" or the display key. Processors are immutable once built.
    mutable std::map<std::string, OCIO::ConstCPUProcessorRcPtr> cache_;
};

}  // namespace

std::shared_ptr<const ColorConfig> load_ocio_config(const std::string& path) {
    try {
        auto cfg = OCIO::Config::CreateFromFile(path.c_str());
        cfg->validate();
        return std::make_shared<const OcioConfig>(path, cfg);
    } catch (const OCIO::Exception& e) {
        throw InputError(path + ": cannot load OCIO config: " + e.what());
    }
}

}  // namespace specula::detail
