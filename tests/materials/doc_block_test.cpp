// SPDX-License-Identifier: Apache-2.0
// The doc block at the top of every built-in plugin file agrees with the plugin's schema, so
// the two cannot drift: each schema parameter is documented exactly once, with its type and
// default, and the table names nothing the schema lacks.
//
// The grammar of a block (materials/plugins/<kind>/<stem>.cpp):
//   - the first /** ... */ comment of the file; its first line reads "Plugin `<name>` (<kind>)",
//     and the file lies in the folder <kind>s;
//   - at most one table whose header is | parameter | type | default | range | doc |, then a
//     separator row, then one row per line (every row has those five cells);
//   - a plugin without parameters has a line starting with "No parameters" (and no rows), or a
//     table with no rows.
// A row's parameter cell is a comma-separated list of names, each optionally in backticks,
// where "atten_a0..a2" (or "atten_a0..2") stands for atten_a0, atten_a1, atten_a2. The type
// (to_string(ParamType), or "bool" for a boolean, or "point" for a vector that is a position)
// applies to every name. The default is one value for all names or one per name, separated by
// commas outside brackets ("1, 0, 0"); values compare with describe(default) up to formatting
// (backticks, quotes, spaces, the spelling of a number). The range column is free text.
// A reference row leaves type, default and range empty and says "as `<plugin>`" in its doc
// cell: its names are documented by that plugin of the same kind, which must declare them
// with the same type and default ("| color, shadows, atten_a0..a2 | | | | as `point` |").
#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "materials/model/registry.h"
#include "support/registry.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::string without_backticks(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
    return trim(s);
}

// Splits at commas outside brackets.
std::vector<std::string> split_top_level(const std::string& s) {
    std::vector<std::string> out(1);
    int depth = 0;
    for (char c : s) {
        if (c == '[' || c == '(') ++depth;
        if (c == ']' || c == ')') --depth;
        if (c == ',' && depth == 0) {
            out.emplace_back();
            continue;
        }
        out.back() += c;
    }
    for (std::string& p : out)
        p = trim(p);
    return out;
}

// One line of the doc block, without its leading " * ", with its 1-based line in the file.
struct Line {
    int number = 0;
    std::string text;
};

struct DocBlock {
    std::string file;        // as shown in messages, relative to the source root
    std::string name, kind;  // from "Plugin `name` (kind)"
    int first_line = 0;      // the line that says so
    std::vector<Line> lines;
};

// The first /** ... */ block of `source`; nullopt with `why` set when there is none or its
// first line does not name a plugin.
std::optional<DocBlock> read_doc_block(const std::string& file, const std::string& source,
                                       std::string& why) {
    std::istringstream in(source);
    std::string raw;
    DocBlock b;
    b.file = file;
    bool open = false, closed = false;
    for (int n = 1; std::getline(in, raw); ++n) {
        std::string t = trim(raw);
        if (!open) {
            if (t.rfind("/**", 0) != 0) continue;
            open = true;
            b.first_line = n;
            t = trim(t.substr(3));
        }
        const std::size_t end = t.find("*/");
        if (end != std::string::npos) t = trim(t.substr(0, end));
        if (t.rfind('*', 0) == 0) t = t.substr(1);
        if (!t.empty() && t[0] == ' ') t = t.substr(1);
        if (!t.empty() || !b.lines.empty()) b.lines.push_back({n, t});
        if (end != std::string::npos) {
            closed = true;
            break;
        }
    }
    if (!closed) {
        why = file + ": no /** ... */ doc block";
        return std::nullopt;
    }
    // "Plugin `name` (kind)..."
    const std::string& head = b.lines.empty() ? std::string() : b.lines[0].text;
    const std::size_t q1 = head.find('`'), q2 = head.find('`', q1 + 1);
    const std::size_t p1 = head.find('(', q2), p2 = head.find(')', p1);
    if (head.rfind("Plugin `", 0) != 0 || q2 == std::string::npos || p1 != q2 + 2 ||
        p2 == std::string::npos) {
        why = file + ":" + std::to_string(b.first_line) +
              ": the doc block does not start with \"Plugin `<name>` (<kind>)\"";
        return std::nullopt;
    }
    b.first_line = b.lines[0].number;
    b.name = head.substr(q1 + 1, q2 - q1 - 1);
    b.kind = head.substr(p1 + 1, p2 - p1 - 1);
    return b;
}

