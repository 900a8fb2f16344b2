// Batch manifests (docs/batch.md): a valid manifest reads back its items
// with paths relative to the manifest and defaults merged; every rule
// rejects its input at the line and column of the offending value, located
// independently here by searching the text; the JSON locator finds values
// through nesting, escapes and look-alike strings.
#include "io/manifest.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/json_position.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

constexpr const char* kFile = "runs/manifest.json";

// "line L, column C" of the first occurrence of `marker` in `text` (the
// oracle: counted here, not by the code under test).
std::string placeOf(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Manifest parse(const std::string& text) {
  return parseManifest(text, kFile, false);
}

// Rejected at the value that starts with `marker` (its first occurrence).
void expectRejected(const std::string& text, const std::string& marker,
                    const std::string& fragment) {
  SCOPED_TRACE("input: " + text);
  isolux::testing::expectInputError([&] { parse(text); }, kFile, placeOf(text, marker), fragment);
}

std::string withItems(const std::string& items) {
  return "{\"isolux_batch\": 1,\n \"items\": [\n" + items + "\n]}";
}

TEST(Manifest, ReadsItemsWithPathsRelativeToTheManifestAndDefaultsMerged) {
  const std::string ok = R"({"isolux_batch": 1,
 "defaults": {"solve": {"unoccluded": true}},
 "items": [
  {"name": "a", "scene": "scenes/a.json", "solve": {"tolerance": 0.02}},
  {"scene": "../b.json", "solve": {"tolerance": 0.1}},
  {"name": "u", "scene": "/abs/u.json", "solve": {"method": "uniform-quadratic", "budget": 81,
                                                   "unoccluded": false}},
  {"name": "anim", "scene": "a.json", "animation": {"frames": 5, "tracks": [
    {"surfaces": ["lamp", "shade"], "pivot": [1, 2, 3],
     "keys": [{"frame": 1, "translate": [0, 0, 1]},
              {"frame": 4, "rotate": {"axis": [0, 0, 2], "degrees": 90}}]}]}}
 ]})";
  const Manifest m = parse(ok);
  EXPECT_EQ(m.path, kFile);
  ASSERT_EQ(m.items.size(), 4u);
  EXPECT_EQ(m.items[0].name, "a");
  EXPECT_EQ(m.items[0].scene, "runs/scenes/a.json");
  EXPECT_EQ(m.items[1].name, "b");  // from the scene's file name
  EXPECT_EQ(m.items[1].scene, "b.json");
  EXPECT_EQ(m.items[2].scene, "/abs/u.json");
  EXPECT_EQ(solveArguments(m.items[0].solve),
            (std::vector<std::string>{"--tolerance", "0.02", "--unoccluded"}));
  EXPECT_EQ(solveArguments(m.items[1].solve),
            (std::vector<std::string>{"--tolerance", "0.1", "--unoccluded"}));
  EXPECT_EQ(solveArguments(m.items[2].solve),
            (std::vector<std::string>{"--method", "uniform-quadratic", "--budget", "81"}));
  EXPECT_FALSE(m.items[0].animation);
  ASSERT_TRUE(m.items[3].animation);
  const Animation& a = *m.items[3].animation;
  EXPECT_EQ(a.frames, 5);
  ASSERT_EQ(a.tracks.size(), 1u);
  EXPECT_EQ(a.tracks[0].surfaces, (std::vector<std::string>{"lamp", "shade"}));
  EXPECT_EQ(a.tracks[0].pivot, Vec3d(1, 2, 3));
  EXPECT_EQ(a.tracks[0].place, placeOf(ok, R"(["lamp", "shade"])"));
  ASSERT_EQ(a.tracks[0].keys.size(), 2u);
  EXPECT_EQ(a.tracks[0].keys[0].frame, 1);
  EXPECT_EQ(a.tracks[0].keys[0].translation, Vec3d(0, 0, 1));
  EXPECT_EQ(a.tracks[0].keys[0].angle, 0);
  EXPECT_EQ(a.tracks[0].keys[1].axis, Vec3d(0, 0, 1));  // normalized
  EXPECT_DOUBLE_EQ(a.tracks[0].keys[1].angle, std::numbers::pi / 2);
  EXPECT_EQ(m.items[3].place, placeOf(ok, R"({"name": "anim")"));
}

