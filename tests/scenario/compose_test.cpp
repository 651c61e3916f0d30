// Composition: extends chains, relative paths, overrides, cycles.
#include <gtest/gtest.h>

#include "ccsim/scenario/compose.hpp"
#include "scenario_fixture.hpp"
#include "test_support.hpp"

using ccsim::scenario::composeScenario;
using ccsim::scenario::Node;
using ccsim::scenario::Override;
using ccsim::scenario::ScenarioError;
using ccsim::test::TempDir;

namespace {

std::vector<std::string> composeErrors(const std::string& path, const std::vector<Override>& o = {}) {
  try {
    composeScenario(path, o);
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  return {};
}

}  // namespace

TEST(Compose, ExtendsMergesParentUnderChild) {
  TempDir dir;
  dir.write("shared/system.yaml", "system:\n  base: {mass_kg: 10, inertia_kgm2: 1}\n");
  const auto child = dir.write("cases/a.yaml", "extends: ../shared/system.yaml\nsystem:\n  base: {mass_kg: 12}\n");
  const Node root = composeScenario(child.string(), {});
  EXPECT_EQ(root.find("extends"), nullptr);
  const Node* base = root.find("system")->find("base");
  EXPECT_EQ(base->find("mass_kg")->scalar, "12");
  EXPECT_EQ(base->find("mass_kg")->origin.str(), child.string() + ":3:19");
  EXPECT_EQ(base->find("inertia_kgm2")->scalar, "1");
  EXPECT_NE(base->find("inertia_kgm2")->origin.file.find("system.yaml"), std::string::npos);
}

TEST(Compose, ExtendsListAppliesInOrderThenTheFileItself) {
  TempDir dir;
  dir.write("p1.yaml", "x: {a: 1, b: 1, c: 1}\n");
  dir.write("p2.yaml", "x: {b: 2, c: 2}\n");
  const auto child = dir.write("c.yaml", "extends: [p1.yaml, p2.yaml]\nx: {c: 3}\n");
  const Node root = composeScenario(child.string(), {});
  EXPECT_EQ(root.find("x")->find("a")->scalar, "1");
  EXPECT_EQ(root.find("x")->find("b")->scalar, "2");
  EXPECT_EQ(root.find("x")->find("c")->scalar, "3");
}

TEST(Compose, NestedExtendsResolveRelativeToEachFile) {
  TempDir dir;
  dir.write("a/b/grand.yaml", "g: 1\n");
  dir.write("a/parent.yaml", "extends: b/grand.yaml\np: 2\n");
  const auto child = dir.write("child.yaml", "extends: a/parent.yaml\nc: 3\n");
  const Node root = composeScenario(child.string(), {});
  EXPECT_EQ(root.find("g")->scalar, "1");
  EXPECT_EQ(root.find("p")->scalar, "2");
}

TEST(Compose, IncludeCycleIsReportedAtTheExtendsThatClosesIt) {
  TempDir dir;
  dir.write("a.yaml", "extends: b.yaml\nx: 1\n");
  const auto b = dir.write("b.yaml", "y: 2\nextends: a.yaml\n");
  const auto errors = composeErrors((dir.path() / "a.yaml").string());
  EXPECT_TRUE(ccsim::test::hasError(errors, b.string() + ":2:10: extends: ", "include cycle: a.yaml -> b.yaml -> a.yaml"));
}

TEST(Compose, MissingExtendsFileNamesTheReferenceAndThePath) {
  TempDir dir;
  const auto a = dir.write("a.yaml", "x: 1\nextends: nothere.yaml\n");
  const auto errors = composeErrors(a.string());
  EXPECT_TRUE(ccsim::test::hasError(errors, a.string() + ":2:10: extends: ", "no such file"));
  EXPECT_TRUE(ccsim::test::hasError(errors, a.string(), "nothere.yaml"));
}

// A relative extends that is not beside the file is looked up in ccsim's data directory (CCSIM_DATA_DIR, else the
// source tree): README's `extends: scenarios/paper/fig5b_ccc_nonideal.yaml` works from a file in any folder. A file
// beside it wins.
TEST(Compose, ExtendsFallsBackToTheShippedScenarios) {
  TempDir dir;
  const auto mine = dir.write("mine.yaml", "extends: scenarios/tests/smoke.yaml\nx: 1\n");
  const Node root = composeScenario(mine.string(), {});
  ASSERT_NE(root.find("simulation"), nullptr);
  EXPECT_NE(root.find("simulation")->find("duration_s")->origin.file.find(std::string(CCSIM_SOURCE_DIR) +
                                                                           "/scenarios/tests/smoke.yaml"),
            std::string::npos);
  dir.write("scenarios/tests/smoke.yaml", "local: true\n");
  const Node local = composeScenario(mine.string(), {});
  EXPECT_NE(local.find("local"), nullptr);
  EXPECT_EQ(local.find("simulation"), nullptr);
  // Absent in both places: the message names both.
  const auto a = dir.write("a.yaml", "extends: scenarios/none.yaml\n");
  const auto errors = composeErrors(a.string());
  EXPECT_TRUE(ccsim::test::hasError(errors, a.string() + ":1:10: extends: ",
                                    "nor " + std::string(CCSIM_SOURCE_DIR) + "/scenarios/none.yaml in ccsim's data directory"))
      << errors.front();
}

TEST(Compose, MissingScenarioFile) {
  const auto errors = composeErrors("/nonexistent/dir/s.yaml");
  EXPECT_TRUE(ccsim::test::hasError(errors, "/nonexistent/dir/s.yaml:0:0: ", "no such scenario file"));
}

TEST(Compose, OverridesSetScalarsListsAndNewKeys) {
  TempDir dir;
  const auto a = dir.write("a.yaml", "c:\n  contact: {f_d: 1}\n  l: [1, 2, 3]\n  items:\n    - {m: 1}\n    - {m: 2}\n");
  const Node root = composeScenario(a.string(), {{"c.contact.f_d=2"}, {"c.l=[4, 5]"}, {"c.items.1.m=7"},
                                                 {"c.new.deep=true"}});
  const Node* c = root.find("c");
  EXPECT_EQ(c->find("contact")->find("f_d")->scalar, "2");
  EXPECT_EQ(c->find("contact")->find("f_d")->origin.file, "<command line --set #1>");
  ASSERT_EQ(c->find("l")->items.size(), 2u);
  EXPECT_EQ(c->find("l")->items[1].scalar, "5");
  EXPECT_EQ(c->find("items")->items[1].find("m")->scalar, "7");
  EXPECT_EQ(c->find("new")->find("deep")->scalar, "true");
}

TEST(Compose, MalformedOverridesAreErrorsNamingTheArgument) {
  TempDir dir;
  const auto a = dir.write("a.yaml", "c: {l: [1, 2]}\n");
  EXPECT_TRUE(ccsim::test::hasError(composeErrors(a.string(), {{"no_equals_sign"}}), "<command line --set #1>:1:1: ",
                                    "expected key.path=value"));
  EXPECT_TRUE(ccsim::test::hasError(composeErrors(a.string(), {{"c.x=1"}, {"c.l.5=1"}}),
                                    "<command line --set #2>:1:1: c.l.5: ", "index out of range"));
  EXPECT_TRUE(ccsim::test::hasError(composeErrors(a.string(), {{"c..x=1"}}), "<command line --set #1>:1:1: c..x: ",
                                    "empty segment"));
}
