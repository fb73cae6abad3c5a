// SPDX-License-Identifier: Apache-2.0
// TextureCache: the existence checks and colour conversion of one texture read (the file
// itself is read by the imaging module), and the once-per-key bookkeeping around it.
#include "imaging/texture_cache.h"

#include "imaging/image_io.h"
#include "imaging/module_api.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <system_error>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "imaging/memory_budget.h"
#include "imaging/texture_memory.h"

namespace fs = std::filesystem;

namespace specula {

namespace {

// The working space every texture is converted to: the config's scene-linear role, which is
// what the renderer shades in (docs/architecture.md, Conventions).
constexpr const char* kWorkingSpace = "scene_linear";

// The key and the Texture's colour space for data textures (bump heights, masks): never
// converted, whatever the config calls its data space.
constexpr const char* kRaw = "raw";

// How many colour space names an "unknown colour space" message lists before "...".
constexpr std::size_t kListedSpaces = 8;

bool is_raw(const std::string& space) {
    return space == "raw" || space == "data";
}

// The key's colour space: "raw" for data, else the config's canonical name, so that aliases
// and roles of one space share one texture.
std::string resolve_space(const ColorManager& colors, const std::string& path,
                          const std::string& space) {
    if (is_raw(space)) return kRaw;
    std::string canonical = colors.canonical_space(space);
    if (!canonical.empty()) return canonical;
    const std::vector<std::string> names = colors.space_names();
    std::string known;
    for (std::size_t i = 0; i < names.size() && i < kListedSpaces; ++i)
        known += (i == 0 ? " (" : ", ") + names[i];
    if (!known.empty()) known += names.size() > kListedSpaces ? ", ...)" : ")";
    throw InputError(path + ": unknown colour space '" + space +
                     "'; expected \"raw\", \"data\" or a colour space, alias or role of " +
                     colors.config_path() + known);
}

// Absolute, with symlinks resolved where the file exists, so that two spellings of one file
// share one texture. Lexical only where resolution fails (a missing file is reported later).
std::string canonical_path(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    if (ec) return fs::path(path).lexically_normal().string();
    fs::path c = fs::weakly_canonical(p, ec);
    return (ec ? p.lexically_normal() : c).string();
}

// Reads and converts one file; `path` is the caller's spelling, used in every message. The
// file's existence is checked here, so that a missing texture is reported without loading the
// imaging module; the module reads the rest (header checks, channels, straight alpha).
Texture load(const std::string& path, const std::string& canonical, const std::string& space,
             const ColorManager& colors, const TextureLimits& limits) {
    const std::string what = path + ": cannot read texture: ";
    std::error_code ec;
    if (!fs::exists(canonical, ec)) throw InputError(what + "file does not exist");
    if (fs::is_directory(canonical, ec))
        throw InputError(what + "is a directory; expected an image file");
    check_input_file(path, "texture", kMaxImageFileBytes);
    Texture tex;
    tex.path = canonical;
    tex.colorspace = space;
    detail::imaging_module().read_texture(path, canonical, limits, tex);
    if (space != kRaw) {
        colors.convert(tex.texels.data(), tex.width, tex.height, tex.channels, space,
                       kWorkingSpace);
        // The module refuses non-finite texels as stored; a finite one near float's limit
        // (3e38) can still leave the conversion's matrix or curve as an infinity.
        for (std::size_t i = 0; i < tex.texels.size(); ++i)
            if (!std::isfinite(tex.texels[i])) {
                const std::size_t texel = i / std::size_t(tex.channels);
                throw InputError(path + ": texel (" + std::to_string(texel % tex.width) + ", " +
                                 std::to_string(texel / tex.width) + ") channel " +
                                 std::to_string(i % tex.channels) + " is " +
                                 (std::isnan(tex.texels[i]) ? "NaN" : "infinite") +
                                 " after conversion from " + space + " to " + kWorkingSpace +
                                 "; expected values the working space can hold");
            }
    }
    return tex;
}

}  // namespace

TextureCache::TextureCache(ColorManager colors, TextureLimits limits)
    : colors_(std::move(colors)), limits_(limits) {}

std::shared_ptr<const Texture> TextureCache::get(const std::string& path,
                                                 const std::string& colorspace) {
    return read(path, colorspace, TextureFilter::nearest);
}

std::shared_ptr<const Texture> TextureCache::get_filtered(const std::string& path,
                                                          const std::string& colorspace,
                                                          TextureFilter filter) {
    Ptr tex = read(path, colorspace, filter);
    build_filter(*tex, filter, path, allocatable());
    return tex;
}

std::uint64_t TextureCache::allocatable() const {
    return std::min(limits_.allocatable, allocatable_bytes());
}

std::shared_ptr<const Texture> TextureCache::read(const std::string& path,
                                                  const std::string& colorspace,
                                                  TextureFilter filter) {
    if (path.empty())
        throw InputError("texture: expected the path of an image file, got an empty string");
    const Key key{canonical_path(path), resolve_space(colors_, path, colorspace)};
    std::promise<Ptr> promise;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (auto it = loaded_.find(key); it != loaded_.end()) return it->second;
        if (auto it = loading_.find(key); it != loading_.end()) {
            const std::shared_future<Ptr> pending = it->second;
            lock.unlock();
            return pending.get();  // rethrows the loader's error
        }
        loading_.emplace(key, promise.get_future().share());
    }
    try {
        TextureLimits limits = limits_;
        limits.filter = filter;
        limits.allocatable = allocatable();
        Ptr tex =
            std::make_shared<const Texture>(load(path, key.first, key.second, colors_, limits));
        {
            std::lock_guard<std::mutex> lock(mutex_);
            loaded_.emplace(key, tex);
            loading_.erase(key);
        }
        promise.set_value(tex);
        return tex;
    } catch (...) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            loading_.erase(key);
        }
        promise.set_exception(std::current_exception());
        throw;
    }
}

