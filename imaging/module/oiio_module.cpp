// SPDX-License-Identifier: Apache-2.0
// The imaging module (module_api.h): image files through OpenImageIO, colour through
// OpenColorIO (ocio_config.cpp), and the one exported entry point.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
#include "imaging/module/ocio_config.h"
#include "imaging/module/stderr_capture.h"
#include "imaging/module_api.h"
#include "imaging/texture_cache.h"
#include "imaging/texture_memory.h"

namespace specula::detail {

namespace {

// A library's error text as one line of a message: libpng and OpenImageIO each add lines of
// their own ("libpng error: ...\n..."), folded here with "; ", blank ones dropped.
std::string one_line(const std::string& text) {
    std::string out, line;
    auto flush = [&] {
        const std::size_t a = line.find_first_not_of(" \t\r");
        if (a != std::string::npos) {
            const std::size_t b = line.find_last_not_of(" \t\r");
            out += (out.empty() ? "" : "; ") + line.substr(a, b - a + 1);
        }
        line.clear();
    };
    for (char c : text) {
        if (c == '\n') {
            flush();
        } else {
            line += c;
        }
    }
    flush();
    return out;
}

std::string channel_name(const OIIO::ImageSpec& spec, int c) {
    if (c < int(spec.channelnames.size()) && !spec.channelnames[c].empty())
        return spec.channelnames[c];
    return std::to_string(c);
}

// Source channels of a texture's R, G, B (and A, or -1), following read_image: named RGB,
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

class OiioModule final : public ImagingModule {
  public:
    std::shared_ptr<const ColorConfig> load_config(const std::string& path) const override {
        return load_ocio_config(path);
    }

    // Every call that runs libpng (or another image library) captures what it prints itself
    // (stderr_capture.h), so that a refusal stays one line.
    std::pair<std::string, bool> image_format(const std::string& file) const override {
        return with_stderr_folded([&] { return image_format_of(file); });
    }

    Image read_image(const std::string& path) const override {
        return with_stderr_folded([&] { return read_image_of(path); });
    }

    std::string write_png8(const std::string& file, const std::uint8_t* rgb, int width,
                           int height) const override {
        StderrCapture capture;
        std::string why = write_png8_of(file, rgb, width, height);
        const std::string text = capture.finish();
        if (why.empty()) {
            pass_to_stderr(text);
            return why;
        }
        return fold_lines(why, text);
    }

    void read_texture(const std::string& path, const std::string& file, const TextureLimits& limits,
                      Texture& tex) const override {
        with_stderr_folded([&] { read_texture_of(path, file, limits, tex); });
    }

  private:
    static std::pair<std::string, bool> image_format_of(const std::string& file) {
        auto in = OIIO::ImageInput::open(file);
        if (!in) throw InputError(file + ": cannot read image: " + one_line(OIIO::geterror()));
        const OIIO::TypeDesc t = in->spec().format;
        return {in->format_name(), t.basetype == OIIO::TypeDesc::FLOAT ||
                                       t.basetype == OIIO::TypeDesc::HALF ||
                                       t.basetype == OIIO::TypeDesc::DOUBLE};
    }