std::vector<std::string> cells_of(const std::string& row) {
    std::string inner = trim(row).substr(1);  // after the leading '|'
    if (!inner.empty() && inner.back() == '|') inner.pop_back();
    std::vector<std::string> cells(1);
    for (char c : inner) {
        if (c == '|') {
            cells.emplace_back();
        } else {
            cells.back() += c;
        }
    }
    for (std::string& c : cells)
        c = trim(c);
    return cells;
}

// The names a parameter cell stands for ("atten_a0..a2" expanded); "" in `why` when fine.
std::vector<std::string> names_of(const std::string& cell, std::string& why) {
    std::vector<std::string> names;
    for (const std::string& item : split_top_level(without_backticks(cell))) {
        const std::size_t dots = item.find("..");
        if (dots == std::string::npos) {
            if (item.empty() || item.find_first_of(" :()[]") != std::string::npos) {
                why = "cannot read \"" + item + "\" as a parameter name";
                return {};
            }
            names.push_back(item);
            continue;
        }
        // stem + first digits .. (a suffix of the stem) + last digits
        const std::string left = item.substr(0, dots), right = item.substr(dots + 2);
        const std::size_t ld = left.find_last_not_of("0123456789") + 1;
        const std::size_t rd = right.find_last_not_of("0123456789") + 1;
        const std::string stem = left.substr(0, ld), tail = right.substr(0, rd);
        const bool suffix = tail.size() <= stem.size() &&
                            stem.compare(stem.size() - tail.size(), tail.size(), tail) == 0;
        if (ld == left.size() || rd == right.size() || ld == 0 || !suffix) {
            why = "cannot read \"" + item + "\" as a range like atten_a0..a2";
            return {};
        }
        const int first = std::stoi(left.substr(ld)), last = std::stoi(right.substr(rd));
        if (last < first) {
            why = "the range \"" + item + "\" runs backwards";
            return {};
        }
        for (int i = first; i <= last; ++i)
            names.push_back(stem + std::to_string(i));
    }
    return names;
}

// A default as written or as describe() prints it: numbers (one, or a bracketed list) or a word.
struct Value {
    std::vector<double> numbers;
    bool numeric = false;
    std::string word;
    bool operator==(const Value& o) const {
        return numeric == o.numeric && (numeric ? numbers == o.numbers : word == o.word);
    }
};

std::optional<double> parse_number(const std::string& s) {
    double d = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return d;
}

Value parse_value(const std::string& text) {
    std::string t = without_backticks(text);
    Value v;
    if (t.size() >= 2 && t.front() == '[' && t.back() == ']') {
        v.numeric = true;
        for (const std::string& part : split_top_level(t.substr(1, t.size() - 2))) {
            const std::optional<double> d = parse_number(part);
            if (!d) {
                v.numeric = false;
                break;
            }
            v.numbers.push_back(*d);
        }
        if (v.numeric) return v;
        v.numbers.clear();
    } else if (const std::optional<double> d = parse_number(t)) {
        v.numeric = true;
        v.numbers = {*d};
        return v;
    }
    if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
    v.word = t;
    return v;
}

bool type_matches(const std::string& written, const ParamSpec& s) {
    if (written == to_string(s.type)) return true;
    if (s.type == ParamType::Bool && written == "bool") return true;
    return s.type == ParamType::Vector && s.is_point && written == "point";
}

std::string type_words(const ParamSpec& s) {
    const std::string t = to_string(s.type);
    if (s.type == ParamType::Bool) return "'" + t + "' or 'bool'";
    if (s.type == ParamType::Vector && s.is_point) return "'point' or 'vector' (a position)";
    return "'" + t + "'";
}

