// SPDX-License-Identifier: Apache-2.0
// POV-Ray implementations of the built-in plugins: each one's template from povray_templates/
// and the derivation its own file there registers (translator/pov_derive.h).
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "translator/pov_derive.h"
#include "translator/templates.h"

namespace specula {
namespace {

std::map<std::string, PovImpl::Derive>& derivations() {
    static std::map<std::string, PovImpl::Derive> table;
    return table;
}

std::string key_of(PluginKind kind, const std::string& name) {
    return std::string(to_string(kind)) + "/" + name;
}

}  // namespace

PovDeriveRegistration::PovDeriveRegistration(PluginKind kind, const char* name,
                                             PovImpl::Derive derive) {
    if (!derivations().emplace(key_of(kind, name), std::move(derive)).second)
        throw std::logic_error("the POV-Ray derivation of " + key_of(kind, name) +
                               " is registered twice");
}

const PovImpl::Derive* registered_pov_derive(PluginKind kind, const std::string& name) {
    const auto& table = derivations();
    const auto it = table.find(key_of(kind, name));
    return it == table.end() ? nullptr : &it->second;
}

// A built-in plugin's POV-Ray implementation: its template povray_templates/<kind>s/<name>.pov
// and, when its file beside the template registered one, its derivation; so adding a plugin
// edits no file here.
const PovImpl* builtin_pov_impl(PluginKind kind, const std::string& name) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<PovImpl>> impls;
    const std::string stem = std::string(to_string(kind)) + "s/" + name;
    if (!has_builtin_template(stem + ".pov")) return nullptr;
    const std::lock_guard<std::mutex> lock(mutex);
    auto& impl = impls[stem];
    if (!impl) {
        const PovImpl::Derive* derive = registered_pov_derive(kind, name);
        impl = std::make_unique<PovImpl>(stem + ".pov", builtin_template(stem + ".pov"),
                                         derive ? *derive : PovImpl::Derive{});
        // A term's additions to its pigment live in a second file, <name>.pigment.pov.
        if (has_builtin_template(stem + ".pigment.pov"))
            impl->with_pigment(builtin_template(stem + ".pigment.pov"));
    }
    return impl.get();
}

}  // namespace specula
