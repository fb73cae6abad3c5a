// SPDX-License-Identifier: Apache-2.0
// EXR/PNG round trips, channel handling, atomic writes, errors and half rounding.
#include "imaging/image_io.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/address_sanitizer.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

Image ramp(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y, {0.1f * x - 0.2f, 0.37f * y + 0.001f, 3.0f + x * y * 0.0137f});
    return img;
}

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

using specula::testing::input_error;

TEST(ImageIo, FloatExrRoundTripIsExact) {
    TempDir tmp("exr-float");
    const Image img = ramp(5, 3);
    write_exr(tmp.file("a.exr"), img);
    const Image back = read_image(tmp.file("a.exr"));
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgb, img.rgb);
    EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"a.exr"});  // no temp left
}

// Every compression `specula render --exr-compression` offers: the lossless ones give back
// each value exactly, in float and in half (a noisy image over several 16- and 32-line
// blocks, so every block is compressed); the lossy ones still read back, close.
TEST(ImageIo, ExrCompressionsRoundTrip) {
    TempDir tmp("exr-compression");
    Image img(67, 41);
    std::uint32_t h = 12345;
    for (float& v : img.rgb) {
        h = h * 1664525u + 1013904223u;
        v = float(h >> 8) / float(1 << 24) * 4.0f - 0.5f;
    }
    for (const char* name : {"none", "rle", "zips", "zip", "zip:1", "zips:9", "piz", "pxr24", "b44",
                             "b44a", "dwaa", "dwab"}) {
        const ExrCodec codec = parse_exr_compression(name, "--exr-compression");
        const ExrCompression c = codec.method;
        EXPECT_EQ(exr_compression_name(codec), name);
        for (ExrPixel pixel : {ExrPixel::Float, ExrPixel::Half}) {
            SCOPED_TRACE(std::string(name) + (pixel == ExrPixel::Half ? " half" : " float"));
            const std::string f = tmp.file(std::string(name) + ".exr");
            write_exr(f, img, pixel, "lin_rec709", codec);
            const Image back = read_image(f);
            const Image want = pixel == ExrPixel::Half ? round_to_half(img) : img;
            if (exr_lossless(c, pixel)) {
                EXPECT_EQ(back.rgb, want.rgb);
            } else {
                double worst = 0;
                for (std::size_t i = 0; i < want.rgb.size(); ++i)
                    worst = std::max(worst, double(std::abs(back.rgb[i] - want.rgb[i])));
                EXPECT_LT(worst, 2.0);
            }
        }
    }
    EXPECT_TRUE(exr_lossless(ExrCompression::Pxr24, ExrPixel::Half));
    EXPECT_FALSE(exr_lossless(ExrCompression::Pxr24, ExrPixel::Float));
    for (const char* bad : {"lzw", "zip:0", "zip:10", "piz:1", "zip:"})
        EXPECT_EQ(input_error([&] { parse_exr_compression(bad, "--exr-compression"); }),
                  "--exr-compression " + std::string(bad) +
                      ": expected one of none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab, "
                      "or zip:N or zips:N with a level N from 1 (fastest) to 9");
}

