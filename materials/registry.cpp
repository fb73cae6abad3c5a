// SPDX-License-Identifier: Apache-2.0
#include "materials/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "materials/error.h"
#include "materials/plugin_api.h"

namespace specula {

const char* to_string(PluginKind k) {
    switch (k) {
        case PluginKind::Term:
            return "term";
        case PluginKind::Light:
            return "light";
        case PluginKind::Effect:
            return "effect";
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

// One name space for every kind, so a name in a scene file can never be ambiguous.
static void check_fresh(const std::string& name, bool taken) {
    if (taken) throw InputError("plugin '" + name + "' is registered twice");
}

void Registry::add_term(std::shared_ptr<const TermPlugin> p) {
    const std::string name = p->info().name;
    check_fresh(name, m_terms.count(name) || m_lights.count(name) || m_effects.count(name));
    m_terms.emplace(name, std::move(p));
}

void Registry::add_effect(std::shared_ptr<const EffectPlugin> p) {
    const std::string name = p->info().name;
    check_fresh(name, m_terms.count(name) || m_lights.count(name) || m_effects.count(name));
    m_effects.emplace(name, std::move(p));
}

void Registry::add_light(std::shared_ptr<const LightPlugin> p) {
    const std::string name = p->info().name;
    check_fresh(name, m_terms.count(name) || m_lights.count(name) || m_effects.count(name));
    m_lights.emplace(name, std::move(p));
}

static std::string target_key(const std::string& target, PluginKind kind, const std::string& name) {
    return target + "/" + to_string(kind) + "/" + name;
}

void Registry::add_target_impl(const std::string& target, PluginKind kind, const std::string& name,
                               std::shared_ptr<const TargetImpl> impl) {
    m_targets[target_key(target, kind, name)] = std::move(impl);
}

const TermPlugin* Registry::find_term(const std::string& name) const {
    auto it = m_terms.find(name);
    return it == m_terms.end() ? nullptr : it->second.get();
}

const LightPlugin* Registry::find_light(const std::string& name) const {
    auto it = m_lights.find(name);
    return it == m_lights.end() ? nullptr : it->second.get();
}

const EffectPlugin* Registry::find_effect(const std::string& name) const {
    auto it = m_effects.find(name);
    return it == m_effects.end() ? nullptr : it->second.get();
}

const PluginInfo* Registry::find_info(PluginKind kind, const std::string& name) const {
    switch (kind) {
        case PluginKind::Term:
            if (const TermPlugin* p = find_term(name)) return &p->info();
            break;
        case PluginKind::Light:
            if (const LightPlugin* p = find_light(name)) return &p->info();
            break;
        case PluginKind::Effect:
            if (const EffectPlugin* p = find_effect(name)) return &p->info();
            break;
    }
    return nullptr;
}

const TargetImpl* Registry::find_target_impl(const std::string& target, PluginKind kind,
                                             const std::string& name) const {
    auto it = m_targets.find(target_key(target, kind, name));
    return it == m_targets.end() ? nullptr : it->second.get();
}

std::vector<const PluginInfo*> Registry::list(PluginKind kind) const {
    std::vector<const PluginInfo*> out;
    auto add = [&](const auto& plugins) {
        for (const auto& [n, p] : plugins)
            out.push_back(&p->info());
    };
    if (kind == PluginKind::Term)
        add(m_terms);
    else if (kind == PluginKind::Light)
        add(m_lights);
    else
        add(m_effects);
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
    reg(this);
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

}  // namespace specula
