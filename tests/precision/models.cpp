// SPDX-License-Identifier: Apache-2.0
// The tables of plugin models (tests/precision/models.h), filled by each plugin's model file.
#include "precision/models.h"

#include <stdexcept>

namespace specula::props {
namespace {

template <class Model>
std::map<std::string, Model>& table() {
    static std::map<std::string, Model> t;
    return t;
}

template <class Model>
bool declare(const std::string& name, const Model& model) {
    if (!table<Model>().emplace(name, model).second)
        throw std::logic_error("tests/precision: the model of '" + name + "' is declared twice");
    return true;
}

}  // namespace

const std::map<std::string, TermModel>& term_models() {
    return table<TermModel>();
}
const std::map<std::string, LightModel>& light_models() {
    return table<LightModel>();
}
const std::map<std::string, FogModel>& fog_models() {
    return table<FogModel>();
}

bool declare_term_model(const std::string& name, const TermModel& model) {
    return declare(name, model);
}
bool declare_light_model(const std::string& name, const LightModel& model) {
    return declare(name, model);
}
bool declare_fog_model(const std::string& name, const FogModel& model) {
    return declare(name, model);
}

}  // namespace specula::props
