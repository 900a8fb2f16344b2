// Helpers shared by test binaries of more than one library: checking that
// bad input is rejected with a message naming the file and the place, and
// listing what a run left in a directory.
#pragma once

#include <cstdlib>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace isolux::testing {

// parse() throws an InputError with exactly this file and place whose message contains fragment.
template <class Parse>
void expectInputError(Parse parse, const std::string& file, const std::string& place,
                      const std::string& fragment) {
  try {
    parse();
    ADD_FAILURE() << "accepted: expected an InputError at '" << place << "' containing '"
                  << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.where(), place) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message '" << e.what() << "' lacks '" << fragment << "'";
  }
}

// The names of the entries in dir, sorted and joined by spaces ("a.json b.csv"); "" if empty.
inline std::string listDirectory(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& name : names)
    out += (out.empty() ? "" : " ") + name;
  return out;
}

// A fresh temporary directory per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "isolux_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

}  // namespace isolux::testing
