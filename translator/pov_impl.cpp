// SPDX-License-Identifier: Apache-2.0
#include "translator/pov_impl.h"

#include <stdexcept>

#include "imaging/error.h"
#include "materials/model/registry.h"
#include "translator/sdl.h"

namespace specula {

void require_declaration(const PovContext& ctx, const std::string& key, const std::string& text) {
    if (!ctx.declarations)
        throw std::logic_error(ctx.where + ": '" + key +
                               "' must be declared once per scene, but this emission has no "
                               "scene to declare it in (export the whole scene)");
    ctx.declarations->require(key, text);
}

TemplateArgs PovImpl::args_for(const PluginInfo& info, const ParamSet& params,
                               const PovContext& ctx, const TemplateArgs& extra) const {
    TemplateArgs args = extra;
    try {
        fill_args(info, params, args);
        if (m_derive) m_derive(params, ctx, args);
    } catch (const InputError& e) {
        const std::string what = e.what();
        // Messages that already name their place (the derivations' own) pass through as they are.
        if (what.rfind(ctx.where, 0) == 0) throw;
        throw InputError(ctx.where + ": " + what);
    }
    return args;
}

std::string PovImpl::emit(const PluginInfo& info, const ParamSet& params, const PovContext& ctx,
                          const TemplateArgs& extra) const {
    return render_template(m_text, args_for(info, params, ctx, extra), m_name);
}

PovImpl::TermParts PovImpl::emit_term(const PluginInfo& info, const ParamSet& params,
                                      const PovContext& ctx) const {
    if (m_pigment.empty()) return {emit(info, params, ctx), ""};
    const TemplateArgs args = args_for(info, params, ctx, {});
    std::set<std::string> used;
    TermParts parts{render_template(m_text, args, m_name, &used),
                    render_template(m_pigment, args, m_name + " (pigment part)", &used)};
    for (const auto& [k, v] : args)
        if (!used.count(k))
            throw std::logic_error(m_name + ": value '" + k + "' is used by neither template");
    return parts;
}

void PovImpl::fill_args(const PluginInfo& info, const ParamSet& params, TemplateArgs& args) const {
    for (const ParamSpec& spec : info.schema.specs()) {
        if (!params.has(spec.name)) continue;  // an optional parameter the scene left out
        const ParamValue& v = params.value(spec.name);
        if (std::holds_alternative<BindingPtr>(v))
            throw std::logic_error(m_name + ": parameter '" + spec.name +
                                   "' is bound to a pattern; the writer must expand it first");
        switch (spec.type) {
            case ParamType::String:
                args[spec.name] = sdl_string(std::get<std::string>(v), spec.name);
                break;
            case ParamType::Enum:
                args[spec.name] = std::get<std::string>(v);
                break;
            case ParamType::Number:
            case ParamType::Integer:
                args[spec.name] = sdl_number(std::get<double>(v));
                break;
            case ParamType::Bool:
                args[spec.name] = std::get<bool>(v) ? "true" : "false";
                break;
            case ParamType::Color:
                args[spec.name] = sdl_vector(std::get<glm::dvec3>(v));
                break;
            case ParamType::Vector:
                args[spec.name] = sdl_vector(to_pov(std::get<glm::dvec3>(v)));
                break;
        }
    }
}

const PovImpl* builtin_pov_impl(PluginKind kind, const std::string& name);  // builtin_impls.cpp

PovPlugin require_pov_plugin(const Registry& reg, PluginKind kind, const std::string& name,
                             const std::string& where) {
    const PluginInfo* info = reg.find_info(kind, name);
    const PovImpl* impl = info ? find_pov_impl(reg, kind, name) : nullptr;
    if (!impl)
        throw InputError(where + ": " + to_string(kind) + " '" + name +
                         "' has no POV-Ray equivalent, so this scene cannot be exported");
    return {*info, *impl};
}

const PovImpl* find_pov_impl(const Registry& reg, PluginKind kind, const std::string& name) {
    if (const TargetImpl* t = reg.find_target_impl(kPovrayTarget, kind, name))
        if (const auto* p = dynamic_cast<const PovImpl*>(t)) return p;
    return builtin_pov_impl(kind, name);
}

}  // namespace specula
