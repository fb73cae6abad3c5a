// SPDX-License-Identifier: Apache-2.0
// Small rules the built-in plugins share when they state what an instance needs and which
// values it may take once inputs can follow patterns.
#pragma once

#include <string>

#include "materials/model/needs.h"
#include "materials/params/params.h"

namespace specula {

/// True when number or colour `name` is 0 everywhere: a zero constant, or a pattern whose map
/// gives only zeros. Such a term contributes nothing, so it needs nothing.
bool is_zero(const ParamSet& p, const std::string& name);

/// Whether number `name` is the constant `v` (unbound): a term keeps its plainer, faster form
/// while an optional factor stays at its neutral value.
bool is_constant(const ParamSet& p, const std::string& name, double v);

/// The largest value number `name` takes: the constant, or the largest in its pattern's map.
double upper_bound(const ParamSet& p, const std::string& name);

/// `s` marked as an input the lit colour is not linear in (an exponent): a continuous
/// pattern on it has no POV-Ray form (ParamSpec::blends_linearly).
ParamSpec nonlinear(ParamSpec s);

/// A light's needs: the light loop, and shadow rays unless its "shadows" flag is off.
Need light_needs(const ParamSet& p);

struct PluginInfo;
/// `i` completed as a light's declaration: its kind and its needs (light_needs), so a light
/// states only its name, docs, schema and check.
PluginInfo light_info(PluginInfo i);

}  // namespace specula
