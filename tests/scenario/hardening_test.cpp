// Hostile scenario files: each is refused (or loaded) quickly, with a diagnostic at file:line:col,
// instead of running for minutes, exhausting memory, or being silently misread.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>

#include "ccsim/scenario/compose.hpp"
#include "ccsim/scenario/schema.hpp"
#include "ccsim/scenario/tree.hpp"
#include "scenario_fixture.hpp"
#include "test_support.hpp"

using ccsim::scenario::composeScenario;
using ccsim::scenario::Node;
using ccsim::scenario::ScenarioError;
using ccsim::test::hasError;
using ccsim::test::loadErrors;
using ccsim::test::TempDir;
using ccsim::test::withExtra;
using ccsim::test::withLine;

namespace {

// Runs `f`, returns the seconds it took.
double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> composeErrors(const std::string& path) {
  try {
    composeScenario(path, {});
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  return {};
}

// The classic "billion laughs": ten levels, each a list of ten aliases of the level below
// (10^10 nodes once expanded, from well under a kilobyte of text).
std::string aliasBomb() {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

}  // namespace

class Hardening : public ::testing::Test {
 protected:
  TempDir dir;
  std::string file() const { return (dir.path() / "s.yaml").string(); }
  std::string at(int line, int col) const {
    return file() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  }
};

TEST_F(Hardening, AliasBombIsRefusedQuicklyAtTheAliasThatPassesTheNodeLimit) {
  const std::string bomb = aliasBomb();
  EXPECT_LT(bomb.size(), 700u);
  std::vector<std::string> errors;
  const double s = seconds([&] { errors = loadErrors(dir, bomb); });
  ASSERT_EQ(errors.size(), 1u);
  // a4 (10^5 nodes) fits; a5 (10^6) does not: refused at its second alias (line 6, column 15), before copying it.
  EXPECT_TRUE(hasError(errors, file() + ":6:15: a5.1: ",
                       "too many YAML nodes: more than 250000 after expanding aliases"));
  // Bounded by where it stops, not by a clock (the machine is shared; the unbounded code ran for minutes and is caught
  // by CTest's timeout): s is reported only.
  RecordProperty("seconds", std::to_string(s));
}

TEST_F(Hardening, AliasesWithinTheLimitStillExpand) {
  const Node root = ccsim::scenario::parseYaml("a: &p [1, 2]\nb: *p\nc: {k: *p}\n", "f.yaml");
  ASSERT_EQ(root.find("b")->items.size(), 2u);
  EXPECT_EQ(root.find("c")->find("k")->items[1].scalar, "2");
  EXPECT_EQ(root.find("b")->items[1].origin.str(), "f.yaml:1:11");  // where the anchored value was written
}

TEST_F(Hardening, FileLargerThanTheSizeLimitIsRefusedBeforeParsing) {
  // A comment-only file just over 16 MiB: valid YAML, refused by its size alone.
  std::string big(ccsim::scenario::kMaxFileBytes + 1, ' ');
  big[0] = '#';
  std::vector<std::string> errors;
  const double s = seconds([&] { errors = loadErrors(dir, big); });
  EXPECT_TRUE(hasError(errors, at(1, 1), "file too large: more than 16777216 bytes (the limit is 16 MiB)"));
  // Bounded by where it stops, not by a clock (the machine is shared; the unbounded code ran for minutes and is caught
  // by CTest's timeout): s is reported only.
  RecordProperty("seconds", std::to_string(s));
  // An --set value goes through the same parser and the same limit.
  EXPECT_THROW(ccsim::scenario::parseYaml(big, "<command line --set #1>"), ScenarioError);
}

TEST_F(Hardening, OverlongListIsRefusedWhileReadingWithItsLine) {
  // 200 000 numbers (1.2 MB), longer than any list the schema allows: refused at the list, while reading.
  std::string list = "outputs:\n  snapshot_times_s: [";
  for (int i = 0; i < 200000; ++i) list += (i ? ", " : "") + std::to_string(i % 10);
  list += "]\n";
  std::vector<std::string> errors;
  const double s = seconds([&] { errors = loadErrors(dir, withExtra(list)); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(hasError(errors, at(20, 21) + "outputs.snapshot_times_s: ", "list too long: more than 100000 items"));
  // Bounded by where it stops, not by a clock (the machine is shared; the unbounded code ran for minutes and is caught
  // by CTest's timeout): s is reported only.
  RecordProperty("seconds", std::to_string(s));
}

TEST_F(Hardening, ParseLimitOnListsIsAboveEverySchemaMaxItems) {
  // A list the schema accepts must never be refused by the early limit.
  std::function<void(const ccsim::scenario::Field&, const std::string&)> walk =
      [&](const ccsim::scenario::Field& f, const std::string& path) {
        if (f.type == ccsim::scenario::Type::List || f.type == ccsim::scenario::Type::NumberList) {
          EXPECT_LE(static_cast<std::size_t>(f.max_items), ccsim::scenario::kMaxListItems) << path;
        }
        for (const auto& c : f.children) walk(c, path + "." + c.key);
      };
  walk(ccsim::scenario::scenarioSchema(), "");
}

TEST_F(Hardening, DiamondOfExtendsLoadsEachFileOnce) {
  // f0 extends f1 twice, f1 extends f2 twice, ... f16: 2^16 loads of f16 without a cache.
  const int n = 17;
  for (int i = 0; i < n; ++i) {
    const std::string next = "f" + std::to_string(i + 1) + ".yaml";
    std::string text;
    if (i + 1 < n) text += "extends: [" + next + ", ./" + next + "]\n";  // two spellings, one canonical path
    text += "k" + std::to_string(i) + ": " + std::to_string(i) + "\nshared: {from: f" + std::to_string(i) + "}\n";
    dir.write("f" + std::to_string(i) + ".yaml", text);
  }
  Node root;
  const double s = seconds([&] { root = composeScenario((dir.path() / "f0.yaml").string(), {}); });
  // Not a performance bound: a guard against the exponential path (2^16 loads took over 60 s) with a 30x margin over
  // a loaded machine's worst (once a file, it takes milliseconds).
  EXPECT_LT(s, 30.0) << "took " << s << " s: each file loaded more than once?";
  for (int i = 0; i < n; ++i) ASSERT_NE(root.find("k" + std::to_string(i)), nullptr) << i;
  // Origins still name the file each value came from; the file itself wins over its parents.
  EXPECT_EQ(root.find("k16")->origin.str(), (dir.path() / "f16.yaml").string() + ":1:6");
  EXPECT_EQ(root.find("shared")->find("from")->scalar, "f0");
  EXPECT_EQ(root.find("shared")->find("from")->origin.file, (dir.path() / "f0.yaml").string());
}

TEST_F(Hardening, CycleIsStillFoundBehindACachedFile) {
  // c.yaml is composed (and cached) through the first parent; the second parent then closes a cycle.
  dir.write("c.yaml", "x: 1\n");
  dir.write("b.yaml", "extends: [c.yaml, a.yaml]\n");
  const auto a = dir.write("a.yaml", "extends: [c.yaml, b.yaml]\n");
  const auto errors = composeErrors(a.string());
  EXPECT_TRUE(hasError(errors, (dir.path() / "b.yaml").string() + ":1:19: extends: ",
                       "include cycle: a.yaml -> b.yaml -> a.yaml"));
}

TEST_F(Hardening, SecondYamlDocumentIsRefusedWhereItStarts) {
  const auto errors = loadErrors(dir, withExtra("---\nsimulation: {duration_s: 5}\n"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(hasError(errors, at(19, 1), "a scenario file holds one YAML document"));
  // A leading `---` (an explicit first document) is fine.
  EXPECT_TRUE(loadErrors(dir, "---\n" + ccsim::test::joinLines(ccsim::test::minimalLines())).empty());
}

TEST_F(Hardening, TaggedStringIsNotANumber) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(5, "    mass_kg: !!str 19.7")), at(5, 14) + "system.base.mass_kg: ",
                       "expected a number, got the string '19.7'"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(8, "    mount_m: [0, !!str 0.16]")),
                       at(8, 18) + "system.arm.mount_m.1: ", "expected a number"));
  // The tree keeps it as a string (and writes it back quoted); other tags leave a number a number.
  const Node root = ccsim::scenario::parseYaml("a: !!str 1\nb: !!float 1\n", "f.yaml");
  EXPECT_TRUE(root.find("a")->quoted);
  EXPECT_FALSE(root.find("b")->quoted);
  EXPECT_EQ(ccsim::scenario::emitYaml(root), "a: \"1\"\nb: 1\n");
}

TEST_F(Hardening, IntegerKeysMustBeWrittenAsIntegers) {
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  fps: 30.0\n")), at(20, 8) + "render.fps: ",
                       "expected an integer, got '30.0'"));
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  width: 1.28e3\n")), at(20, 10) + "render.width: ",
                       "expected an integer, got '1.28e3'"));
  EXPECT_TRUE(loadErrors(dir, withExtra("render:\n  fps: +30\n")).empty());
}

TEST_F(Hardening, IntegerListItemsMustBeWrittenAsIntegers) {
  const auto errors = loadErrors(dir, withExtra("outputs:\n  plot_size_px: [100.5, 64.2]\n"));
  EXPECT_TRUE(hasError(errors, at(20, 18) + "outputs.plot_size_px.0: ", "expected an integer, got '100.5'"));
  EXPECT_TRUE(hasError(errors, at(20, 25) + "outputs.plot_size_px.1: ", "expected an integer, got '64.2'"));
  EXPECT_TRUE(loadErrors(dir, withExtra("outputs:\n  plot_size_px: [800, 600]\n")).empty());
}
