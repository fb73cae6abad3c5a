// SPDX-License-Identifier: Apache-2.0
// POV-Ray's expressions: floats and vectors of up to five components under one set of
// operators (a float meets a vector as that many copies of itself), colours as five-component
// vectors, strings, and the functions the standard include files and scenes use.
#include <cmath>
#include <optional>

#include "importer/pov_parser.h"

namespace specula::pov {
namespace {

constexpr double kPi = 3.1415926535897932384626;

bool numeric(const Value& v) {
    return std::holds_alternative<double>(v) || std::holds_alternative<Vec>(v);
}

Vec as_vec(const Value& v, int size) {
    if (const double* d = std::get_if<double>(&v)) {
        Vec out;
        out.size = size;
        out.v.fill(*d);
        return out;
    }
    return std::get<Vec>(v);
}

// Applies `op` per component; a float with a vector is promoted, the result has the larger
// size and is a colour when either side is.
template <class Op>
Value combine(const Value& a, const Value& b, Op op) {
    if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b))
        return op(std::get<double>(a), std::get<double>(b));
    const int size = std::max(std::holds_alternative<Vec>(a) ? std::get<Vec>(a).size : 0,
                              std::holds_alternative<Vec>(b) ? std::get<Vec>(b).size : 0);
    const Vec va = as_vec(a, size), vb = as_vec(b, size);
    Vec out;
    out.size = size;
    out.colour = va.colour || vb.colour;
    for (int i = 0; i < size; ++i)
        out.v[std::size_t(i)] = op(va.v[std::size_t(i)], vb.v[std::size_t(i)]);
    return out;
}

bool is_colour_keyword(const std::string& w) {
    return w == "color" || w == "colour" || w == "rgb" || w == "rgbf" || w == "rgbt" ||
           w == "rgbft" || w == "red" || w == "green" || w == "blue" || w == "filter" ||
           w == "transmit" || w == "srgb" || w == "srgbf" || w == "srgbt" || w == "srgbft";
}

}  // namespace

double Parser::number() {
    const Token& at = peek();
    const Token first = at;
    Value v = expression();
    if (const double* d = std::get_if<double>(&v)) return *d;
    expected(first, std::string("a float expression, not ") + describe(v));
}

Vec Parser::vector(int size) {
    const Token first = peek();
    Value v = expression();
    if (!numeric(v)) expected(first, std::string("a vector, not ") + describe(v));
    Vec out = as_vec(v, size);
    if (out.size < size) out.size = size;
    return out;
}

std::array<double, 5> Parser::colour() {
    return std::get<Vec>(colour_expression(nullptr)).v;
}

std::string Parser::string() {
    const Token first = peek();
    Value v = expression();
    if (const std::string* s = std::get_if<std::string>(&v)) return *s;
    expected(first, std::string("a string, not ") + describe(v));
}

bool Parser::starts_value(const Token& t) const {
    return t.kind == Token::Kind::Number || t.kind == Token::Kind::String ||
           t.kind == Token::Kind::Identifier || t.symbol("<") || t.symbol("(") || t.symbol("-") ||
           t.symbol("+") || t.symbol("!");
}

Value Parser::expression() {
    return conditional();
}

Value Parser::conditional() {
    Value c = logical_or();
    if (!peek().symbol("?")) return c;
    const Token q = next();
    if (!std::holds_alternative<double>(c)) expected(q, "a float condition before '?'");
    Value a = conditional();
    expect_symbol(":");
    Value b = conditional();
    return std::abs(std::get<double>(c)) > 1e-10 ? a : b;
}

Value Parser::logical_or() {
    Value a = logical_and();
    while (peek().symbol("|")) {
        const Token op = next();
        Value b = logical_and();
        if (!std::holds_alternative<double>(a) || !std::holds_alternative<double>(b))
            expected(op, "floats on both sides of '|'");
        a = double(std::abs(std::get<double>(a)) > 1e-10 || std::abs(std::get<double>(b)) > 1e-10);
    }
    return a;
}

