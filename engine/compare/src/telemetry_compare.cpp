#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <cstring>
#include <sstream>

#include "ccsim/compare/telemetry.hpp"

namespace ccsim::compare {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
  return s.substr(a, b - a);
}

// Splits one line on commas, with each field's 1-based column in the line.
std::vector<std::pair<std::string, int>> fields(const std::string& line) {
  std::vector<std::pair<std::string, int>> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    out.emplace_back(line.substr(start, end - start), static_cast<int>(start) + 1);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

struct ColumnStats {
  std::string name;
  Tolerance tolerance;
  double max_abs = 0, max_rel = 0, worst_ratio = 0;
  long max_abs_row = -1, max_rel_row = -1, worst_row = -1, first_outside_row = -1, outside = 0;
};

// Where row i is, in words: "t = 9.87 s" from REF's t_s, or "row 12" (1-based) without one.
struct Where {
  const Table& ref;
  int t_col;
  std::string operator()(long row) const {
    if (row < 0) return "-";
    if (t_col < 0) return "row " + std::to_string(row + 1);
    return "t = " + fmtNumber(ref.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(t_col)]) + " s";
  }
  Json t(long row) const {
    if (row < 0 || t_col < 0) return Json();
    return Json(ref.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(t_col)]);
  }
};

double absError(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0.0;
  if (a == b) return 0.0;
  return std::isnan(a) || std::isnan(b) || std::isinf(a) || std::isinf(b) ? HUGE_VAL : std::fabs(a - b);
}

double relError(double a, double b) {
  const double d = absError(a, b);
  if (d == 0.0) return 0.0;
  const double scale = std::max(std::fabs(a), std::fabs(b));
  return std::isfinite(d) && scale > 0 ? d / scale : HUGE_VAL;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

int Table::columnIndex(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

Table parseTelemetry(const std::string& text, const std::string& file) {
  Table t;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto fail = [&](int col, const std::string& what) {
    throw UnreadableError(file + ":" + std::to_string(line_no) + ":" + std::to_string(col) + ": " + what);
  };
  bool blank_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      blank_seen = true;
      continue;
    }
    if (blank_seen) fail(1, "an empty line inside the table");
    const auto parts = fields(line);
    if (t.columns.empty()) {
      for (const auto& [name, col] : parts) {
        const std::string n = trim(name);
        if (n.empty()) fail(col, "empty column name in the header");
        if (t.columnIndex(n) >= 0) fail(col, "duplicate column '" + n + "'");
        t.columns.push_back(n);
      }
      continue;
    }
    if (parts.size() != t.columns.size())
      fail(1, "a row of " + std::to_string(parts.size()) + " fields under a header of " +
                  std::to_string(t.columns.size()) + " columns");
    std::vector<double> row(parts.size());
    for (std::size_t j = 0; j < parts.size(); ++j) {
      const std::string v = trim(parts[j].first);
      const char* end = v.data() + v.size();
      const auto r = std::from_chars(v.data(), end, row[j]);
      if (v.empty() || r.ptr != end || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
        fail(parts[j].second, "column " + t.columns[j] + ": not a number: '" + v + "'");
      if (r.ec == std::errc::result_out_of_range) row[j] = std::strtod(v.c_str(), nullptr);  // ±inf or a denormal
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) {
    line_no = 1;
    fail(1, "empty file: no header row");
  }
  return t;
}

// A telemetry.csv is read whole, so its size is bounded (docs/compare.md): 1 GiB, three times a 300 s run logged at
// every 1 ms tick. It is text: a NUL byte (a sparse or binary file) makes it unreadable, not a table of 0 columns.
constexpr std::uintmax_t kMaxTelemetryBytes = std::uintmax_t{1} << 30;

Table readTelemetry(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTelemetryBytes)
    throw UnreadableError(path + ": " + std::to_string(size) + " bytes, more than the 1 GiB a telemetry.csv may be");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableError(path + ": cannot be read");
  std::string text;
  if (!ec) text.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (std::memchr(chunk, '\0', got) != nullptr)
      throw UnreadableError(path + ": holds NUL bytes: not a text file (a telemetry.csv is CSV text)");
    text.append(chunk, got);
    if (text.size() > kMaxTelemetryBytes)
      throw UnreadableError(path + ": more than the 1 GiB a telemetry.csv may be");
  }
  if (in.bad()) throw UnreadableError(path + ": read error");
  return parseTelemetry(text, path);
}

