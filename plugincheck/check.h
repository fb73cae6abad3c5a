// SPDX-License-Identifier: Apache-2.0
// The model-free property checks of one plugin over random configurations of its own schema
// (plugincheck/cases.h): what holds for every term, light and medium whatever its formula.
// `specula check-plugin` runs them on an installed or external plugin; Specula's own property
// tests (tests/precision) share the configurations and the "no light from behind" check, and
// add what needs each plugin's declared model (energy bounds, float-vs-double error bounds,
// continuity). docs/plugins-external.md lists the properties.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "materials/model/registry.h"
#include "plugincheck/generate.h"

namespace specula::props {

struct CheckOptions {
    std::uint64_t seed = 20261216;  // the run's seed: configuration i's is case_seed(seed, name, i)
    long count = 20000;             // configurations
    bool only = false;              // run the one configuration of seed `only_seed` alone
    std::uint64_t only_seed = 0;
};

struct CheckFailure {
    std::string property;  // "finite", "non-negative", "light from behind", ...
    std::uint64_t seed;    // the configuration's own seed (CheckOptions::only_seed)
    std::string detail;    // what was seen, and the configuration
};

struct CheckResult {
    std::string plugin;
    PluginKind kind = PluginKind::Term;
    long configurations = 0;
    long failure_count = 0;              // all of them
    std::vector<CheckFailure> failures;  // the first few, in full
};

/// Runs the checks of plugin `name` (a term, light or effect of `reg`). InputError naming the
/// plugin when `reg` has none of that name.
CheckResult check_plugin(const Registry& reg, const std::string& name, const CheckOptions& o);

/// One material of one term `term` (drawn by `r`) shaded through the renderer's local model
/// (materials/model/local_model.h) under light `light` placed behind the surface: the light
/// must add nothing, in float and in double, unless the term is lit from behind. Returns what
/// went wrong ("" when nothing did).
std::string light_from_behind(const Registry& reg, const PluginInfo& term, const PluginInfo& light,
                              Rng& r);

}  // namespace specula::props
