// SPDX-License-Identifier: Apache-2.0
#include "translator/templates.h"

#include <set>
#include <sstream>
#include <stdexcept>

namespace specula {

const std::map<std::string, std::string>& embedded_povray_templates();  // generated

const std::string& builtin_template(const std::string& path) {
    const auto& all = embedded_povray_templates();
    auto it = all.find(path);
    if (it == all.end()) throw std::logic_error("no POV-Ray template povray_templates/" + path);
    return it->second;
}

bool has_builtin_template(const std::string& path) {
    return embedded_povray_templates().count(path) != 0;
}

std::string render_template(const std::string& text, const TemplateArgs& args,
                            const std::string& template_name, std::set<std::string>* used_out) {
    // Drop documentation lines first.
    std::string body;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("//!", 0) != 0) body += line + "\n";
    while (!body.empty() && body.back() == '\n')
        body.pop_back();

    // The values may be large (a mesh's vertex lists): each is appended once, into room made
    // for all of them, rather than joined to the text before it in a temporary.
    std::size_t room = body.size();
    for (const auto& [k, v] : args)
        room += v.size();
    std::string out;
    out.reserve(room + 1);  // and the newline the scene's text ends with
    std::set<std::string> used;
    std::size_t pos = 0;
    while (true) {
        const std::size_t open = body.find("{{", pos);
        if (open == std::string::npos) break;
        const std::size_t close = body.find("}}", open);
        if (close == std::string::npos)
            throw std::logic_error(template_name + ": unterminated {{ placeholder");
        const std::string key = body.substr(open + 2, close - open - 2);
        auto it = args.find(key);
        if (it == args.end())
            throw std::logic_error(template_name + ": no value for {{" + key + "}}");
        out.append(body, pos, open - pos);
        out += it->second;
        used.insert(key);
        pos = close + 2;
    }
    out.append(body, pos);
    if (used_out) {
        used_out->insert(used.begin(), used.end());
        return out;
    }
    for (const auto& [k, v] : args)
        if (!used.count(k))
            throw std::logic_error(template_name + ": value '" + k + "' is never used");
    return out;
}

}  // namespace specula
