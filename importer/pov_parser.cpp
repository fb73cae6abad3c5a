// SPDX-License-Identifier: Apache-2.0
// The token stream of the POV-Ray reader: files and macro bodies on a stack, the directives,
// and conditional and loop blocks.
#include "importer/pov_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace specula::pov {
namespace {

namespace fs = std::filesystem;

// Deeper than any sensible include chain or macro recursion; a cycle stops here.
constexpr int kMaxDepth = 64;
// A #while that runs this often is taken to be endless.
constexpr long kMaxIterations = 1000000;
// Macros calling macros can multiply the text read without bound: past this many tokens the
// input is refused (the standard include files read about 60,000).
constexpr long long kMaxTokens = 50000000;
// Larger files are not material libraries or scenes of the kind import reads.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(256) << 20;

// The text of a regular file within kMaxFileBytes; "" with `why` set otherwise.
std::string read_regular(const fs::path& p, std::string& why) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
        why = fs::exists(p, ec) ? "not a regular file" : "no such file";
        return "";
    }
    if (fs::file_size(p, ec) > kMaxFileBytes) {
        why = "larger than 256 MiB";
        return "";
    }
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        why = "cannot be read";
        return "";
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

const char* describe(const Value& v) {
    static const char* const names[] = {"a float",    "a vector",     "a string",  "a finish",
                                        "a pigment",  "a normal",     "a texture", "an interior",
                                        "a material", "a colour map", "a macro",   "an object",
                                        "a transform"};
    return names[v.index()];
}

// An open #if/#ifdef/#ifndef/#else branch, or a #while whose condition starts at `resume`.
struct Parser::Block {
    enum class Kind { If, While } kind = Kind::If;
    Position at;
    std::size_t resume = 0;
    int line = 1, column = 1;
    long iterations = 0;
};

struct Parser::Frame {
    std::unique_ptr<Lexer> lexer;
    bool macro = false;
    std::map<std::string, Value> locals;
    std::vector<Block> blocks;
    Position entered;  // the #include or macro call that opened the frame
    // The tokens already read ahead in this frame when it opened another: they come after it.
    std::vector<Token> stash;
};

std::string povray_include_dir() {
    if (const char* env = std::getenv("SPECULA_POVRAY_INCLUDE"); env && *env) return env;
    return SPECULA_POVRAY_INCLUDE_DIR;
}

Parser::Parser(ParseOptions opts) : m_opts(std::move(opts)) {}
Parser::~Parser() = default;

std::vector<Declared> Parser::declared() const {
    std::vector<Declared> out;
    for (const Declared& d : m_declared)
        if (m_globals.count(d.name)) out.push_back(d);
    return out;
}

void Parser::parse_text(const std::string& text, const std::string& name) {
    auto src = std::make_shared<Source>(Source{name, text});
    auto f = std::make_unique<Frame>();
    f->lexer = std::make_unique<Lexer>(src);
    m_frames.push_back(std::move(f));
    for (Token t = next(); t.kind != Token::Kind::End; t = next())
        if (!scene_item(t)) expected(t, "a directive (#declare, #include...) or a scene item");
}

void Parser::parse_file(const std::string& path) {
    std::string why;
    const std::string text = read_regular(path, why);
    if (!why.empty()) throw InputError(path + ": cannot read the file: " + why);
    parse_text(text, path);
}

std::vector<std::filesystem::path> Parser::search(const std::string& name,
                                                  const Position& from) const {
    // The naming file's folder first, then the search path, as POV-Ray's Library_Path.
    std::vector<fs::path> candidates;
    if (fs::path(name).is_absolute()) {
        candidates.emplace_back(name);
    } else {
        if (from.source) candidates.push_back(fs::path(from.source->name).parent_path() / name);
        for (const std::string& dir : m_opts.include_path)
            candidates.push_back(fs::path(dir) / name);
    }
    return candidates;
}

