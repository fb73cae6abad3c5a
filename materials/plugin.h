// SPDX-License-Identifier: Apache-2.0
// The plugin contract: a declaration (name, doc, typed schema, needs) plus a native factory.
// Other targets (POV-Ray) attach their implementation through the Registry, so adding a target
// never edits a declaration.
#pragma once

#include <memory>
#include <string>

#include "materials/needs.h"
#include "materials/params.h"
#include "materials/shading.h"

namespace specula {

enum class PluginKind { Term, Light, Effect };

const char* to_string(PluginKind k);

/// The declaration every plugin carries.
struct PluginInfo {
    PluginKind kind = PluginKind::Term;
    std::string name;     // registry key and JSON spelling, e.g. "blinn_phong"
    std::string summary;  // one line
    std::string doc;      // longer notes: formula, POV-Ray mapping, approximations
    ParamSchema schema;
    Need needs = Need::None;
    /// Constraints between parameters that no single range can state. Returns "" when the
    /// values are fine, else "<parameter>: <what was expected>"; the loader adds the location.
    std::string (*check)(const ParamSet&) = nullptr;
};

/// A reflection-model term.
class TermPlugin {
  public:
    virtual ~TermPlugin() = default;
    virtual const PluginInfo& info() const = 0;
    virtual std::unique_ptr<ShadingTerm> create(const ParamSet& params) const = 0;
};

/// A light type.
class LightPlugin {
  public:
    virtual ~LightPlugin() = default;
    virtual const PluginInfo& info() const = 0;
    virtual std::unique_ptr<Light> create(const ParamSet& params) const = 0;
};

/// An atmospheric effect (fog).
class EffectPlugin {
  public:
    virtual ~EffectPlugin() = default;
    virtual const PluginInfo& info() const = 0;
    virtual std::unique_ptr<Atmosphere> create(const ParamSet& params) const = 0;
};

/// Base of every per-target implementation (e.g. the translator's POV-Ray emitter). The
/// materials library only stores and returns these; each target knows its own subclass.
class TargetImpl {
  public:
    virtual ~TargetImpl() = default;
};

}  // namespace specula
