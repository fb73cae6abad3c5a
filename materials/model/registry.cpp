// SPDX-License-Identifier: Apache-2.0
#include "materials/model/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "imaging/error.h"
#include "materials/model/plugin_api.h"

namespace specula {

const char* to_string(PluginKind k) {
    switch (k) {
        case PluginKind::Term:
            return "term";
        case PluginKind::Light:
            return "light";
        case PluginKind::Effect:
            return "effect";
        case PluginKind::Shape:
            return "shape";
        case PluginKind::Pattern:
            return "pattern";
    }
    return "?";
}

Registry& Registry::global() {
    static Registry* r = [] {
        auto* reg = new Registry();  // never destroyed: plugins may outlive static teardown
        register_builtin_plugins(*reg);
        return reg;
    }();
    return *r;
}

void Registry::add(std::shared_ptr<const Plugin> p) {
    const std::string name = p->info().name;
    const std::string origin = m_loading.empty() ? "built in" : m_loading;
    if (m_plugins.count(name)) {
        const std::string first = m_origin.count(name) ? m_origin[name] : "built in";
        throw InputError(origin + ": plugin '" + name + "' is registered twice: " +
                         (first == "built in" ? "it is built in" : "first by " + first) +
                         " (plugin names are one name space; rename one, or drop one "
                         "library from SPECULA_PLUGIN_PATH)");
    }
    m_plugins.emplace(name, std::move(p));
    m_origin[name] = origin;
}

static std::string target_key(const std::string& target, PluginKind kind, const std::string& name) {
    return target + "/" + to_string(kind) + "/" + name;
}

void Registry::add_target_impl(const std::string& target, PluginKind kind, const std::string& name,
                               std::shared_ptr<const TargetImpl> impl) {
    m_targets[target_key(target, kind, name)] = std::move(impl);
}

void Registry::throw_unknown(PluginKind kind, const std::string& name, const std::string& where) {
    throw InputError(where + ": unknown " + to_string(kind) + " plugin '" + name + "'");
}

const Plugin* Registry::find_any(PluginKind kind, const std::string& name) const {
    auto it = m_plugins.find(name);
    return it != m_plugins.end() && it->second->info().kind == kind ? it->second.get() : nullptr;
}

const PluginInfo* Registry::find_info(PluginKind kind, const std::string& name) const {
    const Plugin* p = find_any(kind, name);
    return p ? &p->info() : nullptr;
}

const TargetImpl* Registry::find_target_impl(const std::string& target, PluginKind kind,
                                             const std::string& name) const {
    auto it = m_targets.find(target_key(target, kind, name));
    return it == m_targets.end() ? nullptr : it->second.get();
}

std::vector<const PluginInfo*> Registry::list(PluginKind kind) const {
    std::vector<const PluginInfo*> out;
    for (const auto& [n, p] : m_plugins)
        if (p->info().kind == kind) out.push_back(&p->info());
    return out;  // std::map keeps them sorted by name
}

std::string Registry::names(PluginKind kind) const {
    std::string s;
    for (const PluginInfo* i : list(kind))
        s += (s.empty() ? "" : ", ") + i->name;
    return s;
}

void Registry::load_library(const std::string& path) {
    if (std::find(m_loaded.begin(), m_loaded.end(), path) != m_loaded.end()) return;
    // RTLD_LOCAL keeps two plugins' private symbols apart; they see ours through libspecula.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw InputError(path + ": cannot load plugin library: " + dlerror());
    auto version = reinterpret_cast<specula_plugin_abi_version_fn>(
        dlsym(handle, "specula_plugin_abi_version"));
    auto reg =
        reinterpret_cast<specula_plugin_register_fn>(dlsym(handle, "specula_plugin_register"));
    if (!version || !reg) {
        dlclose(handle);
        throw InputError(path +
                         ": not a Specula plugin (expected the entry points "
                         "specula_plugin_abi_version and specula_plugin_register)");
    }
    if (const int v = version(); v != SPECULA_PLUGIN_ABI_VERSION) {
        dlclose(handle);
        throw InputError(path + ": plugin built for ABI version " + std::to_string(v) +
                         ", this Specula expects " + std::to_string(SPECULA_PLUGIN_ABI_VERSION) +
                         "; rebuild the plugin");
    }
    // The handle is never closed: the registry keeps objects whose code lives in it.
    m_loading = path;
    try {
        reg(this);
    } catch (...) {
        m_loading.clear();
        throw;
    }
    m_loading.clear();
    m_loaded.push_back(path);
}

std::vector<std::string> Registry::load_plugin_path(const std::string& path_list) {
    namespace fs = std::filesystem;
    std::vector<std::string> loaded;
    std::stringstream ss(path_list);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        if (dir.empty()) continue;
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            throw InputError("SPECULA_PLUGIN_PATH: '" + dir + "' is not a directory");
        std::vector<fs::path> libs;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".so") libs.push_back(e.path());
        std::sort(libs.begin(), libs.end());  // deterministic order
        for (const fs::path& p : libs) {
            load_library(p.string());
            loaded.push_back(p.string());
        }
    }
    return loaded;
}

std::vector<std::string> Registry::load_environment_plugins() {
    const char* p = std::getenv("SPECULA_PLUGIN_PATH");
    return p && *p ? load_plugin_path(p) : std::vector<std::string>{};
}

}  // namespace specula
