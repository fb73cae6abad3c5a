// SPDX-License-Identifier: Apache-2.0
// The pattern keywords the importer's block readers share (importer/pov_blocks.cpp).
#pragma once

#include <set>
#include <string>

namespace specula::pov {

/// The patterns a pigment, normal or patterned texture may name.
const std::set<std::string>& pattern_names();

/// How many colours (or textures) a list pattern takes (checker A, B); 0 for the others.
int list_entries(const std::string& pattern);

}  // namespace specula::pov
