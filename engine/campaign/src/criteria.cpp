#include "ccsim/campaign/criteria.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/schema.hpp"

namespace ccsim::campaign {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

const char* opText(Criterion::Op op) {
  switch (op) {
    case Criterion::Op::Eq: return "==";
    case Criterion::Op::Ne: return "!=";
    case Criterion::Op::Lt: return "<";
    case Criterion::Op::Le: return "<=";
    case Criterion::Op::Gt: return ">";
    case Criterion::Op::Ge: return ">=";
  }
  return "?";
}

}  // namespace

const std::vector<std::string>& knownSummaryKeys() {
  static const std::vector<std::string> keys = {
      "attitude.max_error_deg",            "capture.contact_before_grasp_s",    "capture.detumbled_time_s",
      "capture.final_relative_rate_dps",   "capture.final_relative_speed_mps",  "capture.grasp_time_s",
      "capture.grasped",                   "capture.peak_grasp_force_N",        "capture.relative_rate_max_dps",
      "capture.relative_rate_rms_dps",     "capture.relative_speed_max_mps",    "capture.relative_speed_rms_mps",
      "capture.settled_time_s",            "contact.capture_window_s",          "contact.duration_s",
      "contact.final_force_N",             "contact.first_time_s",              "contact.held_capture_window",
      "contact.last_time_s",               "contact.longest_hold_s",            "contact.losses",
      "contact.peak_force_N",              "controller.law",                    "ee.max_free_error_m",
      "joints.final_error_deg",            "joints.max_tracking_error_deg",     "momentum.max_angular_drift_Nms",
      "momentum.max_linear_drift_Ns",      "momentum.max_rel_drift",            "render.frames",
      "render.video",                      "scenario.name",                     "timing.real_time_factor",
      "timing.sim_duration_s",             "timing.steps",                      "timing.wall_s"};
  return keys;
}

Criterion parseCriterion(const std::string& text_in) {
  const std::string text = trim(text_in);
  // The operator: the first of "==", "!=", "<=", ">=", "<", ">" in the text.
  static const std::pair<const char*, Criterion::Op> ops[] = {{"==", Criterion::Op::Eq}, {"!=", Criterion::Op::Ne},
                                                              {"<=", Criterion::Op::Le}, {">=", Criterion::Op::Ge},
                                                              {"<", Criterion::Op::Lt},  {">", Criterion::Op::Gt}};
  std::size_t pos = std::string::npos, len = 0;
  Criterion c;
  for (const auto& [spelling, op] : ops) {
    const auto p = text.find(spelling);
    if (p != std::string::npos && (p < pos || (p == pos && std::string(spelling).size() > len))) {
      pos = p;
      len = std::string(spelling).size();
      c.op = op;
    }
  }
  if (pos == std::string::npos)
    throw std::invalid_argument("expected 'KEY OP VALUE' with OP one of == != < <= > >=, got '" + text + "'");
  c.key = trim(text.substr(0, pos));
  const std::string value = trim(text.substr(pos + len));
  if (c.key.empty()) throw std::invalid_argument("missing the summary key before '" + std::string(opText(c.op)) + "'");
  if (value.empty()) throw std::invalid_argument("missing the value after '" + std::string(opText(c.op)) + "'");
  const auto& known = knownSummaryKeys();
  if (std::find(known.begin(), known.end(), c.key) == known.end()) {
    throw std::invalid_argument("unknown summary.json key '" + c.key + "'" + scenario::didYouMean(c.key, known) +
                                " (docs/outputs.md lists them)");
  }
  if (value == "true" || value == "false") {
    c.value = Json::boolean(value == "true");
  } else if (value == "null") {
    c.value = Json::null();
  } else {
    double d = 0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), d);
    if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(d))
      throw std::invalid_argument("the value '" + value + "' is not a number, true, false or null");
    c.value = Json::number(d);
  }
  if (!c.value.isNumber() && c.op != Criterion::Op::Eq && c.op != Criterion::Op::Ne)
    throw std::invalid_argument("'" + std::string(opText(c.op)) + "' needs a number, got '" + value + "'");
  c.text = c.key + " " + opText(c.op) + " " + value;
  return c;
}

bool evaluate(const Criterion& c, const std::map<std::string, Json>& summary) {
  const auto it = summary.find(c.key);
  const Json actual = it == summary.end() ? Json::null() : it->second;
  if (c.value.isNull()) return (c.op == Criterion::Op::Eq) == actual.isNull();
  if (it == summary.end() || actual.kind() != c.value.kind()) return false;  // absent, null or of another kind
  if (actual.isBool()) return (c.op == Criterion::Op::Eq) == (actual.asBool() == c.value.asBool());
  const double a = actual.asNumber(), b = c.value.asNumber();
  switch (c.op) {
    case Criterion::Op::Eq: return a == b;
    case Criterion::Op::Ne: return a != b;
    case Criterion::Op::Lt: return a < b;
    case Criterion::Op::Le: return a <= b;
    case Criterion::Op::Gt: return a > b;
    case Criterion::Op::Ge: return a >= b;
  }
  return false;
}

int worseDirection(const Criterion& c) {
  switch (c.op) {
    case Criterion::Op::Lt:
    case Criterion::Op::Le: return 1;
    case Criterion::Op::Gt:
    case Criterion::Op::Ge: return -1;
    default: return 0;
  }
}

}  // namespace ccsim::campaign
