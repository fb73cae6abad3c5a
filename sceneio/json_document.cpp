// SPDX-License-Identifier: Apache-2.0
#include "sceneio/json_document.h"

#include <set>
#include <vector>

#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {
namespace {

// A scene is at most about 8 levels deep (objects / i / material term / input / pattern
// object / map / entry / colour); 64 leaves room for any structure a later format adds, and
// refusing deeper files while parsing keeps every recursive step after it (nlohmann's dump()
// for messages, destruction) far from the stack's limit: a 100000-deep array crashed them.
constexpr int kMaxDepth = 64;

// The most keys one object may hold. The parser keeps each object's keys in file order in a
// list (nlohmann::ordered_json), so an object of n keys takes n^2 / 2 comparisons to build:
// 10^5 keys took 77 s. 10^4 (10^4 materials) takes well under a second.
constexpr std::size_t kMaxKeys = 10000;

// A DOM-less pass over the text before nlohmann builds its DOM, for what the DOM cannot say:
// the first key repeated within one object, with its JSON pointer (nlohmann would keep the last
// value silently, and a repeated key is as much a typo as an unknown one); nesting deeper than
// kMaxDepth, refused as soon as it starts; objects of more than kMaxKeys keys; and the byte of
// a parse error that nlohmann reports without a position ("1e999"). A separate pass, not
// nlohmann's parser callback: with a callback, nlohmann 3.11 scans the enclosing array for
// discarded values after every object it closes, so an array of n objects took n^2 / 2 steps
// (10^4 lights took 30 times as long as 10^3 under ASan).
struct Prescan : nlohmann::json_sax<json> {
    struct Frame {
        bool array = false;
        std::size_t index = 0;
        std::set<std::string> keys;  // a set: an object of 10^6 keys must not take 10^12 steps
        std::string key;
    };
    std::vector<Frame> frames;
    std::string duplicate;  // pointer of the first repeat, "" if none
    std::size_t error_byte = 0;
    std::string source;

    std::string pointer() const {
        std::string p;
        for (const Frame& f : frames)
            p += "/" + (f.array ? std::to_string(f.index) : pointer_token(f.key));
        return p;
    }
    bool element_done() {
        if (!frames.empty() && frames.back().array) ++frames.back().index;
        return true;
    }
    bool open(bool array) {
        frames.push_back({array});
        if (frames.size() > std::size_t(kMaxDepth))
            throw InputError(source + ": " + printable(pointer(), kMaxPointerShown) +
                             ": nested deeper than " + std::to_string(kMaxDepth) +
                             " levels of arrays and objects (a scene needs about 8)");
        return true;
    }
    bool close() {
        frames.pop_back();
        return element_done();
    }
    bool null() override { return element_done(); }
    bool boolean(bool) override { return element_done(); }
    bool number_integer(number_integer_t) override { return element_done(); }
    bool number_unsigned(number_unsigned_t) override { return element_done(); }
    bool number_float(number_float_t, const string_t&) override { return element_done(); }
    bool string(string_t&) override { return element_done(); }
    bool binary(binary_t&) override { return element_done(); }
    bool start_object(std::size_t) override { return open(false); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        Frame& f = frames.back();
        f.key = k;
        if (!f.keys.insert(k).second && duplicate.empty()) duplicate = pointer();
        if (f.keys.size() > kMaxKeys)
            throw InputError(source + ": " + printable(pointer(), kMaxPointerShown) +
                             ": an object of more than " + std::to_string(kMaxKeys) +
                             " keys (the largest a scene needs is its materials)");
        return true;
    }
    // `pos` is just past the token: record where the token starts, and stop; the DOM parse
    // then throws the same error with nlohmann's message.
    bool parse_error(std::size_t pos, const std::string& token,
                     const nlohmann::detail::exception&) override {
        error_byte = pos >= token.size() ? pos - token.size() + 1 : pos;
        return false;
    }
};

// 1-based line and column of a byte offset, for parse errors.
std::string line_col(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace

std::string pointer_token(const std::string& key) {
    std::string t;
    for (char c : key) {
        if (c == '~')
            t += "~0";
        else if (c == '/')
            t += "~1";
        else
            t += c;
    }
    return printable(t);
}

json parse_json_document(const std::string& text, const std::string& source) {
    Prescan scan;
    scan.source = source;
    if (json::sax_parse(text, &scan) && !scan.duplicate.empty())
        throw InputError(source + ": " + scan.duplicate +
                         ": duplicate key (JSON keeps only one of them, silently)");
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        // nlohmann prefixes "[json.exception.parse_error.101] parse error at line 1, column 2: ".
        if (auto p = what.find(": "); p != std::string::npos) what = what.substr(p + 2);
        throw InputError(source + ": " + line_col(text, e.byte) + ": malformed JSON: " + what);
    } catch (const json::exception& e) {
        // e.g. out_of_range.406 "number overflow parsing '1e999'": no position is reported.
        std::string what = e.what();
        if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        throw InputError(source + ": " +
                         (scan.error_byte ? line_col(text, scan.error_byte) + ": " : "") +
                         "malformed JSON: " + printable(what, 200));
    }
    return root;
}

}  // namespace specula