namespace {

// The columns the two tables are compared on, and those only one of them has; ignored ones are in none.
struct ColumnSets {
  std::vector<std::string> only_ref, only_new, common;
  long ignored = 0;  // REF's columns the tolerances ignore
};

ColumnSets matchColumns(const Table& ref, const Table& actual, const NumericTolerances& tol) {
  ColumnSets m;
  for (const auto& c : ref.columns) {
    if (tol.ignored(c)) continue;
    (actual.columnIndex(c) < 0 ? m.only_ref : m.common).push_back(c);
  }
  for (const auto& c : actual.columns) {
    if (!tol.ignored(c) && ref.columnIndex(c) < 0) m.only_new.push_back(c);
  }
  for (const auto& c : ref.columns) m.ignored += tol.ignored(c) ? 1 : 0;
  return m;
}

// What the report says of a comparison that is not a pass: a short problem for the one-line message, a detail line.
struct Findings {
  std::vector<std::string> problems, details;
  void add(std::string problem, std::string detail) {
    problems.push_back(std::move(problem));
    details.push_back(std::move(detail));
  }
};

// The first of the n rows whose t_s differ beyond t_s's tolerance (JSON null: none, or no t_s in either).
Json checkTimeBase(const Table& ref, const Table& actual, const NumericTolerances& tol, std::size_t n, Findings& f) {
  const int t_ref = tol.ignored("t_s") ? -1 : ref.columnIndex("t_s");
  const int t_new = tol.ignored("t_s") ? -1 : actual.columnIndex("t_s");
  if (t_ref < 0 || t_new < 0) return Json();
  const Tolerance tt = tol.resolve("t_s");
  for (std::size_t i = 0; i < n; ++i) {
    const double a = ref.rows[i][static_cast<std::size_t>(t_ref)];
    const double b = actual.rows[i][static_cast<std::size_t>(t_new)];
    if (tt.accepts(a, b)) continue;
    f.add("time bases differ from row " + std::to_string(i + 1) + ": t = " + fmtNumber(a) + " s in REF, " +
              fmtNumber(b) + " s in NEW",
          "time bases differ: row " + std::to_string(i + 1) + " is at t = " + fmtNumber(a) + " s in REF and t = " +
              fmtNumber(b) + " s in NEW");
    return Json::object().set("row", static_cast<long>(i + 1)).set("ref_t_s", a).set("new_t_s", b);
  }
  return Json();
}

// One common column over the first n rows: its largest absolute and relative errors, its worst share of the
// tolerance and the rows outside it.
ColumnStats columnStats(const Table& ref, const Table& actual, const std::string& name, const NumericTolerances& tol,
                        std::size_t n) {
  ColumnStats s;
  s.name = name;
  s.tolerance = tol.resolve(name);
  const auto ja = static_cast<std::size_t>(ref.columnIndex(name));
  const auto jb = static_cast<std::size_t>(actual.columnIndex(name));
  for (std::size_t i = 0; i < n; ++i) {
    const double a = ref.rows[i][ja], b = actual.rows[i][jb];
    const double d = absError(a, b);
    if (d == 0.0) continue;
    const long row = static_cast<long>(i);
    const double rel = relError(a, b), ratio = s.tolerance.ratio(a, b);
    if (d > s.max_abs || s.max_abs_row < 0) {
      s.max_abs = d;
      s.max_abs_row = row;
    }
    if (rel > s.max_rel || s.max_rel_row < 0) {
      s.max_rel = rel;
      s.max_rel_row = row;
    }
    if (ratio > s.worst_ratio) {
      s.worst_ratio = ratio;
      s.worst_row = row;
    }
    if (ratio > 1.0) {
      ++s.outside;
      if (s.first_outside_row < 0) s.first_outside_row = row;
    }
  }
  return s;
}

double valueAt(const Table& t, const std::string& col, long row) {
  return t.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(t.columnIndex(col))];
}

Json columnJson(const ColumnStats& s, const Table& ref, const Table& actual, const Where& where) {
  Json c = Json::object();
  c.set("name", s.name)
      .set("pass", s.outside == 0)
      .set("tolerance", Json::object().set("abs", s.tolerance.abs).set("rel", s.tolerance.rel)
                            .set("from", s.tolerance.source))
      .set("max_abs_error", s.max_abs)
      .set("max_abs_error_t_s", where.t(s.max_abs_row))
      .set("max_abs_error_row", s.max_abs_row < 0 ? Json() : Json(s.max_abs_row + 1))
      .set("max_rel_error", s.max_rel)
      .set("max_rel_error_t_s", where.t(s.max_rel_row))
      .set("rows_outside", s.outside)
      .set("first_outside_t_s", where.t(s.first_outside_row));
  if (s.max_abs_row >= 0) {
    c.set("ref_at_max_abs_error", valueAt(ref, s.name, s.max_abs_row))
        .set("new_at_max_abs_error", valueAt(actual, s.name, s.max_abs_row));
  }
  return c;
}

std::string failingDetail(const ColumnStats& s, const Table& ref, const Table& actual, const Where& where,
                          std::size_t n) {
  const double a = valueAt(ref, s.name, s.max_abs_row), b = valueAt(actual, s.name, s.max_abs_row);
  return s.name + ": " + std::to_string(s.outside) + " of " + std::to_string(n) + " rows outside abs " +
         fmtNumber(s.tolerance.abs) + ", rel " + fmtNumber(s.tolerance.rel) + " (" + s.tolerance.source +
         "), the first at " + where(s.first_outside_row) + "; largest |Δ| " + fmtNumber(s.max_abs) + " at " +
         where(s.max_abs_row) + " (REF " + fmtNumber(a) + ", NEW " + fmtNumber(b) + "); largest relative error " +
         fmtNumber(s.max_rel) + " at " + where(s.max_rel_row);
}

