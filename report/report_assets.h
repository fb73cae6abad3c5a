// SPDX-License-Identifier: Apache-2.0
// report.css and report.js as strings, generated at configure time from the files beside
// this header, so the page stays one self-contained file while its script is a real file.
#pragma once

namespace specula {

extern const char* const kReportCss;
extern const char* const kReportJs;

}  // namespace specula
