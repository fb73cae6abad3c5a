// SPDX-License-Identifier: Apache-2.0
// The plugin registry: built-in plugins register at start-up, external ones are shared
// libraries found on SPECULA_PLUGIN_PATH and loaded through a versioned C entry point. One
// name space for every kind, so a name in a scene file can never be ambiguous.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "materials/model/plugin.h"

namespace specula {

class Registry {
  public:
    /// The process-wide registry with every built-in plugin. External plugins are added by
    /// load_environment_plugins() or load_plugin_path() (the command line calls the first
    /// once at start-up).
    static Registry& global();

    /// Registers a plugin of any kind; InputError naming both origins if its name is taken.
    void add(std::shared_ptr<const Plugin> p);
    /// Attaches a target's implementation (e.g. target "povray") of plugin `name`.
    void add_target_impl(const std::string& target, PluginKind kind, const std::string& name,
                         std::shared_ptr<const TargetImpl> impl);

    /// The plugin `name` of P's kind, or nullptr: find<TermPlugin>("phong").
    template <class P>
    const P* find(const std::string& name) const {
        const Plugin* p = find_any(P::kKind, name);
        return p ? dynamic_cast<const P*>(p) : nullptr;
    }
    /// The plugin `name` of P's kind; InputError "<where>: unknown <kind> plugin '<name>'"
    /// when there is none.
    template <class P>
    const P& require(const std::string& name, const std::string& where) const {
        if (const P* p = find<P>(name)) return *p;
        throw_unknown(P::kKind, name, where);
    }
    /// The declaration of plugin `name` of `kind`, or nullptr.
    const PluginInfo* find_info(PluginKind kind, const std::string& name) const;
    const TargetImpl* find_target_impl(const std::string& target, PluginKind kind,
                                       const std::string& name) const;

    std::vector<const PluginInfo*> list(PluginKind kind) const;  // sorted by name
    std::string names(PluginKind kind) const;                    // "ambient, lambert, ..."

    /// Loads one plugin library. InputError naming the file if it cannot be opened, lacks the
    /// entry points, or was built for another ABI version.
    void load_library(const std::string& path);
    /// Loads every "*.so" in each directory of a ':'-separated list (e.g. $SPECULA_PLUGIN_PATH).
    /// Returns the libraries loaded, in load order.
    std::vector<std::string> load_plugin_path(const std::string& path_list);
    /// load_plugin_path($SPECULA_PLUGIN_PATH), nothing when it is unset or empty: the one call
    /// a program makes to see the plugins the `specula` command sees (it makes the same).
    std::vector<std::string> load_environment_plugins();

  private:
    const Plugin* find_any(PluginKind kind, const std::string& name) const;
    [[noreturn]] static void throw_unknown(PluginKind kind, const std::string& name,
                                           const std::string& where);

    std::map<std::string, std::shared_ptr<const Plugin>> m_plugins;  // sorted by name
    std::map<std::string, std::shared_ptr<const TargetImpl>> m_targets;
    std::vector<std::string> m_loaded;
    // Where each plugin came from ("built in" or its library), so a name registered twice
    // names both sides.
    std::map<std::string, std::string> m_origin;
    std::string m_loading;  // the library whose register function runs, or ""
};

/// Registers the built-in plugins (called once by Registry::global()).
void register_builtin_plugins(Registry& r);

}  // namespace specula