// The message's problem for the failing columns: the first three with their largest error, the count of the rest.
std::string failingProblem(const std::vector<const ColumnStats*>& failing, std::size_t compared, const Table& ref,
                           const Table& actual, const Where& where) {
  std::string text = std::to_string(failing.size()) + " of " + std::to_string(compared) +
                     " columns outside tolerance: ";
  for (std::size_t k = 0; k < failing.size() && k < 3; ++k) {
    const ColumnStats& s = *failing[k];
    const double a = valueAt(ref, s.name, s.max_abs_row), b = valueAt(actual, s.name, s.max_abs_row);
    const double allowed = std::max(s.tolerance.abs, s.tolerance.rel * std::max(std::fabs(a), std::fabs(b)));
    text += (k == 0 ? "" : ", ") + s.name + " |Δ| " + fmtNumber(s.max_abs) + " at " + where(s.max_abs_row) +
            " (allowed " + fmtNumber(allowed) + "; " + std::to_string(s.outside) + " rows from " +
            where(s.first_outside_row) + ")";
  }
  if (failing.size() > 3) text += " and " + std::to_string(failing.size() - 3) + " more";
  return text;
}

Json names(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const auto& c : v) a.push(c);
  return a;
}

}  // namespace

FileResult compareTelemetry(const Table& ref, const Table& actual, const NumericTolerances& tol,
                            const std::string& file) {
  FileResult r;
  r.file = file;
  r.kind = "telemetry";
  Findings f;
  const ColumnSets cols = matchColumns(ref, actual, tol);
  if (!cols.only_ref.empty())
    f.add("columns only in REF: " + joinNames(cols.only_ref), "columns in REF but not in NEW: " + joinNames(cols.only_ref));
  if (!cols.only_new.empty())
    f.add("columns only in NEW: " + joinNames(cols.only_new), "columns in NEW but not in REF: " + joinNames(cols.only_new));
  const std::size_t n_ref = ref.rows.size(), n_new = actual.rows.size(), n = std::min(n_ref, n_new);
  if (n_ref != n_new)
    f.add("REF has " + std::to_string(n_ref) + " rows, NEW " + std::to_string(n_new),
          "row counts differ: REF " + std::to_string(n_ref) + ", NEW " + std::to_string(n_new) + " (the first " +
              std::to_string(n) + " rows are compared below)");
  const Where where{ref, tol.ignored("t_s") ? -1 : ref.columnIndex("t_s")};
  Json time_base = checkTimeBase(ref, actual, tol, n, f);

  std::vector<ColumnStats> stats;
  for (const auto& name : cols.common) stats.push_back(columnStats(ref, actual, name, tol, n));
  Json columns = Json::array();
  std::vector<const ColumnStats*> failing;
  const ColumnStats* worst = nullptr;
  for (const ColumnStats& s : stats) {
    if (s.worst_ratio > 0 && (worst == nullptr || s.worst_ratio > worst->worst_ratio)) worst = &s;
    columns.push(columnJson(s, ref, actual, where));
    if (s.outside == 0) continue;
    failing.push_back(&s);
    f.details.push_back(failingDetail(s, ref, actual, where, n));
  }
  if (!failing.empty()) f.problems.push_back(failingProblem(failing, stats.size(), ref, actual, where));

  std::string head = std::to_string(cols.common.size()) + " columns, " + std::to_string(n_ref) + " rows";
  if (cols.ignored > 0) head += ", " + std::to_string(cols.ignored) + " ignored";
  if (f.problems.empty()) {
    r.verdict = Verdict::Pass;
    r.message = head + "; " +
                (worst == nullptr ? std::string("identical values")
                                  : "worst " + worst->name + " |Δ| " +
                                        fmtNumber(absError(valueAt(ref, worst->name, worst->worst_row),
                                                           valueAt(actual, worst->name, worst->worst_row))) +
                                        " at " + where(worst->worst_row) + " (" +
                                        fmtNumber(100.0 * worst->worst_ratio) + " % of its tolerance)");
  } else {
    r.verdict = Verdict::Fail;
    r.message = head;
    for (const auto& p : f.problems) r.message += "; " + p;
  }
  r.details = std::move(f.details);
  r.data.set("rows_ref", static_cast<long>(n_ref))
      .set("rows_new", static_cast<long>(n_new))
      .set("columns_compared", static_cast<long>(cols.common.size()))
      .set("columns_ignored", cols.ignored)
      .set("columns_only_in_ref", names(cols.only_ref))
      .set("columns_only_in_new", names(cols.only_new))
      .set("time_base_mismatch", std::move(time_base))
      .set("columns", std::move(columns));
  return r;
}

}  // namespace ccsim::compare
