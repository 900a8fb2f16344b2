// `isolux solve` with calculation surfaces, run as a user would:
// calculation.json, calculation.csv and a plan PNG appear beside the field,
// the numbers agree with each other and with the exact light; a later solve without
// calculation surfaces removes them; bad calculation surfaces are refused
// with one line naming the file and the surface, exit 2, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sampling/irradiance.h"
#include "tests/app/cli_fixture.h"
#include "tests/support/png_read.h"

namespace isolux {
namespace {

using cli_testing::Result;
using nlohmann::json;

// A 1 m square lamp at 2.5 m over a 4 m black floor; the calculation
// surface a 1.6 x 1 m desk area at 0.8 m, given clockwise in plan.
std::string scene(const std::string& calculation) {
  return R"({"isolux": 2, "units": "photometric", "surfaces": [
  {"name": "lamp", "emission": 100,
   "vertices": [[-0.5,-0.5,2.5],[-0.5,0.5,2.5],[0.5,0.5,2.5],[0.5,-0.5,2.5]]},
  {"name": "floor", "vertices": [[-2,-2,0],[2,-2,0],[2,2,0],[-2,2,0]]}],
  "calculation_surfaces": [)" +
         calculation + "]}";
}
const std::string kDesk =
    R"({"name": "desk, east", "polygon": [[0,0],[0,1],[1.6,1],[1.6,0]], "height": 0.8})";

class CalculationCli : public cli_testing::CliFixture {};

TEST_F(CalculationCli, WritesStatisticsAndGridPoints) {
  write("scene.json", scene(kDesk));
  const Result r = run("solve scene.json --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
            "calculation-0.png calculation-0.svg calculation.csv calculation.json field.vtu "
            "isolux.vtp report.json");
  const json calc = json::parse(read("out/calculation.json"));
  EXPECT_EQ(calc["unit"], "lx");
  ASSERT_EQ(calc["surfaces"].size(), 1u);
  const json& s = calc["surfaces"][0];
  EXPECT_EQ(s["name"], "desk, east");
  EXPECT_DOUBLE_EQ(s["area"].get<double>(), 1.6);
  // d = 1.6 m (less than twice 1 m): p = 0.2 x 5^log10(1.6) = 0.278 m,
  // ceil(5.76) = 6 cells of 0.267 m; across 1 m, ceil(3.75) = 4 cells.
  EXPECT_NEAR(s["grid"]["spacing"].get<double>(), 0.2 * std::pow(5.0, std::log10(1.6)), 1e-12);
  EXPECT_EQ(s["grid"]["cells"], json::array({6, 4}));
  EXPECT_EQ(s["grid"]["points"], 24);

  // The CSV's points (the name quoted: it holds a comma), their exact
  // values, and the statistics of those values.
  const std::vector<Emitter> lamp = {PolygonEmitter::fromVertices(
      {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}}, 100.0)};
  const std::string csv = read("out/calculation.csv");
  const std::string prefix = "\"desk, east\",";
  std::string body;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "surface,x,y,z,E");
  double sum = 0, least = 1e300, most = 0;
  std::size_t n = 0;
  while (std::getline(lines, line)) {
    ASSERT_EQ(line.rfind(prefix, 0), 0u) << line;
    body += line.substr(prefix.size()) + "\n";
  }
  for (const std::vector<double>& row : cli_testing::rowsOf("x,y,z,E\n" + body, "x,y,z,E")) {
    ASSERT_EQ(row.size(), 4u);
    EXPECT_NEAR(row[2], 0.8, 1e-12);
    EXPECT_GT(row[0], 0);
    EXPECT_LT(row[0], 1.6);
    const double exact = irradiance(lamp, {row[0], row[1], row[2]}, {0, 0, 1});
    EXPECT_NEAR(row[3], exact, 0.05 * exact);
    sum += row[3];
    least = std::min(least, row[3]);
    most = std::max(most, row[3]);
    ++n;
  }
  ASSERT_EQ(n, 24u);
  EXPECT_NEAR(s["E_avg"].get<double>(), sum / 24, 1e-9 * sum);
  EXPECT_DOUBLE_EQ(s["E_min"].get<double>(), least);
  EXPECT_DOUBLE_EQ(s["E_max"].get<double>(), most);
  EXPECT_NEAR(s["U0"].get<double>(), least / (sum / 24), 1e-12);
  EXPECT_NEAR(s["E_min_over_E_max"].get<double>(), least / most, 1e-12);

  // The certified minimum: the darkest corner, (1.6, 1), lies between its
  // bounds, below every grid point.
  const json& certified = s["E_min_certified"];
  const double corner = irradiance(lamp, {1.6, 1, 0.8}, {0, 0, 1});
  EXPECT_LE(certified["lower"].get<double>(), corner);
  EXPECT_GE(certified["upper"].get<double>(), corner);
  EXPECT_LT(certified["upper"].get<double>(), least);
  EXPECT_NEAR(certified["where"][0].get<double>(), 1.6, 0.1);
  EXPECT_NEAR(certified["where"][1].get<double>(), 1, 0.1);

  // The plan: a PNG of the 1.6 x 1 m map at 400 px/m (640 x 400) with its
  // margins, title, legend and statistics box.
  EXPECT_EQ(s["plan"], "calculation-0.png");
  const isolux::testing::DecodedPng plan =
      isolux::testing::readPng((dir / "out/calculation-0.png").string());
  ASSERT_TRUE(plan.ok) << plan.message;
  EXPECT_EQ(plan.width, 24u + 640u + 150u);
  EXPECT_EQ(plan.height, 40u + 400u + 86u + 24u);

  // The same plan as SVG: well-formed XML (Python's parser), the surface's
  // name escaped in its title, the isolux lines as polylines.
  EXPECT_EQ(s["plan_svg"], "calculation-0.svg");
  const std::string svg = read("out/calculation-0.svg");
  EXPECT_NE(svg.find("<title>desk, east</title>"), std::string::npos);
  EXPECT_NE(svg.find("<polyline points="), std::string::npos);
  EXPECT_NE(svg.find("href=\"data:image/png;base64,"), std::string::npos);
  const std::string parse =
      "/usr/bin/python3 -c 'import sys, xml.etree.ElementTree as e; "
      "e.parse(sys.argv[1])' '" +
      (dir / "out/calculation-0.svg").string() + "' 2>&1";
  EXPECT_EQ(std::system(parse.c_str()), 0) << "calculation-0.svg is not well-formed XML";

  // A solve without calculation surfaces leaves none of this behind.
  write("plain.json", scene(""));
  const Result again = run("solve plain.json --out out --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "field.vtu isolux.vtp report.json");
}

