// SPDX-License-Identifier: Apache-2.0
// `specula check-plugin NAME`: the model-free property checks (plugincheck/check.h) over
// random configurations of the plugin's own schema, for a plugin from SPECULA_PLUGIN_PATH or
// --plugin-path as much as a built-in one. Exit 0 when every property holds, 1 when one fails
// (each failure with the seed that reproduces it), 2 for an unknown plugin or a bad library.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/usage.h"
#include "materials/model/registry.h"
#include "plugincheck/check.h"

namespace specula {

namespace {

// A seed as printed with a failure: any 64-bit unsigned number, in decimal.
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        // Twenty digits may still pass 2^64 - 1: compare as text against it.
        const bool fits = text.size() < 20 || text <= "18446744073709551615";
        if (!digits || !fits)
            return "expected a whole number from 0 to 18446744073709551615, got '" + text + "'";
        return {};
    },
    "SEED");

}  // namespace

void add_check_plugin_command(CLI::App& app, CheckPluginArgs& a) {
    CLI::App* c = app.add_subcommand(
        "check-plugin", "Check a plugin's results over random configurations of its parameters");
    c->add_option("name", a.name, "The term, light or effect plugin to check")->required();
    c->add_option("--plugin-path", a.plugin_path,
                  "A folder of plugin libraries to load first (as SPECULA_PLUGIN_PATH)");
    c->add_option("--seed", a.seed, "The run's seed: the same seed draws the same configurations")
        ->check(kSeed);
    c->add_option("--count", a.count, "How many configurations")->check(integer_in(1, 100000000));
    c->add_option_function<std::uint64_t>(
         "--only", [&a](const std::uint64_t& seed) { a.only_seed = seed; },
         "Run the one configuration of this seed (printed with a failure)")
        ->check(kSeed);
}

int run_check_plugin(const CheckPluginArgs& a) {
    Registry& reg = Registry::global();
    for (const std::string& dir : a.plugin_path)
        reg.load_plugin_path(dir);
    props::CheckOptions o;
    o.seed = a.seed;
    o.count = a.count;
    o.only = a.only_seed.has_value();
    o.only_seed = a.only_seed.value_or(0);
    const props::CheckResult r = props::check_plugin(reg, a.name, o);
    const char* kind = to_string(r.kind);
    if (r.failure_count == 0) {
        std::printf("%s %s: %ld configurations (seed %llu), every property holds\n", kind,
                    r.plugin.c_str(), r.configurations, static_cast<unsigned long long>(a.seed));
        return kExitOk;
    }
    for (const props::CheckFailure& f : r.failures)
        std::printf(
            "%s %s: property \"%s\" fails for seed %llu: %s\n  reproduce: specula "
            "check-plugin %s --only %llu\n",
            kind, r.plugin.c_str(), f.property.c_str(), static_cast<unsigned long long>(f.seed),
            f.detail.c_str(), r.plugin.c_str(), static_cast<unsigned long long>(f.seed));
    std::printf("%s %s: %ld of %ld configurations fail (seed %llu)\n", kind, r.plugin.c_str(),
                r.failure_count, r.configurations, static_cast<unsigned long long>(a.seed));
    return kExitFailed;
}

}  // namespace specula
