// SPDX-License-Identifier: Apache-2.0
#include "imaging/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <limits>

namespace specula {
namespace {

constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mem_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return kUnknown;
}

// What RLIMIT_AS leaves: the limit minus the address space mapped now (/proc/self/statm).
std::uint64_t address_space_left() {
    rlimit lim{};
    if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return kUnknown;
    std::ifstream in("/proc/self/statm");
    std::uint64_t pages = 0;
    if (!(in >> pages)) return kUnknown;
    const std::uint64_t mapped = pages * std::uint64_t(sysconf(_SC_PAGESIZE));
    return mapped >= lim.rlim_cur ? 0 : lim.rlim_cur - mapped;
}

}  // namespace

std::uint64_t allocatable_bytes() {
    const std::uint64_t a = mem_available(), b = address_space_left();
    return a < b ? a : b;
}

std::string byte_size(std::uint64_t bytes) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f GiB (%llu bytes)", double(bytes) / (1ull << 30),
                  static_cast<unsigned long long>(bytes));
    return buf;
}

std::string allocatable_phrase(std::uint64_t allocatable) {
    return "only " + byte_size(allocatable) +
           " can be allocated (the memory available and the address-space limit, ulimit -v)";
}

}  // namespace specula
