// The public facade (include/isolux/isolux.h) against the command line on
// the shipped scenes: the same code runs, so the same numbers, bit for bit
// (irradiance, probe, field.vtu); its errors; solves from several threads.
// Only the public header and libisolux: what a consumer gets.
#include <isolux/isolux.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/cli_fixture.h"

namespace {

using isolux::cli_testing::CliFixture;
using isolux::cli_testing::parseResultCsv;
namespace api = isolux::api;

std::string scenePath(const std::string& name) {
  return std::string(ISOLUX_SOURCE_DIR) + "/data/scenes/" + name;
}

// A grid of points on the floor of occluded_box (z = 0) and one on the
// box's top, all facing up.
std::vector<api::Vec3> floorPoints() {
  std::vector<api::Vec3> points;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j)
      points.push_back({-1.9 + 3.8 * i / 14.0, -1.9 + 3.8 * j / 14.0, 0.0});
  points.push_back({0.1, 0.05, 0.8});
  return points;
}

std::string pointsCsv(const std::vector<api::Vec3>& points) {
  std::string csv = "x,y,z,nx,ny,nz\n";
  char line[128];
  for (const api::Vec3& p : points) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,0,0,1\n", p[0], p[1], p[2]);
    csv += line;
  }
  return csv;
}

class Facade : public CliFixture {};

TEST_F(Facade, IrradianceIsTheCommandsBitForBit) {
  const std::vector<api::Vec3> points = floorPoints();
  const std::vector<api::Vec3> normals(points.size(), {0, 0, 1});
  write("points.csv", pointsCsv(points));
  for (const char* name :
       {"occluded_box.json", "two_lamps.json", "disc_lamp.json", "tilted_panel.json"}) {
    const api::Scene scene = api::Scene::read(scenePath(name));
    for (const bool unoccluded : {false, true}) {
      const auto r = run("irradiance '" + scenePath(name) + "' --points points.csv --out e.csv" +
                         (unoccluded ? " --unoccluded" : ""));
      ASSERT_EQ(r.status, 0) << name << ": " << r.err;
      const std::vector<double> values = api::irradiance(scene, points, normals, {unoccluded});
      const auto rows = parseResultCsv(false, read("e.csv"));
      ASSERT_EQ(rows.size(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(values[i], rows[i][6]) << name << " point " << i;
    }
  }
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  // The box shadows the floor below it.
  const std::vector<api::Vec3> below{{0.0, 0.0, 0.0}};
  const std::vector<api::Vec3> up{{0, 0, 1}};
  EXPECT_LT(api::irradiance(scene, below, up)[0], api::irradiance(scene, below, up, {true})[0]);
}

TEST_F(Facade, SolveWritesWhatTheCommandWrites) {
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  api::SolveOptions options;
  options.tolerance = 0.1;
  options.threads = 2;
  const api::Field field = api::solve(scene, options);
  field.write((dir / "api").string());
  const auto r = run("solve '" + scenePath("occluded_box.json") +
                     "' --out cli --tolerance 0.1 --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read("api/field.vtu"), read("cli/field.vtu"));
  EXPECT_EQ(read("api/discontinuities.vtp"), read("cli/discontinuities.vtp"));
  EXPECT_EQ(read("api/isolux.vtp"), read("cli/isolux.vtp"));
  EXPECT_FALSE(read("api/isolux.vtp").empty());
  EXPECT_FALSE(read("api/field.vtu").empty());
  EXPECT_EQ(listing(), "api cli");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "api"),
            isolux::testing::listDirectory(dir / "cli"));
  // report.json: the same keys; the figures but times and memory the same.
  const std::string report = field.report();
  EXPECT_NE(report.find("\"zones\""), std::string::npos);
  EXPECT_NE(report.find("\"interreflection\""), std::string::npos);

  // probe: as `isolux probe` on the command's file, bit for bit.
  const std::vector<api::Vec3> points = floorPoints();
  const std::vector<api::Vec3> normals(points.size(), {0, 0, 1});
  write("points.csv", pointsCsv(points));
  const auto p = run("probe cli/field.vtu --points points.csv --out probed.csv");
  ASSERT_EQ(p.status, 0) << p.err;
  const auto rows = parseResultCsv(true, read("probed.csv"));
  const std::vector<double> values = field.probe(points, normals);
  ASSERT_EQ(rows.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(values[i], rows[i][6]) << i;
}

TEST_F(Facade, SamplesCarryTheirCellsBoundAndTheMeshItsRegions) {
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  api::SolveOptions options;
  options.tolerance = 0.1;
  options.interreflection = false;
  const api::Field field = api::solve(scene, options);
  const api::Mesh all = field.mesh();
  std::size_t cells = 0, shadowed = 0;
  for (const api::Receiver& receiver : field.receivers()) {
    const api::Mesh mesh = field.mesh(receiver.id);
    cells += mesh.cells.size();
    for (const api::Mesh::Cell& cell : mesh.cells) {
      EXPECT_EQ(cell.surface, receiver.id);
      for (long long node : cell.nodes)
        ASSERT_LT(static_cast<std::size_t>(node), mesh.points.size());
      shadowed += cell.region != api::Mesh::kLit;
    }
  }
  EXPECT_EQ(cells, all.cells.size());
  EXPECT_GT(shadowed, 0u);  // the box's shadow on the floor: penumbra and umbra triangles
  EXPECT_FALSE(field.events().empty());
  // At each cell's first node the sample is a cell's value there and its
  // bound the cell's.
  std::vector<api::Vec3> points;
  for (std::size_t c = 0; c < all.cells.size(); c += 7)
    points.push_back(all.points[static_cast<std::size_t>(all.cells[c].nodes[0])]);
  const std::vector<api::Sample> samples = field.sample(points);
  const std::vector<double> probed = field.probe(points);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_GE(samples[i].cell, 0);
    EXPECT_EQ(samples[i].value, probed[i]);
    EXPECT_EQ(samples[i].bound, all.cells[static_cast<std::size_t>(samples[i].cell)].errorBound);
    EXPECT_GE(samples[i].bound, 0);
  }
  // Off the field: NaN, no cell.
  const std::vector<api::Vec3> away{{10, 10, 10}};
  EXPECT_TRUE(std::isnan(field.sample(away)[0].value));
  EXPECT_EQ(field.sample(away)[0].cell, -1);
}

TEST_F(Facade, APolygonSceneIsTheFileScene) {
  std::vector<api::Polygon> polygons{
      {"lamp",
       {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}},
       {100, 100, 100},
       {0, 0, 0}},
      {"floor", {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}}, {0, 0, 0}, {0.5, 0.5, 0.5}},
      {"box top",
       {{-0.3, -0.3, 0.8}, {0.3, -0.3, 0.8}, {0.3, 0.3, 0.8}, {-0.3, 0.3, 0.8}},
       {0, 0, 0},
       {0.3, 0.3, 0.3}}};
  const api::Scene memory = api::Scene::fromPolygons(polygons);
  const api::Scene file = api::Scene::read(scenePath("occluded_box.json"));
  EXPECT_EQ(memory.surfaces(), 3u);
  EXPECT_EQ(memory.emitters(), 1u);
  EXPECT_EQ(memory.path(), "<memory>");
  ASSERT_EQ(memory.receivers().size(), file.receivers().size());
  const std::vector<api::Vec3> points = floorPoints();
  const std::vector<api::Vec3> normals(points.size(), {0, 0, 1});
  const std::vector<double> a = api::irradiance(memory, points, normals);
  const std::vector<double> b = api::irradiance(file, points, normals);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << i;
}

