// SPDX-License-Identifier: Apache-2.0
// The `specula` command: render, export, import, validate, report, bench, plugins,
// check-plugin. Exit codes: 0 success, 1 a validation case or a check did not pass, 2 bad
// usage or input, 3 an internal error.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/usage.h"
#include "imaging/error.h"
#include "imaging/interrupt.h"
#include "materials/model/registry.h"
#include "materials/params/format.h"
#include "renderer/tiles.h"

namespace {

// A message as the one line it must be: a value it echoes from the input (a colour space, a
// file name, a library's text) cannot break the line or drive the terminal, whatever layer
// built it, since control characters are shown escaped here.
std::string one_line(const char* message) {
    return specula::printable(message, std::numeric_limits<std::size_t>::max());
}

}  // namespace

int main(int argc, char** argv) {
    using namespace specula;
    WorkerThreads workers;
    CLI::App app{"Specula: the classic surface-rendering model, native and through POV-Ray 3.7"};
    app.require_subcommand(1);
    app.set_version_flag("--version", SPECULA_VERSION_STRING);

    RenderArgs ra;
    add_render_command(app, ra);
    ExportArgs ea;
    add_export_command(app, ea);
    ImportArgs ia;
    add_import_command(app, ia);
    ValidateArgs va;
    add_validate_command(app, va);
    ReportArgs rpa;
    add_report_command(app, rpa);
    BenchArgs ba;
    add_bench_command(app, ba);
    PluginsArgs pa;
    add_plugins_command(app, pa);
    CheckPluginArgs cpa;
    add_check_plugin_command(app, cpa);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() != 0) {
            if (const std::string why = misspelt_word(app, argc, argv); !why.empty()) {
                std::fprintf(stderr, "specula: %s\n", why.c_str());
                return kExitBadInput;
            }
        }
        // --help and --version are "errors" with exit code 0 in CLI11.
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitBadInput;
    }
    // Interrupted, the command leaves no temporary file and no POV-Ray child behind.
    detail::install_interrupt_cleanup();
    try {
        Registry::global().load_environment_plugins();
        if (app.got_subcommand("render")) return run_render(ra);
        if (app.got_subcommand("export")) return run_export(ea);
        if (app.got_subcommand("import")) return run_import(ia);
        if (app.got_subcommand("validate")) return run_validate(va);
        if (app.got_subcommand("report")) return run_report(rpa);
        if (app.got_subcommand("bench")) return run_bench(ba);
        if (app.got_subcommand("plugins")) return run_plugins(pa);
        if (app.got_subcommand("check-plugin")) return run_check_plugin(cpa);
    } catch (const InputError& e) {
        std::fprintf(stderr, "specula: %s\n", one_line(e.what()).c_str());
        return kExitBadInput;
    } catch (const ToolError& e) {
        // A library or tool the user can act on (the imaging module missing, say): exit 3 as
        // an internal error, but the message is complete as it is.
        std::fprintf(stderr, "specula: %s\n", one_line(e.what()).c_str());
        return kExitInternal;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "specula: internal error: %s\n", one_line(e.what()).c_str());
        return kExitInternal;
    }
    return kExitBadInput;
}
