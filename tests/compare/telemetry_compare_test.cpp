#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/compare/telemetry.hpp"

namespace ccsim::compare {
namespace {

// Three rows at 1 kHz with the column kinds of a real telemetry.csv (time, phase, a force, an angle, a torque).
const char* kCsv =
    "t_s,phase,contact_force_N,q1_deg,tau1_Nm\n"
    "0,0,0,10.5,0.25\n"
    "0.001,0,0,10.625,0.5\n"
    "0.002,1,12.75,10.75,nan\n";

Table table(const std::string& text = kCsv) { return parseTelemetry(text, "telemetry.csv"); }

const Json* column(const FileResult& r, const std::string& name) {
  for (const Json& c : r.data.find("columns")->items()) {
    if (c.find("name")->asString() == name) return &c;
  }
  return nullptr;
}

TEST(TelemetryCsv, ParsesShortestRoundTripNumbersAndNan) {
  const Table t = table();
  ASSERT_EQ(t.columns.size(), 5u);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[2][2], 12.75);
  EXPECT_TRUE(std::isnan(t.rows[2][4]));
  const Table u = table("a,b\r\n-nan,inf\r\n-inf,1e-320\r\n");
  EXPECT_TRUE(std::isnan(u.rows[0][0]));
  EXPECT_EQ(u.rows[0][1], HUGE_VAL);
  EXPECT_EQ(u.rows[1][0], -HUGE_VAL);
  EXPECT_GT(u.rows[1][1], 0.0) << "a denormal is a number, not an error";
}

TEST(TelemetryCsv, MalformedFilesNameLineAndColumn) {
  auto error = [](const std::string& text) {
    try {
      parseTelemetry(text, "t.csv");
    } catch (const UnreadableError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(""), "t.csv:1:1: empty file: no header row");
  EXPECT_EQ(error("a,b\n1,2\n3\n"), "t.csv:3:1: a row of 1 fields under a header of 2 columns");
  EXPECT_EQ(error("a,b\n1,2\n3,x4\n"), "t.csv:3:3: column b: not a number: 'x4'");
  EXPECT_EQ(error("a,a\n"), "t.csv:1:3: duplicate column 'a'");
  EXPECT_EQ(error("a,,b\n"), "t.csv:1:3: empty column name in the header");
  EXPECT_EQ(error("a\n1\n\n2\n"), "t.csv:4:1: an empty line inside the table");
}

TEST(TelemetryCompare, IdenticalTablesPassWithIdenticalValues) {
  const FileResult r = compareTelemetry(table(), table(), defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.line(), "PASS telemetry.csv (5 columns, 3 rows; identical values)");
}

TEST(TelemetryCompare, NanInBothRunsIsEqualButNotAgainstANumber) {
  Table b = table();
  EXPECT_EQ(compareTelemetry(table(), b, defaultTolerances().telemetry).verdict, Verdict::Pass);
  b.rows[2][4] = 0.75;
  const FileResult r = compareTelemetry(table(), b, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("tau1_Nm |Δ| inf at t = 0.002 s"), std::string::npos) << r.message;
}

TEST(TelemetryCompare, AValueBeyondToleranceFailsNamingColumnAndTime) {
  Table b = table();
  b.rows[2][2] = 12.75 + 1e-3;  // |Δ| 1e-3 > max(1e-6, 1e-6 · 12.751)
  const FileResult r = compareTelemetry(table(), b, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("1 of 5 columns outside tolerance: contact_force_N |Δ| 0.001 at t = 0.002 s"),
            std::string::npos)
      << r.message;
  const Json* c = column(r, "contact_force_N");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->find("max_abs_error")->asNumber(), 1e-3, 1e-15);  // one rounding of 12.751 - 12.75
  EXPECT_EQ(c->find("max_abs_error_t_s")->asNumber(), 0.002);
  EXPECT_EQ(c->find("rows_outside")->asNumber(), 1.0);
  EXPECT_NEAR(c->find("max_rel_error")->asNumber(), 1e-3 / 12.751, 1e-15);
  EXPECT_EQ(c->find("ref_at_max_abs_error")->asNumber(), 12.75);
  ASSERT_EQ(r.details.size(), 1u);
  EXPECT_EQ(r.details[0].rfind("contact_force_N: 1 of 3 rows outside abs 1e-06, rel 1e-06 (default), the first at "
                               "t = 0.002 s", 0),
            0u)
      << r.details[0];
}

TEST(TelemetryCompare, WithinToleranceReportsTheWorstColumn) {
  Table b = table();
  b.rows[1][3] = 10.625 * (1 + 5e-7);  // half the default relative tolerance
  const FileResult r = compareTelemetry(table(), b, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NE(r.message.find("worst q1_deg |Δ| 5.3125e-06 at t = 0.001 s (50 % of its tolerance)"), std::string::npos)
      << r.message;
}

TEST(TelemetryCompare, PerColumnAndPerUnitTolerancesApply) {
  Table b = table();
  // Each change is beyond the default (rel 1e-6 of the value) and within the entry added for it below.
  b.rows[2][2] += 5e-4;  // contact_force_N 12.75: default allows 1.3e-5
  b.rows[0][3] += 5e-5;  // q1_deg 10.5: default allows 1.05e-5
  b.rows[0][4] += 5e-6;  // tau1_Nm 0.25: default allows max(1e-6, 2.5e-7)
  NumericTolerances t = defaultTolerances().telemetry;
  FileResult by_default = compareTelemetry(table(), b, t);
  EXPECT_NE(by_default.message.find("3 of 5 columns outside tolerance"), std::string::npos) << by_default.message;
  t.names.push_back({"contact_force_N", {1e-3, std::nullopt}});
  t.units.push_back({"_deg", {1e-4, std::nullopt}});
  FileResult r = compareTelemetry(table(), b, t);
  EXPECT_EQ(r.verdict, Verdict::Fail) << "tau1_Nm keeps the default";
  EXPECT_NE(r.message.find("1 of 5 columns outside tolerance: tau1_Nm"), std::string::npos) << r.message;
  t.units.push_back({"_Nm", {1e-5, std::nullopt}});
  r = compareTelemetry(table(), b, t);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.message;
  // A column entry beats the unit: q1_deg by name at abs 1e-5 (allowed max(1e-5, 1.05e-5) < 5e-5) fails again.
  t.names.push_back({"q1_deg", {1e-5, std::nullopt}});
  r = compareTelemetry(table(), b, t);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("q1_deg"), std::string::npos) << r.message;
  EXPECT_EQ(column(r, "q1_deg")->find("tolerance")->find("from")->asString(), "abs columns.q1_deg, rel default");
}

TEST(TelemetryCompare, ColumnsInOneRunOnlyFailByName) {
  const Table a = table();
  const Table b = table(
      "t_s,phase,contact_force_N,q1_deg,wheel1_rate_radps\n0,0,0,10.5,1\n0.001,0,0,10.625,1\n0.002,1,12.75,10.75,1\n");
  const FileResult r = compareTelemetry(a, b, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("columns only in REF: tau1_Nm"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("columns only in NEW: wheel1_rate_radps"), std::string::npos) << r.message;
  NumericTolerances t = defaultTolerances().telemetry;
  t.ignore = {"tau*", "wheel*"};
  EXPECT_EQ(compareTelemetry(a, b, t).verdict, Verdict::Pass) << "ignored columns are not required";
}

TEST(TelemetryCompare, ReorderedColumnsAreMatchedByName) {
  const Table b = table(
      "phase,t_s,q1_deg,contact_force_N,tau1_Nm\n0,0,10.5,0,0.25\n0,0.001,10.625,0,0.5\n1,0.002,10.75,12.75,nan\n");
  EXPECT_EQ(compareTelemetry(table(), b, defaultTolerances().telemetry).verdict, Verdict::Pass);
}

TEST(TelemetryCompare, DifferentRowCountsAndTimeBasesFailClearly) {
  const Table shorter = table("t_s,phase,contact_force_N,q1_deg,tau1_Nm\n0,0,0,10.5,0.25\n0.001,0,0,10.625,0.5\n");
  FileResult r = compareTelemetry(table(), shorter, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("REF has 3 rows, NEW 2"), std::string::npos) << r.message;
  Table shifted = table();
  for (auto& row : shifted.rows) row[0] *= 2;  // logged every 2 ms instead of 1 ms
  r = compareTelemetry(table(), shifted, defaultTolerances().telemetry);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("time bases differ from row 2: t = 0.001 s in REF, 0.002 s in NEW"), std::string::npos)
      << r.message;
}

}  // namespace
}  // namespace ccsim::compare
