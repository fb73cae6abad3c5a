// SPDX-License-Identifier: Apache-2.0
#include "report/report_paths.h"

#include <system_error>

#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {

namespace fs = std::filesystem;

namespace {

bool has_control(const std::string& s) {
    for (char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7F) return true;
    }
    return false;
}

// True when `inner` is `outer` or lies below it; both absolute and normal.
bool within(const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty()) continue;  // the trailing "" of a path ending in '/'
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

}  // namespace

void check_case_name(const std::string& name, const std::string& where) {
    if (name.empty() || name == "." || name == ".." || name.size() > kMaxCaseNameBytes ||
        name.find('/') != std::string::npos || name.find('\\') != std::string::npos ||
        has_control(name))
        throw InputError(where + ": expected a case name (one folder name of at most " +
                         std::to_string(kMaxCaseNameBytes) +
                         " bytes, without '/', '\\', control characters, \".\" or \"..\"), got \"" +
                         printable(name) + "\"");
}

std::vector<std::string> linked_files(const CaseReport& c) {
    std::vector<std::string> f = {
        c.image_native,   c.image_povray,        c.image_reference,   c.pov,
        c.preview_native, c.preview_povray,      c.preview_reference, c.povray_log,
        c.pixels,         c.study.truth_preview, c.image_handwritten, c.pov_handwritten};
    for (const Comparison* cmp :
         {&c.native_vs_povray, &c.native_vs_reference, &c.native_vs_handwritten})
        f.insert(f.end(), {cmp->heatmap, cmp->mask, cmp->diff_exr});
    for (const StudyRow& row : c.study.rows)
        f.insert(f.end(), {row.preview, row.heatmap});
    std::erase(f, std::string());
    return f;
}

void check_linked_path(const CaseReport& c, const std::string& rel, const std::string& where) {
    const std::string prefix = "cases/" + c.name + "/";
    bool ok = rel.compare(0, prefix.size(), prefix) == 0 && rel.size() > prefix.size() &&
              rel.find('\\') == std::string::npos && !has_control(rel);
    for (const fs::path& part : fs::path(rel))
        ok = ok && part != "." && part != ".." && !part.empty();
    if (!ok)
        throw InputError(where + ": case " + c.name + " links \"" + printable(rel, 300) +
                         "\", outside its folder " + prefix);
}

fs::path resolve_in_folder(const std::string& dir, const std::string& rel) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(fs::absolute(dir, ec), ec);
    if (ec) throw InputError(dir + ": cannot resolve the folder: " + ec.message());
    const fs::path p = fs::weakly_canonical(root / rel, ec);
    if (ec) throw InputError((fs::path(dir) / rel).string() + ": cannot resolve: " + ec.message());
    if (!within(p, root))
        throw InputError((fs::path(dir) / rel).string() + ": resolves to " + p.string() +
                         ", outside the report folder " + dir);
    const fs::file_status st = fs::status(p, ec);
    if (st.type() == fs::file_type::not_found) return {};
    if (ec || st.type() != fs::file_type::regular)
        throw InputError((fs::path(dir) / rel).string() +
                         ": not a regular file (a report folder links files only)");
    return p;
}

void check_plain_tree(const fs::path& dir) {
    std::error_code ec;
    const fs::file_type t = fs::symlink_status(dir, ec).type();
    if (t == fs::file_type::not_found) return;
    if (t != fs::file_type::directory)
        throw InputError(dir.string() + ": not a folder (a case folder of a report)");
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::file_type e = it->symlink_status().type();
        if (e != fs::file_type::directory && e != fs::file_type::regular)
            throw InputError(it->path().string() +
                             ": not a regular file or folder (a report folder holds only "
                             "those; a link could name anything)");
    }
    if (ec) throw InputError(dir.string() + ": cannot read the folder: " + ec.message());
}

void copy_plain_tree(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::create_directories(to, ec);
    if (ec) throw InputError(to.string() + ": cannot create the folder: " + ec.message());
    for (fs::recursive_directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path target = to / fs::relative(it->path(), from);
        const fs::file_type t = it->symlink_status().type();
        if (t == fs::file_type::directory)
            fs::create_directory(target, ec);
        else if (t == fs::file_type::regular)
            fs::copy_file(it->path(), target, ec);
        else
            throw InputError(it->path().string() +
                             ": not a regular file or folder (a report folder holds only "
                             "those; a link could name anything)");
        if (ec) throw InputError(target.string() + ": cannot copy: " + ec.message());
    }
    if (ec) throw InputError(from.string() + ": cannot read the folder: " + ec.message());
}

}  // namespace specula
