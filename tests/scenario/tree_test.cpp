// The YAML tree: origins of keys and values, quoting, merging, emitting.
#include <gtest/gtest.h>

#include "ccsim/scenario/tree.hpp"

using ccsim::scenario::emitYaml;
using ccsim::scenario::mergeInto;
using ccsim::scenario::Node;
using ccsim::scenario::parseYaml;
using ccsim::scenario::ScenarioError;

TEST(Tree, RecordsLineAndColumnOfKeysAndValues) {
  const Node root = parseYaml("a:\n  b: 12\n  c: [1, 2]\n", "f.yaml");
  const Node* a = root.find("a");
  ASSERT_NE(a, nullptr);
  const Node* b = a->find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->origin.str(), "f.yaml:2:6");
  EXPECT_EQ(b->key_origin.str(), "f.yaml:2:3");
  const Node* c = a->find("c");
  ASSERT_TRUE(c->isSeq());
  EXPECT_EQ(c->items.at(1).origin.str(), "f.yaml:3:10");
}

TEST(Tree, KnowsQuotedScalars) {
  const Node root = parseYaml("a: \"1.5\"\nb: 1.5\n", "f.yaml");
  EXPECT_TRUE(root.find("a")->quoted);
  EXPECT_FALSE(root.find("b")->quoted);
}

TEST(Tree, SyntaxErrorNamesFileLineAndColumn) {
  try {
    parseYaml("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml");
    FAIL() << "expected a syntax error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0].rfind("bad.yaml:", 0), 0u) << e.what();
    EXPECT_NE(e.messages()[0].find("YAML syntax error"), std::string::npos) << e.what();
  }
}

TEST(Tree, DuplicateKeyIsAnError) {
  try {
    parseYaml("a: 1\na: 2\n", "dup.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.messages().at(0), "dup.yaml:2:1: a: duplicate key");
  }
}

TEST(Tree, MergeIsDeepForMapsAndReplacesEverythingElse) {
  Node base = parseYaml("a: {x: 1, y: 2}\nl: [1, 2, 3]\n", "base.yaml");
  const Node over = parseYaml("a: {y: 5, z: 6}\nl: [9]\n", "over.yaml");
  mergeInto(base, over);
  EXPECT_EQ(base.find("a")->find("x")->scalar, "1");
  EXPECT_EQ(base.find("a")->find("y")->scalar, "5");
  EXPECT_EQ(base.find("a")->find("y")->origin.file, "over.yaml");
  EXPECT_EQ(base.find("a")->find("z")->scalar, "6");
  ASSERT_EQ(base.find("l")->items.size(), 1u);
  EXPECT_EQ(base.find("l")->items[0].scalar, "9");
}

TEST(Tree, EmitThenParseGivesTheSameTree) {
  const std::string text = "a:\n  b: 1.25\n  s: \"quoted text\"\n  l: [1, 2]\n  m:\n    - {k: 1}\n    - {k: 2}\n";
  const Node first = parseYaml(text, "x.yaml");
  const Node second = parseYaml(emitYaml(first), "y.yaml");
  EXPECT_EQ(emitYaml(first), emitYaml(second));
  EXPECT_TRUE(second.find("a")->find("s")->quoted);
  EXPECT_EQ(second.find("a")->find("m")->items.at(1).find("k")->scalar, "2");
}
