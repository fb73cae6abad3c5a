// SPDX-License-Identifier: Apache-2.0
// Image file I/O through OpenImageIO, with atomic writes and errors that name the file.
#include "imaging/image_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include "imaging/atomic_file.h"
#include "materials/error.h"

namespace specula {

namespace {

void check_buffer(const std::string& path, const Image& img) {
    if (img.width <= 0 || img.height <= 0 ||
        img.rgb.size() != std::size_t(3) * img.width * img.height)
        throw InputError(path + ": cannot write image: expected a non-empty RGB image, got " +
                         std::to_string(img.width) + "x" + std::to_string(img.height) + " with " +
                         std::to_string(img.rgb.size()) + " values");
}

// Writes `pixels` (interleaved, `type`) through the OIIO plugin `format` to a temporary
// sibling of `path`, then renames it into place.
void write_atomic(const std::string& path, const char* format, const OIIO::ImageSpec& spec,
                  OIIO::TypeDesc type, const void* pixels) {
    const std::string what = "cannot write image";
    if (const std::string why = detail::unwritable_reason(path); !why.empty())
        throw InputError(path + ": " + what + ": " + why);
    auto out = OIIO::ImageOutput::create(format);
    if (!out) throw InputError(path + ": " + what + ": " + OIIO::geterror());
    const std::string tmp = detail::temp_sibling(path);
    const bool ok = out->open(tmp, spec) && out->write_image(type, pixels) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        out.reset();
        detail::discard_temp(tmp);
        throw InputError(path + ": " + what + ": " + (why.empty() ? "unknown error" : why));
    }
    detail::commit_temp(tmp, path, what);
}

}  // namespace

void write_exr(const std::string& path, const Image& img, ExrPixel pixel,
               const std::string& colorspace) {
    check_buffer(path, img);
    OIIO::ImageSpec spec(img.width, img.height, 3,
                         pixel == ExrPixel::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    if (!colorspace.empty()) spec.attribute("specula:colorspace", colorspace);
    write_atomic(path, "openexr", spec, OIIO::TypeDesc::FLOAT, img.rgb.data());
}

Image read_image(const std::string& path) {
    const std::string what = path + ": cannot read image: ";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(what + "file does not exist");
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(what + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep) throw InputError(what + "deep images are not supported");
    const int nc = spec.nchannels;
    int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B");
    if (r < 0 || g < 0 || b < 0) {
        const int y = spec.channelindex("Y");
        const bool grey = nc == 1 || (nc == 2 && spec.alpha_channel == 1) || y >= 0;
        if (grey) {
            r = g = b = y >= 0 ? y : 0;
        } else if (nc >= 3) {
            r = 0, g = 1, b = 2;
        } else {
            throw InputError(what + "expected RGB or grey channels, found " + std::to_string(nc));
        }
    }
    std::vector<float> buf(std::size_t(spec.width) * spec.height * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, buf.data()))
        throw InputError(what + in->geterror());
    Image img(spec.width, spec.height);
    const std::size_t n = std::size_t(spec.width) * spec.height;
    for (std::size_t i = 0; i < n; ++i) {
        img.rgb[3 * i] = buf[nc * i + r];
        img.rgb[3 * i + 1] = buf[nc * i + g];
        img.rgb[3 * i + 2] = buf[nc * i + b];
    }
    return img;
}

std::uint8_t quantize_8bit(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 255;
    return std::uint8_t(std::lround(double(v) * 255.0));
}

void write_png8(const std::string& path, const Image& display_encoded) {
    check_buffer(path, display_encoded);
    std::vector<std::uint8_t> bytes(display_encoded.rgb.size());
    std::transform(display_encoded.rgb.begin(), display_encoded.rgb.end(), bytes.begin(),
                   quantize_8bit);
    OIIO::ImageSpec spec(display_encoded.width, display_encoded.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");  // makes the PNG writer add an sRGB chunk
    write_atomic(path, "png", spec, OIIO::TypeDesc::UINT8, bytes.data());
}

Image round_to_half(const Image& img) {
    Image out = img;
    for (float& v : out.rgb)
        v = float(Imath::half(v));
    return out;
}

}  // namespace specula