std::size_t TextureCache::count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loaded_.size();
}

std::size_t TextureCache::memory_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t total = 0;
    for (const auto& [key, tex] : loaded_)
        total += tex->bytes();
    return total;
}

std::vector<TextureCache::Entry> TextureCache::entries() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Entry> out;
    out.reserve(loaded_.size());
    for (const auto& [key, tex] : loaded_)  // std::map: already by path, then colour space
        out.push_back({tex->path, tex->colorspace, tex->width, tex->height, tex->bytes()});
    return out;
}

LazyTextureCache::LazyTextureCache(std::function<ColorManager()> make_colors, TextureLimits limits)
    : make_colors_(std::move(make_colors)), limits_(limits) {}

TextureCache& LazyTextureCache::cache() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!cache_) {
        auto colors = std::make_unique<ColorManager>(make_colors_());
        cache_ = std::make_unique<TextureCache>(*colors, limits_);
        colors_ = std::move(colors);
    }
    return *cache_;
}

const ColorManager& LazyTextureCache::colors() {
    cache();
    return *colors_;
}

bool LazyTextureCache::made() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_ != nullptr;
}

std::shared_ptr<const Texture> LazyTextureCache::get(const std::string& path,
                                                     const std::string& colorspace) {
    return cache().get(path, colorspace);
}

std::shared_ptr<const Texture> LazyTextureCache::get_filtered(const std::string& path,
                                                              const std::string& colorspace,
                                                              TextureFilter filter) {
    return cache().get_filtered(path, colorspace, filter);
}

std::size_t LazyTextureCache::memory_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_ ? cache_->memory_bytes() : 0;
}

std::size_t LazyTextureCache::count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_ ? cache_->count() : 0;
}

void write_working_copy(TextureCache& cache, const std::string& path, const std::string& colorspace,
                        const std::string& target) {
    const std::shared_ptr<const Texture> tex = cache.get(path, colorspace);
    Image img(tex->width, tex->height);
    for (int y = 0; y < tex->height; ++y)
        for (int x = 0; x < tex->width; ++x) {
            const float* t = tex->texel(x, y);
            img.set(x, y, {t[0], t[1], t[2]});
        }
    write_exr(target, img, ExrPixel::Float, "scene_linear");
}

}  // namespace specula
