// SPDX-License-Identifier: Apache-2.0
// A reader of POV-Ray 3.7's scene language for what material libraries and scenes use:
// the directives (#include on a search path, #declare, #local, #undef, #if/#ifdef/#ifndef/
// #else/#end, #while, #version, #macro and its calls, #debug, #warning, #error), POV-Ray's
// expressions (floats, vectors, colours in every form, strings, its operators and functions),
// and the material blocks (finish, pigment, normal, texture, interior, material, colour map).
// Directives act at the token level, as in POV-Ray: a macro call or an #if may stand anywhere
// a token may. Anything else stops with "file:line:column: <construct> is not supported by
// import".
//
// The language follows POV-Ray's documentation and its parser's observable behaviour; the
// meaning of each block is POV-Ray's (docs/povray-semantics.md), converted to Specula's model
// by importer/pov_to_specula.h.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "importer/pov_lexer.h"
#include "importer/pov_value.h"

namespace specula::pov {

struct ParseOptions {
    /// Folders searched for #include after the including file's own folder, in order
    /// (POV-Ray's Library_Path; the command line adds POV-Ray's include folder last).
    std::vector<std::string> include_path;
    /// Receives #debug and #warning text (default: dropped).
    std::function<void(const std::string&)> message;
    /// What `image_width` and `image_height` read (POV-Ray's +W and +H).
    int image_width = 320, image_height = 240;
};

/// A name declared at the top level, in declaration order, with where it was declared.
struct Declared {
    std::string name;
    Position at;
};

/// POV-Ray's own include folder: $SPECULA_POVRAY_INCLUDE when set, else the one found when
/// Specula was built (Debian's povray-includes), else "".
std::string povray_include_dir();

class Parser {
  public:
    explicit Parser(ParseOptions opts = {});
    ~Parser();

    /// Reads a file (or a text, named `name` in messages) to its end. Throws SyntaxError.
    void parse_file(const std::string& path);
    void parse_text(const std::string& text, const std::string& name);

    /// The global identifiers after parsing.
    const std::map<std::string, Value>& globals() const { return m_globals; }
    /// The scene items read: camera, lights, objects, global settings, background, fog.
    const SceneItems& scene() const { return m_scene; }
    /// The identifiers declared in the files parsed, in order (those #undef'd left out), with
    /// the file each came from.
    std::vector<Declared> declared() const;

  private:
    struct Frame;
    struct Block;

    // The token stream (importer/pov_parser.cpp): directives and macro calls are handled here.
    Token next();
    const Token& peek();
    void unget(Token t);
    Token raw();
    bool expand(const Token& t, bool defining);
    void loop(const Token& t, std::size_t resume, int line, int column, long iterations);
    void push_file(const std::string& path, const Position& from);
    /// Where POV-Ray looks for a file named at `from`, in order.
    std::vector<std::filesystem::path> search(const std::string& name, const Position& from) const;
    void directive(const Token& t);
    void skip_branch(const Token& from, bool to_else);
    void call_macro(const Token& name, const Macro& m);
    void declare(const Token& t, bool local);
    const Value* lookup(const std::string& name) const;
    bool is_defined(const std::string& name) const;
    [[noreturn]] void unsupported(const Token& t, const std::string& what) const;
    [[noreturn]] void expected(const Token& t, const std::string& what) const;
    Token expect_symbol(const char* s);
    void expect_open(const char* block);

    // Expressions (importer/pov_expr.cpp).
    Value expression();
    Value conditional();
    Value logical_or();
    Value logical_and();
    Value comparison();
    Value additive();
    Value multiplicative();
    Value unary();
    Value postfix();
    Value primary();
    Value function_call(const Token& name);
    Value colour_expression(const Token* first);
    double number();
    Vec vector(int size);
    std::vector<SlopeEntry> slope_map(const Token& k);
    std::array<double, 5> colour();
    std::string string();
    bool starts_value(const Token& t) const;
    bool starts_float(const Token& t) const;
    bool starts_colour(const Token& t) const;

    /// When `t` names a declared T, copies it into `out`: a block may start from an
    /// identifier of its kind (`finish { F_MetalA phong 0.3 }`).
    template <class T>
    bool copy_identifier(const Token& t, T& out) const {
        if (t.kind != Token::Kind::Identifier) return false;
        const Value* v = lookup(t.text);
        if (!v || !std::holds_alternative<T>(*v)) return false;
        out = std::get<T>(*v);
        return true;
    }