std::string known_names(const ParamSchema& schema) {
    std::string s;
    for (const ParamSpec& p : schema.specs())
        s += (s.empty() ? "" : ", ") + p.name;
    return s.empty() ? "none" : s;
}

// The parameter table of a block: the line of its header (0: none), of a "No parameters"
// line (0: none), and its rows. Tables with other headers are left alone.
struct Table {
    int header_line = 0, no_parameters_line = 0;
    std::vector<Line> rows;
};

Table read_table(const DocBlock& b, std::vector<std::string>& problems) {
    const auto at = [&](int line) { return b.file + ":" + std::to_string(line) + ": "; };
    const auto is_row = [&](std::size_t i) {
        return i < b.lines.size() && b.lines[i].text.rfind('|', 0) == 0;
    };
    Table t;
    for (std::size_t i = 0; i < b.lines.size(); ++i) {
        const Line& l = b.lines[i];
        if (l.text.rfind("No parameters", 0) == 0) t.no_parameters_line = l.number;
        if (!is_row(i)) continue;
        std::vector<std::string> head = cells_of(l.text);
        for (std::string& c : head)
            for (char& ch : c)
                ch = char(std::tolower(static_cast<unsigned char>(ch)));
        const bool ours =
            head == std::vector<std::string>{"parameter", "type", "default", "range", "doc"};
        if (ours && t.header_line) {
            problems.push_back(at(l.number) + "a second parameter table (the first is at line " +
                               std::to_string(t.header_line) + ")");
        } else if (ours) {
            t.header_line = l.number;
            const std::string sep = is_row(i + 1) ? b.lines[i + 1].text : "";
            if (sep.find('-') == std::string::npos ||
                sep.find_first_not_of("|-: ") != std::string::npos) {
                problems.push_back(at(l.number) + "the table header is not followed by |---|...|");
            } else {
                for (++i; is_row(i + 1);)
                    t.rows.push_back(b.lines[++i]);
                continue;
            }
        }
        while (is_row(i + 1))
            ++i;
    }
    return t;
}

