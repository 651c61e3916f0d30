#include "ccsim/scenario/compose.hpp"
#include "ccsim/scenario/files.hpp"
#include "ccsim/scenario/names.hpp"
#include "scalars.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

namespace ccsim::scenario {
namespace fs = std::filesystem;

namespace {

// Each file composed once per composeScenario, by canonical path: a file extended from several places
// (a diamond, or the same parent twice) is read once, not once per path to it. The composed tree
// keeps the origins of the files it came from, so a cached copy reports errors where a fresh one would.
using ComposeCache = std::map<fs::path, Node>;

// Loads one file and everything it extends; `chain` holds the canonical paths being loaded.
Node loadWithExtends(const fs::path& path, const Origin& named_at, std::vector<fs::path>& chain,
                     ComposeCache& cache) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    const std::string what = notARegularFile(path);
    if (chain.empty())
      throw ScenarioError({Origin{path.string(), 0, 0}.str() + (what == "no such file" ? ": no such scenario file"
                                                                                     : ": the scenario is " + what)});
    throw ScenarioError({diagnostic(named_at, "extends", what + ": " + path.string())});
  }
  fs::path canonical = fs::weakly_canonical(path);
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    std::string cycle;
    for (const auto& p : chain) cycle += p.filename().string() + " -> ";
    cycle += canonical.filename().string();
    throw ScenarioError({diagnostic(named_at, "extends", "include cycle: " + cycle)});
  }
  // After the cycle check: a file on the chain is never in the cache (it is cached once composed).
  if (const auto hit = cache.find(canonical); hit != cache.end()) return hit->second;
  chain.push_back(canonical);
  Node own = parseYamlFile(path.string());
  if (!own.isMap())
    throw ScenarioError({diagnostic(own.origin, "", "a scenario file must be a map of sections")});

  Node result;
  result.kind = Node::Kind::Map;
  result.origin = own.origin;
  if (const Node* ext = own.find("extends")) {
    std::vector<const Node*> parents;
    if (ext->isScalar()) {
      parents.push_back(ext);
    } else if (ext->isSeq()) {
      for (const auto& item : ext->items) parents.push_back(&item);
    }
    if (parents.empty() && !ext->isSeq())
      throw ScenarioError({diagnostic(ext->origin, "extends", "expected a file path or a list of file paths")});
    for (const Node* p : parents) {
      if (!p->isScalar() || p->scalar.empty())
        throw ScenarioError({diagnostic(p->origin, "extends", "expected a file path")});
      // Relative to the file that names it; a relative path that is not there is looked up in ccsim's data
      // directory, so that `extends: scenarios/paper/fig5b_ccc_nonideal.yaml` works from any folder.
      fs::path parent_path = path.parent_path() / p->scalar;
      if (fs::path(p->scalar).is_relative() && fs::symlink_status(parent_path, ec).type() == fs::file_type::not_found) {
        const fs::path shipped = dataDir() / p->scalar;
        if (!fs::is_regular_file(shipped, ec))
          throw ScenarioError({diagnostic(p->origin, "extends", "no such file: " + parent_path.string() +
                                                                    " (nor " + shipped.string() +
                                                                    " in ccsim's data directory)")});
        parent_path = shipped;
      }
      Node parent = loadWithExtends(parent_path, p->origin, chain, cache);
      mergeInto(result, parent);
    }
    own.erase("extends");
  }
  mergeInto(result, own);
  result.origin = own.origin;
  chain.pop_back();
  cache.emplace(canonical, result);
  return result;
}

}  // namespace

void applyOverride(Node& root, const Override& override_, int index) {
  const Origin where{"<command line --set #" + std::to_string(index) + ">", 1, 1};
  const auto eq = override_.assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError({diagnostic(where, "", "expected key.path=value, got '" + override_.assignment + "'")});
  const std::string key_path = override_.assignment.substr(0, eq);
  const std::string value_text = override_.assignment.substr(eq + 1);
  const auto segments = splitKeyPath(key_path);
  if (std::any_of(segments.begin(), segments.end(), [](const std::string& s) { return s.empty(); }))
    throw ScenarioError({diagnostic(where, key_path, "empty segment in the key path")});

  Node value = parseYaml(value_text.empty() ? "''" : value_text, where.file);
  // Every node of the value is attributed to the command line.
  struct Stamp {
    static void apply(Node& n, const Origin& o) {
      n.origin = o;
      n.key_origin = o;
      for (auto& i : n.items) apply(i, o);
      for (auto& [k, v] : n.entries) apply(v, o);
    }
  };
  Stamp::apply(value, where);

  Node* cur = &root;
  std::string walked;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    walked += (walked.empty() ? "" : ".") + seg;
    const bool last = (i + 1 == segments.size());
    if (cur->isSeq()) {
      if (!isIndexSegment(seg))
        throw ScenarioError({diagnostic(where, walked, "is a list: use a numeric index")});
      const std::size_t k = indexValue(seg, cur->items.size());
      if (k >= cur->items.size())
        throw ScenarioError({diagnostic(where, walked, "index out of range (the list has " +
                                                           std::to_string(cur->items.size()) + " items)")});
      if (last) {
        cur->items[k] = value;
        return;
      }
      cur = &cur->items[k];
      continue;
    }
    if (cur->isNull()) {
      cur->kind = Node::Kind::Map;
      cur->origin = where;
    }
    if (!cur->isMap())
      throw ScenarioError({diagnostic(where, walked, "cannot set a key inside a value that is not a map")});
    Node* next = cur->find(seg);
    if (last) {
      cur->set(seg, value);
      return;
    }
    if (next == nullptr) {
      Node fresh;
      fresh.kind = Node::Kind::Map;
      fresh.origin = where;
      fresh.key_origin = where;
      next = &cur->set(seg, fresh);
    }
    cur = next;
  }
}

Node composeScenario(const std::string& path, const std::vector<Override>& overrides) {
  std::vector<fs::path> chain;
  ComposeCache cache;
  Node root = loadWithExtends(fs::path(path), Origin{path, 0, 0}, chain, cache);
  int index = 1;
  for (const auto& o : overrides) applyOverride(root, o, index++);
  return root;
}

}  // namespace ccsim::scenario
