// SPDX-License-Identifier: Apache-2.0
// A built-in plugin's derived POV-Ray values, registered from the plugin's own file beside its
// template (povray_templates/<kind>s/<name>.cpp): the values POV-Ray needs that are not plain
// parameters (phong_size from ns, a light's fade, a plane's normalised distance). A plugin
// whose template needs its parameters alone has no such file.
#pragma once

#include "translator/pov_impl.h"

namespace specula {

/// The derivation registered for plugin `name` of `kind`, or null.
const PovImpl::Derive* registered_pov_derive(PluginKind kind, const std::string& name);

/// Registers `derive` for plugin `name` of `kind` while the translator library loads; one
/// SPECULA_POV_DERIVE line per file. A second registration of the same plugin is a
/// programming error, reported when the library loads.
struct PovDeriveRegistration {
    PovDeriveRegistration(PluginKind kind, const char* name, PovImpl::Derive derive);
};

#define SPECULA_POV_DERIVE_JOIN2(a, b) a##b
#define SPECULA_POV_DERIVE_JOIN(a, b) SPECULA_POV_DERIVE_JOIN2(a, b)
#define SPECULA_POV_DERIVE(kind, name, derive)                             \
    static const ::specula::PovDeriveRegistration SPECULA_POV_DERIVE_JOIN( \
        specula_pov_derive_, __LINE__)(::specula::PluginKind::kind, name, derive)

}  // namespace specula
