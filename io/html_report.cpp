// A solve's results as one HTML page (io/html_report.h).
#include "io/html_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/json_input.h"
#include "io/read_file.h"

namespace isolux {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Printed to four significant figures, as the plans print them: more would
// claim digits the tolerance does not give.
std::string figure(double v) {
  if (!std::isfinite(v)) return "&ndash;";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// A count, its digits grouped by threes ("24,840").
std::string count(double v) {
  if (!std::isfinite(v)) return "&ndash;";
  const std::string digits = std::to_string(std::llabs(std::llround(v)));
  std::string out = v < 0 ? "-" : "";
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return out;
}

// A document read as JSON, every problem an InputError naming the file
// and, within it, `place` ("surfaces[1]").
struct Document {
  std::string path;
  json value;
  std::string place;

  // The value under `key` of `object`, which must hold it with the type
  // `want` accepts ("a number", ...).
  const json& at(const json& object, const char* key, bool (json::*want)() const noexcept,
                 const char* what) const {
    if (!object.is_object() || !object.contains(key) || !(object[key].*want)())
      throw InputError(
          path, place,
          std::string("\"") + key + "\" must be " + what + "; is this a file isolux solve wrote?");
    return object[key];
  }
  double number(const json& object, const char* key) const {
    return at(object, key, &json::is_number, "a number").get<double>();
  }
  // A number, or NaN where the solve wrote null (a dark surface's U0).
  double numberOrNull(const json& object, const char* key) const {
    if (object.is_object() && object.contains(key) && object[key].is_null()) return NAN;
    return number(object, key);
  }
  std::string string(const json& object, const char* key) const {
    return at(object, key, &json::is_string, "a string").get<std::string>();
  }
};

Document readDocument(const std::string& path) {
  return {path, json_input::parse(readTextFile(path), path), ""};
}

// An <img> of the PNG at `path`, embedded.
std::string image(const std::string& path, const std::string& alt) {
  const std::string bytes = readTextFile(path);
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw InputError(path, "", "not a PNG image");
  return "<img src=\"data:image/png;base64," + base64(bytes) + "\" alt=\"" + htmlEscape(alt) +
         "\">";
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th scope=\"row\">" + name + "</th><td>" + value + "</td></tr>\n";
}

constexpr const char* kStyle = R"(<style>
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 60em;
       color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; border-bottom: 1px solid #999; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; }
th, td { padding: 0.25em 0.8em; border: 1px solid #bbb; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
th[scope="row"] { font-weight: normal; background: #f3f3f3; }
.met { background: #d9f2d9; }
.not-met { background: #f7d4d4; }
.undecided { background: #f7ecc4; }
.verdict { font-size: 1.15em; padding: 0.5em 0.8em; display: inline-block; }
img { max-width: 100%; border: 1px solid #ccc; }
footer { margin-top: 3em; font-size: 0.85em; color: #666; }
@media print {
  body { margin: 0; max-width: none; }
  section.surface { page-break-inside: avoid; }
  .met, .not-met, .undecided { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
</style>
)";

std::string summary(const Document& report) {
  const json& r = report.value;
  const std::string unit = htmlEscape(report.string(r, "unit"));
  const std::string method = report.string(r, "method");
  const json& totals = report.at(r, "totals", &json::is_object, "an object");
  const json& evaluations = report.at(totals, "evaluations", &json::is_object, "an object");
  const json& phases = report.at(r, "phases", &json::is_object, "an object");
  std::string out = "<table class=\"summary\">\n";
  out += row("scene", "<code>" + htmlEscape(report.string(r, "scene")) + "</code>");
  std::string how = htmlEscape(method);
  if (method == "structured") {
    how += ", tolerance " + figure(100 * report.number(r, "tolerance")) + "%";
  } else if (method != "elements") {
    how += ", " + figure(report.number(r, "budget")) + " samples per face (no error bound)";
  }
  out += row("method", how);
  out += row("receiving surfaces", count(report.number(totals, "surfaces")));
  if (totals.contains("cells")) out += row("cells", count(report.number(totals, "cells")));
  double evaluated = report.number(evaluations, "value");
  if (evaluations.contains("derivative")) evaluated += report.number(evaluations, "derivative");
  out += row("kernel evaluations", count(evaluated));
  if (totals.contains("max_error_bound") && totals["max_error_bound"].is_number())
    out += row("largest cell error bound",
               figure(report.number(totals, "max_error_bound")) + " " + unit);
  const bool reflected = r.contains("interreflection") && r["interreflection"].is_object() &&
                         r["interreflection"].contains("ran") &&
                         r["interreflection"]["ran"] == true;
  out += row("interreflection", reflected ? "computed" : "not computed (direct light only)");
  if (r.contains("zones") && r["zones"].is_object() && r["zones"].contains("count"))
    out += row("zones", count(report.number(r["zones"], "count")));
  out += row("solve time", figure(report.number(phases, "solve")) + " s");
  out += row("irradiance unit", unit);
  return out + "</table>\n";
}

const char* everywhereClass(const std::string& state) {
  return state == "met" ? "met" : state == "not met" ? "not-met" : "undecided";
}

// One calculation surface: statistics, requirements, plan.
std::string surfaceSection(const Document& document, const json& s, const std::string& unit,
                           const fs::path& dir, std::size_t index, bool& allMet,
                           bool& anyRequired) {
  const Document calculation{document.path, nullptr, "surfaces[" + std::to_string(index) + "]"};
  const std::string name = calculation.string(s, "name");
  std::string out = "<section class=\"surface\">\n<h2>" + htmlEscape(name) + "</h2>\n";
  out += "<table>\n";
  const json& grid = calculation.at(s, "grid", &json::is_object, "an object");
  out += row("area", figure(calculation.number(s, "area")) + " m&sup2;");
  out += row("grid", count(calculation.number(grid, "points")) + " points, spacing " +
                         figure(calculation.number(grid, "spacing")) + " m");
  out += row("E<sub>avg</sub>", figure(calculation.numberOrNull(s, "E_avg")) + " " + unit);
  out += row("E<sub>min</sub> (grid)", figure(calculation.numberOrNull(s, "E_min")) + " " + unit);
  out += row("E<sub>max</sub> (grid)", figure(calculation.numberOrNull(s, "E_max")) + " " + unit);
  out += row("U<sub>0</sub> = E<sub>min</sub> / E<sub>avg</sub>",
             figure(calculation.numberOrNull(s, "U0")));
  out += row("E<sub>min</sub> / E<sub>max</sub>",
             figure(calculation.numberOrNull(s, "E_min_over_E_max")));
  if (s.contains("E_min_certified") && s["E_min_certified"].is_object()) {
    const json& c = s["E_min_certified"];
    out += row("E<sub>min</sub> over the whole area (certified)",
               "between " + figure(calculation.number(c, "lower")) + " and " +
                   figure(calculation.number(c, "upper")) + " " + unit);
  }
  out += "</table>\n";

  if (s.contains("requirements") && s["requirements"].is_object()) {
    anyRequired = true;
    const json& req = s["requirements"];
    const bool met = calculation.at(req, "met", &json::is_boolean, "true or false").get<bool>();
    allMet = allMet && met;
    out +=
        "<table class=\"requirements\">\n<tr><th>requirement</th><th>required</th>"
        "<th>achieved</th><th>verdict</th></tr>\n";
    const std::pair<const char*, const char*> keys[] = {{"E_avg", "E<sub>avg</sub> &ge;"},
                                                        {"E_min", "E<sub>min</sub> &ge;"},
                                                        {"U0", "U<sub>0</sub> &ge;"}};
    for (const auto& [key, label] : keys) {
      if (!req.contains(key) || req[key].is_null()) continue;
      const json& c = req[key];
      const bool ok = calculation.at(c, "met", &json::is_boolean, "true or false").get<bool>();
      const std::string u = std::string(key) == "U0" ? "" : " " + unit;
      out += std::string("<tr><td>") + label + "</td><td class=\"number\">" +
             figure(calculation.number(c, "required")) + u + "</td><td class=\"number\">" +
             figure(calculation.numberOrNull(c, "achieved")) + u + "</td><td class=\"" +
             (ok ? "met" : "not-met") + "\">" + (ok ? "met" : "not met") + "</td></tr>\n";
      if (c.contains("everywhere") && c["everywhere"].is_string()) {
        const std::string state = c["everywhere"].get<std::string>();
        const json& certified = calculation.at(s, "E_min_certified", &json::is_object, "an object");
        out += std::string(
                   "<tr><td>E<sub>min</sub> &ge; over the whole area</td><td "
                   "class=\"number\">") +
               figure(calculation.number(c, "required")) + u + "</td><td class=\"number\">" +
               figure(calculation.number(certified, "lower")) + " to " +
               figure(calculation.number(certified, "upper")) + u + "</td><td class=\"" +
               everywhereClass(state) + "\">" + htmlEscape(state) + "</td></tr>\n";
      }
    }
    out += "</table>\n";
  }
  if (s.contains("plan") && s["plan"].is_string()) {
    const std::string plan = s["plan"].get<std::string>();
    // The plan is named relative to DIR; a path that leaves it is not one
    // the solve wrote.
    if (plan.empty() || plan.find('/') != std::string::npos || plan[0] == '.')
      throw InputError(calculation.path, calculation.place, "plan is not a file name in DIR");
    out += "<figure>" + image((dir / plan).string(), "plan of " + name) + "<figcaption>Plan of " +
           htmlEscape(name) + " (" + unit +
           "): false colour, the grid's values where they fit, the "
           "statistics.</figcaption></figure>\n";
  }
  return out + "</section>\n";
}

}  // namespace

std::string htmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += rest == 2 ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string solveReportHtml(const std::string& directory) {
  const fs::path dir(directory);
  const Document report = readDocument((dir / "report.json").string());
  if (!report.value.is_object() || !report.value.contains("method") ||
      !report.value.contains("totals"))
    throw InputError(report.path, "", "not the report.json of an isolux solve");
  const std::string unit = htmlEscape(report.string(report.value, "unit"));
  const std::string scene = fs::path(report.string(report.value, "scene")).filename().string();

  std::string sections;
  bool allMet = true, anyRequired = false;
  std::size_t surfaces = 0;
  const fs::path calculationPath = dir / "calculation.json";
  if (fs::exists(calculationPath)) {
    const Document calculation = readDocument(calculationPath.string());
    const json& list = calculation.at(calculation.value, "surfaces", &json::is_array, "an array");
    surfaces = list.size();
    for (std::size_t k = 0; k < list.size(); ++k)
      sections += surfaceSection(calculation, list[k], unit, dir, k, allMet, anyRequired);
  }

  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      htmlEscape("isolux report: " + scene) + "</title>\n" + kStyle + "</head>\n<body>\n<h1>" +
      htmlEscape("Lighting report: " + scene) + "</h1>\n";
  if (anyRequired) {
    page += std::string("<p class=\"verdict ") + (allMet ? "met" : "not-met") + "\">" +
            (allMet ? "Every requirement is met on its calculation grid."
                    : "Some requirements are not met (below).") +
            "</p>\n";
  }
  page += "<h2>The scene and its solve</h2>\n" + summary(report);
  if (surfaces == 0) {
    page +=
        "<p>The scene has no calculation surfaces (docs/scene-format.md, "
        "<code>calculation_surfaces</code>), so there are no statistics to report.</p>\n";
  } else {
    page +=
        "<p>Statistics over each surface's EN 12464-1 grid (its points are the cell "
        "centres); the certified minimum bounds E over the whole area from the "
        "reconstruction's cell error bounds.</p>\n";
  }
  page += sections;
  if (const fs::path view = dir / "view.png"; fs::exists(view)) {
    page += "<section class=\"surface\">\n<h2>Camera view</h2>\n<figure>" +
            image(view.string(), "camera view of the solved scene") +
            "<figcaption>The scene's camera, shaded by the solved field.</figcaption></figure>\n"
            "</section>\n";
  }
  page += "<footer>Written by <code>isolux report</code> from " +
          htmlEscape(dir.filename().empty() ? directory : dir.filename().string()) +
          "/report.json" + (surfaces > 0 ? " and calculation.json" : std::string()) +
          ".</footer>\n</body>\n</html>\n";
  return page;
}

}  // namespace isolux
