// Reference tables (io/reference_csv.h): columns found by name in any
// order, comments skipped, the direct part read when present, and errors
// that name the line and the column.
#include "io/reference_csv.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

constexpr const char* kFile = "ref.csv";

void expectRejected(const std::string& text, const std::string& place,
                    const std::string& fragment) {
  SCOPED_TRACE("input: " + text);
  testing::expectInputError([&] { parseReferenceCsv(text, kFile); }, kFile, place, fragment);
}

TEST(ReferenceCsv, ReadsNamedColumnsInAnyOrderAndSkipsComments) {
  const ReferenceTable t = parseReferenceCsv(
      "# made by isolux reference\n"
      "E_standard_error,E,extra,nz,ny,nx,z,y,x,surface_id,E_direct,E_direct_standard_error\n"
      "0.5,10,7,2,0,0,3,2,1,4,6,0.25\r\n"
      "\n"
      "0,0,7,0,-1,0,0,0,0,12,0,0\n",
      kFile);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.surfaceIds[0], 4);
  EXPECT_EQ(t.positions[0], (Vec3d{1, 2, 3}));
  EXPECT_EQ(t.normals[0], (Vec3d{0, 0, 1}));  // normalized
  EXPECT_EQ(t.irradiance[0], 10);
  EXPECT_EQ(t.standardError[0], 0.5);
  ASSERT_EQ(t.direct.size(), 2u);
  EXPECT_EQ(t.direct[0], 6);
  EXPECT_EQ(t.directStandardError[0], 0.25);
  EXPECT_EQ(t.surfaceIds[1], 12);
  EXPECT_EQ(t.normals[1], (Vec3d{0, -1, 0}));
}

TEST(ReferenceCsv, WithoutTheDirectColumnsTheDirectPartIsEmpty) {
  const ReferenceTable t = parseReferenceCsv(
      "surface_id,x,y,z,nx,ny,nz,E,E_standard_error,E_direct\n0,0,0,0,0,0,1,3,0.1,2\n", kFile);
  EXPECT_EQ(t.size(), 1u);
  EXPECT_TRUE(t.direct.empty());
}

TEST(ReferenceCsv, ErrorsNameTheLineAndColumn) {
  const std::string header = "surface_id,x,y,z,nx,ny,nz,E,E_standard_error\n";
  expectRejected("surface_id,x,y,z,nx,ny,nz,E\n", "line 1", "no column 'E_standard_error'");
  expectRejected("", "", "no header line");
  expectRejected(header + "0,0,0,0,0,0,1,3\n", "line 2", "expected 9 values");
  expectRejected(header + "0,0,0,zero,0,0,1,3,0.1\n", "line 2, column 4 (z)", "'zero'");
  expectRejected(header + "0,0,0,0,0,0,1,nan,0.1\n", "line 2, column 8 (E)", "not a finite");
  expectRejected(header + "1.5,0,0,0,0,0,1,3,0.1\n", "line 2, column 1 (surface_id)",
                 "non-negative integer");
  expectRejected(header + "-1,0,0,0,0,0,1,3,0.1\n", "line 2, column 1 (surface_id)",
                 "non-negative integer");
  expectRejected(header + "0,0,0,0,0,0,0,3,0.1\n", "line 2", "the normal");
  expectRejected(header + "0,0,0,0,0,0,1,3,-0.1\n", "line 2, column 9 (E_standard_error)",
                 "cannot be negative");
}

}  // namespace
}  // namespace isolux