// Requirements reach calculation.json with their verdicts, and `isolux
// report` turns the solve into one page that a strict HTML5 parser accepts
// (html5lib, Debian's python3-html5lib: scripts/install-deps.sh).
TEST_F(CalculationCli, RequirementsAreJudgedAndTheReportIsValidHtml) {
  write("scene.json",
        scene(R"({"name": "desk, east", "polygon": [[0,0],[0,1],[1.6,1],[1.6,0]], "height": 0.8,
                  "requirements": {"E_avg": 1, "E_min": 1, "U0": 0.1}},
                 {"name": "far <corner>", "polygon": [[1,-2],[2,-2],[2,-1],[1,-1]], "height": 0,
                  "requirements": {"E_avg": 1e6, "E_min": 1e6}})"));
  Result r = run("solve scene.json --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const json calc = json::parse(read("out/calculation.json"));
  const json& desk = calc["surfaces"][0]["requirements"];
  EXPECT_TRUE(desk["met"].get<bool>());
  EXPECT_EQ(desk["E_avg"]["achieved"], calc["surfaces"][0]["E_avg"]);
  EXPECT_EQ(desk["E_min"]["everywhere"], "met");  // 1 lx is far below the certified interval
  const json& far = calc["surfaces"][1]["requirements"];
  EXPECT_FALSE(far["met"].get<bool>());
  EXPECT_FALSE(far["E_avg"]["met"].get<bool>());
  EXPECT_EQ(far["E_min"]["everywhere"], "not met");
  EXPECT_TRUE(far["U0"].is_null());

  r = run("report out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "isolux report: wrote out/report.html\n");
  const std::string html = read("out/report.html");
  EXPECT_NE(html.find("<h2>far &lt;corner&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("Some requirements are not met"), std::string::npos);
  const std::string check =
      "/usr/bin/python3 -c 'import html5lib, sys; "
      "html5lib.HTMLParser(strict=True).parse(open(sys.argv[1], \"rb\"))' '" +
      (dir / "out/report.html").string() + "' 2>&1";
  EXPECT_EQ(std::system(check.c_str()), 0) << "html5lib refuses out/report.html";

  // Elsewhere with --out; a directory that is not a solve's: exit 2, nothing written.
  r = run("report out --out page.html");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read("page.html"), html);
  std::filesystem::create_directory(dir / "empty");
  r = run("report empty --out empty.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("empty/report.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.html"));
  r = run("report missing");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing: not a directory"), std::string::npos) << r.err;
}

TEST_F(CalculationCli, UniformBaselinesCertifyNothing) {
  // Their cells claim no bound (0): a certified minimum from them would be
  // a false claim.
  write("scene.json", scene(kDesk));
  const Result r = run("solve scene.json --out out --quiet --method uniform-linear --budget 100");
  ASSERT_EQ(r.status, 0) << r.err;
  const json calc = json::parse(read("out/calculation.json"));
  EXPECT_TRUE(calc["surfaces"][0]["E_min_certified"].is_null());
  EXPECT_GT(calc["surfaces"][0]["E_min"].get<double>(), 0);
}

TEST_F(CalculationCli, InfoShowsTheGrid) {
  write("scene.json", scene(kDesk));
  const Result r = run("info scene.json --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json info = json::parse(r.out);
  ASSERT_EQ(info["calculation_surfaces"].size(), 1u);
  const json& c = info["calculation_surfaces"][0];
  EXPECT_EQ(c["name"], "desk, east");
  EXPECT_DOUBLE_EQ(c["area"].get<double>(), 1.6);
  EXPECT_EQ(c["normal"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(c["cells"], json::array({6, 4}));
  EXPECT_EQ(c["points"], 24);
  const Result text = run("info scene.json");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("calculation surfaces: 1\n  'desk, east'"), std::string::npos)
      << text.out;
}

TEST_F(CalculationCli, BadSurfacesAreRefusedWithTheirPlace) {
  const std::string place = "scene.json: calculation surface 'desk' (calculation_surfaces[0]): ";
  write("scene.json",
        scene(R"({"name": "desk", "polygon": [[0,0,0.8],[1,0,0.8],[1,1,0.9],[0,1,0.8]]})"));
  expectRefused("solve scene.json --out out", place + "polygon is not planar");
  write("scene.json", scene(R"({"name": "desk", "polygon": [[0,0],[1,1],[2,2]], "height": 1})"));
  expectRefused("solve scene.json --out out", place + "polygon");
  write("scene.json", scene(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": NaN})"));
  expectRefused("solve scene.json --out out", "scene.json: line ");
  write("scene.json", scene(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1})"));
  expectRefused("solve scene.json --out out --method elements --element-size 0.5",
                place + "calculation surfaces are not solved by --method elements");
}

}  // namespace
}  // namespace isolux
