// SPDX-License-Identifier: Apache-2.0
#include "importer/pov_lexer.h"

#include <cctype>
#include <cstdlib>

namespace specula::pov {
namespace {

bool digit(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool ident_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

}  // namespace

std::string Position::where() const {
    return (source ? source->name : std::string("<input>")) + ":" + std::to_string(line) + ":" +
           std::to_string(column);
}

SyntaxError::SyntaxError(const Position& at, const std::string& message)
    : InputError(at.where() + ": " + message) {}

Lexer::Lexer(std::shared_ptr<const Source> source, std::size_t begin, std::size_t end, int line,
             int column)
    : m_source(std::move(source)), m_pos(begin), m_end(end), m_line(line), m_column(column) {}

Lexer::Lexer(std::shared_ptr<const Source> source) : Lexer(source, 0, source->text.size(), 1, 1) {}

char Lexer::peek(std::size_t ahead) const {
    return m_pos + ahead < m_end ? m_source->text[m_pos + ahead] : '\0';
}

void Lexer::advance() {
    if (m_source->text[m_pos] == '\n') {
        ++m_line;
        m_column = 1;
    } else {
        ++m_column;
    }
    ++m_pos;
}

Position Lexer::here() const {
    return {m_source, m_line, m_column};
}

void Lexer::skip_space_and_comments() {
    while (m_pos < m_end) {
        const char c = peek();
        if (std::isspace(static_cast<unsigned char>(c))) {
            advance();
        } else if (c == '/' && peek(1) == '/') {
            while (m_pos < m_end && peek() != '\n')
                advance();
        } else if (c == '/' && peek(1) == '*') {
            // Block comments nest, as in POV-Ray.
            const Position start = here();
            advance();
            advance();
            int depth = 1;
            while (depth > 0) {
                if (m_pos >= m_end) throw SyntaxError(start, "no */ closes this comment");
                if (peek() == '*' && peek(1) == '/') {
                    advance();
                    advance();
                    --depth;
                } else if (peek() == '/' && peek(1) == '*') {
                    advance();
                    advance();
                    ++depth;
                } else {
                    advance();
                }
            }
        } else {
            return;
        }
    }
}

Token Lexer::next() {
    skip_space_and_comments();
    Token t;
    t.at = here();
    t.offset = m_pos;
    if (m_pos >= m_end) {
        t.end = m_pos;
        return t;
    }
    const char c = peek();
    if (digit(c) || (c == '.' && digit(peek(1)))) {
        t.kind = Token::Kind::Number;
        const std::size_t start = m_pos;
        while (digit(peek()))
            advance();
        if (peek() == '.' && !ident_start(peek(1))) {
            advance();
            while (digit(peek()))
                advance();
        }
        if ((peek() == 'e' || peek() == 'E') &&
            (digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && digit(peek(2))))) {
            advance();
            if (peek() == '+' || peek() == '-') advance();
            while (digit(peek()))
                advance();
        }
        t.text = m_source->text.substr(start, m_pos - start);
        t.number = std::strtod(t.text.c_str(), nullptr);
    } else if (ident_start(c)) {
        t.kind = Token::Kind::Identifier;
        const std::size_t start = m_pos;
        while (ident_char(peek()))
            advance();
        t.text = m_source->text.substr(start, m_pos - start);
    } else if (c == '#') {
        t.kind = Token::Kind::Directive;
        advance();
        while (peek() == ' ' || peek() == '\t')
            advance();
        const std::size_t start = m_pos;
        while (ident_char(peek()))
            advance();
        t.text = m_source->text.substr(start, m_pos - start);
        if (t.text.empty()) throw SyntaxError(t.at, "expected a directive name after '#'");
    } else if (c == '"') {
        t.kind = Token::Kind::String;
        advance();
        for (;;) {
            if (m_pos >= m_end || peek() == '\n')
                throw SyntaxError(t.at, "no closing '\"' on this line");
            const char s = peek();
            advance();
            if (s == '"') break;
            if (s != '\\') {
                t.text += s;
                continue;
            }
            const char e = peek();
            if (m_pos >= m_end) throw SyntaxError(t.at, "no closing '\"' on this line");
            advance();
            switch (e) {
                case 'n':
                    t.text += '\n';
                    break;
                case 't':
                    t.text += '\t';
                    break;
                case 'r':
                    t.text += '\r';
                    break;
                case '"':
                case '\\':
                case '\'':
                    t.text += e;
                    break;
                default:  // POV-Ray keeps an unknown escape as written
                    t.text += '\\';
                    t.text += e;
            }
        }
    } else {
        t.kind = Token::Kind::Symbol;
        static const char* const two[] = {"<=", ">=", "!="};
        for (const char* s : two)
            if (c == s[0] && peek(1) == s[1]) {
                t.text = s;
                advance();
                advance();
                t.end = m_pos;
                return t;
            }
        static const std::string one = "{}()[]<>,;=+-*/!?:&|.";
        if (one.find(c) == std::string::npos)
            throw SyntaxError(t.at, std::string("unexpected character '") + c + "'");
        t.text = std::string(1, c);
        advance();
    }
    t.end = m_pos;
    return t;
}

}  // namespace specula::pov
