// The HTML report of a solve (io/html_report.h): base64 against RFC 4648's
// vectors, escaping, a page built from a solve's files (names escaped,
// verdicts, images embedded byte for byte), and every broken input refused
// naming its file.
#include "io/html_report.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/image.h"
#include "io/read_file.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

using namespace std::string_literals;

TEST(HtmlReport, Base64MatchesTheRfcVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00\x80", 4)), "//4AgA==");
}

TEST(HtmlReport, EscapesMarkup) {
  EXPECT_EQ(htmlEscape(R"(<desk "A" & 'B'>)"), "&lt;desk &quot;A&quot; &amp; &#39;B&#39;&gt;");
  EXPECT_EQ(htmlEscape("plain"), "plain");
}

class HtmlReportDir : public testing::TempDirTest {
 protected:
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  void writeSolve(const std::string& calculation) const {
    write("report.json", R"({"method": "structured", "tolerance": 0.05, "budget": null,
      "unit": "lx", "scene": "scenes/<office>.json",
      "totals": {"surfaces": 3, "evaluations": {"value": 1000, "derivative": 20}, "cells": 40,
                 "max_error_bound": 1.5, "seconds": 0.1},
      "phases": {"read": 0.01, "solve": 2.5, "write": 0.2},
      "interreflection": {"ran": true}, "zones": {"count": 1}})");
    if (!calculation.empty()) write("calculation.json", calculation);
    const std::vector<std::uint8_t> rgb(2 * 2 * 3, 200);
    writePng((dir / "calculation-0.png").string(), 2, 2, rgb);
  }
  std::string page() const { return solveReportHtml(dir.string()); }
};

const std::string kCalculation = R"({"unit": "lx", "surfaces": [
  {"name": "desk <east>", "area": 1.6, "grid": {"spacing": 0.278, "points": 24},
   "E_avg": 606.5, "E_min": 499.3, "E_max": 700, "U0": 0.8233, "E_min_over_E_max": 0.71,
   "E_min_certified": {"lower": 435.6, "upper": 462.7, "where": [2.7, 2.6, 0.76]},
   "requirements": {"met": false,
     "E_avg": {"required": 750, "achieved": 606.5, "met": false},
     "E_min": {"required": 450, "achieved": 499.3, "met": true, "everywhere": "undecided"},
     "U0": null},
   "plan": "calculation-0.png"}]})";

TEST_F(HtmlReportDir, APageOfTheSolveWithItsVerdictsAndPlans) {
  writeSolve(kCalculation);
  const std::string html = page();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<title>isolux report: &lt;office&gt;.json</title>"), std::string::npos);
  EXPECT_NE(html.find("<h2>desk &lt;east&gt;</h2>"), std::string::npos);
  EXPECT_EQ(html.find("<east>"), std::string::npos);
  EXPECT_NE(html.find("structured, tolerance 5%"), std::string::npos);
  EXPECT_NE(html.find("<td>1,020</td>"), std::string::npos);  // evaluations, grouped
  EXPECT_NE(html.find("Some requirements are not met"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"not-met\">not met</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"met\">met</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"undecided\">undecided</td>"), std::string::npos);
  EXPECT_NE(html.find("between 435.6 and 462.7 lx"), std::string::npos);
  // The plan embedded byte for byte; no camera view without view.png.
  const std::string png = readTextFile((dir / "calculation-0.png").string());
  EXPECT_NE(html.find("data:image/png;base64," + base64(png) + "\""), std::string::npos);
  EXPECT_EQ(html.find("Camera view"), std::string::npos);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
}

TEST_F(HtmlReportDir, EveryRequirementMetAndTheCameraView) {
  std::string all = kCalculation;
  all.replace(all.find(R"("met": false,)"), 13, R"("met": true,)");
  writeSolve(all);
  std::filesystem::copy_file(dir / "calculation-0.png", dir / "view.png");
  const std::string html = page();
  EXPECT_NE(html.find("Every requirement is met"), std::string::npos);
  EXPECT_NE(html.find("<h2>Camera view</h2>"), std::string::npos);
}