void Parser::push_file(const std::string& name, const Position& from) {
    for (const fs::path& p : search(name, from)) {
        std::string why;
        std::string text = read_regular(p, why);
        if (why == "no such file") continue;
        if (!why.empty()) throw SyntaxError(from, "cannot include \"" + p.string() + "\": " + why);
        if (++m_depth > kMaxDepth)
            throw SyntaxError(from, "#include nested deeper than " + std::to_string(kMaxDepth) +
                                        " files (a file including itself?)");
        auto f = std::make_unique<Frame>();
        f->lexer = std::make_unique<Lexer>(
            std::make_shared<Source>(Source{p.lexically_normal().string(), std::move(text)}));
        f->entered = from;
        m_frames.back()->stash = std::move(m_pending);
        m_pending.clear();
        m_frames.push_back(std::move(f));
        return;
    }
    std::string where;
    for (const std::string& dir : m_opts.include_path)
        where += (where.empty() ? "" : ", ") + dir;
    throw SyntaxError(from, "cannot find the include file \"" + name +
                                "\" (searched beside the including file" +
                                (where.empty() ? "" : " and in " + where) + ")");
}

Token Parser::raw() {
    for (;;) {
        Frame& f = *m_frames.back();
        Token t = f.lexer->next();
        if (++m_tokens > kMaxTokens)
            throw SyntaxError(t.at, "the input expands to more than " + std::to_string(kMaxTokens) +
                                        " tokens (macros calling macros?)");
        if (t.kind != Token::Kind::End || m_frames.size() == 1) {
            if (t.kind == Token::Kind::End && !f.blocks.empty())
                throw SyntaxError(f.blocks.back().at, "no #end closes this block");
            return t;
        }
        if (!f.blocks.empty())
            throw SyntaxError(f.blocks.back().at, "no #end closes this block in its file");
        m_frames.pop_back();
        --m_depth;
        std::vector<Token>& stash = m_frames.back()->stash;
        if (!stash.empty()) {
            m_pending = std::move(stash);
            stash.clear();
            Token first = std::move(m_pending.back());
            m_pending.pop_back();
            return first;
        }
    }
}

bool Parser::expand(const Token& t, bool defining) {
    if (t.kind == Token::Kind::Directive) {
        // A look-ahead leaves the directives that define things for their turn, so that a
        // declaration takes effect after the value before it is stored.
        if (!defining && (t.text == "declare" || t.text == "local" || t.text == "undef" ||
                          t.text == "include" || t.text == "macro"))
            return false;
        directive(t);
        return true;
    }
    if (t.kind == Token::Kind::Identifier) {
        const Value* v = lookup(t.text);
        if (v && std::holds_alternative<std::shared_ptr<const Macro>>(*v)) {
            call_macro(t, *std::get<std::shared_ptr<const Macro>>(*v));
            return true;
        }
    }
    return false;
}

Token Parser::next() {
    for (;;) {
        Token t;
        if (!m_pending.empty()) {
            t = std::move(m_pending.back());
            m_pending.pop_back();
        } else {
            t = raw();
        }
        if (!expand(t, true)) return t;
    }
}

const Token& Parser::peek() {
    while (m_pending.empty()) {
        Token t = raw();
        if (!expand(t, false)) m_pending.push_back(std::move(t));
    }
    return m_pending.back();
}

void Parser::unget(Token t) {
    m_pending.push_back(std::move(t));
}

Token Parser::expect_symbol(const char* s) {
    Token t = next();
    if (!t.symbol(s)) expected(t, std::string("'") + s + "'");
    return t;
}

void Parser::expect_open(const char* block) {
    Token t = next();
    if (!t.symbol("{")) expected(t, std::string("'{' after ") + block);
}

void Parser::expected(const Token& t, const std::string& what) const {
    const std::string got = t.kind == Token::Kind::End         ? "the end of the file"
                            : t.kind == Token::Kind::String    ? "a string"
                            : t.kind == Token::Kind::Directive ? "#" + t.text
                                                               : "'" + t.text + "'";
    throw SyntaxError(t.at, "expected " + what + ", got " + got);
}

void Parser::unsupported(const Token& t, const std::string& what) const {
    throw SyntaxError(t.at, what + " is not supported by import");
}

const Value* Parser::lookup(const std::string& name) const {
    for (auto f = m_frames.rbegin(); f != m_frames.rend(); ++f)
        if (auto it = (*f)->locals.find(name); it != (*f)->locals.end()) return &it->second;
    if (auto it = m_globals.find(name); it != m_globals.end()) return &it->second;
    return nullptr;
}

