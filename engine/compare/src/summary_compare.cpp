#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "ccsim/compare/summary.hpp"
#include "ccsim/compare/telemetry.hpp"

namespace ccsim::compare {
namespace {

void flattenInto(const Json& j, const std::string& prefix, FlatJson& out) {
  if (j.kind() == Json::Kind::Object && !j.members().empty()) {
    for (const auto& [k, v] : j.members()) flattenInto(v, prefix.empty() ? k : prefix + "." + k, out);
  } else if (j.kind() == Json::Kind::Array && !j.items().empty()) {
    for (std::size_t i = 0; i < j.items().size(); ++i)
      flattenInto(j.items()[i], prefix + "." + std::to_string(i + 1), out);
  } else {
    out.emplace_back(prefix, j);
  }
}

const char* typeName(const Json& j) {
  switch (j.kind()) {
    case Json::Kind::Null: return "null";
    case Json::Kind::Bool: return "a boolean";
    case Json::Kind::Number: return "a number";
    case Json::Kind::String: return "a string";
    case Json::Kind::Array: return "an empty list";
    case Json::Kind::Object: return "an empty object";
  }
  return "?";
}

std::string text(const Json& j) {
  switch (j.kind()) {
    case Json::Kind::Null: return "null";
    case Json::Kind::Bool: return j.asBool() ? "true" : "false";
    case Json::Kind::Number: return fmtNumber(j.asNumber());
    case Json::Kind::String: return jsonQuote(j.asString());
    case Json::Kind::Array: return "[]";
    case Json::Kind::Object: return "{}";
  }
  return "?";
}

const Json* lookup(const FlatJson& flat, const std::string& key) {
  for (const auto& [k, v] : flat) {
    if (k == key) return &v;
  }
  return nullptr;
}

}  // namespace

FlatJson flattenJson(const Json& j) {
  FlatJson out;
  flattenInto(j, "", out);
  return out;
}

Json readSummary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw UnreadableError(path + ": read error");
  try {
    Json j = parseJson(s.str());
    if (j.kind() != Json::Kind::Object) throw UnreadableError(path + ": not a JSON object");
    return j;
  } catch (const JsonError& e) {
    throw UnreadableError(path + ":" + e.what());
  }
}

FileResult compareSummary(const Json& ref_json, const Json& new_json, const NumericTolerances& tol,
                          const std::string& file) {
  FileResult r;
  r.file = file;
  r.kind = "summary";
  const FlatJson ref = flattenJson(ref_json), actual = flattenJson(new_json);
  std::vector<std::string> only_ref, only_new, failing, ignored;
  Json keys = Json::array();
  long compared = 0;
  double worst_ratio = 0;
  std::string worst_key;
  for (const auto& [key, a] : ref) {
    if (tol.ignored(key)) {
      ignored.push_back(key);
      continue;
    }
    const Json* b = lookup(actual, key);
    if (b == nullptr) {
      only_ref.push_back(key);
      continue;
    }
    ++compared;
    Json entry = Json::object();
    entry.set("key", key).set("ref", a).set("new", *b);
    bool pass = true;
    std::string why;
    if (a.kind() != b->kind()) {
      pass = false;
      why = std::string("REF ") + typeName(a) + " " + text(a) + ", NEW " + typeName(*b) + " " + text(*b);
    } else if (a.kind() == Json::Kind::Number) {
      const Tolerance t = tol.resolve(key);
      const double ratio = t.ratio(a.asNumber(), b->asNumber());
      const double d = std::fabs(a.asNumber() - b->asNumber());
      entry.set("abs_error", d).set("tolerance", Json::object().set("abs", t.abs).set("rel", t.rel).set("from", t.source));
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_key = key;
      }
      if (ratio > 1.0) {
        pass = false;
        why = "REF " + text(a) + ", NEW " + text(*b) + " (|Δ| " + fmtNumber(d) + ", allowed " +
              fmtNumber(std::max(t.abs, t.rel * std::max(std::fabs(a.asNumber()), std::fabs(b->asNumber())))) +
              ", " + t.source + ")";
      }
    } else if (a.kind() == Json::Kind::Bool ? a.asBool() != b->asBool() : a.asString() != b->asString()) {
      pass = false;
      why = "REF " + text(a) + ", NEW " + text(*b);
    }
    entry.set("pass", pass);
    keys.push(std::move(entry));
    if (!pass) {
      failing.push_back(key + " " + why);
      r.details.push_back(key + ": " + why);
    }
  }
  for (const auto& [key, b] : actual) {
    if (!tol.ignored(key) && lookup(ref, key) == nullptr) only_new.push_back(key);
  }
  auto joined = [](const std::vector<std::string>& v, std::size_t most) {
    std::string out;
    for (std::size_t i = 0; i < v.size() && i < most; ++i) out += (i == 0 ? "" : ", ") + v[i];
    if (v.size() > most) out += " and " + std::to_string(v.size() - most) + " more";
    return out;
  };
  for (const auto& k : only_ref) r.details.push_back(k + ": in REF only");
  for (const auto& k : only_new) r.details.push_back(k + ": in NEW only");

  std::string head = std::to_string(compared) + " keys";
  if (!ignored.empty()) head += ", " + std::to_string(ignored.size()) + " ignored (" + joined(ignored, 4) + ")";
  if (failing.empty() && only_ref.empty() && only_new.empty()) {
    r.verdict = Verdict::Pass;
    r.message = head + (worst_key.empty() ? "; identical values"
                                          : "; worst " + worst_key + " at " + fmtNumber(100.0 * worst_ratio) +
                                                " % of its tolerance");
  } else {
    r.verdict = Verdict::Fail;
    r.message = head;
    if (!failing.empty())
      r.message += "; " + std::to_string(failing.size()) + " outside tolerance: " + joined(failing, 3);
    if (!only_ref.empty()) r.message += "; only in REF: " + joined(only_ref, 5);
    if (!only_new.empty()) r.message += "; only in NEW: " + joined(only_new, 5);
  }
  Json ignored_j = Json::array(), only_ref_j = Json::array(), only_new_j = Json::array();
  for (const auto& k : ignored) ignored_j.push(k);
  for (const auto& k : only_ref) only_ref_j.push(k);
  for (const auto& k : only_new) only_new_j.push(k);
  r.data.set("keys_compared", compared)
      .set("ignored", std::move(ignored_j))
      .set("only_in_ref", std::move(only_ref_j))
      .set("only_in_new", std::move(only_new_j))
      .set("keys", std::move(keys));
  return r;
}

}  // namespace ccsim::compare