// The problems of one row, whose parameters are added to `documented` (name -> line).
void check_row(const DocBlock& b, const Line& row, const PluginInfo& info, const Registry& reg,
               std::map<std::string, int>& documented, std::vector<std::string>& problems) {
    const std::string at = b.file + ":" + std::to_string(row.number) + ": ";
    const std::vector<std::string> cells = cells_of(row.text);
    if (cells.size() != 5) {
        problems.push_back(at +
                           "expected 5 cells (parameter | type | default | range | doc), got " +
                           std::to_string(cells.size()));
        return;
    }
    std::string why;
    const std::vector<std::string> names = names_of(cells[0], why);
    if (!why.empty() || names.empty()) {
        problems.push_back(at + (why.empty() ? "no parameter named" : why));
        return;
    }
    const std::string type = without_backticks(cells[1]);
    const std::string& doc = cells[4];
    const std::size_t ref_end = doc.rfind("as `", 0) == 0 ? doc.find('`', 4) : std::string::npos;
    const bool reference =
        type.empty() && cells[2].empty() && cells[3].empty() && ref_end != std::string::npos;
    const PluginInfo* ref =
        reference ? reg.find_info(info.kind, doc.substr(4, ref_end - 4)) : nullptr;
    if (reference && !ref) {
        problems.push_back(at + "refers to " + doc.substr(0, ref_end + 1) + ", which is no " +
                           to_string(info.kind) + " plugin");
        return;
    }
    const std::vector<std::string> defaults =
        names.size() == 1 ? std::vector<std::string>{cells[2]} : split_top_level(cells[2]);
    if (!reference && defaults.size() != 1 && defaults.size() != names.size()) {
        problems.push_back(at + "the default cell \"" + cells[2] + "\" has " +
                           std::to_string(defaults.size()) + " values for " +
                           std::to_string(names.size()) + " parameters");
        return;
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
        const std::string where = at + "parameter '" + names[k] + "': ";
        const ParamSpec* spec = info.schema.find(names[k]);
        if (!spec) {
            problems.push_back(where + "the schema of `" + info.name +
                               "` has no such parameter (it has " + known_names(info.schema) + ")");
            continue;
        }
        if (auto [it, fresh] = documented.emplace(names[k], row.number); !fresh) {
            problems.push_back(where + "documented twice (first at line " +
                               std::to_string(it->second) + ")");
            continue;
        }
        const std::string expected = describe(spec->default_value);
        if (reference) {
            const ParamSpec* other = ref->schema.find(names[k]);
            if (!other)
                problems.push_back(where + "documented \"as `" + ref->name +
                                   "`\", which has no such parameter");
            else if (other->type != spec->type || other->is_point != spec->is_point ||
                     describe(other->default_value) != expected)
                problems.push_back(
                    where + "documented \"as `" + ref->name + "`\", but there it is a " +
                    to_string(other->type) + " defaulting to " + describe(other->default_value) +
                    ", here a " + to_string(spec->type) + " defaulting to " + expected);
            continue;
        }
        if (!type_matches(type, *spec))
            problems.push_back(where + "the type column says '" + type +
                               "', the schema's type is " + type_words(*spec));
        const std::string& written = defaults.size() == 1 ? defaults[0] : defaults[k];
        // An optional parameter has no default to state: its column says "derived".
        const bool optional = spec->presence == ParamSpec::Presence::Optional;
        if (optional ? written != "derived" : !(parse_value(written) == parse_value(expected)))
            problems.push_back(where + "the default column says '" + written +
                               "', the schema's default is " +
                               (optional ? std::string("derived") : expected));
    }
}