bool Parser::is_defined(const std::string& name) const {
    return lookup(name) != nullptr;
}

void Parser::declare(const Token& t, bool local) {
    Token name = raw();  // a macro's name may be declared again: no call here
    // `#declare deprecated [once] "message" Name = ...` warns where Name is used; the warning
    // is POV-Ray's business, the value is the same.
    if (name.word("deprecated")) {
        name = raw();
        if (name.word("once")) name = raw();
        if (name.kind != Token::Kind::String)
            expected(name, "the message of a deprecated identifier");
        name = raw();
    }
    if (name.kind != Token::Kind::Identifier) expected(name, "an identifier after #" + t.text);
    Token eq = next();
    if (eq.symbol("[")) unsupported(eq, "an array element");
    if (!eq.symbol("=")) expected(eq, "'=' after #" + t.text + " " + name.text);
    const Token& first = peek();
    Value v = block_keyword(first) ? block_value(next()) : expression();
    if (peek().symbol(";")) next();
    if (local) {
        m_frames.back()->locals[name.text] = std::move(v);
        return;
    }
    m_globals[name.text] = std::move(v);
    m_declared.push_back({name.text, name.at});
}

void Parser::call_macro(const Token& name, const Macro& m) {
    std::map<std::string, Value> args;
    expect_symbol("(");
    for (std::size_t i = 0; i < m.params.size(); ++i) {
        if (i > 0) expect_symbol(",");
        const Token& first = peek();
        args[m.params[i]] = block_keyword(first) ? block_value(next()) : expression();
    }
    Token close = next();
    if (!close.symbol(")"))
        expected(close, "')' after the " + std::to_string(m.params.size()) +
                            " argument(s) of macro " + name.text);
    if (++m_depth > kMaxDepth)
        throw SyntaxError(name.at, "macro calls nested deeper than " + std::to_string(kMaxDepth));
    auto f = std::make_unique<Frame>();
    f->lexer = std::make_unique<Lexer>(m.source, m.begin, m.end, m.line, m.column);
    f->macro = true;
    f->locals = std::move(args);
    f->entered = name.at;
    m_frames.back()->stash = std::move(m_pending);
    m_pending.clear();
    m_frames.push_back(std::move(f));
}

void Parser::skip_branch(const Token& from, bool to_else) {
    Lexer& lx = *m_frames.back()->lexer;
    int depth = 0;
    for (;;) {
        Token t = lx.next();
        if (t.kind == Token::Kind::End)
            throw SyntaxError(from.at, "no #end closes this #" + from.text);
        if (t.kind != Token::Kind::Directive) continue;
        if (t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "while" ||
            t.text == "macro" || t.text == "switch" || t.text == "for") {
            ++depth;
        } else if (t.text == "end") {
            if (depth-- == 0) return;
        } else if (t.text == "else" && depth == 0 && to_else) {
            m_frames.back()->blocks.push_back({Block::Kind::If, t.at});
            return;
        }
    }
}

void Parser::loop(const Token& t, std::size_t resume, int line, int column, long iterations) {
    expect_symbol("(");
    const double c = number();
    expect_symbol(")");
    if (std::abs(c) <= 1e-10) return skip_branch(t, false);
    if (++iterations > kMaxIterations)
        throw SyntaxError(
            t.at, "#while ran " + std::to_string(kMaxIterations) + " times (an endless loop?)");
    m_frames.back()->blocks.push_back({Block::Kind::While, t.at, resume, line, column, iterations});
}

