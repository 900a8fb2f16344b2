// Atomic output: a complete new file or the old one, never a partial one,
// and never an input overwritten by its own output.
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

namespace fs = std::filesystem;

class IoAtomicFile : public testing::TempDirTest {
 protected:
  static std::string contents(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void put(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  // Names of the files in dir, sorted, as "a b c".
  std::string listing() const { return testing::listDirectory(dir); }
};

TEST_F(IoAtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const std::string out = (dir / "out.csv").string();
  writeFileAtomically(out, "first\n");
  EXPECT_EQ(contents(out), "first\n");
  writeFileAtomically(out, "second, longer\n");
  EXPECT_EQ(contents(out), "second, longer\n");
  writeFileAtomically(out, "");
  EXPECT_EQ(contents(out), "");
  EXPECT_EQ(listing(), "out.csv");
}

TEST_F(IoAtomicFile, TemporaryIsHiddenInTheSameDirectory) {
  const std::string out = (dir / "out.csv").string();
  AtomicFile file(out);
  EXPECT_EQ(fs::path(file.temporaryPath()).parent_path(), dir);
  EXPECT_EQ(fs::path(file.temporaryPath()).filename().string().rfind(".out.csv.tmp.", 0), 0u);
  EXPECT_TRUE(fs::exists(file.temporaryPath()));
  EXPECT_FALSE(fs::exists(out));  // nothing at the destination until commit
}

TEST_F(IoAtomicFile, ExceptionBeforeCommitKeepsTheEarlierOutput) {
  const std::string out = (dir / "out.csv").string();
  put(out, "earlier result\n");
  try {
    AtomicFile file(out);
    file.write("half of a new res");
    throw std::runtime_error("computation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(contents(out), "earlier result\n");
  EXPECT_EQ(listing(), "out.csv");
}

TEST_F(IoAtomicFile, ExceptionBeforeCommitCreatesNothing) {
  const std::string out = (dir / "out.csv").string();
  try {
    AtomicFile file(out);
    file.write("partial");
    throw std::runtime_error("computation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(listing(), "");
}

TEST_F(IoAtomicFile, MissingDirectoryIsAnInputErrorNamingTheOutput) {
  const std::string out = (dir / "no" / "such" / "out.csv").string();
  try {
    writeFileAtomically(out, "x");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), out);
    EXPECT_NE(std::string(e.what()).find("cannot create a temporary file"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(listing(), "");
}

TEST_F(IoAtomicFile, DirectoryDestinationIsRefusedAndUntouched) {
  fs::create_directory(dir / "results");
  put(dir / "results" / "keep.txt", "keep");
  EXPECT_THROW(writeFileAtomically((dir / "results").string(), "x"), InputError);
  EXPECT_THROW(writeFileAtomically((dir / "results").string() + "/", "x"), InputError);
  EXPECT_EQ(contents(dir / "results" / "keep.txt"), "keep");
  EXPECT_EQ(listing(), "results");
}

TEST_F(IoAtomicFile, FailedRenameRemovesTheTemporary) {
  // The destination appears as a non-empty directory after the temporary
  // was made, so the rename at commit fails.
  const fs::path out = dir / "out.csv";
  AtomicFile file(out.string());
  file.write("data");
  fs::create_directory(out);
  put(out / "inside", "keep");
  EXPECT_THROW(file.commit(), InputError);
  EXPECT_FALSE(fs::exists(file.temporaryPath()));
  EXPECT_EQ(contents(out / "inside"), "keep");
  EXPECT_EQ(listing(), "out.csv");
}

TEST_F(IoAtomicFile, OutputThatIsAnInputIsRefused) {
  const fs::path input = dir / "points.csv";
  put(input, "x,y,z,nx,ny,nz\n");
  fs::create_symlink(input, dir / "link.csv");
  const std::string inputs[] = {(dir / "scene.json").string(), input.string()};
  for (const fs::path& same : {input, dir / "." / "points.csv", dir / "link.csv"}) {
    try {
      checkNotAnInput(same.string(), inputs);
      ADD_FAILURE() << same;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), same.string());
      EXPECT_NE(std::string(e.what()).find("is the same file as the input"), std::string::npos);
    }
  }
  // A new file, or another existing one, is fine.
  EXPECT_NO_THROW(checkNotAnInput((dir / "new.csv").string(), inputs));
  put(dir / "other.csv", "");
  EXPECT_NO_THROW(checkNotAnInput((dir / "other.csv").string(), inputs));
  EXPECT_EQ(contents(input), "x,y,z,nx,ny,nz\n");
}

}  // namespace
}  // namespace isolux
