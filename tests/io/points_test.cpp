// Receiver points CSV: strict parsing with errors naming line and column,
// normalization of normals, and an output that reads back bit for bit.
#include "io/points.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

constexpr const char* kFile = "points.csv";
constexpr const char* kHeader = "x,y,z,nx,ny,nz\n";

// Parsing `text` throws an InputError naming kFile, exactly `place`, and
// a message containing `fragment`.
void expectRejected(const std::string& text, const std::string& place,
                    const std::string& fragment) {
  SCOPED_TRACE("input: " + text);
  testing::expectInputError([&] { parsePoints(text, kFile); }, kFile, place, fragment);
}

TEST(CsvPointsParse, AcceptsSpacesCrCommentsBlankLinesAndBom) {
  const ReceiverPoints points = parsePoints(
      "\xEF\xBB\xBF# receivers on the floor\r\n"
      " x , y ,z,nx,ny,nz \r\n"
      "\n"
      "  # a comment between points\n"
      "1.5, -2, 3e-1, 0, 0, 2\r\n"
      "   \t \n"
      "-0,0.25,1E3,0,-5,0",  // no final newline
      kFile);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points.positions[0], Vec3d(1.5, -2, 0.3));
  EXPECT_EQ(points.normals[0], Vec3d(0, 0, 1));  // normalized
  EXPECT_EQ(points.positions[1], Vec3d(-0.0, 0.25, 1000));
  EXPECT_TRUE(std::signbit(points.positions[1].x));
  EXPECT_EQ(points.normals[1], Vec3d(0, -1, 0));
}

TEST(CsvPointsParse, HeaderOnlyIsAnEmptySet) {
  EXPECT_EQ(parsePoints(kHeader, kFile).size(), 0u);
}

TEST(CsvPointsParse, TinyNormalsAndUnderflowingValues) {
  const ReceiverPoints points =
      parsePoints(std::string(kHeader) + "1e-400,0,0,1e-300,0,1e-300\n", kFile);
  EXPECT_EQ(points.positions[0].x, 0.0);  // rounds to zero, as a double must
  EXPECT_NEAR(points.normals[0].x, std::sqrt(0.5), 2e-16);
  EXPECT_NEAR(points.normals[0].z, std::sqrt(0.5), 2e-16);
}

TEST(CsvPointsHeader, MustBeExactlyTheSixColumns) {
  expectRejected("x,y,z\n", "line 1", "the header must be exactly x,y,z,nx,ny,nz, not 'x,y,z'");
  expectRejected("x,y,z,nx,ny,nz,E\n", "line 1", "must be exactly");
  expectRejected("X,Y,Z,NX,NY,NZ\n", "line 1", "must be exactly");
  expectRejected("# only a comment\n\nx,z,y,nx,ny,nz\n", "line 3", "must be exactly");
  expectRejected("1,2,3,0,0,1\n", "line 1", "must be exactly");
  expectRejected("", "", "no header line");
  expectRejected("# nothing\n\n", "", "no header line");
}

TEST(CsvPointsValues, EachValueIsParsedStrictly) {
  const std::string h = kHeader;
  expectRejected(h + "1,2,3,0,0,1\n1.5x,2,3,0,0,1\n", "line 3, column 1 (x)",
                 "'1.5x' is not a number");
  expectRejected(h + "1,,3,0,0,1\n", "line 2, column 2 (y)", "empty value");
  expectRejected(h + "1,2,abc,0,0,1\n", "line 2, column 3 (z)", "'abc' is not a number");
  expectRejected(h + "1,2,3,0x1,0,1\n", "line 2, column 4 (nx)", "'0x1' is not a number");
  expectRejected(h + "1,2,3,0,+1,1\n", "line 2, column 5 (ny)", "'+1' is not a number");
  expectRejected(h + "1,2,3,0,0,1 2\n", "line 2, column 6 (nz)", "'1 2' is not a number");
  expectRejected(h + "1,2,3,0,0,\"1\"\n", "line 2, column 6 (nz)", "is not a number");
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-Infinity", "1e999", "-1e400"}) {
    expectRejected(h + "0," + bad + ",0,0,0,1\n", "line 2, column 2 (y)",
                   std::string("'") + bad + "' is not a finite number");
  }
}