    static Image read_image_of(const std::string& path) {
        const std::string what = path + ": cannot read image: ";
        auto in = OIIO::ImageInput::open(path);
        if (!in) throw InputError(what + one_line(OIIO::geterror()));
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.deep) throw InputError(what + "deep images are not supported");
        // A reference or compared image obeys the texture limits, checked on the header before
        // anything is allocated.
        const TextureLimits limits;
        const std::uint64_t count =
            std::uint64_t(std::max(spec.width, 0)) * std::uint64_t(std::max(spec.height, 0));
        if (spec.width <= 0 || spec.height <= 0 || spec.width > limits.max_side ||
            spec.height > limits.max_side || count > limits.max_texels)
            throw InputError(what + "image header claims " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + "; expected at least 1x1 and at most " +
                             std::to_string(limits.max_side) + " per side and " +
                             std::to_string(limits.max_texels) + " pixels in all");
        const int nc = spec.nchannels;
        // The decoded channels and the RGB image are alive at once.
        const std::uint64_t need = count * std::uint64_t(std::max(nc, 0) + 3) * sizeof(float);
        if (const std::uint64_t can = allocatable_bytes(); need > can)
            throw InputError(what + "a " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + " image needs " + byte_size(need) +
                             " to read (its channels as floats and the RGB image); " +
                             allocatable_phrase(can));
        int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B");
        if (r < 0 || g < 0 || b < 0) {
            const int y = spec.channelindex("Y");
            const bool grey = nc == 1 || (nc == 2 && spec.alpha_channel == 1) || y >= 0;
            if (grey) {
                r = g = b = y >= 0 ? y : 0;
            } else if (nc >= 3) {
                r = 0, g = 1, b = 2;
            } else {
                throw InputError(what + "expected RGB or grey channels, found " +
                                 std::to_string(nc));
            }
        }
        std::vector<float> buf(std::size_t(spec.width) * spec.height * nc);
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, buf.data()))
            throw InputError(what + one_line(in->geterror()));
        Image img(spec.width, spec.height);
        const std::size_t n = std::size_t(spec.width) * spec.height;
        for (std::size_t i = 0; i < n; ++i) {
            img.rgb[3 * i] = buf[nc * i + r];
            img.rgb[3 * i + 1] = buf[nc * i + g];
            img.rgb[3 * i + 2] = buf[nc * i + b];
        }
        return img;
    }

    static std::string write_png8_of(const std::string& file, const std::uint8_t* rgb, int width,
                                     int height) {
        OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:ColorSpace", "sRGB");  // makes the PNG writer add an sRGB chunk
        auto out = OIIO::ImageOutput::create("png");
        if (!out) return one_line(OIIO::geterror());
        if (out->open(file, spec) && out->write_image(OIIO::TypeDesc::UINT8, rgb) && out->close())
            return "";
        const std::string why = one_line(out->geterror());
        return why.empty() ? "unknown error" : why;
    }

    static void read_texture_of(const std::string& path, const std::string& file,
                                const TextureLimits& limits, Texture& tex) {
        const std::string what = path + ": cannot read texture: ";
        // Ask readers that would premultiply (PNG, TIFF) for the stored, straight values: the
        // colour conversion must see the encoded colour, not colour times alpha.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto in = OIIO::ImageInput::open(file, &config);
        if (!in)
            throw InputError(what + "expected an image file OpenImageIO can read; " +
                             one_line(OIIO::geterror()));
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.deep) throw InputError(what + "deep images are not supported");

        // Everything below is decided from the header, before a single pixel is read or
        // allocated.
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
        // The decode buffer and the texels are alive at once, then the filter's data joins
        // the texels.
        check_texture_fits(path, w, h, nused, count * std::uint64_t(span + nused) * sizeof(float),
                           limits.filter, limits.allocatable);
        std::vector<float> buf(std::size_t(count) * span);
        if (!in->read_image(0, 0, first, last + 1, OIIO::TypeDesc::FLOAT, buf.data()))
            throw InputError(what + one_line(in->geterror()));
        const bool associated = ch.a >= 0 && spec.get_int_attribute("oiio:UnassociatedAlpha") == 0;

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
                    throw InputError(
                        path + ": texel (" + std::to_string(i % w) + ", " + std::to_string(i / w) +
                        ") channel " + channel_name(spec, used[k]) + " is " +
                        (std::isnan(v) ? "NaN" : "infinite") + "; expected finite values");
                dst[k] = v;
            }
            // Files that store premultiplied colour (OpenEXR) are brought to straight alpha,
            // the one convention of Texture; alpha 0 keeps its colour, which cannot be
            // recovered.
            if (associated && dst[3] > 0.0f)
                for (int k = 0; k < 3; ++k)
                    dst[k] /= dst[3];
        }
    }
};

}  // namespace

}  // namespace specula::detail

// The module's only exported symbol (CXX_VISIBILITY_PRESET hidden hides everything else),
// under the name the loader asks for.
static_assert(std::string_view(specula::detail::kImagingModuleEntry) ==
              "specula_imaging_module_v2");
extern "C" __attribute__((visibility("default"))) const specula::detail::ImagingModule*
specula_imaging_module_v2() {
    static const specula::detail::OiioModule module;
    return &module;
}
