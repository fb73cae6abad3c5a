// SPDX-License-Identifier: Apache-2.0
#include "report/viewer_data.h"

#include <zlib.h>

#include <bit>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "imaging/error.h"

namespace specula {

namespace {

using Words = std::vector<std::uint32_t>;

Words words_of(const Image& img) {
    Words w(img.rgb.size());
    for (std::size_t i = 0; i < w.size(); ++i)
        w[i] = std::bit_cast<std::uint32_t>(img.rgb[i]);
    return w;
}

// Byte plane p holds byte p (little-endian order) of every word: the sign/exponent bytes of
// neighbouring pixels repeat, and so compress, once they sit together.
std::string shuffle4_deflate(const Words& w) {
    const std::size_t n = w.size();
    std::vector<unsigned char> planes(4 * n);
    for (std::size_t i = 0; i < n; ++i)
        for (int p = 0; p < 4; ++p)
            planes[std::size_t(p) * n + i] = static_cast<unsigned char>(w[i] >> (8 * p));
    uLongf size = compressBound(uLong(planes.size()));
    std::vector<unsigned char> z(size);
    if (compress2(z.data(), &size, planes.data(), uLong(planes.size()), 9) != Z_OK)
        throw InputError("pixel_script: zlib could not compress an image");
    return base64(z.data(), size);
}

std::vector<unsigned char> unbase64(const std::string& s) {
    auto val = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    if (s.size() % 4) throw InputError("pixel data: base64 length is not a multiple of 4");
    std::vector<unsigned char> out;
    for (std::size_t i = 0; i < s.size(); i += 4) {
        std::uint32_t n = 0;
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = s[i + k];
            if (c == '=' && i + 4 == s.size() && k >= 2) {
                ++pad;
                n <<= 6;
                continue;
            }
            const int v = val(c);
            if (v < 0 || pad) throw InputError("pixel data: not base64");
            n = n << 6 | std::uint32_t(v);
        }
        out.push_back(static_cast<unsigned char>(n >> 16));
        if (pad < 2) out.push_back(static_cast<unsigned char>(n >> 8));
        if (pad < 1) out.push_back(static_cast<unsigned char>(n));
    }
    return out;
}

}  // namespace

std::string base64(const unsigned char* data, std::size_t size) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    for (std::size_t i = 0; i < size; i += 3) {
        const std::uint32_t n = std::uint32_t(data[i]) << 16 |
                                (i + 1 < size ? std::uint32_t(data[i + 1]) << 8 : 0) |
                                (i + 2 < size ? std::uint32_t(data[i + 2]) : 0);
        out += abc[n >> 18 & 63];
        out += abc[n >> 12 & 63];
        out += i + 1 < size ? abc[n >> 6 & 63] : '=';
        out += i + 2 < size ? abc[n & 63] : '=';
    }
    return out;
}

std::string pixel_script(const std::string& key,
                         const std::vector<std::pair<std::string, const Image*>>& images) {
    if (images.empty()) throw InputError("pixel_script: no images");
    const int w = images.front().second->width, h = images.front().second->height;
    nlohmann::json data = nlohmann::json::object();
    std::vector<Words> done;
    for (const auto& [name, img] : images) {
        if (img->width != w || img->height != h)
            throw InputError("pixel_script: " + name + " is " + std::to_string(img->width) + "x" +
                             std::to_string(img->height) + ", " + images.front().first + " " +
                             std::to_string(w) + "x" + std::to_string(h));
        Words words = words_of(*img);
        nlohmann::json v;
        for (std::size_t k = 0; k < done.size() && v.is_null(); ++k)
            if (done[k] == words) v = {{"same", images[k].first}};
        if (v.is_null()) {
            v = {{"codec", "shuffle4-deflate"}};
            Words coded = words;
            // Every later image is a near copy of the first (native): XOR leaves its differences.
            if (!done.empty()) {
                for (std::size_t i = 0; i < coded.size(); ++i)
                    coded[i] ^= done.front()[i];
                v["xor"] = images.front().first;
            }
            v["data"] = shuffle4_deflate(coded);
        }
        data[name] = std::move(v);
        done.push_back(std::move(words));
    }
    return "speculaPixels(" + nlohmann::json(key).dump() + ", " + std::to_string(w) + ", " +
           std::to_string(h) + ", " + data.dump() + ");\n";
}

std::vector<float> decode_pixel_image(
    const std::string& value_json, std::size_t count,
    const std::vector<std::pair<std::string, std::vector<float>>>& earlier) {
    const nlohmann::json v = nlohmann::json::parse(value_json);
    auto named = [&](const nlohmann::json& n) -> const std::vector<float>& {
        for (const auto& [name, values] : earlier)
            if (n.is_string() && name == n.get<std::string>()) return values;
        throw InputError("pixel data: refers to an image not decoded before it: " + n.dump());
    };
    auto floats_of = [](const std::vector<unsigned char>& bytes) {
        std::vector<float> out(bytes.size() / 4);
        for (std::size_t i = 0; i < out.size(); ++i) {
            std::uint32_t u = 0;
            for (int p = 0; p < 4; ++p)
                u |= std::uint32_t(bytes[4 * i + p]) << (8 * p);
            out[i] = std::bit_cast<float>(u);
        }
        return out;
    };
    if (v.is_string()) {
        std::vector<float> out = floats_of(unbase64(v.get<std::string>()));
        if (out.size() != count)
            throw InputError("pixel data: expected " + std::to_string(count) + " words");
        return out;
    }
    if (!v.is_object()) throw InputError("pixel data: expected a string or an object");
    if (v.contains("same")) return named(v["same"]);
    if (v.value("codec", "") != "shuffle4-deflate" || !v.contains("data") || !v["data"].is_string())
        throw InputError("pixel data: expected \"same\" or codec \"shuffle4-deflate\" with data");
    const std::vector<unsigned char> z = unbase64(v["data"].get<std::string>());
    const std::vector<float>* base = v.contains("xor") ? &named(v["xor"]) : nullptr;
    std::vector<unsigned char> planes(4 * count);
    uLongf size = uLongf(planes.size());
    if (uncompress(planes.data(), &size, z.data(), uLong(z.size())) != Z_OK ||
        size != planes.size() || (base && base->size() != count))
        throw InputError("pixel data: not a zlib stream of " + std::to_string(count) + " words");
    const std::size_t n = count;
    std::vector<unsigned char> bytes(size);
    for (std::size_t i = 0; i < n; ++i)
        for (int p = 0; p < 4; ++p) {
            unsigned char b = planes[std::size_t(p) * n + i];
            if (base)
                b ^=
                    static_cast<unsigned char>(std::bit_cast<std::uint32_t>((*base)[i]) >> (8 * p));
            bytes[4 * i + p] = b;
        }
    return floats_of(bytes);
}

}  // namespace specula
