// SPDX-License-Identifier: Apache-2.0
// Scene-level SDL that plugins share: text a plugin's emission needs to exist once per scene,
// before every material (Specula's noise as `#declare` functions, translator/procedural_sdl.h).
// The writer owns one sink per export and writes what was required, in the order first
// required, ahead of the atmosphere, lights and materials; a scene that requires nothing gets
// nothing, so its SDL is unchanged.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace specula {

class PovDeclarations {
  public:
    /// Adds `text` under `key` the first time; again with the same text, nothing. The same key
    /// with another text is a std::logic_error: two emitters disagree on one declaration.
    void require(const std::string& key, const std::string& text);
    bool empty() const { return m_items.empty(); }
    /// Every text, in the order first required, each ending in a newline; "" when empty.
    std::string text() const;

  private:
    std::vector<std::pair<std::string, std::string>> m_items;
};

}  // namespace specula
