#pragma once
// The declarative schema of a scenario file: every key, its type, range, default and meaning.
// One table drives validation, defaults, the effective scenario and docs/scenarios.md.
#include <optional>
#include <string>
#include <vector>

#include "ccsim/scenario/tree.hpp"

namespace ccsim::scenario {

enum class Type { Map, List, Number, Integer, Bool, String, Enum, Vector, NumberList, StringList, Path };

struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
};

struct Field {
  std::string key;
  Type type = Type::Number;
  std::string doc;                    // one line: what it is, with its unit
  bool required = false;
  std::string default_yaml;           // YAML text of the default ("" = none)
  Range range;                        // Number, Integer, Vector and NumberList elements
  std::vector<std::string> choices;   // Enum
  int length = 0;                     // Vector: exact number of components
  int min_items = 0;                  // List, NumberList
  int max_items = 1 << 20;
  bool even = false;                  // Integer: must be even (yuv420p sizes)
  bool integer_items = false;         // Vector, NumberList: each element must be written as an integer
  std::vector<Field> children;        // Map: its keys; List: the keys of each item
  // Map: a bool written in its place stands for {bool_shorthand: value} (`fig8: false` = `fig8: {enabled: false}`).
  std::string bool_shorthand;
};

// The whole schema (the root is a Map whose children are the top-level sections).
const Field& scenarioSchema();

// Checks `root` against the schema and collects every problem (formatted diagnostics):
// unknown keys (with a did-you-mean), missing required keys, wrong types, non-finite or
// out-of-range values, wrong vector lengths, missing referenced files.
// Then fills in every default, so the tree becomes the effective scenario.
// `root_file` is used as the location of problems with no better place (a missing top-level key).
// With `render_file_errors`, missing files under render.* (the font, meshes) go there instead of into the result, for
// the caller to count only when the run renders.
std::vector<std::string> validateAndFillDefaults(Node& root, const std::string& root_file,
                                                 std::vector<std::string>* render_file_errors = nullptr);

// docs/scenarios.md's key reference, generated from the schema.
std::string schemaMarkdown();

}  // namespace ccsim::scenario
