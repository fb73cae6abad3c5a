// SPDX-License-Identifier: Apache-2.0
// The tokens of POV-Ray's scene language: numbers, strings, identifiers (keywords are
// identifiers the parser recognises by name), symbols and `#` directives, each with the file,
// line and column it starts at. Comments are `//` to the end of the line and `/* */`, which
// nest as in POV-Ray.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "imaging/error.h"

namespace specula::pov {

/// One source text: a file's contents, or a macro's, kept alive while tokens point into it.
struct Source {
    std::string name;  // as messages print it: the path as given or found
    std::string text;
};

/// Where a token starts: 1-based line and column (columns count bytes).
struct Position {
    std::shared_ptr<const Source> source;
    int line = 1, column = 1;

    /// "file:line:column".
    std::string where() const;
};

/// Bad POV-Ray input: "file:line:column: message" (an InputError, so exit code 2).
class SyntaxError : public InputError {
  public:
    SyntaxError(const Position& at, const std::string& message);
};

struct Token {
    enum class Kind {
        End,         // the end of the source
        Number,      // text: the digits as written; number: the value
        String,      // text: the contents, escapes resolved
        Identifier,  // text: the name (a keyword or a declared identifier)
        Directive,   // text: the directive's name without '#' ("declare", "if", "end"...)
        Symbol,      // text: one of { } ( ) [ ] < > , ; = + - * / ! ? : & | . <= >= !=
    };
    Kind kind = Kind::End;
    std::string text;
    double number = 0;
    Position at;
    std::size_t offset = 0;  // byte offset of the token in its source
    std::size_t end = 0;     // byte offset just past it

    bool is(Kind k, const char* t) const { return kind == k && text == t; }
    bool symbol(const char* t) const { return is(Kind::Symbol, t); }
    bool word(const char* t) const { return is(Kind::Identifier, t); }
};

/// Reads one source text from `begin` to `end` (a macro body is a slice of its file).
class Lexer {
  public:
    Lexer(std::shared_ptr<const Source> source, std::size_t begin, std::size_t end, int line,
          int column);
    explicit Lexer(std::shared_ptr<const Source> source);

    /// The next token; Kind::End at the end, repeatedly.
    Token next();
    const std::shared_ptr<const Source>& source() const { return m_source; }
    /// The position the lexer has reached (after the last token read), and where it stops.
    std::size_t offset() const { return m_pos; }
    std::size_t limit() const { return m_end; }

  private:
    void skip_space_and_comments();
    char peek(std::size_t ahead = 0) const;
    void advance();
    Position here() const;

    std::shared_ptr<const Source> m_source;
    std::size_t m_pos, m_end;
    int m_line, m_column;
};

}  // namespace specula::pov
