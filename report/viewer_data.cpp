// SPDX-License-Identifier: Apache-2.0
#include "report/viewer_data.h"

#include <bit>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "imaging/error.h"

namespace specula {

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
    for (const auto& [name, img] : images) {
        if (img->width != w || img->height != h)
            throw InputError("pixel_script: " + name + " is " + std::to_string(img->width) + "x" +
                             std::to_string(img->height) + ", " + images.front().first + " " +
                             std::to_string(w) + "x" + std::to_string(h));
        // The page reads little-endian; swap on a big-endian host.
        std::vector<unsigned char> bytes(img->rgb.size() * 4);
        for (std::size_t i = 0; i < img->rgb.size(); ++i) {
            std::uint32_t u = std::bit_cast<std::uint32_t>(img->rgb[i]);
            if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
            std::memcpy(&bytes[4 * i], &u, 4);
        }
        data[name] = base64(bytes.data(), bytes.size());
    }
    return "speculaPixels(" + nlohmann::json(key).dump() + ", " + std::to_string(w) + ", " +
           std::to_string(h) + ", " + data.dump() + ");\n";
}

}  // namespace specula