TEST(Manifest, DefaultsAreMergedKeyByKeyAndThenChecked) {
  // A default tolerance reaches a uniform item, which cannot take one.
  const std::string text = R"({"isolux_batch": 1, "defaults": {"solve": {"tolerance": 0.02}},
 "items": [{"name": "u", "scene": "u.json", "solve": {"method": "uniform-linear", "budget": 9}}]})";
  expectRejected(text, R"({"name": "u")", "\"tolerance\" applies only to the structured method");
}

// An item that does not name its method is solved with its scene's
// settings, which may choose a uniform method, and a uniform method's
// budget may come from them too: the manifest leaves both to the solve
// rather than refuse what `isolux solve` accepts.
TEST(Manifest, LeavesToTheSolveWhatTheScenesSettingsMayDecide) {
  const std::string text = R"({"isolux_batch": 1, "items": [
  {"name": "a", "scene": "a.json", "solve": {"budget": 100}},
  {"name": "b", "scene": "b.json", "solve": {"method": "uniform-linear"}}]})";
  const Manifest m = parseManifest(text, "m.json", false);
  ASSERT_EQ(m.items.size(), 2u);
  EXPECT_EQ(m.items[0].solve.budget, 100);
  EXPECT_EQ(m.items[1].solve.method, "uniform-linear");
  EXPECT_FALSE(m.items[1].solve.budget);
}

TEST(Manifest, RejectsEachBrokenRuleAtTheLineAndColumnOfTheValue) {
  const std::string scene = R"(  {"name": "a", "scene": "a.json")";
  expectRejected("[1]", "[1]", "must be a JSON object");
  expectRejected(R"({"items": []})", R"({"items")", "missing \"isolux_batch\"");
  expectRejected(R"({"isolux_batch": 2, "items": []})", "2", "unsupported");
  expectRejected(R"({"isolux_batch": 1, "itemz": []})", "[]", "unknown key \"itemz\"");
  expectRejected(R"({"isolux_batch": 1, "items": []})", "[]", "must not be empty");
  expectRejected(withItems(R"(  {"name": "a"})"), R"({"name")", "needs \"scene\"");
  expectRejected(withItems(R"(  {"name": "a", "scene": 3})"), "3}", "must be a string");
  expectRejected(withItems(R"(  {"name": "../a", "scene": "a.json"})"), R"("../a")",
                 "not a folder name");
  expectRejected(withItems(R"(  {"name": ".a", "scene": "a.json"})"), R"(".a")",
                 "not a folder name");
  expectRejected(withItems(R"(  {"name": "batch.json", "scene": "a.json"})"), R"("batch.json")",
                 "not a folder name");
  expectRejected(withItems(scene + "},\n" + R"(  {"name": "a", "scene": "b.json"})"),
                 R"({"name": "a", "scene": "b)", "another item is named 'a'");
  expectRejected(withItems(scene + R"(, "solve": {"tolerance": 1}})"), "1}}",
                 "items[0].solve.tolerance must be in (0, 1)");
  expectRejected(withItems(scene + R"(, "solve": {"budget": 12.5}})"), "12.5",
                 "must be an integer");
  expectRejected(withItems(scene + R"(, "solve": {"method": "structured", "budget": 100}})"),
                 R"({"name")", "\"budget\" applies only to the uniform methods");
  expectRejected(withItems(scene + R"(, "solve": {"method": "uniform-quadratic", "budget": 5}})"),
                 R"({"name")", "at least 9");
  expectRejected(withItems(scene + R"(, "solve": {"method": "adaptive"}})"), R"("adaptive")",
                 "must be one of structured, uniform-linear or uniform-quadratic");
  expectRejected(withItems(scene + R"(, "solve": {"unoccluded": 1}})"), "1}}",
                 "must be true or false");
  expectRejected(withItems(scene + R"(, "animation": {"frames": 0, "tracks": []}})"), "0,",
                 "must be in [1, 100000]");
  const std::string track = R"(, "animation": {"frames": 3, "tracks": [{"surfaces": ["lamp"], )";
  expectRejected(withItems(scene + track + R"("keys": [{"frame": 3}]}]}})"), "3}]",
                 "must be in [0, 2]");
  expectRejected(withItems(scene + track + R"("keys": [{"frame": 1}, {"frame": 1}]}]}})"),
                 R"({"frame": 1}]})", "key frames must increase");
  expectRejected(
      withItems(scene + track +
                R"("keys": [{"frame": 0, "rotate": {"axis": [0, 0, 0], "degrees": 1}}]}]}})"),
      "[0, 0, 0]", "must not be zero");
  expectRejected(withItems(scene + track + R"("keys": [{"frame": 0, "translate": [1, 2]}]}]}})"),
                 "[1, 2]", "array of 3 numbers");
  expectRejected(
      withItems(scene + track +
                R"("keys": [{"frame": 0}]}, {"surfaces": ["lamp"], "keys": [{"frame": 0}]}]}})"),
      R"("lamp"], "keys": [{"frame": 0}]}]})", "moved by another track");
  expectRejected(withItems(scene + track + R"("keys": [{"frame": 0, "scale": 2}]}]}})"), "2}]",
                 "unknown key \"scale\"");
  // After a byte-order mark (which the parser skips), columns still count bytes.
  expectRejected("\xEF\xBB\xBF" + withItems(R"(  {"scene": 3})"), "3}", "must be a string");
  // Syntax errors keep the parser's own place.
  isolux::testing::expectInputError([] { parse("{\"isolux_batch\": 1,\n  \"items\": [,]}"); },
                                    kFile, "line 2, column 13", "");
}

