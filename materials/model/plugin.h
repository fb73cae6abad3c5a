// SPDX-License-Identifier: Apache-2.0
// The plugin contract: a declaration (name, doc, typed schema, needs) plus a native factory,
// one template for every kind. Other targets (POV-Ray) attach their implementation through
// the Registry, so adding a target never edits a declaration.
#pragma once

#include <memory>
#include <string>
#include <tuple>

#include "materials/mapping/pattern.h"
#include "materials/model/needs.h"
#include "materials/model/shading.h"
#include "materials/model/shape.h"
#include "materials/params/params.h"

namespace specula {

enum class PluginKind { Term, Light, Effect, Shape, Pattern };

/// How a pattern's values become a map's input: its style (list or blend) and, for lists,
/// the number of entries it expects (2 for checker).
struct PatternTraits {
    MapStyle style = MapStyle::Blend;
    int list_entries = 0;
};
inline constexpr PluginKind kAllPluginKinds[] = {PluginKind::Term, PluginKind::Light,
                                                 PluginKind::Effect, PluginKind::Shape,
                                                 PluginKind::Pattern};

const char* to_string(PluginKind k);

/// The declaration every plugin carries. Built with designated initialisers, so each string
/// says what it is:
///   PluginInfo{.kind = PluginKind::Term, .name = "lambert", .summary = "...", ...}
struct PluginInfo {
    PluginKind kind = PluginKind::Term;
    std::string name;     // registry key and JSON spelling, e.g. "blinn_phong"
    std::string summary;  // one line
    std::string doc;      // longer notes: formula, POV-Ray mapping, approximations
    ParamSchema schema;
    /// Everything an instance may need, for the documentation.
    Need needs = Need::None;
    /// Constraints between parameters that no single range can state. Returns "" when the
    /// values are fine, else "<parameter>: <what was expected>"; the loader adds the location.
    std::string (*check)(const ParamSet&) = nullptr;
    /// What one use with these parameters needs (a mirror with kr = 0 traces nothing, a
    /// shadowless light casts no shadow rays). nullptr: always `needs`.
    Need (*needs_of)(const ParamSet&) = nullptr;

    /// Patterns only: how their values meet a map (a list of entries or a blend).
    PatternTraits pattern{};

    Need instance_needs(const ParamSet& p) const { return needs_of ? needs_of(p) : needs; }
};

/// What every plugin is: its declaration.
class Plugin {
  public:
    virtual ~Plugin() = default;
    virtual const PluginInfo& info() const = 0;
};

/// A plugin of kind K whose native implementation is a `Native`, created from validated
/// parameters (and, for some kinds, a placement).
template <PluginKind K, class Native, class... Args>
class PluginFor : public Plugin {
  public:
    static constexpr PluginKind kKind = K;
    using Product = Native;
    using Arguments = std::tuple<Args...>;
    virtual std::unique_ptr<Native> create(const ParamSet& params, Args... args) const = 0;
};

/// A reflection-model term; its number and colour inputs are read through params.input().
using TermPlugin = PluginFor<PluginKind::Term, ShadingTerm>;
using LightPlugin = PluginFor<PluginKind::Light, Light>;
/// An atmospheric effect (fog).
using EffectPlugin = PluginFor<PluginKind::Effect, Atmosphere>;
/// A shape, placed by its object's transformation composed into render space.
using ShapePlugin = PluginFor<PluginKind::Shape, Shape, const Transform&, const RenderFrame&>;
/// A pattern for bindings; PluginInfo::pattern says how its values meet a map.
using PatternPlugin = PluginFor<PluginKind::Pattern, Pattern>;

/// The plugin of kind `Base` whose native implementation is `Impl`, constructed from the
/// parameters (and the kind's extra arguments): what every built-in plugin is, so that a
/// plugin file holds its declaration and its native code and nothing else. An `Impl` with a
/// static `create(params, args...)` chooses the product itself (a cheaper class where a
/// parameter keeps its neutral value, so the common case pays nothing for the feature).
template <class Base, class Impl, class = typename Base::Arguments>
class NativePlugin;

template <class Base, class Impl, class... Args>
class NativePlugin<Base, Impl, std::tuple<Args...>> final : public Base {
  public:
    explicit NativePlugin(const PluginInfo& (*info)()) : m_info(info) {}
    const PluginInfo& info() const override { return m_info(); }
    std::unique_ptr<typename Base::Product> create(const ParamSet& p, Args... args) const override {
        if constexpr (requires { Impl::create(p, args...); })
            return Impl::create(p, args...);
        else
            return std::make_unique<Impl>(p, args...);
    }

  private:
    const PluginInfo& (*m_info)();
};

/// Base of every per-target implementation (e.g. the translator's POV-Ray emitter). The
/// materials library only stores and returns these; each target knows its own subclass.
class TargetImpl {
  public:
    virtual ~TargetImpl() = default;
};

}  // namespace specula
