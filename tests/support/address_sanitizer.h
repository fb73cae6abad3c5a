// SPDX-License-Identifier: Apache-2.0
// Whether this test binary runs under AddressSanitizer, which reserves terabytes of address
// space for its shadow memory: a test that limits the address space (RLIMIT_AS, `ulimit -v`)
// to see a refusal cannot run under it.
#pragma once

namespace specula::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace specula::testing