TEST(Manifest, ChecksThatScenesExistRelativeToTheManifest) {
  const std::string text = withItems(R"(  {"name": "a", "scene": "no_such_scene.json"})");
  isolux::testing::expectInputError([&] { parseManifest(text, kFile); }, kFile,
                                    placeOf(text, R"("no_such_scene)"),
                                    "runs/no_such_scene.json' is not a file");
}

TEST(JsonPosition, FindsValuesThroughNestingEscapesAndLookAlikes) {
  const std::string text =
      "{\"a\": \"[\\\"b\\\": 1]\", \"b\": [10, {\"c\\u0064\": [1, 2, {\"x\": true}]}, "
      "\"}\"],\n \"b2\": null}";
  const auto offset = [&](std::vector<JsonStep> path) { return jsonValueOffset(text, path); };
  EXPECT_EQ(offset({}), 0u);
  EXPECT_EQ(offset({"a"}), text.find("\"[\\\""));
  EXPECT_EQ(offset({"b"}), text.find("[10"));
  EXPECT_EQ(offset({"b", std::size_t{0}}), text.find("10"));
  EXPECT_EQ(offset({"b", std::size_t{1}, "cd"}), text.find("[1, 2"));
  EXPECT_EQ(offset({"b", std::size_t{1}, "cd", std::size_t{2}, "x"}), text.find("true"));
  EXPECT_EQ(offset({"b", std::size_t{2}}), text.find("\"}\""));
  EXPECT_EQ(offset({"b2"}), text.find("null"));
  EXPECT_FALSE(offset({"c"}));
  EXPECT_FALSE(offset({"b", std::size_t{3}}));
  EXPECT_FALSE(offset({"a", "x"}));
  EXPECT_EQ(jsonPathName(std::vector<JsonStep>{"items", std::size_t{2}, "solve", "tolerance"}),
            "items[2].solve.tolerance");
}

}  // namespace
}  // namespace isolux