Value Parser::logical_and() {
    Value a = comparison();
    while (peek().symbol("&")) {
        const Token op = next();
        Value b = comparison();
        if (!std::holds_alternative<double>(a) || !std::holds_alternative<double>(b))
            expected(op, "floats on both sides of '&'");
        a = double(std::abs(std::get<double>(a)) > 1e-10 && std::abs(std::get<double>(b)) > 1e-10);
    }
    return a;
}

Value Parser::comparison() {
    Value a = additive();
    for (;;) {
        const Token& p = peek();
        // Inside <...> a '>' closes the vector (m_in_vector), as in POV-Ray.
        const bool cmp = p.symbol("<") || p.symbol("<=") || p.symbol("=") || p.symbol("!=") ||
                         p.symbol(">=") || (p.symbol(">") && m_in_vector == 0);
        if (!cmp) return a;
        const Token op = next();
        Value b = additive();
        if (!std::holds_alternative<double>(a) || !std::holds_alternative<double>(b))
            expected(op, "floats on both sides of '" + op.text + "'");
        const double x = std::get<double>(a), y = std::get<double>(b);
        const std::string& o = op.text;
        a = double(o == "<"    ? x < y
                   : o == "<=" ? x <= y
                   : o == "="  ? x == y
                   : o == "!=" ? x != y
                   : o == ">=" ? x >= y
                               : x > y);
    }
}

Value Parser::additive() {
    Value a = multiplicative();
    while (peek().symbol("+") || peek().symbol("-")) {
        const Token op = next();
        Value b = multiplicative();
        if (!numeric(a) || !numeric(b)) expected(op, "numbers on both sides of '" + op.text + "'");
        a = op.text == "+" ? combine(a, b, [](double x, double y) { return x + y; })
                           : combine(a, b, [](double x, double y) { return x - y; });
    }
    return a;
}

Value Parser::multiplicative() {
    Value a = unary();
    while (peek().symbol("*") || peek().symbol("/")) {
        const Token op = next();
        Value b = unary();
        if (!numeric(a) || !numeric(b)) expected(op, "numbers on both sides of '" + op.text + "'");
        a = op.text == "*" ? combine(a, b, [](double x, double y) { return x * y; })
                           : combine(a, b, [](double x, double y) { return x / y; });
    }
    return a;
}

Value Parser::unary() {
    const Token& p = peek();
    if (p.symbol("-") || p.symbol("+") || p.symbol("!")) {
        const Token op = next();
        Value v = unary();
        if (!numeric(v)) expected(op, "a number after '" + op.text + "'");
        if (op.text == "+") return v;
        if (op.text == "-") return combine(0.0, v, [](double, double y) { return -y; });
        if (!std::holds_alternative<double>(v)) expected(op, "a float after '!'");
        return double(std::abs(std::get<double>(v)) <= 1e-10);
    }
    return postfix();
}

Value Parser::postfix() {
    Value v = primary();
    while (peek().symbol(".")) {
        const Token dot = next();
        const Token m = next();
        if (!std::holds_alternative<Vec>(v)) expected(dot, "a vector before '.'");
        static const std::map<std::string, int> members = {
            {"x", 0},        {"y", 1},     {"z", 2},     {"t", 3},    {"u", 0},
            {"v", 1},        {"red", 0},   {"green", 1}, {"blue", 2}, {"filter", 3},
            {"transmit", 4}, {"gray", -1}, {"grey", -1}};
        auto it = members.find(m.text);
        if (it == members.end()) expected(m, "a component (x, y, z, t, red, green, blue...)");
        const Vec& vec = std::get<Vec>(v);
        if (it->second < 0) {
            v = 0.297 * vec.v[0] + 0.589 * vec.v[1] + 0.114 * vec.v[2];
        } else {
            if (it->second >= vec.size) expected(m, "a component the vector has");
            v = vec.v[std::size_t(it->second)];
        }
    }
    return v;
}

