#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <sstream>

#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/schema.hpp"
#include "ccsim/scenario/text.hpp"
#include "scalars.hpp"

namespace ccsim::scenario {
namespace fs = std::filesystem;

namespace {

const Origin kDefaultOrigin{"<default>", 0, 0};

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string typeName(const Field& f) {
  switch (f.type) {
    case Type::Map: return "a map";
    case Type::List: return "a list of maps";
    case Type::Number: return "a number";
    case Type::Integer: return f.even ? "an even integer" : "an integer";
    case Type::Bool: return "true or false";
    case Type::String: return "a string";
    case Type::Enum: return "one of the listed names";
    case Type::Vector: return "a list of " + std::to_string(f.length) + " numbers";
    case Type::NumberList: return "a list of numbers";
    case Type::StringList: return "a list of strings";
    case Type::Path: return "a file path";
  }
  return "?";
}

std::string choicesText(const Field& f) {
  std::string s;
  for (const auto& c : f.choices) s += (s.empty() ? "" : ", ") + c;
  return s;
}

std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null: return "nothing";
    case Node::Kind::Scalar: return quoted(n.scalar);
    case Node::Kind::Sequence: return "a list";
    case Node::Kind::Map: return "a map";
  }
  return "?";
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string rangeText(const Range& r) {
  std::string lo = r.min ? (r.min_exclusive ? "> " : ">= ") + formatNumber(*r.min) : "";
  std::string hi = r.max ? (r.max_exclusive ? "< " : "<= ") + formatNumber(*r.max) : "";
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

// [-+]?[0-9]+, the decimal integers of YAML's core schema.
bool isIntegerLiteral(const std::string& text) {
  const std::size_t start = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (start == text.size()) return false;
  return std::all_of(text.begin() + static_cast<std::ptrdiff_t>(start), text.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

bool inRange(const Range& r, double v) {
  if (r.min && (r.min_exclusive ? !(v > *r.min) : !(v >= *r.min))) return false;
  if (r.max && (r.max_exclusive ? !(v < *r.max) : !(v <= *r.max))) return false;
  return true;
}

class Validator {
 public:
  explicit Validator(std::string root_file) : root_file_(std::move(root_file)) {}
  std::vector<std::string> errors;
  std::vector<std::string> render_file_errors;  // missing files under render.* (see checkPath)

  void check(Node& n, const Field& f, const std::string& path) {
    switch (f.type) {
      case Type::Map: checkMap(n, f, path); break;
      case Type::List: checkList(n, f, path); break;
      case Type::Number: checkNumber(n, f, path, false); break;
      case Type::Integer: checkNumber(n, f, path, true); break;
      case Type::Bool:
        if (!n.isScalar() || n.quoted || !parseBool(n.scalar).has_value())
          fail(n.origin, path, "expected true or false, got " + describe(n));
        break;
      case Type::String:
        if (!n.isScalar()) fail(n.origin, path, "expected a string, got " + describe(n));
        break;
      case Type::Enum: checkEnum(n, f, path); break;
      case Type::Vector:
      case Type::NumberList: checkNumbers(n, f, path); break;
      case Type::StringList: checkStrings(n, f, path); break;
      case Type::Path: checkPath(n, path); break;
    }
  }

 private:
  std::string root_file_;

  void fail(const Origin& where, const std::string& path, const std::string& what) {
    Origin o = where;
    if (o.line == 0 && o.file.empty()) o = Origin{root_file_, 1, 1};
    errors.push_back(diagnostic(o, path, what));
  }

  void checkMap(Node& n, const Field& f, const std::string& path) {
    if (n.isNull()) {  // `section:` with nothing under it: an empty map
      n.kind = Node::Kind::Map;
    }
    if (!f.bool_shorthand.empty() && n.isScalar() && !n.quoted && parseBool(n.scalar).has_value()) {
      Node value = n;  // `key: true` is `key: {enabled: true}`, at the same place
      n = Node{};
      n.kind = Node::Kind::Map;
      n.origin = value.origin;
      n.key_origin = value.key_origin;
      value.key_origin = value.origin;
      n.set(f.bool_shorthand, std::move(value));
    }
    if (!n.isMap()) {
      fail(n.origin, path, "expected a map of keys, got " + describe(n));
      return;
    }
    for (const auto& [key, value] : n.entries) {
      const auto it = std::find_if(f.children.begin(), f.children.end(),
                                   [&](const Field& c) { return c.key == key; });
      if (it == f.children.end()) fail(value.key_origin, join(path, key), "unknown key" + suggestion(key, f));
    }
    for (const Field& child : f.children) {
      const std::string child_path = join(path, child.key);
      Node* value = n.find(child.key);
      if (value == nullptr) {
        if (!child.default_yaml.empty()) {
          Node d = parseYaml(child.default_yaml, kDefaultOrigin.file);
          stamp(d);
          n.set(child.key, d);
          value = n.find(child.key);
          // Defaults are trusted, but paths still need resolving and checking.
          if (child.type == Type::Path) checkPath(*value, child_path);
          continue;
        }
        if (child.required) {
          fail(n.origin, child_path, "missing required key (" + child.doc + ")");
          continue;
        }
        if (child.type == Type::Map) {  // optional section: create it to fill its defaults
          Node empty;
          empty.kind = Node::Kind::Map;
          empty.origin = n.origin;
          empty.key_origin = n.origin;
          value = &n.set(child.key, empty);
        } else {
          if (child.type == Type::List) {
            Node empty;
            empty.kind = Node::Kind::Sequence;
            empty.origin = n.origin;
            n.set(child.key, empty);
          }
          continue;
        }
      }
      check(*value, child, child_path);
    }
  }

  void checkList(Node& n, const Field& f, const std::string& path) {
    if (n.isNull()) n.kind = Node::Kind::Sequence;
    if (!n.isSeq()) {
      fail(n.origin, path, "expected a list, got " + describe(n));
      return;
    }
    checkCount(n, f, path);
    Field item = f;
    item.type = Type::Map;
    for (std::size_t i = 0; i < n.items.size(); ++i) checkMap(n.items[i], item, path + "." + std::to_string(i));
  }

  void checkCount(const Node& n, const Field& f, const std::string& path) {
    const int count = static_cast<int>(n.items.size());
    if (count < f.min_items || count > f.max_items)
      fail(n.origin, path, "expected " + std::to_string(f.min_items) + " to " + std::to_string(f.max_items) +
                               " items, got " + std::to_string(count));
  }

  void checkNumber(const Node& n, const Field& f, const std::string& path, bool want_integer) {
    if (n.isScalar() && n.quoted) {
      fail(n.origin, path, "expected " + typeName(f) + ", got the string " + describe(n) + " (quoted or tagged !!str)");
      return;
    }
    if (!n.isScalar()) {
      fail(n.origin, path, "expected " + typeName(f) + ", got " + describe(n));
      return;
    }
    const NumberParse p = parseNumber(n.scalar);
    if (p.status == NumberParse::Status::NotANumber) {
      fail(n.origin, path, "expected " + typeName(f) + ", got " + describe(n));
      return;
    }
    if (p.status == NumberParse::Status::NonFinite) {
      fail(n.origin, path, "must be a finite number, got " + describe(n));
      return;
    }
    // An integer is written as one ("1.0", "1e3" are refused, not truncated or rounded).
    if (want_integer && (!isIntegerLiteral(n.scalar) || std::fabs(p.value) > 9.0e15)) {
      fail(n.origin, path, "expected an integer, got " + describe(n));
      return;
    }
    if (!inRange(f.range, p.value)) {
      fail(n.origin, path, "out of range: must be " + rangeText(f.range) + ", got " + describe(n));
      return;
    }
    if (f.even && std::fmod(p.value, 2.0) != 0.0) fail(n.origin, path, "must be even, got " + describe(n));
  }

  void checkEnum(const Node& n, const Field& f, const std::string& path) {
    if (!n.isScalar()) {
      fail(n.origin, path, "expected one of " + choicesText(f) + ", got " + describe(n));
      return;
    }
    if (std::find(f.choices.begin(), f.choices.end(), n.scalar) == f.choices.end())
      fail(n.origin, path, "unknown value " + quoted(n.scalar) + didYouMean(n.scalar, f.choices) + "; expected one of " +
                               choicesText(f));
  }

  void checkNumbers(const Node& n, const Field& f, const std::string& path) {
    if (!n.isSeq()) {
      fail(n.origin, path, "expected " + typeName(f) + ", got " + describe(n));
      return;
    }
    if (f.type == Type::Vector && static_cast<int>(n.items.size()) != f.length) {
      fail(n.origin, path, "wrong length: expected " + std::to_string(f.length) + " numbers, got " +
                               std::to_string(n.items.size()));
      return;
    }
    if (f.type == Type::NumberList) checkCount(n, f, path);
    Field element = f;
    element.type = f.integer_items ? Type::Integer : Type::Number;
    for (std::size_t i = 0; i < n.items.size(); ++i)
      checkNumber(n.items[i], element, path + "." + std::to_string(i), f.integer_items);
  }

  void checkStrings(const Node& n, const Field& f, const std::string& path) {
    if (!n.isSeq()) {
      fail(n.origin, path, "expected " + typeName(f) + ", got " + describe(n));
      return;
    }
    checkCount(n, f, path);
    for (std::size_t i = 0; i < n.items.size(); ++i)
      if (!n.items[i].isScalar())
        fail(n.items[i].origin, path + "." + std::to_string(i), "expected a string, got " + describe(n.items[i]));
      else if (n.items[i].scalar.size() > 200)
        fail(n.items[i].origin, path + "." + std::to_string(i), "longer than 200 characters");
  }

  void checkPath(Node& n, const std::string& path) {
    if (!n.isScalar() || n.scalar.empty()) {
      fail(n.origin, path, "expected a file path, got " + describe(n));
      return;
    }
    fs::path p(n.scalar);
    if (p.is_relative()) {
      // Relative to the file the path was written in; defaults and --set are relative to the working dir.
      const bool from_file = n.origin.line > 0 && n.origin.file.front() != '<';
      p = (from_file ? fs::path(n.origin.file).parent_path() : fs::current_path()) / p;
    }
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      // The renderer's files (font, meshes) are needed only by a run that renders: the caller decides.
      const std::string what = notARegularFile(p) + ": " + p.lexically_normal().string();
      if (path.rfind("render.", 0) == 0) {
        render_file_errors.push_back(diagnostic(n.origin, path, what));
        n.scalar = fs::absolute(p).lexically_normal().string();
        return;
      }
      fail(n.origin, path, what);
      return;
    }
    n.scalar = fs::absolute(p).lexically_normal().string();
  }

  static void stamp(Node& n) {
    n.origin = kDefaultOrigin;
    n.key_origin = kDefaultOrigin;
    for (auto& i : n.items) stamp(i);
  }

  static std::string suggestion(const std::string& key, const Field& f) {
    std::vector<std::string> names;
    for (const auto& c : f.children) names.push_back(c.key);
    return didYouMean(key, names);
  }
};

// The table of a section's leaf keys (numbers, names, paths, ...), if it has any.
void leafTable(std::ostringstream& out, const Field& section) {
  const bool has_leaves = std::any_of(section.children.begin(), section.children.end(),
                                      [](const Field& g) { return g.type != Type::Map && g.type != Type::List; });
  if (!has_leaves) return;
  out << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const Field& g : section.children) {
    if (g.type == Type::Map || g.type == Type::List) continue;
    std::string allowed = g.type == Type::Enum ? choicesText(g) : rangeText(g.range);
    if (g.even) allowed += allowed.empty() ? "even" : ", even";
    out << "| `" << g.key << "` | " << typeName(g) << " | "
        << (!g.default_yaml.empty() ? "`" + g.default_yaml + "`" : g.required ? "**required**" : "derived")
        << " | " << allowed << " | " << g.doc << " |\n";
  }
}

void markdownSection(std::ostringstream& out, const Field& f, const std::string& path) {
  for (const Field& c : f.children) {
    const std::string p = join(path, c.key);
    if (c.type == Type::Map || c.type == Type::List) {
      out << "\n### `" << p << (c.type == Type::List ? "[]" : "") << "`\n\n" << c.doc;
      if (c.type == Type::List)
        out << " (a list of " << c.min_items << " to " << c.max_items << " items, each with the keys below)";
      out << (c.required ? ". Required." : ".") << "\n\n";
      leafTable(out, c);
      markdownSection(out, c, p);
    }
  }
}

}  // namespace

std::vector<std::string> validateAndFillDefaults(Node& root, const std::string& root_file,
                                                 std::vector<std::string>* render_file_errors) {
  Validator v(root_file);
  if (root.origin.line == 0) root.origin = Origin{root_file, 1, 1};
  v.check(root, scenarioSchema(), "");
  if (render_file_errors != nullptr)
    *render_file_errors = v.render_file_errors;
  else
    v.errors.insert(v.errors.end(), v.render_file_errors.begin(), v.render_file_errors.end());
  return v.errors;
}

std::string schemaMarkdown() {
  std::ostringstream out;
  out << "\n### Top level\n\nKeys beside the sections. `extends` (a path or a list of paths) is composed before "
         "validation: each path is relative to the file that names it; a relative path that is not there is looked "
         "up in ccsim's data directory (CCSIM_DATA_DIR, else the source tree ccsim was built from), so "
         "`extends: scenarios/paper/fig5b_ccc_nonideal.yaml` works from any folder.\n\n";
  leafTable(out, scenarioSchema());
  markdownSection(out, scenarioSchema(), "");
  return out.str();
}

}  // namespace ccsim::scenario