void Parser::directive(const Token& t) {
    Frame& f = *m_frames.back();
    const std::string& d = t.text;
    if (d == "include") {
        // A literal name is read as it is: an expression would look one token past it, which
        // at the end of a file means leaving that file before the include is opened.
        Token name = m_pending.empty() ? raw() : next();
        std::string file;
        if (name.kind == Token::Kind::String) {
            file = name.text;
        } else {
            unget(name);
            file = string();
        }
        push_file(file, t.at);
    } else if (d == "declare" || d == "local") {
        declare(t, d == "local");
    } else if (d == "undef") {
        Token name = raw();
        if (name.kind != Token::Kind::Identifier) expected(name, "an identifier after #undef");
        for (auto fr = m_frames.rbegin(); fr != m_frames.rend(); ++fr)
            if ((*fr)->locals.erase(name.text)) return;
        m_globals.erase(name.text);
    } else if (d == "ifdef" || d == "ifndef") {
        expect_symbol("(");
        Token name = raw();
        if (name.kind != Token::Kind::Identifier) expected(name, "an identifier in #" + d);
        expect_symbol(")");
        const bool take = is_defined(name.text) == (d == "ifdef");
        if (take)
            f.blocks.push_back({Block::Kind::If, t.at});
        else
            skip_branch(t, true);
    } else if (d == "if") {
        expect_symbol("(");
        const double c = number();
        expect_symbol(")");
        // POV-Ray takes a condition as true when it is not within 1e-10 of zero.
        if (std::abs(c) > 1e-10)
            m_frames.back()->blocks.push_back({Block::Kind::If, t.at});
        else
            skip_branch(t, true);
    } else if (d == "else") {
        if (f.blocks.empty() || f.blocks.back().kind != Block::Kind::If)
            throw SyntaxError(t.at, "#else without an #if in this file");
        f.blocks.pop_back();
        skip_branch(t, false);
    } else if (d == "while") {
        loop(t, f.lexer->offset(), t.at.line, t.at.column + int(t.end - t.offset), 0);
    } else if (d == "end") {
        if (f.blocks.empty()) throw SyntaxError(t.at, "#end without an open block in this file");
        const Block b = f.blocks.back();
        if (b.kind == Block::Kind::If) {
            f.blocks.pop_back();
            return;
        }
        // Back to the condition, which is read again from there.
        f.blocks.pop_back();
        f.lexer = std::make_unique<Lexer>(f.lexer->source(), b.resume, f.lexer->limit(), b.line,
                                          b.column);
        Token again = t;
        again.text = "while";
        again.at = b.at;
        loop(again, b.resume, b.line, b.column, b.iterations);
    } else if (d == "version") {
        m_version = number();
        if (peek().symbol(";")) next();
    } else if (d == "debug" || d == "warning") {
        const std::string text = string();
        if (m_opts.message) m_opts.message(text);
    } else if (d == "error") {
        throw SyntaxError(t.at, "#error: " + string());
    } else if (d == "macro") {
        Token name = raw();
        if (name.kind != Token::Kind::Identifier) expected(name, "a macro name after #macro");
        expect_symbol("(");
        auto m = std::make_shared<Macro>();
        m->at = name.at;
        for (Token p = raw(); !p.symbol(")"); p = raw()) {
            if (!m->params.empty()) {
                if (!p.symbol(",")) expected(p, "',' or ')' in the parameters of " + name.text);
                p = raw();
            }
            if (p.kind != Token::Kind::Identifier) expected(p, "a parameter name");
            m->params.push_back(p.text);
        }
        m->source = f.lexer->source();
        m->begin = f.lexer->offset();
        // The body ends at its #end; the lexer's line and column there are not needed again.
        Lexer& lx = *f.lexer;
        int depth = 0;
        for (;;) {
            Token b = lx.next();
            if (b.kind == Token::Kind::End) throw SyntaxError(t.at, "no #end closes this #macro");
            if (b.kind != Token::Kind::Directive) continue;
            if (b.text == "if" || b.text == "ifdef" || b.text == "ifndef" || b.text == "while" ||
                b.text == "macro" || b.text == "switch" || b.text == "for")
                ++depth;
            else if (b.text == "end" && depth-- == 0) {
                m->end = b.offset;
                break;
            }
        }
        // The body's first line and column: counted from the start of the file.
        const std::string& text = m->source->text;
        m->line = 1 + int(std::count(text.begin(), text.begin() + long(m->begin), '\n'));
        const std::size_t nl = text.rfind('\n', m->begin == 0 ? 0 : m->begin - 1);
        m->column = int(m->begin - (nl == std::string::npos ? 0 : nl + 1)) + 1;
        m_globals[name.text] = std::shared_ptr<const Macro>(std::move(m));
    } else {
        unsupported(t, "#" + d);
    }
}

}  // namespace specula::pov
