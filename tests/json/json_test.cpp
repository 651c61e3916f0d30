// ccsim_json: the value, the writer's options (key order, number styles, integers, escapes, layout), round trips
// and every rejection of the parser with its line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "ccsim/json/json.hpp"

namespace ccsim::json {
namespace {

const WriteOptions kDigits17{.numbers = NumberStyle::Digits17};

std::string error(const std::string& text) {
  try {
    parse(text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(JsonValue, BuildsFindsAndReplacesInPlace) {
  Json o = Json::object();
  o.set("b", 1).set("a", "x").set("b", 2.5);
  ASSERT_EQ(o.members().size(), 2u);
  EXPECT_EQ(o.members()[0].first, "b") << "a replaced member keeps its place";
  EXPECT_EQ(o.find("b")->asNumber(), 2.5);
  EXPECT_EQ(o.find("a")->asString(), "x");
  EXPECT_EQ(o.find("c"), nullptr);
  Json a = Json::array();
  a.push(true).push(Json()).push(7L);
  ASSERT_EQ(a.items().size(), 3u);
  EXPECT_TRUE(a.items()[0].isBool());
  EXPECT_TRUE(a.items()[1].isNull());
  EXPECT_TRUE(a.items()[2].isNumber());
  EXPECT_TRUE(a.items()[2].isInteger());
  EXPECT_FALSE(Json(7.0).isInteger());
  EXPECT_EQ(Json::number(3).kind(), Kind::Number);
  EXPECT_FALSE(Json::number(3).isInteger());
  EXPECT_EQ(Json::string("s").kind(), Kind::String);
}

TEST(JsonWriter, KeyOrderInsertionOrSortedBytewise) {
  Json o = Json::object();
  for (const char* k : {"b", "a_b", "\xc3\xa9", "a.b", "B", "a"}) o.set(k, 1);
  EXPECT_EQ(o.dump({.indent = 0}), "{\"b\":1,\"a_b\":1,\"\xc3\xa9\":1,\"a.b\":1,\"B\":1,\"a\":1}\n");
  EXPECT_EQ(o.dump({.key_order = KeyOrder::Sorted, .indent = 0}),
            "{\"B\":1,\"a\":1,\"a.b\":1,\"a_b\":1,\"b\":1,\"\xc3\xa9\":1}\n");
}

TEST(JsonWriter, NumberStylesOnHardValues) {
  struct Case {
    double v;
    const char* digits17;
    const char* shortest;
  };
  const Case cases[] = {
      {0.1, "0.10000000000000001", "0.1"},
      {1e-300, "1e-300", "1e-300"},
      {5e-324, "4.9406564584124654e-324", "5e-324"},
      {1.7976931348623157e308, "1.7976931348623157e+308", "1.7976931348623157e+308"},
      {-0.0, "-0", "-0"},
      {9007199254740992.0, "9007199254740992", "9007199254740992"},  // 2^53
      {1e16, "10000000000000000", "1e+16"},
      {1e-7, "9.9999999999999995e-08", "1e-07"},
      {100, "100", "100"},
      {0.30000000000000004, "0.30000000000000004", "0.30000000000000004"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(formatNumber(c.v, NumberStyle::Digits17), c.digits17);
    EXPECT_EQ(formatNumber(c.v, NumberStyle::Shortest), c.shortest);
    // Both read back to the same double, the sign of zero included.
    EXPECT_TRUE(sameBits(parse(c.digits17).asNumber(), c.v)) << c.digits17;
    EXPECT_TRUE(sameBits(parse(c.shortest).asNumber(), c.v)) << c.shortest;
  }
  for (const double v : {std::nan(""), std::numeric_limits<double>::infinity(), -HUGE_VAL}) {
    EXPECT_EQ(formatNumber(v, NumberStyle::Digits17), "null");
    EXPECT_EQ(formatNumber(v, NumberStyle::Shortest), "null");
    EXPECT_EQ(Json(v).dump(), "null\n");
  }
}

TEST(JsonWriter, IntegersExactOrInTheNumberStyle) {
  EXPECT_EQ(Json(9007199254740993L).dump(kDigits17), "9007199254740993\n") << "2^53 + 1, exact";
  EXPECT_EQ(Json(std::numeric_limits<long>::min()).dump(), "-9223372036854775808\n");
  EXPECT_EQ(Json(100000000000000000L).dump(kDigits17), "100000000000000000\n");
  WriteOptions as_double = kDigits17;
  as_double.exact_integers = false;
  EXPECT_EQ(Json(100000000000000000L).dump(as_double), "1e+17\n");
  EXPECT_EQ(Json(9007199254740993L).dump(as_double), "9007199254740992\n");
  EXPECT_EQ(Json(-42).dump(as_double), "-42\n");
  EXPECT_EQ(Json(9007199254740992L).asNumber(), 9007199254740992.0);
}

TEST(JsonWriter, EscapesOfControlCharacters) {
  const std::string s = std::string("q\"b\\n\nt\tr\r\x01\x1f\x7f\xc3\xa9/") + '\0';
  EXPECT_EQ(quote(s, Escapes::Hex), "\"q\\\"b\\\\n\\u000at\\u0009r\\u000d\\u0001\\u001f\x7f\xc3\xa9/\\u0000\"");
  EXPECT_EQ(quote(s, Escapes::NewlineTab), "\"q\\\"b\\\\n\\nt\\tr\\u000d\\u0001\\u001f\x7f\xc3\xa9/\\u0000\"");
  EXPECT_EQ(quote(s, Escapes::NewlineTabReturn), "\"q\\\"b\\\\n\\nt\\tr\\r\\u0001\\u001f\x7f\xc3\xa9/\\u0000\"");
  for (const Escapes e : {Escapes::Hex, Escapes::NewlineTab, Escapes::NewlineTabReturn})
    EXPECT_EQ(parse(quote(s, e)).asString(), s);
}

TEST(JsonWriter, LayoutOptions) {
  Json o = Json::object();
  o.set("list", Json::array().push(1).push("x").push(Json()))
      .set("nested", Json::array().push(Json::array().push(2)).push(Json::object().set("k", false)))
      .set("empty", Json::object())
      .set("none", Json::array());
  EXPECT_EQ(o.dump(),
            "{\n"
            "  \"list\": [\n"
            "    1,\n"
            "    \"x\",\n"
            "    null\n"
            "  ],\n"
            "  \"nested\": [\n"
            "    [\n"
            "      2\n"
            "    ],\n"
            "    {\n"
            "      \"k\": false\n"
            "    }\n"
            "  ],\n"
            "  \"empty\": {},\n"
            "  \"none\": []\n"
            "}\n");
  EXPECT_EQ(o.dump({.indent = 4, .inline_scalar_arrays = true, .trailing_newline = false}),
            "{\n"
            "    \"list\": [1, \"x\", null],\n"
            "    \"nested\": [\n"
            "        [2],\n"
            "        {\n"
            "            \"k\": false\n"
            "        }\n"
            "    ],\n"
            "    \"empty\": {},\n"
            "    \"none\": []\n"
            "}");
  EXPECT_EQ(o.dump({.indent = 0, .inline_scalar_arrays = true, .trailing_newline = false}),
            "{\"list\":[1, \"x\", null],\"nested\":[[2],{\"k\":false}],\"empty\":{},\"none\":[]}");
}

TEST(JsonParser, RoundTripsInEveryStyle) {
  Json o = Json::object();
  o.set("s", std::string("a\"\\\n\t\r\x01\xc3\xa9\xf0\x9f\x98\x80"))
      .set("n", Json::array().push(0.1).push(-0.0).push(5e-324).push(1.7976931348623157e308).push(1e-300).push(-1e22))
      .set("i", 9007199254740992L)
      .set("b", true)
      .set("z", Json())
      .set("o", Json::object().set("y", Json::object()).set("x", Json::array()));
  for (const NumberStyle numbers : {NumberStyle::Digits17, NumberStyle::Shortest}) {
    for (const KeyOrder order : {KeyOrder::Insertion, KeyOrder::Sorted}) {
      for (const int indent : {0, 2}) {
        const WriteOptions w{
            .key_order = order, .numbers = numbers, .indent = indent, .inline_scalar_arrays = indent == 0};
        const std::string text = o.dump(w);
        const Json back = parse(text);
        EXPECT_EQ(back.dump(w), text);
        EXPECT_EQ(back.find("s")->asString(), o.find("s")->asString());
        for (std::size_t k = 0; k < o.find("n")->items().size(); ++k)
          EXPECT_TRUE(sameBits(back.find("n")->items()[k].asNumber(), o.find("n")->items()[k].asNumber())) << text;
      }
    }
  }
  EXPECT_EQ(parse(R"(["\u00e9\ud83d\ude00\u0041\/\b\f", "\u0000"])").items()[0].asString(),
            "\xc3\xa9\xf0\x9f\x98\x80" "A/\b\f");
  EXPECT_EQ(parse(R"("\u0000")").asString(), std::string(1, '\0'));
  EXPECT_EQ(parse(" \t\r\n[ ] ").items().size(), 0u);
  EXPECT_EQ(parse("-0").asNumber(), 0.0);
  EXPECT_TRUE(std::signbit(parse("-0").asNumber()));
  EXPECT_EQ(parse("1E+2").asNumber(), 100.0);
}

TEST(JsonParser, RejectsWithLineAndColumn) {
  const std::pair<std::string, std::string> cases[] = {
      {"", "1:1: unexpected end of the text"},
      {"[1,", "1:4: unexpected end of the text"},
      {"{\n  \"a\": 01\n}", "2:9: expected ',' or '}'"},
      {"{\"a\": 1,}", "1:9: expected a member name in quotes"},
      {"{\"a\" 1}", "1:6: expected ':' after the member name"},
      {"[1 2]", "1:4: expected ',' or ']'"},
      {"{\"a\": 1} x", "1:10: unexpected text after the JSON value"},
      {"{\"a\": 1, \"a\": 2}", "1:14: duplicate member \"a\""},
      {"[nan]", "1:2: unexpected character 'n'"},
      {"[Infinity]", "1:2: unexpected character 'I'"},
      {"[+1]", "1:2: unexpected character '+'"},
      {"[.5]", "1:2: unexpected character '.'"},
      {"[tru]", "1:2: unexpected character 't'"},
      {"[1.]", "1:4: malformed number"},
      {"[1.e5]", "1:4: malformed number"},
      {"[1e]", "1:4: malformed number"},
      {"[-]", "1:3: malformed number"},
      {"[1e999]", "1:2: number out of range"},
      {"[\n -1e-400]", "2:2: number out of range"},
      {"\"a\tb\"", "1:4: control character in a string"},
      {"\"a\nb\"", "2:1: control character in a string"},
      {"\"\\x\"", "1:3: bad escape '\\x'"},
      {"\"\\u12g4\"", "1:7: bad hex digit in a \\u escape"},
      {"\"\\u12\"", "1:4: truncated \\u escape"},
      {"\"\\ud83d\"", "1:8: unpaired surrogate in a \\u escape"},
      {"\"\\ude00\\ud83d\"", "1:8: unpaired surrogate in a \\u escape"},
      {"\"\\ud83d\\u0041\"", "1:14: bad low surrogate"},
      {"\"abc", "1:5: unterminated string"},
      {"\"abc\\", "1:6: unterminated string"},
      {"[\n  1,\n  x]", "3:3: unexpected character 'x'"},
      {std::string(65, '['), "1:65: nested too deeply"},
      {std::string(300, '['), "1:65: nested too deeply"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(error(text), message) << text;
  try {
    parse("[\n  1,\n  x]");
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 3);
  }
  // 64 levels are allowed.
  EXPECT_EQ(parse(std::string(64, '[') + std::string(64, ']')).items().size(), 1u);
  EXPECT_EQ(parse(std::string(62, '[') + "{\"k\": 1}" + std::string(62, ']')).items().size(), 1u);
  EXPECT_EQ(error(std::string(63, '[') + "{\"k\": 1}" + std::string(63, ']')), "1:69: nested too deeply");
  // A duplicate in a large object (the hashed check).
  std::string big = "{";
  for (int k = 0; k < 40; ++k) big += "\"k" + std::to_string(k) + "\": " + std::to_string(k) + ",";
  EXPECT_EQ(parse(big.substr(0, big.size() - 1) + "}").members().size(), 40u);
  EXPECT_EQ(error(big + "\"k3\": 0}"), "1:" + std::to_string(big.size() + 6) + ": duplicate member \"k3\"");
}

TEST(JsonFlatten, LeavesUnderDottedNames) {
  const auto flat = flatten(parse(R"({"b": {"x": 1, "y": {"z": null}}, "a": [1, {"q": 2}], "e": {}, "s": "t"})"));
  ASSERT_EQ(flat.size(), 4u);
  EXPECT_EQ(flat.at("b.x").asNumber(), 1.0);
  EXPECT_TRUE(flat.at("b.y.z").isNull());
  EXPECT_TRUE(flat.at("a").isArray());
  EXPECT_EQ(flat.at("s").asString(), "t");
  EXPECT_EQ(flatten(parse("3")).at("").asNumber(), 3.0);
}

}  // namespace
}  // namespace ccsim::json
