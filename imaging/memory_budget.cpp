// SPDX-License-Identifier: Apache-2.0
#include "imaging/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <limits>

namespace specula {
namespace {

constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

std::atomic<std::uint64_t> g_cap{kUnknown};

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
    const std::uint64_t a = mem_available(), b = address_space_left(), c = g_cap.load();
    return std::min({a, b, c});
}

void cap_allocatable_bytes(std::uint64_t bytes) {
    g_cap.store(bytes);
}

std::string byte_size(std::uint64_t bytes) {
    const unsigned long long n = bytes;
    if (n < 1024) return std::to_string(n) + " bytes";
    const char* unit = n >= (1ull << 30) ? "GiB" : n >= (1ull << 20) ? "MiB" : "KiB";
    const double scale = n >= (1ull << 30) ? 0x1p30 : n >= (1ull << 20) ? 0x1p20 : 0x1p10;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f %s (%llu bytes)", double(n) / scale, unit, n);
    return buf;
}

std::string allocatable_phrase(std::uint64_t allocatable) {
    return "only " + byte_size(allocatable) +
           " can be allocated (the memory available and the address-space limit, ulimit -v)";
}

}  // namespace specula
