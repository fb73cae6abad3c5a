// SPDX-License-Identifier: Apache-2.0
// The POV-Ray implementation of a plugin: a template plus an optional function deriving the
// values POV-Ray needs that are not plain parameters (e.g. roughness = 1/ns). Built-in plugins
// get theirs from their template and their own file beside it (translator/pov_derive.h);
// external plugins attach one to the Registry under target "povray".
#pragma once

#include <functional>
#include <string>

#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "translator/conventions.h"
#include "translator/declarations.h"
#include "translator/templates.h"

namespace specula {

inline constexpr const char* kPovrayTarget = "povray";

/// An image the scene declares in a colour space POV-Ray cannot decode (or a Radiance HDR
/// file, which POV-Ray decodes differently, docs/povray-semantics.md 9.3): the exported scene reads
/// `target`, a linear copy in the working space that the caller writes (imaging/texture_cache.h:
/// write_working_copy) before POV-Ray runs.
struct PovTextureBake {
    std::string source, colorspace, target;
    std::string where;  // the image pattern's binding, "scene.json: /materials/m/color"
};

/// An image the exported scene names as it is: `format` is the keyword the SDL reads it with.
/// The caller opens it before POV-Ray runs (validation/pov_bakes.h: check_pov_images), since
/// POV-Ray itself would fail on a file that is missing, corrupt or of another format.
struct PovImageFile {
    std::string file, colorspace, format;
    std::string where;  // the image pattern's binding, "scene.json: /materials/m/color"
};

struct PovContext {
    const Scene& scene;
    Bounds bounds;
    std::string where;  // "scene.json: /lights/2", for messages of emitters that refuse
    /// Where emitters put SDL the scene needs once (the writer's sink); nullptr outside a
    /// whole-scene export, where an emitter that needs one refuses (require_declaration).
    PovDeclarations* declarations = nullptr;
    /// Where baked textures go (the .pov's folder), and the list they are added to; without
    /// them an emitter that needs a bake refuses, naming the texture.
    std::string bake_dir;
    std::vector<PovTextureBake>* bakes = nullptr;
    /// Where the images the SDL names directly are listed, when the caller checks them.
    std::vector<PovImageFile>* images = nullptr;
    /// The registry the scene is exported with, and the index of the object being written
    /// (-1 outside an object): a Gouraud mesh evaluates its material at its vertices.
    const Registry* registry = &Registry::global();
    int object = -1;
};

/// Requires scene-level `text` under `key` through ctx.declarations; std::logic_error naming
/// ctx.where when the context has no sink.
void require_declaration(const PovContext& ctx, const std::string& key, const std::string& text);

class PovImpl final : public TargetImpl {
  public:
    using Derive = std::function<void(const ParamSet&, const PovContext&, TemplateArgs&)>;

    /// `name` labels errors; `text` is the template. Every parameter becomes an argument of
    /// the same name (numbers as numbers, colours as <r, g, b>, vectors converted to POV-Ray
    /// coordinates, flags as true/false, strings quoted, enumerations as their bare choice)
    /// unless `derive` erases or replaces it. Inputs bound to patterns never reach a template:
    /// the writer expands them into pattern blocks first.
    PovImpl(std::string name, std::string text, Derive derive = {})
        : m_name(std::move(name)), m_text(std::move(text)), m_derive(std::move(derive)) {}

    /// A term that also writes into the pigment (after every colour of it: transparent's
    /// `filter f transmit t`) has a second template for that part.
    PovImpl& with_pigment(std::string text) {
        m_pigment = std::move(text);
        return *this;
    }

    /// The template filled from the parameters, `derive`, and the writer's own `extra`
    /// arguments (a shape's {{modifiers}}).
    std::string emit(const PluginInfo& info, const ParamSet& params, const PovContext& ctx,
                     const TemplateArgs& extra = {}) const;

    /// A term's two parts: its finish lines and what it adds after each pigment colour ("" for
    /// most); every value must be used by one of the two templates.
    struct TermParts {
        std::string finish, pigment;
    };
    TermParts emit_term(const PluginInfo& info, const ParamSet& params,
                        const PovContext& ctx) const;

  private:
    void fill_args(const PluginInfo& info, const ParamSet& params, TemplateArgs& args) const;

    TemplateArgs args_for(const PluginInfo& info, const ParamSet& params, const PovContext& ctx,
                          const TemplateArgs& extra) const;

    std::string m_name, m_text, m_pigment;
    Derive m_derive;
};

/// The POV-Ray implementation for a plugin: the registry's, else the built-in one; nullptr if
/// the plugin has none (the translator then refuses the scene, never drops the plugin).
const PovImpl* find_pov_impl(const Registry& reg, PluginKind kind, const std::string& name);

/// A plugin's declaration with its POV-Ray implementation.
struct PovPlugin {
    const PluginInfo& info;
    const PovImpl& impl;
};
/// Both, or the refusal every writer gives: InputError "<where>: <kind> '<name>' has no
/// POV-Ray equivalent, so this scene cannot be exported".
PovPlugin require_pov_plugin(const Registry& reg, PluginKind kind, const std::string& name,
                             const std::string& where);

}  // namespace specula