Value Parser::primary() {
    const Token t = next();
    switch (t.kind) {
        case Token::Kind::Number:
            return t.number;
        case Token::Kind::String:
            return t.text;
        case Token::Kind::Symbol:
            if (t.symbol("(")) {
                const int saved = m_in_vector;
                m_in_vector = 0;
                Value v = expression();
                m_in_vector = saved;
                expect_symbol(")");
                return v;
            }
            if (t.symbol("<")) {
                Vec out;
                out.size = 0;
                ++m_in_vector;
                for (;;) {
                    const double c = number();
                    if (out.size == 5) throw SyntaxError(t.at, "a vector has at most 5 components");
                    out.v[std::size_t(out.size++)] = c;
                    // Commas between components are optional in POV-Ray.
                    if (peek().symbol(">")) {
                        next();
                        break;
                    }
                    if (peek().symbol(",")) next();
                }
                --m_in_vector;
                if (out.size < 2) throw SyntaxError(t.at, "a vector has at least 2 components");
                return out;
            }
            expected(t, "an expression");
        case Token::Kind::Identifier:
            break;
        default:
            expected(t, "an expression");
    }
    if (is_colour_keyword(t.text)) return colour_expression(&t);
    if (const Value* v = lookup(t.text)) return *v;
    const std::string& w = t.text;
    auto axis = [](int i) {
        Vec v;
        v.v[std::size_t(i)] = 1;
        return Value(v);
    };
    if (w == "x") return axis(0);
    if (w == "y") return axis(1);
    if (w == "z") return axis(2);
    if (w == "t") {
        Vec v;
        v.size = 4;
        v.v[3] = 1;
        return v;
    }
    if (w == "u" || w == "v") {
        Vec v;
        v.size = 2;
        v.v[w == "u" ? 0 : 1] = 1;
        return v;
    }
    if (w == "pi") return kPi;
    if (w == "true" || w == "yes" || w == "on") return 1.0;
    if (w == "false" || w == "no" || w == "off") return 0.0;
    if (w == "version") return m_version;
    if (w == "clock") return 0.0;
    if (w == "image_width") return double(m_opts.image_width);
    if (w == "image_height") return double(m_opts.image_height);
    if (w == "clock_on") return 0.0;
    if (peek().symbol("(")) return function_call(t);
    throw SyntaxError(t.at, "undefined identifier '" + w + "'");
}

Value Parser::function_call(const Token& name) {
    const std::string& f = name.text;
    expect_symbol("(");
    std::vector<Value> args;
    if (!peek().symbol(")")) {
        for (;;) {
            args.push_back(expression());
            if (!peek().symbol(",")) break;
            next();
        }
    }
    expect_symbol(")");
    auto arity = [&](std::size_t n) {
        if (args.size() != n)
            throw SyntaxError(name.at, f + " takes " + std::to_string(n) + " argument(s), got " +
                                           std::to_string(args.size()));
    };
    auto num = [&](std::size_t i) {
        if (!std::holds_alternative<double>(args[i]))
            throw SyntaxError(name.at, f + ": argument " + std::to_string(i + 1) +
                                           " must be a float, not " + describe(args[i]));
        return std::get<double>(args[i]);
    };
    auto vec = [&](std::size_t i) {
        if (!numeric(args[i]))
            throw SyntaxError(name.at, f + ": argument " + std::to_string(i + 1) +
                                           " must be a vector, not " + describe(args[i]));
        return as_vec(args[i], 3);
    };
    static const std::map<std::string, double (*)(double)> one = {
        {"abs", std::fabs},    {"acos", std::acos}, {"asin", std::asin}, {"atan", std::atan},
        {"ceil", std::ceil},   {"cos", std::cos},   {"cosh", std::cosh}, {"exp", std::exp},
        {"floor", std::floor}, {"log", std::log10}, {"ln", std::log},    {"sin", std::sin},
        {"sinh", std::sinh},   {"sqrt", std::sqrt}, {"tan", std::tan},   {"tanh", std::tanh}};
    if (auto it = one.find(f); it != one.end()) {
        arity(1);
        return it->second(num(0));
    }
    if (f == "int") return arity(1), std::trunc(num(0));
    if (f == "radians") return arity(1), num(0) * kPi / 180;
    if (f == "degrees") return arity(1), num(0) * 180 / kPi;
    if (f == "pow") return arity(2), std::pow(num(0), num(1));
    if (f == "atan2") return arity(2), std::atan2(num(0), num(1));
    if (f == "mod") return arity(2), std::fmod(num(0), num(1));
    if (f == "div") return arity(2), std::trunc(num(0) / num(1));
    if (f == "select") {
        if (args.size() != 3 && args.size() != 4) arity(3);
        const double c = num(0);
        if (args.size() == 3) return c < 0 ? args[1] : args[2];
        return c < 0 ? args[1] : c == 0 ? args[2] : args[3];
    }
    if (f == "min" || f == "max") {
        if (args.empty()) arity(1);
        double r = num(0);
        for (std::size_t i = 1; i < args.size(); ++i)
            r = f == "min" ? std::min(r, num(i)) : std::max(r, num(i));
        return r;
    }
    if (f == "vlength") {
        arity(1);
        const Vec a = vec(0);
        return std::sqrt(a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2]);
    }
    if (f == "vdot") {
        arity(2);
        const Vec a = vec(0), b = vec(1);
        return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2];
    }
    if (f == "vnormalize" || f == "vcross") {
        const Vec a = vec(0);
        Vec r;
        if (f == "vnormalize") {
            arity(1);
            const double l = std::sqrt(a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2]);
            if (l == 0) throw SyntaxError(name.at, "vnormalize of a zero vector");
            for (int i = 0; i < 3; ++i)
                r.v[std::size_t(i)] = a.v[std::size_t(i)] / l;
        } else {
            arity(2);
            const Vec b = vec(1);
            r.v = {a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2],
                   a.v[0] * b.v[1] - a.v[1] * b.v[0], 0, 0};
        }
        return r;
    }
    unsupported(name, "the function '" + f + "'");
}

