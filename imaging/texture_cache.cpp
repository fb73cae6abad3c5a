// SPDX-License-Identifier: Apache-2.0
// TextureCache: the header checks, channel selection, alpha convention and colour conversion
// of one texture read, and the once-per-key bookkeeping around it.
#include "imaging/texture_cache.h"

#include "imaging/image_io.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "materials/error.h"

namespace fs = std::filesystem;

namespace specula {

namespace {

// The working space every texture is converted to: the config's scene-linear role, which is
// what the renderer shades in (DESIGN.md, Conventions).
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

std::string channel_name(const OIIO::ImageSpec& spec, int c) {
    if (c < int(spec.channelnames.size()) && !spec.channelnames[c].empty())
        return spec.channelnames[c];
    return std::to_string(c);
}

// Source channels of the texture's R, G, B (and A, or -1), following read_image: named RGB,
// else luminance Y or a lone grey channel (expanded), else the first three channels.
struct Channels {
    int r = -1, g = -1, b = -1, a = -1;
};

Channels select_channels(const OIIO::ImageSpec& spec, const std::string& what) {
    const int nc = spec.nchannels;
    Channels ch{spec.channelindex("R"), spec.channelindex("G"), spec.channelindex("B"), -1};
    if (ch.r < 0 || ch.g < 0 || ch.b < 0) {
        const int y = spec.channelindex("Y");
        const bool grey = nc == 1 || (nc == 2 && spec.alpha_channel == 1) || y >= 0;
        if (grey) {
            ch.r = ch.g = ch.b = y >= 0 ? y : 0;
        } else if (nc >= 3) {
            ch.r = 0, ch.g = 1, ch.b = 2;
        } else {
            throw InputError(what + "expected RGB, grey or grey + alpha channels, found " +
                             std::to_string(nc));
        }
    }
    const int a = spec.alpha_channel >= 0 ? spec.alpha_channel : spec.channelindex("A");
    if (a >= 0 && a != ch.r && a != ch.g && a != ch.b) ch.a = a;
    return ch;
}

// Reads and converts one file; `path` is the caller's spelling, used in every message.
Texture load(const std::string& path, const std::string& canonical, const std::string& space,
             const ColorManager& colors, const TextureLimits& limits) {
    const std::string what = path + ": cannot read texture: ";
    std::error_code ec;
    if (!fs::exists(canonical, ec)) throw InputError(what + "file does not exist");
    if (fs::is_directory(canonical, ec))
        throw InputError(what + "is a directory; expected an image file");

    // Ask readers that would premultiply (PNG, TIFF) for the stored, straight values: the
    // colour conversion must see the encoded colour, not colour times alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(canonical, &config);
    if (!in)
        throw InputError(what + "expected an image file OpenImageIO can read; " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep) throw InputError(what + "deep images are not supported");

    // Everything below is decided from the header, before a single pixel is read or allocated.
    const int w = spec.width, h = spec.height;
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    if (w <= 0 || h <= 0)
        throw InputError(path + ": image is " + size + "; expected at least 1x1 texels");
    const std::uint64_t count = std::uint64_t(w) * std::uint64_t(h);
    if (w > limits.max_side || h > limits.max_side || count > limits.max_texels)
        throw InputError(path + ": image header claims " + size + " (" + std::to_string(count) +
                         " texels); expected at most " + std::to_string(limits.max_side) +
                         " per side and " + std::to_string(limits.max_texels) + " in all");
    const Channels ch = select_channels(spec, what);

    // Only the span of channels used is read, so extra layers (EXR AOVs) cost no memory.
    const int used[] = {ch.r, ch.g, ch.b, ch.a};
    const int nused = ch.a >= 0 ? 4 : 3;
    const int first = *std::min_element(used, used + nused);
    const int last = *std::max_element(used, used + nused);
    const int span = last - first + 1;
    std::vector<float> buf(std::size_t(count) * span);
    if (!in->read_image(0, 0, first, last + 1, OIIO::TypeDesc::FLOAT, buf.data()))
        throw InputError(what + in->geterror());
    const bool associated = ch.a >= 0 && spec.get_int_attribute("oiio:UnassociatedAlpha") == 0;

    Texture tex;
    tex.path = canonical;
    tex.colorspace = space;
    tex.width = w;
    tex.height = h;
    tex.channels = nused;
    tex.texels.resize(std::size_t(count) * nused);
    for (std::size_t i = 0; i < count; ++i) {
        const float* src = buf.data() + i * span;
        float* dst = tex.texels.data() + i * nused;
        for (int k = 0; k < nused; ++k) {
            const float v = src[used[k] - first];
            if (!std::isfinite(v))
                throw InputError(path + ": texel (" + std::to_string(i % w) + ", " +
                                 std::to_string(i / w) + ") channel " +
                                 channel_name(spec, used[k]) + " is " +
                                 (std::isnan(v) ? "NaN" : "infinite") + "; expected finite values");
            dst[k] = v;
        }
        // Files that store premultiplied colour (OpenEXR) are brought to straight alpha, the
        // one convention of Texture; alpha 0 keeps its colour, which cannot be recovered.
        if (associated && dst[3] > 0.0f)
            for (int k = 0; k < 3; ++k)
                dst[k] /= dst[3];
    }
    if (space != kRaw) colors.convert(tex.texels.data(), w, h, nused, space, kWorkingSpace);
    return tex;
}

}  // namespace

TextureCache::TextureCache(ColorManager colors, TextureLimits limits)
    : colors_(std::move(colors)), limits_(limits) {}

std::shared_ptr<const Texture> TextureCache::get(const std::string& path,
                                                 const std::string& colorspace) {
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
        Ptr tex =
            std::make_shared<const Texture>(load(path, key.first, key.second, colors_, limits_));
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