// Error(kind) whose message is `message`.
template <class Call>
void expectError(Call call, api::Error::Kind kind, const std::string& message) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected " << message;
  } catch (const api::Error& e) {
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(kind));
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST_F(Facade, ErrorsAreTheCommandsMessages) {
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  api::SolveOptions bad;
  bad.tolerance = 1.5;
  expectError([&] { api::solve(scene, bad); }, api::Error::Kind::kUsage,
              "solve: --tolerance: must be in (0, 1) (0.05 is 5%), got 1.5");
  const auto r = run("solve '" + scenePath("occluded_box.json") + "' --out x --tolerance 1.5");
  EXPECT_EQ(r.err, "isolux: solve: --tolerance: must be in (0, 1) (0.05 is 5%), got 1.5\n");
  api::SolveOptions budget;
  budget.budget = 16;
  expectError([&] { api::solve(scene, budget); }, api::Error::Kind::kUsage,
              "solve: --budget applies only to the uniform methods: the structured method "
              "chooses its own samples (report.json counts them)");
  expectError([] { api::Scene::read("no-such-scene.json"); }, api::Error::Kind::kInput,
              "no-such-scene.json: cannot open: No such file or directory");
  const std::vector<api::Polygon> bent{
      {"bent", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}}, {1, 1, 1}, {0, 0, 0}}};
  try {
    api::Scene::fromPolygons(bent);
    ADD_FAILURE() << "a non-planar polygon was accepted";
  } catch (const api::Error& e) {
    EXPECT_EQ(e.kind(), api::Error::Kind::kInput);
    EXPECT_EQ(std::string(e.what()).rfind("<memory>: surface 'bent' (surfaces[0])", 0), 0u)
        << e.what();
  }
  const std::vector<api::Polygon> nan{
      {"", {{0, 0, 0}, {1, 0, NAN}, {1, 1, 0}}, {1, 1, 1}, {0, 0, 0}}};
  expectError([&] { api::Scene::fromPolygons(nan); }, api::Error::Kind::kInput,
              "<memory>: surfaces[0]: vertices[1]: is not finite");
  const std::vector<api::Vec3> points{{0, 0, 0}}, zero{{0, 0, 0}};
  expectError([&] { api::irradiance(scene, points, zero); }, api::Error::Kind::kInput,
              "normals[0]: is zero");
  expectError([&] { api::irradiance(scene, points, {}); }, api::Error::Kind::kUsage,
              "normals: 0 normals for 1 points");
}

