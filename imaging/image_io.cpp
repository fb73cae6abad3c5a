// SPDX-License-Identifier: Apache-2.0
// Image file I/O with atomic writes and errors that name the file. The linear EXR output goes
// straight through OpenEXR (ten shared objects); reading and PNG previews go through
// OpenImageIO in the imaging module (module_api.h), loaded on the first such call.
#include "imaging/image_io.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <exception>
#include <filesystem>
#include <system_error>
#include <thread>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "imaging/input_file.h"
#include "imaging/module_api.h"

namespace specula {

namespace {

constexpr const char* kCannotWrite = "cannot write image";

void check_buffer(const std::string& path, const Image& img) {
    if (img.width <= 0 || img.height <= 0 ||
        img.rgb.size() != std::size_t(3) * img.width * img.height)
        throw InputError(path + ": " + kCannotWrite + ": expected a non-empty RGB image, got " +
                         std::to_string(img.width) + "x" + std::to_string(img.height) + " with " +
                         std::to_string(img.rgb.size()) + " values");
}

// Runs `write(tmp)` on a temporary sibling of `path` and renames it into place; `write`
// returns "" or why it failed, and the temporary is removed on failure.
template <class Write>
void write_atomic(const std::string& path, Write write) {
    if (const std::string why = detail::unwritable_reason(path); !why.empty())
        throw InputError(path + ": " + kCannotWrite + ": " + why);
    const std::string tmp = detail::temp_sibling(path);
    std::string why;
    try {
        why = write(tmp);
    } catch (const std::exception& e) {
        why = e.what();
        if (why.empty()) why = "unknown error";
    }
    if (!why.empty()) {
        detail::discard_temp(tmp);
        throw InputError(path + ": " + kCannotWrite + ": " + why);
    }
    detail::commit_temp(tmp, path, kCannotWrite);
}

// The local time as OpenImageIO stamps its files ("DateTime", EXR's capDate):
// "YYYY:MM:DD hh:mm:ss".
std::string capture_date() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &local);
    return buf;
}

// OpenEXR compresses the 16-line blocks on its own thread pool, one per core, created on the
// first write: the bytes are the same (each block is compressed alone), the time is not: a
// 1080p float image took 0.49 s on one thread, 0.28 s on two (ZIP is most of a 1080p render's
// whole-process time).
void start_exr_threads() {
    static const bool started = [] {
        Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
        return true;
    }();
    (void)started;
}

// The file OpenImageIO 2.4's OpenEXR writer made before this writer replaced it, byte for byte
// (tests/imaging/image_io_test.cpp compares the two): a scanline image, increasing y, ZIP in
// blocks of 16 lines, R G B channels, OpenEXR's default header (display window = data window,
// pixel aspect 1, screen window centre 0 and width 1), the time written as OIIO stamps it, and
// the colour space as a string.
struct NamedCompression {
    ExrCompression c;
    const char* name;
    Imf::Compression imf;
};
constexpr NamedCompression kCompressions[] = {
    {ExrCompression::None, "none", Imf::NO_COMPRESSION},
    {ExrCompression::Rle, "rle", Imf::RLE_COMPRESSION},
    {ExrCompression::Zips, "zips", Imf::ZIPS_COMPRESSION},
    {ExrCompression::Zip, "zip", Imf::ZIP_COMPRESSION},
    {ExrCompression::Piz, "piz", Imf::PIZ_COMPRESSION},
    {ExrCompression::Pxr24, "pxr24", Imf::PXR24_COMPRESSION},
    {ExrCompression::B44, "b44", Imf::B44_COMPRESSION},
    {ExrCompression::B44a, "b44a", Imf::B44A_COMPRESSION},
    {ExrCompression::Dwaa, "dwaa", Imf::DWAA_COMPRESSION},
    {ExrCompression::Dwab, "dwab", Imf::DWAB_COMPRESSION},
};

const NamedCompression& named(ExrCompression c) {
    for (const NamedCompression& n : kCompressions)
        if (n.c == c) return n;
    return kCompressions[3];
}

