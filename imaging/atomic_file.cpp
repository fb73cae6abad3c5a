// SPDX-License-Identifier: Apache-2.0
// Write-then-rename helpers (see atomic_file.h).
#include "imaging/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "materials/error.h"

namespace fs = std::filesystem;

namespace specula::detail {

std::string temp_sibling(const std::string& path) {
    // pid + counter: unique across concurrent writers in this and other processes.
    static std::atomic<unsigned> counter{0};
    const fs::path p(path);
    const std::string name = "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                             std::to_string(counter++) + p.extension().string();
    return (p.parent_path() / name).string();
}

void commit_temp(const std::string& tmp, const std::string& path, const std::string& what) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw InputError(path + ": " + what + ": " + ec.message());
    }
}

std::string unwritable_reason(const std::string& path) {
    fs::path dir = fs::path(path).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::exists(dir, ec)) return "directory '" + dir.string() + "' does not exist";
    if (!fs::is_directory(dir, ec)) return "'" + dir.string() + "' is not a directory";
    if (fs::is_directory(path, ec)) return "it is a directory";
    return "";
}

void write_text_atomic(const std::string& path, const std::string& text) {
    const std::string what = "cannot write file";
    if (const std::string why = unwritable_reason(path); !why.empty())
        throw InputError(path + ": " + what + ": " + why);
    const std::string tmp = temp_sibling(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path + ": " + what + ": " + std::strerror(errno));
        out.write(text.data(), std::streamsize(text.size()));
        out.close();
        if (!out) {
            std::error_code ignored;
            fs::remove(tmp, ignored);
            throw InputError(path + ": " + what + ": write failed");
        }
    }
    commit_temp(tmp, path, what);
}

}  // namespace specula::detail