    // Blocks (importer/pov_blocks.cpp).
    Value block_value(const Token& keyword);
    bool block_keyword(const Token& t) const;
    Finish finish(const Token& keyword, const Finish* base = nullptr);
    void reflection(Finish& f);
    /// A pigment block; with `base`, it modifies that pigment (a texture's, as POV-Ray's
    /// Parse_Pigment does): its modifiers add to the base's, a pattern keyword retypes it.
    Pigment pigment(const Token& keyword, const Pigment* base = nullptr);
    /// A pigment's inside up to the symbol `close` (`}` of a block, `]` of a map entry).
    Pigment pigment_body(const Token& at, const char* close, const Pigment* base = nullptr);
    /// A pattern keyword and its own arguments (gradient's direction, a spiral's arms), as a
    /// new pattern or, with `base`, as the base retyped (pattern_start in pov_pigment_blocks).
    Pattern pattern_start(const Token& keyword, const Pattern* base);
    /// A pigment_map's [value PIGMENT_BODY] entries (a list pattern's pigments are read where
    /// the pattern is).
    void pigment_map(Pattern& p, const Token& keyword);
    void blend_entries(const Token& keyword, const char* map, bool average,
                       const std::function<void(double, const Token&)>& entry);
    /// A normal's inside up to the symbol `close`; `base` as for pigment_body.
    Normal normal_body(const Token& at, const char* close, const Normal* base = nullptr);
    void normal_map(Normal& n, const Token& keyword);
    bool pattern_modifier(Pattern& p, const Token& t);
    /// `warp { turbulence V [octaves n] [omega w] [lambda l] }` after its keyword `k`, as a
    /// step; the other warps are refused as unsupported.
    Step turbulence_warp(const Token& k);
    bool transform_step(std::vector<Step>& steps, const Token& t);
    /// The declared transform t names, or null.
    const Transformation* declared_transform(const Token& t) const {
        if (t.kind != Token::Kind::Identifier) return nullptr;
        const Value* v = lookup(t.text);
        return v ? std::get_if<Transformation>(v) : nullptr;
    }
    ColourMap colour_map(const Token& keyword);
    Normal normal(const Token& keyword, const Normal* base = nullptr);
    Interior interior(const Token& keyword);
    Texture texture(const Token& keyword);
    Texture texture_body(const Token& keyword, const char* close);
    void texture_pattern(TextureLayer& layer, const Token& name);
    void texture_map(TextureLayer& layer, const Token& keyword);
    Material material(const Token& keyword);

    // Scene items (importer/pov_scene_blocks.cpp).
    bool object_keyword(const Token& t) const;
    bool scene_item(const Token& t);
    Object object(const Token& keyword);
    void object_modifier(Object& o, const Token& t);
    Camera camera(const Token& keyword);
    Light light_source(const Token& keyword);
    void global_settings(const Token& keyword);
    Fog fog(const Token& keyword);
    Vec3 vec3();

    // Images (importer/pov_image_blocks.cpp).
    Pattern image_map(const Token& keyword, Normal* bump);
    std::string image_file(const std::string& name, const Position& from) const;
    SkySphere sky_sphere(const Token& keyword);

    // Meshes (importer/pov_mesh_block.cpp).
    std::shared_ptr<const Mesh2> mesh2();

    ParseOptions m_opts;
    SceneItems m_scene;
    std::map<std::string, Value> m_globals;
    std::vector<Declared> m_declared;
    std::vector<std::unique_ptr<Frame>> m_frames;
    std::vector<Token> m_pending;  // tokens put back, last first
    double m_version = 3.7;
    int m_in_vector = 0;     // inside <...>, where '>' closes the vector
    int m_depth = 0;         // nesting of includes and macro calls, bounded
    long long m_tokens = 0;  // tokens read, bounded
};

/// Moves the patterns of a layer's pigment and normal by `steps`, as POV-Ray transforms a
/// texture's pigment and normal when the transformation is read: a pigment or normal block
/// read later is not moved by it (pov_texture_blocks.cpp).
void settle_steps(TextureLayer& layer, const std::vector<Step>& steps);

}  // namespace specula::pov