std::string write_exr_file(const std::string& file, const Image& img, ExrPixel pixel,
                           const std::string& colorspace, const ExrCodec& codec) {
    Imf::Header header(img.width, img.height);
    header.compression() = named(codec.method).imf;
    if (codec.level > 0) header.zipCompressionLevel() = codec.level;
    Imf::addCapDate(header, capture_date());
    const Imf::PixelType type = pixel == ExrPixel::Half ? Imf::HALF : Imf::FLOAT;
    for (const char* c : {"R", "G", "B"})
        header.channels().insert(c, Imf::Channel(type));
    if (!colorspace.empty()) header.insert("specula:colorspace", Imf::StringAttribute(colorspace));
    // Half is rounded here, with Imath's round-to-nearest-even, as OIIO did before writing.
    std::vector<Imath::half> halves;
    Imf::FrameBuffer fb;
    const std::size_t px = 3 * sizeof(float), row = px * std::size_t(img.width);
    if (pixel == ExrPixel::Half) {
        halves.assign(img.rgb.begin(), img.rgb.end());
        const std::size_t hpx = 3 * sizeof(Imath::half), hrow = hpx * std::size_t(img.width);
        char* base = reinterpret_cast<char*>(halves.data());
        for (int c = 0; c < 3; ++c)
            fb.insert(c == 0   ? "R"
                      : c == 1 ? "G"
                               : "B",
                      Imf::Slice(Imf::HALF, base + c * sizeof(Imath::half), hpx, hrow));
    } else {
        // OpenEXR only reads through the slice pointers.
        char* base = const_cast<char*>(reinterpret_cast<const char*>(img.rgb.data()));
        for (int c = 0; c < 3; ++c)
            fb.insert(c == 0   ? "R"
                      : c == 1 ? "G"
                               : "B",
                      Imf::Slice(Imf::FLOAT, base + c * sizeof(float), px, row));
    }
    start_exr_threads();
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(img.height);
    return "";
}

}  // namespace

ExrCodec parse_exr_compression(const std::string& name, const std::string& what) {
    const std::size_t colon = name.find(':');
    const std::string method = name.substr(0, colon);
    std::string list;
    ExrCodec found{ExrCompression::Zip, -1};
    for (const NamedCompression& n : kCompressions) {
        list += (list.empty() ? "" : ", ") + std::string(n.name);
        if (method != n.name) continue;
        if (colon == std::string::npos) {
            found = {n.c, 0};
            continue;
        }
        const std::string level = name.substr(colon + 1);
        const bool zip = n.c == ExrCompression::Zip || n.c == ExrCompression::Zips;
        if (zip && level.size() == 1 && level[0] >= '1' && level[0] <= '9')
            found = {n.c, level[0] - '0'};
    }
    if (found.level >= 0) return found;
    throw InputError(what + " " + name + ": expected one of " + list +
                     ", or zip:N or zips:N with a level N from 1 (fastest) to 9");
}

std::string exr_compression_name(const ExrCodec& c) {
    return std::string(named(c.method).name) + (c.level ? ":" + std::to_string(c.level) : "");
}

bool exr_lossless(ExrCompression c, ExrPixel pixel) {
    switch (c) {
        case ExrCompression::None:
        case ExrCompression::Rle:
        case ExrCompression::Zips:
        case ExrCompression::Zip:
        case ExrCompression::Piz:
            return true;
        case ExrCompression::Pxr24:
            return pixel == ExrPixel::Half;
        default:
            return false;
    }
}

void write_exr(const std::string& path, const Image& img, ExrPixel pixel,
               const std::string& colorspace, const ExrCodec& codec) {
    check_buffer(path, img);
    write_atomic(path, [&](const std::string& tmp) {
        return write_exr_file(tmp, img, pixel, colorspace, codec);
    });
}

Image read_image(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path + ": cannot read image: file does not exist");
    check_input_file(path, "image", kMaxImageFileBytes);
    return detail::imaging_module().read_image(path);
}

ImageFileFormat image_file_format(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path + ": cannot read image: file does not exist");
    check_input_file(path, "image", kMaxImageFileBytes);
    const auto [name, floating] = detail::imaging_module().image_format(path);
    return {name, floating};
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
    const detail::ImagingModule& module = detail::imaging_module();
    write_atomic(path, [&](const std::string& tmp) {
        return module.write_png8(tmp, bytes.data(), display_encoded.width, display_encoded.height);
    });
}

Image round_to_half(const Image& img) {
    Image out = img;
    for (float& v : out.rgb)
        v = float(Imath::half(v));
    return out;
}

}  // namespace specula