// Every way the block `b` disagrees with the schema of `info` (the referenced plugins are
// looked up in `reg`), each as "file:line: what"; empty when they agree.
std::vector<std::string> check_doc_block(const DocBlock& b, const PluginInfo& info,
                                         const Registry& reg) {
    std::vector<std::string> problems;
    const auto at = [&](int line) { return b.file + ":" + std::to_string(line) + ": "; };
    const ParamSchema& schema = info.schema;
    if (b.kind != to_string(info.kind))
        problems.push_back(at(b.first_line) + "the block says kind '" + b.kind + "', plugin `" +
                           info.name + "` is a " + to_string(info.kind));
    const Table t = read_table(b, problems);
    if (schema.specs().empty() && !t.no_parameters_line && !t.header_line)
        problems.push_back(at(b.first_line) +
                           "no parameters, which the block must say (a line \"No parameters.\" "
                           "or an empty table)");
    if (!schema.specs().empty() && t.no_parameters_line)
        problems.push_back(at(t.no_parameters_line) +
                           "the block says \"No parameters\", the schema has " +
                           known_names(schema));
    if (!schema.specs().empty() && !t.header_line && !t.no_parameters_line)
        problems.push_back(at(b.first_line) + "no parameter table, the schema has " +
                           known_names(schema));

    std::map<std::string, int> documented;  // name -> line
    for (const Line& row : t.rows)
        check_row(b, row, info, reg, documented, problems);
    if (t.header_line)
        for (const ParamSpec& s : schema.specs())
            if (!documented.count(s.name))
                problems.push_back(at(t.header_line) + "parameter '" + s.name +
                                   "': in the schema of `" + info.name +
                                   "`, missing from the table");
    return problems;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

const fs::path& source_root() {
    static const fs::path root = fs::path(SPECULA_TEST_DIR).parent_path();
    return root;
}

// Every built-in plugin file's doc block, sorted by file name.
std::vector<DocBlock> builtin_doc_blocks(std::vector<std::string>& problems) {
    std::vector<fs::path> files;
    for (const auto& dir : fs::directory_iterator(source_root() / "materials" / "plugins"))
        if (dir.is_directory())
            for (const auto& f : fs::directory_iterator(dir.path()))
                if (f.path().extension() == ".cpp") files.push_back(f.path());
    std::sort(files.begin(), files.end());
    std::vector<DocBlock> blocks;
    for (const fs::path& f : files) {
        const std::string shown = fs::relative(f, source_root()).generic_string();
        std::string why;
        if (std::optional<DocBlock> b = read_doc_block(shown, read_text(f), why))
            blocks.push_back(std::move(*b));
        else
            problems.push_back(why);
    }
    return blocks;
}

TEST(DocBlock, EveryBuiltinPluginFileAgreesWithItsSchema) {
    const Registry reg = testing::builtins_with();
    std::vector<std::string> problems;
    const std::vector<DocBlock> blocks = builtin_doc_blocks(problems);
    std::map<std::string, const DocBlock*> by_name;  // "kind name" -> block
    for (const DocBlock& b : blocks) {
        auto [it, fresh] = by_name.emplace(b.kind + " " + b.name, &b);
        if (!fresh)
            problems.push_back(b.file + ": documents plugin `" + b.name + "`, as " +
                               it->second->file + " does");
    }
    int checked = 0;
    for (PluginKind kind : kAllPluginKinds) {
        for (const PluginInfo* info : reg.list(kind)) {
            const auto it = by_name.find(std::string(to_string(kind)) + " " + info->name);
            if (it == by_name.end()) {
                problems.push_back(std::string("materials/plugins/") + to_string(kind) +
                                   "s/: no file's doc block starts \"Plugin `" + info->name +
                                   "` (" + to_string(kind) + ")\"");
                continue;
            }
            const DocBlock& b = *it->second;
            const std::string folder = fs::path(b.file).parent_path().filename().string();
            if (folder != std::string(to_string(kind)) + "s")
                problems.push_back(b.file + ": a " + to_string(kind) + " plugin outside " +
                                   "materials/plugins/" + to_string(kind) + "s/");
            for (std::string& p : check_doc_block(b, *info, reg))
                problems.push_back(std::move(p));
            by_name.erase(it);
            ++checked;
        }
    }
    for (const auto& [key, b] : by_name)
        problems.push_back(b->file + ":" + std::to_string(b->first_line) + ": documents plugin `" +
                           b->name + "` (" + b->kind +
                           "), which is not registered under that name and kind");
    EXPECT_GT(checked, 0);  // so that an empty registry cannot pass
    for (const std::string& p : problems)
        ADD_FAILURE() << p;
}

// The checker itself: a block for `phong` as it should be, then one wrong thing at a time.
std::vector<std::string> check_text(const std::string& text) {
    const Registry reg = testing::builtins_with();
    std::string why;
    std::optional<DocBlock> b = read_doc_block("phong.cpp", text, why);
    if (!b) return {why};
    for (PluginKind kind : kAllPluginKinds)
        if (b->kind == to_string(kind))
            if (const PluginInfo* info = reg.find_info(kind, b->name))
                return check_doc_block(*b, *info, reg);
    return {"no plugin " + b->name};
}

std::string phong_block(const std::string& rows) {
    return "// SPDX\n/**\n * Plugin `phong` (term): Phong.\n *\n"
           " * | parameter | type | default | range | doc |\n"
           " * |---|---|---|---|---|\n" +
           rows + " */\n";
}

bool any_contains(const std::vector<std::string>& problems, const std::string& part) {
    for (const std::string& p : problems)
        if (p.find(part) != std::string::npos) return true;
    return false;
}

TEST(DocBlock, AcceptsTheGrammarItDocuments) {
    EXPECT_EQ(check_text(phong_block(" * | ks | number | 0.5 | >= 0 | x |\n"
                                     " * | `ns` | number | `40.0` | >= 0 | y |\n"
                                     " * | metallic | number | 0 | [0, 1] | z |\n"
                                     " * | albedo | bool | false | | w |\n")),
              std::vector<std::string>{});
    EXPECT_EQ(check_text(phong_block(" * | ks, ns | number | 0.5, 40 | >= 0 | both |\n"
                                     " * | metallic | number | 0 | [0, 1] | z |\n"
                                     " * | albedo | bool | false | | w |\n")),
              std::vector<std::string>{});
    // A reference row: `blinn_phong` declares ks with the same type and default.
    EXPECT_EQ(check_text(phong_block(" * | ks | | | | as `blinn_phong` |\n"
                                     " * | ns | number | 40 | >= 0 | y |\n"
                                     " * | metallic | number | 0 | [0, 1] | z |\n"
                                     " * | albedo | bool | false | | w |\n")),
              std::vector<std::string>{});
}

TEST(DocBlock, RejectsAWrongRowNamingFileParameterAndDifference) {
    const std::vector<std::string> wrong_default =
        check_text(phong_block(" * | ks | number | 0.6 | >= 0 | x |\n"
                               " * | ns | number | 40 | >= 0 | y |\n"
                               " * | metallic | number | 0 | [0, 1] | z |\n"
                               " * | albedo | bool | false | | w |\n"));
    ASSERT_EQ(wrong_default.size(), 1u);
    EXPECT_EQ(wrong_default[0],
              "phong.cpp:7: parameter 'ks': the default column says '0.6', the schema's "
              "default is 0.5");

    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks | colour | 0.5 | >= 0 | x |\n"
                                                    " * | ns | number | 40 | >= 0 | y |\n")),
                             "phong.cpp:7: parameter 'ks': the type column says 'colour'"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks | number | 0.5 | >= 0 | x |\n")),
                             "parameter 'ns': in the schema of `phong`, missing from the table"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks | number | 0.5 | >= 0 | x |\n"
                                                    " * | ns | number | 40 | >= 0 | y |\n"
                                                    " * | kz | number | 1 | | z |\n")),
                             "phong.cpp:9: parameter 'kz': the schema of `phong` has no such"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks, ns | number | 0.5, 40 | | x |\n"
                                                    " * | ns | number | 40 | >= 0 | y |\n")),
                             "phong.cpp:8: parameter 'ns': documented twice (first at line 7)"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks, ns | number | 0.5, 40, 1 | | x |\n")),
                             "has 3 values for 2 parameters"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks, ns: as `point` |\n"
                                                    " * | ns | number | 40 | >= 0 | y |\n")),
                             "phong.cpp:7: expected 5 cells"));
    EXPECT_TRUE(any_contains(check_text(phong_block(" * | ks | | | | as `lambert` |\n"
                                                    " * | ns | number | 40 | >= 0 | y |\n")),
                             "parameter 'ks': documented \"as `lambert`\", which has no such"));
    EXPECT_TRUE(any_contains(
        check_text("/**\n * Plugin `phong` (term): Phong.\n *\n * No parameters.\n */\n"),
        "phong.cpp:4: the block says \"No parameters\""));
}

TEST(DocBlock, APluginWithoutParametersMustSaySo) {
    EXPECT_EQ(check_text("/**\n * Plugin `checker` (pattern): cubes.\n *\n * No parameters.\n */"),
              std::vector<std::string>{});
    EXPECT_TRUE(any_contains(check_text("/**\n * Plugin `checker` (pattern): cubes.\n */"),
                             "phong.cpp:2: no parameters, which the block must say"));
}

TEST(DocBlock, ExpandsNameRanges) {
    std::string why;
    EXPECT_EQ(names_of("atten_a0..a2", why),
              (std::vector<std::string>{"atten_a0", "atten_a1", "atten_a2"}));
    EXPECT_EQ(names_of("`color`, samples1..2", why),
              (std::vector<std::string>{"color", "samples1", "samples2"}));
    EXPECT_EQ(why, "");
    EXPECT_TRUE(names_of("atten_a0..b2", why).empty());
    EXPECT_NE(why, "");
}

}  // namespace
}  // namespace specula