TEST(ImageIo, HalfExrStoresRoundedValues) {
    TempDir tmp("exr-half");
    const Image img = ramp(4, 4);
    write_exr(tmp.file("h.exr"), img, ExrPixel::Half, "lin_rec709");
    const Image back = read_image(tmp.file("h.exr"));
    EXPECT_EQ(back.rgb, round_to_half(img).rgb);
    EXPECT_NE(back.rgb, img.rgb);

    auto in = OIIO::ImageInput::open(tmp.file("h.exr"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(in->spec().get_string_attribute("specula:colorspace"), "lin_rec709");
    EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
}

// The EXR as OpenImageIO wrote it before write_exr went straight to OpenEXR: the same spec.
void write_exr_with_oiio(const std::string& path, const Image& img, ExrPixel pixel,
                         const std::string& colorspace) {
    OIIO::ImageSpec spec(img.width, img.height, 3,
                         pixel == ExrPixel::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    if (!colorspace.empty()) spec.attribute("specula:colorspace", colorspace);
    auto out = OIIO::ImageOutput::create("openexr");
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, img.rgb.data()) &&
                out->close())
        << out->geterror();
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ImageIo, ExrIsByteForByteWhatOpenImageIoWrote) {
    TempDir tmp("exr-bytes");
    // Over 16 rows (one ZIP block) and with values that half rounds, NaN and infinities.
    Image img = ramp(37, 41);
    img.rgb[7] = std::numeric_limits<float>::quiet_NaN();
    img.rgb[8] = std::numeric_limits<float>::infinity();
    img.rgb[9] = -70000.0f;  // beyond half: -inf there
    img.rgb[10] = 1e-9f;     // below half's subnormals: 0 there
    for (const ExrPixel pixel : {ExrPixel::Float, ExrPixel::Half})
        for (const std::string space : {"", "lin_rec709"}) {
            // Both stamp the time to the second (capDate): of ours before and after OIIO's,
            // one was written in the same second as OIIO's.
            const std::string before = tmp.file("before.exr"), oiio = tmp.file("oiio.exr"),
                              after = tmp.file("after.exr");
            write_exr(before, img, pixel, space);
            write_exr_with_oiio(oiio, img, pixel, space);
            write_exr(after, img, pixel, space);
            const std::string a = file_bytes(before), b = file_bytes(oiio), c = file_bytes(after);
            EXPECT_GT(b.size(), 1000u);
            EXPECT_TRUE(a == b || c == b)
                << (pixel == ExrPixel::Half ? "half" : "float") << " '" << space
                << "': " << a.size() << " bytes against OIIO's " << b.size();
        }
}

TEST(ImageIo, UnwritablePathIsInputErrorAndLeavesNothing) {
    TempDir tmp("exr-bad");
    const std::string missing_dir = tmp.file("no/such/dir/x.exr");
    std::string msg = input_error([&] { write_exr(missing_dir, ramp(2, 2)); });
    EXPECT_NE(msg.find(missing_dir + ": cannot write image"), std::string::npos) << msg;

    fs::create_directory(tmp.path() / "adir");
    msg = input_error([&] { write_exr(tmp.file("adir"), ramp(2, 2)); });
    EXPECT_NE(msg.find("cannot write image"), std::string::npos) << msg;
    msg = input_error([&] { write_png8(tmp.file("adir"), ramp(2, 2)); });
    EXPECT_NE(msg.find("cannot write image"), std::string::npos) << msg;
    EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"adir"});
    EXPECT_TRUE(fs::is_empty(tmp.path() / "adir"));

    msg = input_error([&] { write_exr(tmp.file("empty.exr"), Image()); });
    EXPECT_NE(msg.find("non-empty"), std::string::npos) << msg;
}

TEST(ImageIo, ReadErrorsNameTheFile) {
    TempDir tmp("read-bad");
    const std::string missing = tmp.file("missing.exr");
    std::string msg = input_error([&] { read_image(missing); });
    EXPECT_NE(msg.find(missing + ": cannot read image"), std::string::npos) << msg;

    const std::string junk = tmp.file("junk.exr");
    std::ofstream(junk) << "this is not an image";
    msg = input_error([&] { read_image(junk); });
    EXPECT_NE(msg.find(junk + ": cannot read image"), std::string::npos) << msg;
}

