// SPDX-License-Identifier: Apache-2.0
#include "apps/specula/usage.h"

#include <charconv>
#include <cstdlib>
#include <vector>

#include "imaging/suggest.h"

namespace specula {
namespace {

bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
}

std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::Option* o : app.get_options()) {
        for (const std::string& l : o->get_lnames())
            out.push_back("--" + l);
        for (const std::string& s : o->get_snames())
            out.push_back("-" + s);
    }
    return out;
}

std::vector<const CLI::App*> subcommands(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App*) { return true; });
}

// "render", "report compare": the command path for messages and --help.
std::string path_of(const CLI::App& app) {
    std::string p;
    for (const CLI::App* a = &app; a && a->get_parent(); a = a->get_parent())
        p = a->get_name() + (p.empty() ? "" : " " + p);
    return p;
}

}  // namespace

std::string misspelt_word(const CLI::App& app, int argc, const char* const* argv) {
    const CLI::App* cur = &app;
    for (int i = 1; i < argc; ++i) {
        const std::string tok = argv[i];
        if (tok == "--") break;
        const std::string where = path_of(*cur);
        const std::string prefix = where.empty() ? "" : where + ": ";
        const std::string help = "specula " + (where.empty() ? "" : where + " ") + "--help";
        if (tok.size() > 1 && tok[0] == '-' && !is_number(tok)) {
            const std::string name =
                tok.rfind("--", 0) == 0 ? tok.substr(0, tok.find('=')) : tok.substr(0, 2);
            if (cur->get_option_no_throw(name)) continue;
            return prefix + "unknown option '" + name + "'" +
                   did_you_mean(name, option_names(*cur), '\'') + "; see " + help;
        }
        const std::vector<const CLI::App*> subs = subcommands(*cur);
        if (subs.empty()) continue;  // a positional argument or an option's value
        const CLI::App* next = nullptr;
        std::vector<std::string> names;
        for (const CLI::App* s : subs) {
            names.push_back(s->get_name());
            if (s->check_name(tok)) next = s;
        }
        if (!next) {
            std::string list;
            for (const std::string& n : names)
                list += (list.empty() ? "" : ", ") + n;
            return prefix + "unknown command '" + tok + "'" + did_you_mean(tok, names, '\'') +
                   " (commands: " + list + "); see " + help;
        }
        cur = next;
    }
    return "";
}

CLI::Validator integer_in(long long lo, long long hi) {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return CLI::Validator(
        [lo, hi, range](std::string& s) -> std::string {
            long long v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi)
                return "expected an integer in " + range + ", got '" + s + "'";
            return "";
        },
        "INT in " + range);
}

}  // namespace specula
