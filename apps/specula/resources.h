// SPDX-License-Identifier: Apache-2.0
// Data files the command needs (the OCIO config, the bundled suite): beside an installed
// binary in ../share/specula, else in the source tree the binary was built from.
#pragma once

#include <filesystem>
#include <string>

namespace specula {

inline std::string resource_path(const std::string& installed_rel, const std::string& build_path) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed =
            exe.parent_path().parent_path() / "share" / "specula" / installed_rel;
        if (std::filesystem::exists(installed, ec)) return installed.string();
    }
    return build_path;
}

inline std::string default_ocio_config() {
    return resource_path("config.ocio", SPECULA_DEFAULT_OCIO_CONFIG);
}

}  // namespace specula
