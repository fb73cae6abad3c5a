// SPDX-License-Identifier: Apache-2.0
// The POV-Ray reader (importer/pov_parser.h): tokens, expressions, colours, directives and
// blocks, each against what POV-Ray does with the same text, and its messages.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"
#include "materials/model/registry.h"

namespace specula::pov {
namespace {

namespace fs = std::filesystem;

std::vector<Token> tokens(const std::string& text) {
    Lexer lx(std::make_shared<Source>(Source{"t.inc", text}));
    std::vector<Token> out;
    for (Token t = lx.next(); t.kind != Token::Kind::End; t = lx.next())
        out.push_back(t);
    return out;
}

// Parses `text` and returns the global `name`.
Value value_of(const std::string& text, const std::string& name = "X") {
    Parser p;
    p.parse_text(text, "t.inc");
    auto it = p.globals().find(name);
    if (it == p.globals().end()) throw std::logic_error(name + " not declared");
    return it->second;
}

double num(const std::string& expr) {
    return std::get<double>(value_of("#declare X = " + expr + ";"));
}

Vec vec(const std::string& expr) {
    return std::get<Vec>(value_of("#declare X = " + expr + ";"));
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

// The message of converting `#declare X = pigment { <pigment> }` to Specula.
std::string to_specula_error(const std::string& pigment) {
    try {
        to_specula("X", value_of("#declare X = pigment { " + pigment + " }"), Registry::global());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string error_of(const std::string& text) {
    try {
        Parser p;
        p.parse_text(text, "t.inc");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(PovLexer, TokensWithPositionsNestedCommentsAndEscapes) {
    const auto t =
        tokens("#declare A = 1.5e2; /* a /* nested */ comment */\n  \"x\\\"y\" .5 <= //c\n b");
    ASSERT_EQ(t.size(), 9u);
    EXPECT_EQ(t[0].kind, Token::Kind::Directive);
    EXPECT_EQ(t[0].text, "declare");
    EXPECT_EQ(t[3].number, 150);
    EXPECT_EQ(t[5].kind, Token::Kind::String);
    EXPECT_EQ(t[5].text, "x\"y");
    EXPECT_EQ(t[5].at.line, 2);
    EXPECT_EQ(t[5].at.column, 3);
    EXPECT_EQ(t[6].number, 0.5);
    EXPECT_TRUE(t[7].symbol("<="));
    EXPECT_EQ(error_of("/* open"), "t.inc:1:1: no */ closes this comment");
    EXPECT_EQ(error_of("#declare S = \"open"), "t.inc:1:14: no closing '\"' on this line");
    EXPECT_EQ(error_of("#declare S = 1 $"), "t.inc:1:16: unexpected character '$'");
}

TEST(PovExpressions, FloatsFollowPovRaysPrecedenceAndFunctions) {
    EXPECT_EQ(num("1 + 2 * 3"), 7);
    EXPECT_EQ(num("-2 * -3"), 6);
    EXPECT_EQ(num("(1 + 2) * 3"), 9);
    EXPECT_EQ(num("2 < 3"), 1);
    EXPECT_EQ(num("1 = 2 | 3 >= 3"), 1);
    EXPECT_EQ(num("!0 & 1"), 1);
    EXPECT_EQ(num("0 ? 5 : 6"), 6);
    EXPECT_EQ(num("sqrt(16) + pow(2, 3) + max(1, 4, 2) + mod(7, 3) + int(-2.5)"),
              4 + 8 + 4 + 1 - 2);
    EXPECT_NEAR(num("sin(pi / 2)"), 1, 1e-15);
    EXPECT_EQ(num("<1, 2, 3>.y"), 2);
    EXPECT_EQ(num("vlength(<3, 4, 0>)"), 5);
}

TEST(PovExpressions, VectorsPromoteFloatsAndCommasAreOptional) {
    const Vec a = vec("<1, 2, 3> * 2 + 1");
    EXPECT_EQ(a.size, 3);
    EXPECT_EQ(a.v[0], 3);
    EXPECT_EQ(a.v[2], 7);
    const Vec b = vec("< -1 0 0 >");  // woods.inc writes this
    EXPECT_EQ(b.v[0], -1);
    EXPECT_EQ(b.v[1], 0);
    const Vec c = vec("<1, 2> + <0, (2 > 1)>");  // inside <...> a '>' compares in parentheses
    EXPECT_EQ(c.size, 2);
    EXPECT_EQ(c.v[1], 3);
    const Vec d = vec("x * 2 - z");
    EXPECT_EQ(d.v[0], 2);
    EXPECT_EQ(d.v[2], -1);
}

TEST(PovColours, EveryFormGivesFiveComponentsAsPovRay) {
    const Vec a = vec("rgb <1, 0.5, 0.25>");
    EXPECT_TRUE(a.colour);
    EXPECT_EQ(a.size, 5);
    EXPECT_EQ(a.v[1], 0.5);
    EXPECT_EQ(a.v[3], 0);
    const Vec t = vec("rgbt <1, 1, 1, 0.7>");
    EXPECT_EQ(t.v[3], 0);
    EXPECT_EQ(t.v[4], 0.7);
    const Vec f = vec("rgbf <1, 1, 1, 0.7>");
    EXPECT_EQ(f.v[3], 0.7);
    const Vec ft = vec("color rgbft <0.1, 0.2, 0.3, 0.4, 0.5>");
    EXPECT_EQ(ft.v[4], 0.5);
    const Vec r = vec("color red 1 green 0.5 filter 0.25");
    EXPECT_EQ(r.v[0], 1);
    EXPECT_EQ(r.v[1], 0.5);
    EXPECT_EQ(r.v[2], 0);
    EXPECT_EQ(r.v[3], 0.25);
    const Vec g = vec("rgb 0.5");  // a float fills r, g, b
    EXPECT_EQ(g.v[2], 0.5);
    EXPECT_EQ(g.v[3], 0);
    // A colour identifier, modified, and colour arithmetic on all five components.
    const Value m = value_of(
        "#declare W = rgb 1; #declare X = color W transmit 0.5; #declare Y = W * 0.5;", "X");
    EXPECT_EQ(std::get<Vec>(m).v[4], 0.5);
    EXPECT_EQ(std::get<Vec>(value_of("#declare W = rgb 1; #declare Y = W * 0.5;", "Y")).v[0], 0.5);
    EXPECT_EQ(error_of("#declare X = srgb <1, 1, 1>;"),
              "t.inc:1:14: 'srgb' (an sRGB colour) is not supported by import");
}

TEST(PovDirectives, ConditionalsLoopsAndMacros) {
    EXPECT_EQ(num("0\n#ifdef(Nothing) + 100 #else + 1 #end"), 1);
    const std::string guarded =
        "#ifndef(G) #declare G = 1; #declare X = 2; #else #declare X = 3; #end\n"
        "#if (version < 3.1) #declare X = 4; #end";
    EXPECT_EQ(std::get<double>(value_of(guarded)), 2);
    EXPECT_EQ(std::get<double>(value_of("#version 3.5; #declare X = version;")), 3.5);
    EXPECT_EQ(std::get<double>(value_of("#declare I = 0; #declare X = 0;\n"
                                        "#while (I < 5) #declare X = X + I; #declare I = I + 1; "
                                        "#end")),
              10);
    // A macro's body stands where it is called, its parameters as locals.
    const Value in = value_of(
        "#macro Fade(D) ior 1.5 fade_distance D fade_power 1001 #end\n"
        "#declare X = interior { Fade(2 * 3) caustics 0.5 }");
    EXPECT_EQ(std::get<Interior>(in).fade_distance, 6);
    EXPECT_EQ(std::get<Interior>(in).caustics, 0.5);
    EXPECT_EQ(error_of("#declare A = 1; #undef A #declare X = A;"),
              "t.inc:1:39: undefined identifier 'A'");
    EXPECT_EQ(error_of("#if (1) #declare X = 1;"), "t.inc:1:1: no #end closes this block");
    EXPECT_EQ(error_of("#end"), "t.inc:1:1: #end without an open block in this file");
    EXPECT_EQ(error_of("#error \"stop\""), "t.inc:1:1: #error: stop");
    EXPECT_EQ(error_of("#declare I = 0; #while (1) #end"),
              "t.inc:1:17: #while ran 1000000 times (an endless loop?)");
    EXPECT_EQ(error_of("#fopen F \"x\" read"), "t.inc:1:1: #fopen is not supported by import");
    // Deprecated identifiers keep their value.
    EXPECT_EQ(std::get<double>(value_of("#declare deprecated once \"old\" X = 7;")), 7);
}

TEST(PovDirectives, IncludesSearchThePathAndNameTheMissingFile) {
    const fs::path dir =
        fs::temp_directory_path() / ("specula_pov_inc_" + std::to_string(::getpid()));
    fs::create_directories(dir / "lib");
    std::ofstream(dir / "lib" / "a.inc") << "#declare A = 4;\n";
    std::ofstream(dir / "main.pov") << "#include \"a.inc\"\n#declare X = A * 2;\n";
    ParseOptions o;
    o.include_path = {(dir / "lib").string()};
    Parser p(o);
    p.parse_file((dir / "main.pov").string());
    EXPECT_EQ(std::get<double>(p.globals().at("X")), 8);
    Parser q;
    try {
        q.parse_file((dir / "main.pov").string());
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "main.pov").string() +
                                             ":1:1: cannot find the include file \"a.inc\" "
                                             "(searched beside the including file)");
    }
    std::ofstream(dir / "self.inc") << "#include \"self.inc\"\n";
    EXPECT_NE(error_of("#include \"" + (dir / "self.inc").string() + "\"").find("nested deeper"),
              std::string::npos);
    fs::remove_all(dir);
}

TEST(PovBlocks, FinishesStartFromPovRaysDefaultsAndInherit) {
    const Finish f = std::get<Finish>(value_of(
        "#declare F = finish { ambient 0.2 phong 0.5 metallic reflection { 0.1, 0.5 fresnel on "
        "falloff 2 } }\n#declare X = finish { F diffuse albedo 0.7, 0.2 roughness 0.01 }"));
    EXPECT_EQ(f.ambient[1], 0.2);
    EXPECT_EQ(f.phong, 0.5);
    EXPECT_EQ(f.metallic, 1);
    EXPECT_EQ(f.reflection.min[0], 0.1);
    EXPECT_EQ(f.reflection.max[0], 0.5);
    EXPECT_TRUE(f.reflection.fresnel);
    EXPECT_EQ(f.reflection.falloff, 2);
    EXPECT_EQ(f.diffuse, 0.7);
    EXPECT_TRUE(f.diffuse_albedo);
    EXPECT_EQ(f.diffuse_back, 0.2);
    EXPECT_EQ(f.roughness, 0.01);
    EXPECT_EQ(f.phong_size, 40);  // POV-Ray's default
    // Fresnel with one colour reflects nothing facing the viewer.
    const Finish g =
        std::get<Finish>(value_of("#declare X = finish { reflection { 0.6 fresnel } }"));
    EXPECT_EQ(g.reflection.min[0], 0);
    EXPECT_EQ(g.reflection.max[0], 0.6);
    const Finish i = std::get<Finish>(
        value_of("#declare X = finish { irid { 0.3 thickness 0.2 turbulence 0.1 } }"));
    EXPECT_EQ(i.irid, 0.3);
    EXPECT_EQ(i.irid_thickness, 0.2);
    EXPECT_EQ(i.irid_turbulence, 0.1);
    EXPECT_EQ(error_of("#declare X = finish { phong }"),
              "t.inc:1:29: expected an expression, got '}'");
    // A finish block in a texture modifies the texture's finish, as POV-Ray's Parse_Finish
    // does: stones1.inc's T_Stone6 keeps T_Grnt19's crand under its own phong.
    const Texture t =
        std::get<Texture>(value_of("#declare T = texture { finish { crand 0.02 ambient 0.3 } }\n"
                                   "#declare X = texture { T finish { phong 1 phong_size 90 } }"));
    EXPECT_EQ(t.layers[0].finish->crand, 0.02);
    EXPECT_EQ(t.layers[0].finish->ambient[0], 0.3);
    EXPECT_EQ(t.layers[0].finish->phong, 1);
    // A finish identifier first replaces it.
    const Texture u =
        std::get<Texture>(value_of("#declare F = finish { phong 0.5 }\n"
                                   "#declare T = texture { finish { crand 0.02 } }\n"
                                   "#declare X = texture { T finish { F diffuse 0.3 } }"));
    EXPECT_EQ(u.layers[0].finish->crand, 0);
    EXPECT_EQ(u.layers[0].finish->phong, 0.5);
    EXPECT_EQ(u.layers[0].finish->diffuse, 0.3);
}

TEST(PovBlocks, PigmentsPatternsMapsTexturesAndMaterials) {
    const Pigment p = std::get<Pigment>(value_of(
        "#declare X = pigment { granite turbulence <0.1, 0.2, 0.3> octaves 4 scale 2 sine_wave\n"
        " color_map { [0, 0.5 rgb 0 rgb 1] [0.5 rgbt <1, 0, 0, 0.5>] } }"));
    ASSERT_TRUE(p.pattern);
    EXPECT_EQ(p.pattern->name, "granite");
    EXPECT_EQ(p.pattern->numbers.at("turbulence").v[1], 0.2);
    EXPECT_EQ(p.pattern->numbers.at("octaves").v[0], 4);
    EXPECT_EQ(p.pattern->wave, "sine");
    ASSERT_EQ(p.pattern->map.size(), 3u);  // the range entry is two
    EXPECT_EQ(p.pattern->map[1].value, 0.5);
    EXPECT_EQ(p.pattern->map[2].colour[4], 0.5);
    ASSERT_EQ(p.pattern->transform.size(), 1u);
    const Pigment c = std::get<Pigment>(value_of("#declare X = pigment { checker rgb 1, rgb 0 }"));
    ASSERT_TRUE(c.pattern);
    EXPECT_TRUE(c.pattern->list);
    EXPECT_EQ(c.pattern->map.size(), 2u);
    const Texture t = std::get<Texture>(
        value_of("#declare X = texture { pigment { rgb 1 } } texture { finish { phong 1 } }"));
    EXPECT_EQ(t.layers.size(), 2u);
    const Material m = std::get<Material>(
        value_of("#declare T = texture { pigment { rgbf <1, 1, 1, 0.9> } }\n"
                 "#declare X = material { texture { T } interior { ior 1.5 dispersion 1.02 } }"));
    ASSERT_TRUE(m.texture && m.interior);
    EXPECT_EQ(m.interior->ior, 1.5);
    EXPECT_EQ(m.texture->layers[0].pigment->colour[3], 0.9);
    EXPECT_EQ(error_of("#declare X = pigment { function { x } }"),
              "t.inc:1:24: the pigment 'function' is not supported by import");
    EXPECT_EQ(error_of("#declare X = pigment { Nothing }"),
              "t.inc:1:24: undefined identifier 'Nothing' (expected a colour)");
    EXPECT_EQ(error_of("rainbow { }"),
              "t.inc:1:1: the scene item 'rainbow' is not supported by import");
}

// A normal block becomes the material's "normal" on POV-Ray's method: its pattern (bozo and
// spotted as the noise plugin), amount, accuracy, slope_map and transforms after the pattern's
// own; a slope_map on a pattern whose normal POV-Ray computes by its own function is dropped,
// as POV-Ray ignores it.
TEST(PovBlocks, NormalsImportOnPovRaysMethod) {
    const Registry& reg = Registry::global();
    const auto normal_of = [&](const std::string& block) {
        const Value v = value_of("#declare X = texture { pigment { rgb 1 } " + block + " }");
        return to_specula("X", v, reg).at("X").at("normal");
    };
    const nlohmann::json w = normal_of("normal { ripples 0.75 frequency 10 } scale 2");
    EXPECT_EQ(w.at("pattern"), "ripples");
    EXPECT_EQ(w.at("method"), "povray");
    EXPECT_EQ(w.at("bump_size"), 0.75);
    EXPECT_EQ(w.at("frequency"), 10.0);
    ASSERT_EQ(w.at("transform").size(), 1u);
    const nlohmann::json b = normal_of("normal { bumps -0.5 scale <1, 0.001, 0.001> }");
    EXPECT_EQ(b.at("pattern"), "bumps");
    EXPECT_EQ(b.at("bump_size"), -0.5);
    const nlohmann::json s = normal_of(
        "normal { bozo bump_size 0.3 slope_map { [0 <0, 1>] [1, <1, 0>] } accuracy 0.01 }");
    EXPECT_EQ(s.at("pattern"), "noise");
    EXPECT_EQ(s.at("noise"), "povray");
    EXPECT_EQ(s.at("step"), 0.01);
    EXPECT_EQ(s.at("slope_map"), nlohmann::json::parse("[[0, [0, 1]], [1, [1, 0]]]"));
    EXPECT_FALSE(normal_of("normal { dents 0.4 slope_map { [0 <0, 1>] } }").contains("slope_map"));
    EXPECT_EQ(error_of("#declare X = normal { granite slope_map { } }"),
              "t.inc:1:31: a slope map needs at least one entry");
}

// A pigment_map, and a list pattern's pigments: each entry that is a pattern becomes a pattern
// object in the map, placed in object space (its steps, then its enclosing pattern's); solid
// entries stay colours. POV-Ray reads the entries at the turbulent point of a turbulent
// pattern but marble and wood, which import refuses.
TEST(PovBlocks, PigmentMapsImportAsPatternEntries) {
    const Registry& reg = Registry::global();
    const auto colour_of = [&](const std::string& pigment) {
        return to_specula("X", value_of("#declare X = pigment { " + pigment + " }"), reg)
            .at("X")
            .at("color");
    };
    const nlohmann::json g = colour_of(
        "gradient y pigment_map { [0 rgb <1, 0, 0>] [1 checker rgb 0, rgb 1 scale 0.25] } "
        "scale 2");
    EXPECT_EQ(g.at("pattern"), "gradient");
    ASSERT_EQ(g.at("map").size(), 2u);
    EXPECT_EQ(g.at("map")[0], nlohmann::json::parse("[0.0, [1.0, 0.0, 0.0]]"));
    const nlohmann::json& sub = g.at("map")[1][1];
    EXPECT_EQ(sub.at("pattern"), "checker");
    EXPECT_EQ(sub.at("transform"),
              nlohmann::json::parse(R"([{"scale": [0.25, 0.25, 0.25]}, {"scale": [2, 2, 2]}])"));
    const nlohmann::json c =
        colour_of("checker pigment { rgb <0, 0, 1> }, pigment { granite scale 0.5 } scale 3");
    EXPECT_EQ(c.at("map")[0], nlohmann::json::parse("[0.0, 0.0, 1.0]"));
    EXPECT_EQ(c.at("map")[1].at("pattern"), "granite");
    EXPECT_EQ(c.at("map")[1].at("transform").size(), 2u);
    // An identifier's pigment as an entry, and filter that differs between entries.
    const nlohmann::json t = to_specula("X",
                                        value_of("#declare P = pigment { rgbf <1, 1, 1, 0.5> }\n"
                                                 "#declare X = texture { pigment { onion "
                                                 "pigment_map { [0 rgb 0] [1 P] } } }"),
                                        reg)
                                 .at("X");
    EXPECT_EQ(t.at("transparent").at("filter").at("map"),
              nlohmann::json::parse("[[0.0, 0.0], [1.0, 0.5]]"));
    EXPECT_TRUE(contains(to_specula_error("gradient y turbulence 0.5 pigment_map { [0 rgb 0] [1 "
                                          "checker] }"),
                         "a pattern in the map of a turbulent pattern is not supported by import"));
    // An average's entries: weights, 1 where left out.
    const nlohmann::json a = colour_of("average pigment_map { [2 rgb 1] [granite] }");
    EXPECT_EQ(a.at("pattern"), "average");
    EXPECT_EQ(a.at("map")[0], nlohmann::json::parse("[2.0, [1.0, 1.0, 1.0]]"));
    EXPECT_EQ(a.at("map")[1][0], 1.0);
    EXPECT_EQ(a.at("map")[1][1].at("pattern"), "granite");
    EXPECT_EQ(error_of("#declare X = pigment { gradient y pigment_map { } }"),
              "t.inc:1:35: a pigment_map needs at least one entry");
}

// A normal_map, and a list pattern's normals: each entry a normal of its own, placed after the
// enclosing pattern's steps; the pattern's own amount is then unused.
TEST(PovBlocks, NormalMapsImportAsNormalEntries) {
    const Registry& reg = Registry::global();
    const auto normal_of = [&](const std::string& block) {
        const Value v = value_of("#declare X = texture { pigment { rgb 1 } " + block + " }");
        return to_specula("X", v, reg).at("X").at("normal");
    };
    const nlohmann::json g = normal_of(
        "normal { gradient y 0.7 normal_map { [0.2 bumps 0.8 scale 0.1] [0.8, dents 0.4] } "
        "scale 2 }");
    EXPECT_EQ(g.at("pattern"), "gradient");
    EXPECT_FALSE(g.contains("bump_size"));
    ASSERT_EQ(g.at("normal_map").size(), 2u);
    EXPECT_EQ(g.at("normal_map")[0][0], double(0.2f));
    EXPECT_EQ(g.at("normal_map")[0][1].at("pattern"), "bumps");
    EXPECT_EQ(g.at("normal_map")[0][1].at("bump_size"), 0.8);
    EXPECT_EQ(g.at("normal_map")[0][1].at("transform").size(), 2u);
    EXPECT_EQ(g.at("normal_map")[1][1].at("pattern"), "dents");
    const nlohmann::json c =
        normal_of("normal { checker normal { bumps 0.3 }, normal { ripples 0.5 } scale 0.5 }");
    EXPECT_EQ(c.at("pattern"), "checker");
    ASSERT_EQ(c.at("normal_map").size(), 2u);
    EXPECT_EQ(c.at("normal_map")[1].at("pattern"), "ripples");
    EXPECT_EQ(error_of("#declare X = normal { gradient x normal_map { } }"),
              "t.inc:1:34: a normal_map needs at least one entry");
}

// A pigment or normal block after a texture identifier modifies the texture's own, as POV-Ray's
// Parse_Pigment and Parse_Tnormal do, and a transformation moves what the texture holds when
// it is read.
TEST(PovBlocks, PigmentsAndNormalsModifyTheTexturesOwn) {
    const std::string base =
        "#declare T = texture { pigment { wood color_map { [0 rgb 1] [1 rgb 0] } scale 0.5 "
        "turbulence 0.1 } normal { bumps 0.6 scale 0.2 } }\n";
    const auto layer = [&](const std::string& x) {
        return std::get<Texture>(value_of(base + "#declare X = texture { " + x + " }")).layers[0];
    };
    // Modifiers add to the pigment's own: its scale, then the new rotate.
    const TextureLayer a = layer("T pigment { rotate y*30 }");
    ASSERT_TRUE(a.pigment && a.pigment->pattern);
    EXPECT_EQ(a.pigment->pattern->name, "wood");
    ASSERT_EQ(a.pigment->pattern->transform.size(), 2u);
    EXPECT_EQ(a.pigment->pattern->transform[0].kind, Step::Kind::Scale);
    EXPECT_EQ(a.pigment->pattern->transform[1].kind, Step::Kind::Rotate);
    EXPECT_EQ(a.pigment->pattern->map.size(), 2u);
    EXPECT_EQ(a.normal->pattern.name, "bumps");
    // The texture's translate moves the pigment and normal it holds, then the pigment's own
    // scale comes after it; the layer keeps no step of its own.
    const TextureLayer b = layer("T translate x pigment { scale 2 } normal { 0.3 }");
    EXPECT_TRUE(b.transform.empty());
    ASSERT_EQ(b.pigment->pattern->transform.size(), 3u);
    EXPECT_EQ(b.pigment->pattern->transform[1].kind, Step::Kind::Translate);
    EXPECT_EQ(b.pigment->pattern->transform[2].kind, Step::Kind::Scale);
    ASSERT_EQ(b.normal->pattern.transform.size(), 2u);
    EXPECT_EQ(b.normal->bump_size, 0.3);
    // A pattern keyword retypes: the map, turbulence and steps stay, wood's triangle wave
    // stays with them, the bumps' scale and amount stay under dents.
    const TextureLayer c = layer("T pigment { bozo } normal { dents }");
    EXPECT_EQ(c.pigment->pattern->name, "bozo");
    EXPECT_EQ(c.pigment->pattern->wave, "triangle");
    EXPECT_EQ(c.pigment->pattern->map.size(), 2u);
    EXPECT_TRUE(c.pigment->pattern->numbers.count("turbulence"));
    EXPECT_EQ(c.pigment->pattern->transform.size(), 1u);
    EXPECT_EQ(c.normal->pattern.name, "dents");
    EXPECT_EQ(c.normal->bump_size, 0.6);
    EXPECT_EQ(c.normal->pattern.transform.size(), 1u);
    // A colour makes the pigment solid; the normal stays.
    const TextureLayer d = layer("T pigment { rgb <0.1, 0.2, 0.3> }");
    EXPECT_FALSE(d.pigment->pattern);
    EXPECT_EQ(d.pigment->colour[2], 0.3);
    EXPECT_EQ(d.normal->pattern.name, "bumps");
    // A normal block in a texture of its own after a transformation is not moved by it.
    const TextureLayer e = layer("pigment { bozo } scale 3 normal { bumps 0.4 }");
    EXPECT_TRUE(e.transform.empty());
    EXPECT_EQ(e.pigment->pattern->transform.size(), 1u);
    EXPECT_TRUE(e.normal->pattern.transform.empty());
    // An identifier's amount follows it; an identifier first still replaces the whole block.
    const Normal n = std::get<Normal>(
        value_of("#declare N = normal { dents 0.2 }\n#declare X = normal { N 0.9 scale 2 }"));
    EXPECT_EQ(n.pattern.name, "dents");
    EXPECT_EQ(n.bump_size, 0.9);
    EXPECT_TRUE(contains(error_of("#declare P = pigment { checker rgb 1, rgb 0 }\n"
                                  "#declare X = pigment { P bozo }"),
                         "t.inc:2:26: a pattern retyping the list pattern 'checker'"));
}

// The standard library: every file reads, and its material items are POV-Ray's 487.
TEST(PovStandardLibrary, EveryFileReadsWithItsMaterialItems) {
    const std::string dir = povray_include_dir();
    if (dir.empty()) GTEST_SKIP() << "POV-Ray's include files are not installed";
    const std::pair<const char*, int> files[] = {
        {"finish.inc", 8}, {"metals.inc", 105},   {"golds.inc", 55},
        {"glass.inc", 18}, {"glass_old.inc", 18}, {"textures.inc", 107},
        {"woods.inc", 73}, {"stones1.inc", 83},   {"stones2.inc", 20}};
    int total = 0;
    for (const auto& [name, expected] : files) {
        ParseOptions o;
        o.include_path = {dir};
        Parser p(o);
        p.parse_text("#include \"colors.inc\"\n", "header");  // stones*.inc expect it
        const std::string path = (fs::path(dir) / name).string();
        p.parse_file(path);
        int items = 0;
        for (const Declared& d : p.declared())
            if (d.at.source->name == path && is_material_item(p.globals().at(d.name))) ++items;
        EXPECT_EQ(items, expected) << name;
        total += items;
    }
    EXPECT_EQ(total, 487);
}

}  // namespace
}  // namespace specula::pov