TEST_F(Facade, SolvesFromSeveralThreadsAreTheSolvesOneAfterAnother) {
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  api::SolveOptions options;
  options.tolerance = 0.2;
  const std::vector<api::Vec3> points = floorPoints();
  const std::vector<double> alone = api::solve(scene, options).probe(points);
  std::vector<std::vector<double>> together(3);
  std::vector<std::thread> threads;
  for (auto& out : together)
    threads.emplace_back([&] { out = api::solve(scene, options).probe(points); });
  for (std::thread& t : threads)
    t.join();
  for (const auto& out : together)
    EXPECT_EQ(out, alone);
}

TEST_F(Facade, CancelStopsASolve) {
  const api::Scene scene = api::Scene::read(scenePath("occluded_box.json"));
  api::cancel();
  expectError([&] { api::solve(scene); }, api::Error::Kind::kCancelled, "interrupted");
  api::resetCancel();
  api::SolveOptions options;
  options.tolerance = 0.2;
  EXPECT_NO_THROW(api::solve(scene, options));
}

// A scene with a luminaire (a 0.6 x 0.3 m opening, a type C table with
// upward light) and a plate that shadows part of it: the library's
// irradiance is the command's, bit for bit, with shadows and without, at
// the default bound and a tighter one; the cylindrical irradiance refuses
// the luminaire as the command does.
TEST_F(Facade, LuminaireIrradianceIsTheCommandsBitForBit) {
  write("panel.ies",
        "IESNA:LM-63-2002\n[TEST] isolux facade test\nTILT=NONE\n"
        "1 -1 1 5 3 1 2 0.3 0.6 0\n1 1 40\n0 45 90 135 180\n0 90 180\n"
        "1000 800 300 100 50\n1000 700 200 80 50\n1000 600 150 60 50\n");
  write("scene.json", R"({"isolux": 2, "units": "photometric",
    "surfaces": [{"name": "floor", "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]},
                 {"name": "plate", "vertices": [[-1,-1,1.5],[0.1,-1,1.5],[0.1,1,1.5],[-1,1,1.5]]}],
    "luminaires": [{"name": "L1", "photometry": "panel.ies", "position": [0, 0, 2]}]})");
  std::vector<api::Vec3> points;
  for (int i = 0; i < 7; ++i)
    points.push_back({-1.5 + 0.5 * i, 0.2, 0.0});
  const std::vector<api::Vec3> normals(points.size(), {0, 0, 1});
  write("points.csv", pointsCsv(points));
  const api::Scene scene = api::Scene::read((dir / "scene.json").string());
  for (const bool unoccluded : {false, true}) {
    for (const double tolerance : {0.01, 0.002}) {
      const auto r = run("irradiance scene.json --points points.csv --out e.csv --tolerance " +
                         std::to_string(tolerance) + (unoccluded ? " --unoccluded" : ""));
      ASSERT_EQ(r.status, 0) << r.err;
      const std::vector<double> values =
          api::irradiance(scene, points, normals, {unoccluded, tolerance});
      const auto rows = parseResultCsv(false, read("e.csv"));
      ASSERT_EQ(rows.size(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(values[i], rows[i][6]) << unoccluded << " " << tolerance << " point " << i;
    }
  }
  // The plate darkens the floor under the opening.
  EXPECT_LT(api::irradiance(scene, points, normals)[3],
            api::irradiance(scene, points, normals, {true})[3]);
  expectError([&] { api::cylindricalIrradiance(scene, points, normals); }, api::Error::Kind::kInput,
              (dir / "scene.json").string() +
                  ": luminaire 'L1' (luminaires[0]): luminaires are not included in the "
                  "cylindrical irradiance yet");
  expectError(
      [&] {
        api::semiCylindricalIrradiance(scene, points, normals, {1, 0, 0});
      },
      api::Error::Kind::kInput,
      (dir / "scene.json").string() +
          ": luminaire 'L1' (luminaires[0]): luminaires are not included in the "
          "semi-cylindrical irradiance yet");
  expectError(
      [&] {
        api::irradiance(scene, points, normals, {false, 1.5});
      },
      api::Error::Kind::kUsage,
      "irradiance: tolerance: must be in (0, 1) (0.001 is 0.1%), got 1.5");
}

}  // namespace
