// SPDX-License-Identifier: Apache-2.0
#include "imaging/input_file.h"

#include <sys/stat.h>

#include "imaging/error.h"

namespace specula {

namespace {

const char* kind_of(mode_t m) {
    if (S_ISDIR(m)) return "is a folder";
    if (S_ISCHR(m)) return "is a character device";
    if (S_ISBLK(m)) return "is a block device";
    if (S_ISFIFO(m)) return "is a FIFO";
    if (S_ISSOCK(m)) return "is a socket";
    return "is not a regular file";
}

void check_stat(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                const struct stat& st) {
    if (!S_ISREG(st.st_mode))
        throw InputError(path + ": " + what + ": " + kind_of(st.st_mode) +
                         "; expected a regular file");
    if (std::uintmax_t(st.st_size) > max_bytes)
        throw InputError(path + ": " + what + ": " + std::to_string(st.st_size) +
                         " bytes; expected at most " + std::to_string(max_bytes));
}

}  // namespace

void check_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;  // missing: the reader says so
    check_stat(path, what, max_bytes, st);
}

}  // namespace specula
