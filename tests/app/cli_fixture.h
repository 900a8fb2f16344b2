// Running the real `isolux` executable from a test, as a user would: each
// test gets a fresh temporary directory to run in, and helpers to write
// inputs, read outputs and list what a run left behind.
#pragma once

#include <vector>

#include <cmath>

#include <charconv>

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/test_support.h"

namespace isolux::cli_testing {

// A 2 m cube seen from inside: every face towards the centre, the ceiling
// emitting (reflectance 0), the other faces reflecting 0.5. A convex
// enclosure, so no visibility is needed (the interreflection tests' scene).
inline constexpr const char* kClosedCube = R"({"isolux": 1, "surfaces": [
  {"name": "ceiling", "emission": 10, "vertices": [[0,0,2],[0,2,2],[2,2,2],[2,0,2]]},
  {"name": "floor", "reflectance": 0.5, "vertices": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]]},
  {"name": "south", "reflectance": 0.5, "vertices": [[0,0,0],[0,0,2],[2,0,2],[2,0,0]]},
  {"name": "north", "reflectance": 0.5, "vertices": [[0,2,0],[2,2,0],[2,2,2],[0,2,2]]},
  {"name": "west", "reflectance": 0.5, "vertices": [[0,0,0],[0,2,0],[0,2,2],[0,0,2]]},
  {"name": "east", "reflectance": 0.5, "vertices": [[2,0,0],[2,0,2],[2,2,2],[2,2,0]]}]})";

struct Result {
  int status = -1;
  std::string out, err;
};

// stderr holds exactly one line, "isolux: " + a message starting with `start`.
inline void expectOneLineError(const Result& r, const std::string& start) {
  EXPECT_EQ(r.err.rfind("isolux: " + start, 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

class CliFixture : public isolux::testing::TempDirTest {
 protected:
  // Runs `isolux ARGS` inside dir (so relative paths land there).
  Result run(const std::string& args) const {
    const std::string command = "cd '" + dir.string() + "' && '" ISOLUX_EXECUTABLE "' " + args +
                                " >'" + (dir / ".stdout").string() + "' 2>'" +
                                (dir / ".stderr").string() + "'";
    const int wait = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(wait) ? WEXITSTATUS(wait) : -1;
    r.out = read(".stdout");
    r.err = read(".stderr");
    std::filesystem::remove(dir / ".stdout");
    std::filesystem::remove(dir / ".stderr");
    return r;
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir / name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  bool exists(const std::string& name) const { return std::filesystem::exists(dir / name); }
  // The files in dir, sorted ("a.json b.csv"): no temporaries left behind.
  std::string listing() const { return isolux::testing::listDirectory(dir); }
  // A refused run: status 2, nothing on stdout, one line on stderr starting
  // with `start`, and the test directory as it was (no output, no
  // temporary).
  void expectRefused(const std::string& args, const std::string& start) const {
    const std::string before = listing();
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    expectOneLineError(r, start);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(listing(), before) << args;
  }
};

// The numeric rows of a CSV after its header line (checked against
// `header`; '#' comment lines before it are skipped).
inline std::vector<std::vector<double>> rowsOf(const std::string& csv, const std::string& header) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
  }
  EXPECT_EQ(line, header);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      double v = 0;
      EXPECT_EQ(std::from_chars(field.data(), field.data() + field.size(), v).ec, std::errc())
          << line;
      row.push_back(v);
    }
    rows.push_back(row);
  }
  return rows;
}

// The rows of an x,y,z,nx,ny,nz,E result CSV, checking its header; "nan" is
// accepted in E only when allowNan (probe output off the field).
inline std::vector<std::vector<double>> parseResultCsv(bool allowNan, const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  EXPECT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "x,y,z,nx,ny,nz,E");
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      if (allowNan && field == "nan") {
        row.push_back(std::nan(""));
        continue;
      }
      double v = 0;
      const auto result = std::from_chars(field.data(), field.data() + field.size(), v);
      EXPECT_EQ(result.ec, std::errc()) << line;
      EXPECT_EQ(result.ptr, field.data() + field.size()) << line;
      row.push_back(v);
    }
    EXPECT_EQ(row.size(), 7u) << line;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace isolux::cli_testing
