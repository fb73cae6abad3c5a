// SPDX-License-Identifier: Apache-2.0
// The term transparent's model for the property tests (tests/precision/models.h): its opacity and transmission.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_term_model(
    "transparent", TermModel{.error_ulps = [](const TermCase&) { return 4.0; },
                             .error_text = "4 eps (opacity and transmission)",
                             .continuity = [](const TermCase&, double) { return 0.0; }});

}  // namespace
}  // namespace specula::props
