// The text of report.html: one self-contained page (inline CSS, JS and SVG; the contact sheet
// and the video are files beside it in the same out folder, linked relatively).
#pragma once

#include <string>

#include "stages/report/report_inputs.h"

namespace sp {

inline constexpr const char* kReportHtml = "report.html";
inline constexpr const char* kReportRecord = "report.json";
inline constexpr const char* kContactSheetPng = "contact-sheet.png";

// The page for `inputs`; `contactSheet` is the sheet's file name, empty when there is none.
std::string reportHtml(const ReportInputs& inputs, const std::string& contactSheet);

}  // namespace sp
