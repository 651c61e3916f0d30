#include "ccsim/compare/report.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "ccsim/version.hpp"

namespace ccsim::compare {
namespace fs = std::filesystem;
namespace {

Json partialJson(const PartialTolerance& p) {
  Json j = Json::object();
  if (p.abs) j.set("abs", *p.abs);
  if (p.rel) j.set("rel", *p.rel);
  return j;
}

Json numericJson(const NumericTolerances& n) {
  Json names = Json::object(), units = Json::object(), ignore = Json::array();
  for (const auto& [k, v] : n.names) names.set(k, partialJson(v));
  for (const auto& [k, v] : n.units) units.set(k, partialJson(v));
  for (const auto& p : n.ignore) ignore.push(p);
  return Json::object().set("default", partialJson(n.defaults)).set(n.names_key, std::move(names))
      .set("units", std::move(units)).set("ignore", std::move(ignore));
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no other control characters, not even as references.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t' || c == '\r') out += c;
    }
  }
  return out;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

const char* verdictWord(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Error: return "error";
    case Verdict::Skipped: return "skipped";
    case Verdict::Note: return "note";
  }
  return "?";
}

}  // namespace

std::optional<ReportFormat> reportFormatFor(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".json") return ReportFormat::Json;
  if (ext == ".xml") return ReportFormat::JUnit;
  return std::nullopt;
}

Json tolerancesJson(const Tolerances& t) {
  Json images = Json::object(), files = Json::object(), ignore = Json::array();
  images.set("threshold", t.images.defaults.threshold).set("max_fraction", t.images.defaults.max_fraction)
      .set("min_psnr_db", t.images.defaults.min_psnr_db);
  for (const ImageRule& r : t.images.files) {
    Json j = Json::object();
    if (r.threshold) j.set("threshold", *r.threshold);
    if (r.max_fraction) j.set("max_fraction", *r.max_fraction);
    if (r.min_psnr_db) j.set("min_psnr_db", *r.min_psnr_db);
    files.set(r.pattern, std::move(j));
  }
  images.set("files", std::move(files));
  for (const auto& p : t.ignore) ignore.push(p);
  return Json::object().set("file", t.source.empty() ? Json() : Json(t.source))
      .set("telemetry", numericJson(t.telemetry)).set("summary", numericJson(t.summary))
      .set("images", std::move(images)).set("ignore", std::move(ignore));
}

std::string jsonReport(const RunComparison& c, const Tolerances& t, const ReportInfo& info) {
  Json files = Json::array(), not_compared = Json::array();
  long counts[5] = {};
  for (const FileResult& f : c.files) {
    ++counts[static_cast<int>(f.verdict)];
    Json details = Json::array();
    for (const auto& d : f.details) details.push(d);
    files.push(Json::object().set("file", f.file).set("kind", f.kind).set("verdict", verdictWord(f.verdict))
                   .set("message", f.message).set("line", f.line()).set("details", std::move(details))
                   .set("seconds", f.seconds).set("data", f.data));
  }
  for (const auto& f : c.not_compared) not_compared.push(f);
  Json counts_j = Json::object();
  for (int v = 0; v < 5; ++v) counts_j.set(verdictWord(static_cast<Verdict>(v)), counts[v]);
  Json root = Json::object();
  root.set("tool", "ccsim " + info.command).set("version", ccsim::kVersion).set("ref", c.ref.string())
      .set("new", c.actual.string()).set("verdict", verdictWord(c.verdict())).set("exit_code", exitCode(c.verdict()))
      .set("seconds", info.seconds).set("counts", std::move(counts_j)).set("tolerances", tolerancesJson(t))
      .set("files", std::move(files)).set("not_compared", std::move(not_compared));
  return root.dump(kReportJson);
}

std::string junitReport(const RunComparison& c, const Tolerances& t, const ReportInfo& info) {
  long failures = 0, errors = 0, skipped = 0;
  for (const FileResult& f : c.files) {
    failures += f.verdict == Verdict::Fail ? 1 : 0;
    errors += f.verdict == Verdict::Error ? 1 : 0;
    skipped += f.verdict == Verdict::Skipped ? 1 : 0;
  }
  const std::string name = "ccsim " + info.command;
  const std::string counts = " tests=\"" + std::to_string(c.files.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" +
                             std::to_string(skipped) + "\" time=\"" + seconds(info.seconds) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + xmlEscape(name) + "\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xmlEscape(name + " " + c.actual.string()) + "\"" + counts + ">\n";
  x += "    <properties>\n";
  x += "      <property name=\"ref\" value=\"" + xmlEscape(c.ref.string()) + "\"/>\n";
  x += "      <property name=\"new\" value=\"" + xmlEscape(c.actual.string()) + "\"/>\n";
  x += "      <property name=\"tolerances\" value=\"" + xmlEscape(t.source.empty() ? "defaults" : t.source) + "\"/>\n";
  x += "      <property name=\"version\" value=\"" + xmlEscape(ccsim::kVersion) + "\"/>\n";
  x += "    </properties>\n";
  for (const FileResult& f : c.files) {
    x += "    <testcase classname=\"ccsim.compare." + xmlEscape(f.kind) + "\" name=\"" + xmlEscape(f.file) +
         "\" time=\"" + seconds(f.seconds) + "\"";
    std::string body;
    std::string details;
    for (const auto& d : f.details) details += d + "\n";
    if (f.verdict == Verdict::Fail) {
      body = "      <failure type=\"outside tolerance\" message=\"" + xmlEscape(f.message) + "\">" +
             xmlEscape(details.empty() ? f.message : details) + "</failure>\n";
    } else if (f.verdict == Verdict::Error) {
      body = "      <error type=\"unreadable\" message=\"" + xmlEscape(f.message) + "\">" + xmlEscape(f.message) +
             "</error>\n";
    } else if (f.verdict == Verdict::Skipped) {
      body = "      <skipped message=\"" + xmlEscape(f.message) + "\"/>\n";
    }
    body += "      <system-out>" + xmlEscape(f.line()) + "</system-out>\n";
    x += ">\n" + body + "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void writeReport(const std::string& path, const RunComparison& c, const Tolerances& t, const ReportInfo& info) {
  const auto format = reportFormatFor(path);
  if (!format) throw WriteError("report " + path + ": unknown format (the name must end in .json or .xml)");
  const std::string text = *format == ReportFormat::Json ? jsonReport(c, t, info) : junitReport(c, t, info);
  const fs::path target(path);
  const fs::path partial =
      target.parent_path() / ("." + target.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (f == nullptr) throw WriteError("cannot write the report " + partial.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw WriteError("cannot write the report " + partial.string() + ": " + std::strerror(written ? errno : saved));
  }
  std::error_code ec;
  fs::rename(partial, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw WriteError("cannot rename the report into " + path + ": " + ec.message());
  }
}

}  // namespace ccsim::compare
