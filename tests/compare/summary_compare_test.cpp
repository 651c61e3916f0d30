#include <gtest/gtest.h>

#include "ccsim/compare/summary.hpp"

namespace ccsim::compare {
namespace {

// As engine/sim's JsonObject writes summary.json: nested objects, 17 significant digits, NaN as null.
const char* kSummary = R"({
  "capture": {
    "grasped": true,
    "grasp_time_s": null
  },
  "contact": {
    "peak_force_N": 12.345678901234567,
    "losses": 2
  },
  "controller": {
    "law": "ccc_robust"
  },
  "timing": {
    "real_time_factor": 4.5,
    "steps": 1500,
    "wall_s": 0.33333333333333331
  }
})";

Json summary(const std::string& text = kSummary) { return parseJson(text); }

Json with(const std::string& dotted, Json value) {
  Json j = summary();
  Json* node = &j;
  std::string rest = dotted;
  for (;;) {
    const std::size_t dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    Json* next = nullptr;
    for (auto& [k, v] : node->members()) {
      if (k == key) next = &v;
    }
    if (next == nullptr) throw std::runtime_error("no key " + key);
    if (dot == std::string::npos) {
      *next = std::move(value);
      return j;
    }
    node = next;
    rest = rest.substr(dot + 1);
  }
}

TEST(SummaryJson, FlattensNestedObjectsToDottedKeys) {
  const FlatJson flat = flattenJson(summary());
  ASSERT_EQ(flat.size(), 8u);
  EXPECT_EQ(flat[0].first, "capture.grasped");
  EXPECT_EQ(flat[3].first, "contact.losses");
  EXPECT_EQ(flat[3].second.asNumber(), 2.0);
  EXPECT_EQ(flat[2].second.asNumber(), 12.345678901234567) << "17 digits read back to the same double";
}

TEST(SummaryCompare, IdenticalSummariesPass) {
  const FileResult r = compareSummary(summary(), summary(), defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.line(),
            "PASS summary.json (6 keys, 2 ignored (timing.real_time_factor, timing.wall_s); identical values)");
}

TEST(SummaryCompare, TimingWallClockKeysAreExcluded) {
  Json b = with("timing.wall_s", 99.0);
  b = [&] {
    Json c = b;
    for (auto& [k, v] : c.members()) {
      if (k == "timing") v.set("real_time_factor", 0.01);
    }
    return c;
  }();
  EXPECT_EQ(compareSummary(summary(), b, defaultTolerances().summary).verdict, Verdict::Pass);
  // The deterministic timing keys are compared: a different step count is a different run.
  const FileResult r = compareSummary(summary(), with("timing.steps", 1501.0), defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("timing.steps REF 1500, NEW 1501"), std::string::npos) << r.message;
}

// Provenance (the ccsim version, the effective scenario's hash) is never compared: a reference made by an older
// ccsim, or from a scenario that differs only where the run did not look, compares by what the run did. Present in
// one summary only, it is not a missing key either.
TEST(SummaryCompare, ProvenanceIsNotCompared) {
  Json ref = summary(), neu = summary();
  ref.set("provenance", Json::object().set("ccsim_version", Json("0.1.0")).set("effective_scenario_sha256", Json("aa")));
  neu.set("provenance", Json::object().set("ccsim_version", Json("0.2.0")).set("effective_scenario_sha256", Json("bb")));
  const FileResult r = compareSummary(ref, neu, defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  EXPECT_NE(r.line().find("4 ignored"), std::string::npos) << r.line();
  EXPECT_EQ(compareSummary(ref, summary(), defaultTolerances().summary).verdict, Verdict::Pass);
}

TEST(SummaryCompare, AChangedKeyFailsNamingItAndBothValues) {
  const FileResult r = compareSummary(summary(), with("contact.peak_force_N", 12.5), defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("1 outside tolerance: contact.peak_force_N REF 12.3457, NEW 12.5 (|Δ| 0.154321, "
                           "allowed 1.25e-05, default)"),
            std::string::npos)
      << r.message;
  ASSERT_EQ(r.details.size(), 1u);
  // Within a key's own tolerance it passes.
  NumericTolerances t = defaultTolerances().summary;
  t.names.push_back({"contact.*", {0.2, std::nullopt}});
  EXPECT_EQ(compareSummary(summary(), with("contact.peak_force_N", 12.5), t).verdict, Verdict::Pass);
}

TEST(SummaryCompare, StringsAndBooleansCompareExactly) {
  EXPECT_EQ(compareSummary(summary(), with("controller.law", "ccc"), defaultTolerances().summary).verdict,
            Verdict::Fail);
  const FileResult r = compareSummary(summary(), with("capture.grasped", false), defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("capture.grasped REF true, NEW false"), std::string::npos) << r.message;
}

TEST(SummaryCompare, NullEqualsNullButNotANumber) {
  // summary.json writes NaN (and "never happened") as null: two nulls are the same metric.
  EXPECT_EQ(compareSummary(summary(), summary(), defaultTolerances().summary).verdict, Verdict::Pass);
  const FileResult r = compareSummary(summary(), with("capture.grasp_time_s", 12.0), defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("capture.grasp_time_s REF null null, NEW a number 12"), std::string::npos) << r.message;
}

TEST(SummaryCompare, KeysInOneRunOnlyFail) {
  Json b = summary();
  b.members().erase(b.members().begin());  // capture.*
  b.set("render", Json::object().set("frames", 15));
  const FileResult r = compareSummary(summary(), b, defaultTolerances().summary);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("only in REF: capture.grasped, capture.grasp_time_s"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("only in NEW: render.frames"), std::string::npos) << r.message;
}

TEST(Json, ParsesWhatItWritesAndRejectsMalformedText) {
  const Json j = summary();
  const Json again = parseJson(j.dump());
  EXPECT_EQ(again.dump(), j.dump());
  const Json s = parseJson(R"({"a": "x\"y\\z\u00e9\ud83d\ude00", "b": [1, -2.5e3, true, null], "c": {}})");
  EXPECT_EQ(s.find("a")->asString(), "x\"y\\z\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_EQ(s.find("b")->items()[1].asNumber(), -2500.0);
  auto error = [](const std::string& text) {
    try {
      parseJson(text);
    } catch (const JsonError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("{\n  \"a\": 01\n}"), "2:9: expected ',' or '}'");
  EXPECT_EQ(error("{\"a\": 1,}"), "1:9: expected a member name in quotes");
  EXPECT_EQ(error("{\"a\": 1} x"), "1:10: unexpected text after the JSON value");
  EXPECT_EQ(error("{\"a\": 1, \"a\": 2}"), "1:14: duplicate member \"a\"");
  EXPECT_EQ(error("[nan]"), "1:2: unexpected character 'n'");
  EXPECT_EQ(error(std::string(300, '[')), "1:65: nested too deeply");  // 64 levels at most
}

}  // namespace
}  // namespace ccsim::compare