TEST_F(HtmlReportDir, WithoutCalculationSurfacesOnlyTheSummary) {
  writeSolve("");
  const std::string html = page();
  EXPECT_NE(html.find("no calculation surfaces"), std::string::npos);
  EXPECT_EQ(html.find("requirement"), std::string::npos);
}

TEST_F(HtmlReportDir, BrokenInputsAreRefusedNamingTheirFile) {
  const std::string report = (dir / "report.json").string();
  const std::string calculation = (dir / "calculation.json").string();
  testing::expectInputError([&] { page(); }, report, "", "");  // missing
  write("report.json", "{\"method\": ");
  testing::expectInputError([&] { page(); }, report, "line 1, column 12", "");
  write("report.json", R"({"surfaces": []})");
  testing::expectInputError([&] { page(); }, report, "", "not the report.json of an isolux solve");
  writeSolve(R"({"unit": "lx", "surfaces": [{"name": "d"}]})");
  testing::expectInputError([&] { page(); }, calculation, "surfaces[0]", "must be");
  std::string escaping = kCalculation;
  escaping.replace(escaping.find("calculation-0.png"), 17, "../secret.png");
  writeSolve(escaping);
  testing::expectInputError([&] { page(); }, calculation, "surfaces[0]",
                            "plan is not a file name in DIR");
  writeSolve(kCalculation);
  write("calculation-0.png", "GIF89a");
  testing::expectInputError([&] { page(); }, (dir / "calculation-0.png").string(), "",
                            "not a PNG image");
}

// Values of the wrong type anywhere a page reads are bad input (exit 2),
// never an exception of the JSON library (exit 1).
TEST_F(HtmlReportDir, WrongTypesAreInputErrors) {
  const std::string report = R"({"method": "structured", "tolerance": 0.05, "unit": "lx",
      "scene": "s.json", "totals": {"surfaces": 1, "evaluations": {"value": 1}},
      "phases": {"solve": 1}, "interreflection": {"ran": "yes"}, "zones": {"count": 2}})";
  writeSolve("");
  write("report.json", report);
  EXPECT_NO_THROW(page());  // "ran": "yes" is not true: not computed
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {R"("tolerance": 0.05)", R"("tolerance": "5%")"},
           {R"("surfaces": 1)", R"("surfaces": [1])"},
           {R"("evaluations": {"value": 1})", R"("evaluations": 7)"},
           {R"("count": 2)", R"("count": null)"},
           {R"("solve": 1)", R"("solve": true)"},
           {R"("unit": "lx")", R"("unit": 3)"}}) {
    std::string broken = report;
    broken.replace(broken.find(from), from.size(), to);
    write("report.json", broken);
    EXPECT_THROW(page(), InputError) << to;
  }
  write("report.json", report);
  for (const std::string& calculation :
       {std::string(R"({"surfaces": 3})"), std::string(R"({"surfaces": [3]})"),
        std::string(R"({"surfaces": [{"name": "d", "area": 1, "grid": [], "E_avg": 1}]})"),
        R"({"surfaces": [{"name": "d", "area": 1, "grid": {"points": 1, "spacing": 1},
            "E_avg": 1, "E_min": 1, "E_max": 1, "U0": 1, "E_min_over_E_max": 1,
            "requirements": {"met": true, "E_avg": 5}}]})"s,
        R"({"surfaces": [{"name": "d", "area": 1, "grid": {"points": 1, "spacing": 1},
            "E_avg": 1, "E_min": 1, "E_max": 1, "U0": 1, "E_min_over_E_max": 1,
            "requirements": {"met": true, "E_min": {"required": 1, "achieved": 1, "met": true,
            "everywhere": "met"}}}]})"s}) {
    write("calculation.json", calculation);
    EXPECT_THROW(page(), InputError) << calculation;
  }
}

}  // namespace
}  // namespace isolux