Value Parser::colour_expression(const Token* first) {
    Vec c;
    c.size = 5;
    c.colour = true;
    bool started = false, any = false;
    std::optional<Token> head;  // the colour keyword the caller has read, if any
    if (first) head = *first;
    const auto current = [&]() -> Token { return head ? *head : peek(); };
    const auto consume = [&] {
        if (head)
            head.reset();
        else
            next();
    };
    static const std::map<std::string, int> single = {
        {"red", 0}, {"green", 1}, {"blue", 2}, {"filter", 3}, {"transmit", 4}};
    for (;;) {
        const Token t = current();
        const std::string w = t.kind == Token::Kind::Identifier ? t.text : "";
        if (w == "color" || w == "colour") {
            consume();
            continue;
        }
        if (auto it = single.find(w); it != single.end()) {
            consume();
            c.v[std::size_t(it->second)] = number();
            any = true;
            continue;
        }
        if (w == "rgb" || w == "rgbf" || w == "rgbt" || w == "rgbft") {
            if (started) break;
            consume();
            const int n = w == "rgb" ? 3 : w == "rgbft" ? 5 : 4;
            const Vec v = vector(n);
            for (int i = 0; i < n; ++i)
                c.v[std::size_t(i)] = v.v[std::size_t(i)];
            if (w == "rgbt") {
                c.v[4] = c.v[3];
                c.v[3] = 0;
            }
            started = any = true;
            continue;
        }
        if (w.rfind("srgb", 0) == 0) unsupported(t, "'" + w + "' (an sRGB colour)");
        // A colour identifier, or any expression: five components, a float promoted to all.
        const bool value = t.kind != Token::Kind::Identifier
                               ? starts_value(t)
                               : lookup(w) != nullptr || w == "x" || w == "y" || w == "z";
        if (started || head || !value) break;
        const Value v = expression();
        if (!numeric(v)) expected(t, std::string("a colour, not ") + describe(v));
        const Vec e = as_vec(v, 5);
        for (int i = 0; i < 5; ++i)
            c.v[std::size_t(i)] = i < e.size ? e.v[std::size_t(i)] : 0;
        started = any = true;
    }
    if (!any) {
        const Token t = current();
        if (t.kind == Token::Kind::Identifier && !lookup(t.text) && t.text != "x" &&
            t.text != "y" && t.text != "z")
            throw SyntaxError(t.at, "undefined identifier '" + t.text + "' (expected a colour)");
        expected(t, "a colour");
    }
    return c;
}

}  // namespace specula::pov
