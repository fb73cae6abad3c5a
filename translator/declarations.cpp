// SPDX-License-Identifier: Apache-2.0
#include "translator/declarations.h"

#include <stdexcept>

namespace specula {

void PovDeclarations::require(const std::string& key, const std::string& text) {
    for (const auto& [k, t] : m_items) {
        if (k != key) continue;
        if (t != text)
            throw std::logic_error("two emitters declare '" + key + "' with different SDL");
        return;
    }
    m_items.emplace_back(key, text);
}

std::string PovDeclarations::text() const {
    std::string out;
    for (const auto& [k, t] : m_items)
        out += t.empty() || t.back() == '\n' ? t : t + "\n";
    return out;
}

}  // namespace specula