TEST(CsvPointsValues, WrongColumnCountsAndZeroNormals) {
  const std::string h = kHeader;
  expectRejected(h + "1,2,3,0,0\n", "line 2", "expected 6 values (x,y,z,nx,ny,nz), found 5");
  expectRejected(h + "1,2,3,0,0,1,7\n", "line 2", "found 7");
  expectRejected(h + "1,2,3,0,0,1,\n", "line 2", "found 7");
  // Line numbers count comment and blank lines.
  expectRejected(h + "# c\n\n1,2,3,0,0,1\n1,2,3,0,0,0\n", "line 5, columns 4-6 (nx, ny, nz)",
                 "the normal is zero");
  expectRejected(h + "1,2,3,-0,0,0\n", "line 2, columns 4-6 (nx, ny, nz)", "the normal is zero");
}

TEST(CsvPointsFile, MissingFileNamesIt) {
  try {
    readPoints("/nonexistent/points.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/points.csv");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

std::vector<double> parseRow(const std::string& row) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= row.size()) {
    std::size_t end = row.find(',', start);
    if (end == std::string::npos) end = row.size();
    double v = 0;
    const auto result = std::from_chars(row.data() + start, row.data() + end, v);
    EXPECT_EQ(result.ec, std::errc()) << row;
    EXPECT_EQ(result.ptr, row.data() + end) << row;
    values.push_back(v);
    start = end + 1;
  }
  return values;
}

// %.17g is enough digits for any double to read back as itself.
TEST(CsvPointsWrite, OutputReadsBackBitForBit) {
  const double awkward[] = {0.1,
                            1.0 / 3.0,
                            -2.5e300,
                            1e-300,
                            std::numeric_limits<double>::denorm_min(),
                            std::nextafter(1.0, 2.0),
                            -0.0,
                            123456789.123456789};
  ReceiverPoints points;
  std::vector<double> irradiance;
  for (double a : awkward) {
    points.positions.push_back({a, -a, a * 0.5});
    points.normals.push_back(normalize(Vec3d(std::sin(a) + 0.1, 1, 2)));
    irradiance.push_back(a * 3);
  }
  const std::string csv = formatIrradianceCsv(points, irradiance);
  ASSERT_EQ(csv.rfind("x,y,z,nx,ny,nz,E\n", 0), 0u);

  std::vector<std::string> rows;
  for (std::size_t start = csv.find('\n') + 1; start < csv.size();) {
    const std::size_t end = csv.find('\n', start);
    rows.push_back(csv.substr(start, end - start));
    start = end + 1;
  }
  ASSERT_EQ(rows.size(), points.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> v = parseRow(rows[i]);
    ASSERT_EQ(v.size(), 7u);
    const Vec3d p{v[0], v[1], v[2]}, n{v[3], v[4], v[5]};
    EXPECT_EQ(p, points.positions[i]) << rows[i];
    EXPECT_EQ(n, points.normals[i]) << rows[i];
    EXPECT_EQ(v[6], irradiance[i]) << rows[i];
    EXPECT_EQ(std::signbit(v[0]), std::signbit(points.positions[i].x)) << rows[i];
  }

  // The position and normal columns are themselves a valid points file.
  std::string asInput = "x,y,z,nx,ny,nz\n";
  for (const std::string& row : rows)
    asInput += row.substr(0, row.rfind(',')) + "\n";
  const ReceiverPoints back = parsePoints(asInput, kFile);
  EXPECT_EQ(back.positions, points.positions);
  for (std::size_t i = 0; i < back.size(); ++i)
    EXPECT_NEAR(length(back.normals[i] - points.normals[i]), 0, 1e-15);
}

}  // namespace
}  // namespace isolux
