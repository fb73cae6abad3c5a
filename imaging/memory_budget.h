// SPDX-License-Identifier: Apache-2.0
// What the process may still allocate, so that a size asked for by the input (a render's
// resolution, a texture and its filter's tables) is refused with the numbers before anything
// is allocated, instead of ending in std::bad_alloc or, with overcommit, in the OOM killer.
#pragma once

#include <cstdint>
#include <string>

namespace specula {

/// Bytes this process may still allocate: the smaller of the memory the system has available
/// (MemAvailable in /proc/meminfo, which counts reclaimable caches) and what the address-space
/// limit (RLIMIT_AS, `ulimit -v`) leaves beyond what is mapped now. UINT64_MAX when neither
/// is known.
std::uint64_t allocatable_bytes();

/// Caps what allocatable_bytes() answers at `bytes` from now on, for a program that runs
/// under an allocation limit the system does not show: the fuzz targets run under libFuzzer's
/// -malloc_limit_mb and -rss_limit_mb, which neither /proc/meminfo nor RLIMIT_AS reflects.
void cap_allocatable_bytes(std::uint64_t bytes);

/// "9.0 GiB (9663676416 bytes)", "3.8 KiB (3928 bytes)", "12 bytes": a size for messages,
/// readable in the largest binary unit it reaches, and exact.
std::string byte_size(std::uint64_t bytes);

/// What a refusal names as the limit: "only B can be allocated (the memory available and
/// the address-space limit, ulimit -v)".
std::string allocatable_phrase(std::uint64_t allocatable);

}  // namespace specula