// A reference image whose header claims 10^10 pixels is refused on the header, before its
// pixels are allocated; a FIFO is refused before it is opened; and libpng's own lines are one.
TEST(ImageIo, ReadRefusesHugeHeadersFifosAndFoldsLibraryMessages) {
    TempDir tmp("read-hostile");
    const std::string huge = tmp.file("huge.ppm");
    std::ofstream(huge, std::ios::binary) << "P6\n100000 100000\n255\n";
    std::string msg = input_error([&] { read_image(huge); });
    EXPECT_NE(msg.find(huge + ": cannot read image: image header claims 100000x100000"),
              std::string::npos)
        << msg;
    const std::string fifo = tmp.file("fifo.exr");
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    msg = input_error([&] { read_image(fifo); });
    EXPECT_EQ(msg, fifo + ": image: is a FIFO; expected a regular file");
    const std::string cut = tmp.file("cut.png");
    std::ofstream(cut, std::ios::binary) << "\x89PNG\r\n\x1a\n";
    msg = input_error([&] { read_image(cut); });
    EXPECT_NE(msg.find(cut + ": cannot read image"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    msg = input_error([&] { image_file_format(cut); });
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(image_file_format(huge).name, "pnm");
}

// A reference within the header bounds whose pixels would not fit in what the process can
// allocate is refused before they are allocated: checked in a child whose address space is
// limited to 4 GiB, so the 6 GiB a 16384^2 RGB image needs cannot fit on any machine.
TEST(ImageIo, ReadRefusesAnImageThatWouldNotFitInMemory) {
    if (specula::testing::kAddressSanitizer)
        GTEST_SKIP()
            << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS fits it";
    TempDir tmp("read-memory");
    const std::string huge = tmp.file("huge.ppm");
    std::ofstream(huge, std::ios::binary) << "P6\n16384 16384\n255\n";
    const std::string log = tmp.file("child.txt");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const rlimit lim{std::uint64_t{4} << 30, std::uint64_t{4} << 30};
        int code = 3;
        if (setrlimit(RLIMIT_AS, &lim) == 0) {
            try {
                read_image(huge);
                code = 1;
            } catch (const InputError& e) {
                std::ofstream(log) << e.what();
                code = 0;
            } catch (...) {
                code = 2;
            }
        }
        _exit(code);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: accepted, 2: another exception, 3: no rlimit";
    std::ifstream in(log);
    const std::string msg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(msg.find(huge + ": cannot read image: a 16384x16384 image needs 6.0 GiB "
                              "(6442450944 bytes) to read (its channels as floats and the RGB "
                              "image); only "),
              std::string::npos)
        << msg;
}

TEST(ImageIo, GreyIsExpandedAndAlphaDropped) {
    TempDir tmp("channels");
    const std::string grey = tmp.file("grey.exr"), rgba = tmp.file("rgba.exr");
    {
        const float g[] = {0.25f, 0.5f};
        auto out = OIIO::ImageOutput::create(grey);
        ASSERT_TRUE(out->open(grey, OIIO::ImageSpec(2, 1, 1, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, g));
        ASSERT_TRUE(out->close());
    }
    {
        const float p[] = {0.1f, 0.2f, 0.3f, 0.9f};
        auto out = OIIO::ImageOutput::create(rgba);
        ASSERT_TRUE(out->open(rgba, OIIO::ImageSpec(1, 1, 4, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, p));
        ASSERT_TRUE(out->close());
    }
    EXPECT_EQ(read_image(grey).rgb, (decltype(Image::rgb){0.25f, 0.25f, 0.25f, 0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(read_image(rgba).rgb, (decltype(Image::rgb){0.1f, 0.2f, 0.3f}));
}

TEST(ImageIo, Quantize8BitClampsAndRounds) {
    EXPECT_EQ(quantize_8bit(0.0f), 0);
    EXPECT_EQ(quantize_8bit(-0.3f), 0);
    EXPECT_EQ(quantize_8bit(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(quantize_8bit(1.0f), 255);
    EXPECT_EQ(quantize_8bit(7.0f), 255);
    EXPECT_EQ(quantize_8bit(0.5f), 128);  // 127.5 rounds up
    EXPECT_EQ(quantize_8bit(0.2f), 51);
    for (int c = 0; c < 256; ++c)
        EXPECT_EQ(quantize_8bit(c / 255.0f), c);
}

TEST(ImageIo, Png8StoresQuantizedCodes) {
    TempDir tmp("png");
    Image img(4, 1);
    img.set(0, 0, {0.0f, 0.5f, 1.0f});
    img.set(1, 0, {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN()});
    img.set(2, 0, {10 / 255.0f, 200 / 255.0f, 254.4f / 255.0f});
    img.set(3, 0, {0.2f, 0.2f, 0.2f});
    write_png8(tmp.file("p.png"), img);
    const Image back = read_image(tmp.file("p.png"));  // code / 255, no colour conversion
    std::vector<int> codes;
    for (float v : back.rgb)
        codes.push_back(int(std::lround(v * 255)));
    EXPECT_EQ(codes, (std::vector<int>{0, 128, 255, 0, 255, 0, 10, 200, 254, 51, 51, 51}));
    auto in = OIIO::ImageInput::open(tmp.file("p.png"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    EXPECT_EQ(in->spec().nchannels, 3);
}

TEST(ImageIo, RoundToHalfIsNearestEven) {
    Image img(5, 1);
    const float halfway_down = 1.0f + std::ldexp(1.0f, -11);    // between 1 and 1+2^-10
    const float halfway_up = 1.0f + 3 * std::ldexp(1.0f, -11);  // between 1+2^-10, 1+2^-9
    img.rgb = {halfway_down, halfway_up, 0.18f, 0.25f, 3.0f, -0.5f, 70000.0f, 1e-9f,
               0.0f,         0.1f,       0.2f,  0.3f,  0.4f, 0.6f,  0.7f};
    const Image h = round_to_half(img);
    EXPECT_EQ(h.rgb[0], 1.0f);
    EXPECT_EQ(h.rgb[1], 1.0f + std::ldexp(1.0f, -9));
    // docs/povray-semantics.md 13.1: 0.18 is stored as 0.18005.
    EXPECT_FLOAT_EQ(h.rgb[2], 0.180053711f);
    EXPECT_EQ(h.rgb[3], 0.25f);
    EXPECT_EQ(h.rgb[4], 3.0f);
    EXPECT_EQ(h.rgb[5], -0.5f);
    EXPECT_TRUE(std::isinf(h.rgb[6]));  // beyond the half range
    EXPECT_EQ(h.rgb[7], 0.0f);          // below the smallest subnormal half
    for (std::size_t i = 9; i < h.rgb.size(); ++i)
        EXPECT_NEAR(h.rgb[i], img.rgb[i], 5e-4f);
}

}  // namespace
}  // namespace specula
