// A solve's results as one self-contained, printable HTML page, the way a
// lighting designer hands them on (`isolux report`, docs/outputs.md): the
// scene and how it was solved (DIR/report.json), then per calculation
// surface its EN 12464-1 statistics, the certified minimum, the
// requirements the scene sets and whether they are met, and its plan
// (DIR/calculation.json and the plans it names), then the camera view
// (DIR/view.png, when the solve rendered one). Images are embedded as
// data: URLs, so the page is one file that opens anywhere and prints.
#pragma once

#include <string>
#include <string_view>

namespace isolux {

// The page for the solve in `dir`. Throws InputError naming the file and
// what is wrong when report.json is missing or not a solve's report, or a
// calculation.json or plan it needs is missing or malformed.
std::string solveReportHtml(const std::string& dir);

// Text as HTML character data or an attribute value: & < > " ' escaped.
std::string htmlEscape(std::string_view text);

// RFC 4648 base64 (with padding), for data: URLs.
std::string base64(std::string_view bytes);

}  // namespace isolux
