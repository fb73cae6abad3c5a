// SPDX-License-Identifier: Apache-2.0
// Write-then-rename helpers (see atomic_file.h).
#include "imaging/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <system_error>

#include "imaging/interrupt.h"

#include "imaging/error.h"

namespace fs = std::filesystem;

namespace specula::detail {

namespace {

// Temporary files in flight -> their slot in the interrupt registry.
std::mutex g_mutex;
std::map<std::string, int> g_slots;

void forget(const std::string& tmp) {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_slots.find(tmp);
    if (it == g_slots.end()) return;
    forget_temp(it->second);
    g_slots.erase(it);
}

}  // namespace

std::string output_target(const std::string& path) {
    // 40 links, as Linux's own limit (ELOOP), so a loop ends in an error, not a hang.
    fs::path p(path);
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) return p.string();
        p = to.is_absolute() ? to : (p.parent_path() / to).lexically_normal();
    }
    throw InputError(path + ": cannot write file: too many levels of symbolic links");
}

std::string temp_sibling(const std::string& path) {
    // pid + counter: unique across concurrent writers in this and other processes.
    static std::atomic<unsigned> counter{0};
    const fs::path p(output_target(path));
    const std::string name = "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                             std::to_string(counter++) + p.extension().string();
    const std::string tmp = (p.parent_path() / name).string();
    std::lock_guard<std::mutex> lock(g_mutex);
    g_slots[tmp] = remember_temp(tmp);
    return tmp;
}

void discard_temp(const std::string& tmp) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    forget(tmp);
}

void commit_temp(const std::string& tmp, const std::string& path, const std::string& what) {
    std::error_code ec;
    fs::rename(tmp, output_target(path), ec);
    if (ec) {
        discard_temp(tmp);
        throw InputError(path + ": " + what + ": " + ec.message());
    }
    forget(tmp);
}

std::string unwritable_reason(const std::string& path) {
    const std::string target = output_target(path);
    fs::path dir = fs::path(target).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::exists(dir, ec)) return "directory '" + dir.string() + "' does not exist";
    if (!fs::is_directory(dir, ec)) return "'" + dir.string() + "' is not a directory";
    const fs::file_status st = fs::status(target, ec);
    if (fs::is_directory(st)) return "it is a directory";
    // The finished file is renamed over the output, which would replace a device node (as
    // root, /dev/null itself) or a FIFO by a regular file: refused rather than destroyed.
    if (fs::exists(st) && !fs::is_regular_file(st))
        return "it is not a regular file (a device, FIFO or socket), which writing by rename "
               "would replace";
    // A rename needs only the folder's permission, so it would replace a file made read-only
    // (not writable by this user, or by anyone, which root too respects here); writing in
    // place would be refused, and so is this.
    constexpr fs::perms any_write =
        fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
    if (fs::exists(st) &&
        ((st.permissions() & any_write) == fs::perms::none || ::access(target.c_str(), W_OK) != 0))
        return "it is read-only (make it writable to replace it)";
    return "";
}

void write_text_atomic(const std::string& path, const std::string& text) {
    const std::string what = "cannot write file";
    if (const std::string why = unwritable_reason(path); !why.empty())
        throw InputError(path + ": " + what + ": " + why);
    const std::string tmp = temp_sibling(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            const int err = errno;
            discard_temp(tmp);
            throw InputError(path + ": " + what + ": " + std::strerror(err));
        }
        out.write(text.data(), std::streamsize(text.size()));
        out.close();
        if (!out) {
            discard_temp(tmp);
            throw InputError(path + ": " + what + ": write failed");
        }
    }
    commit_temp(tmp, path, what);
}

}  // namespace specula::detail
