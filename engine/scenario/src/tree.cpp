#include "ccsim/scenario/tree.hpp"

#include <filesystem>

#include "ccsim/scenario/files.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace ccsim::scenario {

std::string Origin::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

const Node* Node::find(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

Node* Node::find(const std::string& key) {
  for (auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

Node& Node::set(const std::string& key, Node value) {
  if (Node* existing = find(key)) {
    *existing = std::move(value);
    return *existing;
  }
  entries.emplace_back(key, std::move(value));
  return entries.back().second;
}

bool Node::erase(const std::string& key) {
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    if (it->first == key) {
      entries.erase(it);
      return true;
    }
  }
  return false;
}

ScenarioError::ScenarioError(std::vector<std::string> messages) : messages_(std::move(messages)) {
  for (const auto& m : messages_) {
    if (!joined_.empty()) joined_ += '\n';
    joined_ += m;
  }
}

std::string diagnostic(const Origin& where, const std::string& key_path, const std::string& message) {
  std::string out = where.str() + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

namespace {

Origin originOf(const YAML::Mark& mark, const std::string& file) {
  if (mark.is_null()) return Origin{file, 0, 0};
  return Origin{file, mark.line + 1, mark.column + 1};
}

// Builds the Node tree straight from yaml-cpp's parser events, so that the limits are checked while
// reading: aliases are expanded here (counted against kMaxNodes before they are copied), a list is
// refused as soon as it passes kMaxListItems, and a second document is refused where it starts.
class TreeBuilder : public YAML::EventHandler {
 public:
  explicit TreeBuilder(std::string file) : file_(std::move(file)) {}

  bool hasRoot() const { return has_root_; }
  Node takeRoot() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw ScenarioError({diagnostic(originAt(mark), "",
                                      "a scenario file holds one YAML document: a second one starts here")});
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Node n;
    n.kind = Node::Kind::Null;
    n.origin = originAt(mark);
    countNodes(1, mark);
    complete(std::move(n), 1, anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end())  // yaml-cpp refuses unknown anchors itself; be safe anyway
      throw ScenarioError({diagnostic(originAt(mark), currentPath(), "unknown alias")});
    countNodes(it->second.second, mark);  // before copying: an alias bomb stops here
    complete(Node(it->second.first), it->second.second, YAML::NullAnchor);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Node n;
    n.kind = Node::Kind::Scalar;
    n.origin = originAt(mark);
    n.scalar = value;
    // "!" is yaml-cpp's tag for a quoted scalar; an explicit !!str makes a string just the same.
    n.quoted = (tag == "!" || tag == "tag:yaml.org,2002:str");
    countNodes(1, mark);
    complete(std::move(n), 1, anchor);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Node::Kind::Sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Node::Kind::Map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    Node node;
    std::string path;  // key path of this container, for messages
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::size_t size = 1;  // nodes in this subtree so far (itself included)
    bool have_key = false;  // Map: the next completed node is the value of `key`
    std::string key;
    Origin key_origin;
    std::unordered_set<std::string> keys;
  };

  std::string file_;
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, std::pair<Node, std::size_t>> anchors_;
  Node root_;
  bool has_root_ = false;
  int documents_ = 0;
  std::size_t nodes_ = 0;

  Origin originAt(const YAML::Mark& mark) const { return originOf(mark, file_); }

  // The key path of the node being read now (the next child of the innermost container).
  std::string currentPath() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    if (f.node.isSeq()) return f.path + "." + std::to_string(f.node.items.size());
    if (f.have_key) return f.path.empty() ? f.key : f.path + "." + f.key;
    return f.path;
  }

  void countNodes(std::size_t n, const YAML::Mark& mark) {
    nodes_ += n;
    if (nodes_ > kMaxNodes)
      throw ScenarioError({diagnostic(originAt(mark), currentPath(),
                                      "too many YAML nodes: more than " + std::to_string(kMaxNodes) +
                                          " after expanding aliases (the limit)")});
  }

  void open(Node::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    countNodes(1, mark);
    Frame f;
    f.path = currentPath();
    f.node.kind = kind;
    f.node.origin = originAt(mark);
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    complete(std::move(f.node), f.size, f.anchor);
  }

  // A node is finished: remember it under its anchor, then hand it to its container.
  void complete(Node n, std::size_t size, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = {n, size};
    if (stack_.empty()) {
      root_ = std::move(n);
      has_root_ = true;
      return;
    }
    Frame& parent = stack_.back();
    parent.size += size;
    if (parent.node.isSeq()) {
      if (parent.node.items.size() >= kMaxListItems)
        throw ScenarioError({diagnostic(parent.node.origin, parent.path,
                                        "list too long: more than " + std::to_string(kMaxListItems) +
                                            " items (the limit)")});
      parent.node.items.push_back(std::move(n));
      return;
    }
    if (!parent.have_key) {
      if (!n.isScalar()) throw ScenarioError({diagnostic(n.origin, parent.path, "a key must be a plain name")});
      const std::string child_path = parent.path.empty() ? n.scalar : parent.path + "." + n.scalar;
      if (!parent.keys.insert(n.scalar).second)
        throw ScenarioError({diagnostic(n.origin, child_path, "duplicate key")});
      parent.key = std::move(n.scalar);
      parent.key_origin = n.origin;
      parent.have_key = true;
      return;
    }
    n.key_origin = parent.key_origin;
    if (n.origin.line == 0) n.origin = parent.key_origin;
    parent.node.entries.emplace_back(std::move(parent.key), std::move(n));
    parent.key.clear();
    parent.have_key = false;
  }
};

void emitNode(YAML::Emitter& out, const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null:
      out << YAML::Null;
      break;
    case Node::Kind::Scalar:
      if (n.quoted)
        out << YAML::DoubleQuoted << n.scalar;
      else
        out << n.scalar;
      break;
    case Node::Kind::Sequence: {
      bool flat = true;  // lists of scalars read best on one line
      for (const auto& i : n.items) flat = flat && i.isScalar();
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& i : n.items) emitNode(out, i);
      out << YAML::EndSeq;
      break;
    }
    case Node::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& [k, v] : n.entries) {
        out << YAML::Key << k << YAML::Value;
        emitNode(out, v);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

Node parseYaml(const std::string& text, const std::string& file) {
  if (text.size() > kMaxFileBytes)
    throw ScenarioError({diagnostic(Origin{file, 1, 1}, "",
                                    "too large: " + std::to_string(text.size()) + " bytes (the limit is " +
                                        std::to_string(kMaxFileBytes) + " bytes, 16 MiB)")});
  std::istringstream in(text);
  TreeBuilder builder(file);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({diagnostic(originOf(e.mark, file), "", "YAML syntax error: " + e.msg)});
  }
  Node root;
  if (builder.hasRoot()) root = builder.takeRoot();
  if (root.isNull()) {  // an empty file is an empty map
    root.kind = Node::Kind::Map;
    root.origin = Origin{file, 1, 1};
  }
  return root;
}

Node parseYamlFile(const std::string& path) {
  // Only a regular file (or a link to one) is read: a directory reads as an empty file, a FIFO blocks forever.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && !std::filesystem::is_regular_file(st))
    throw ScenarioError({Origin{path, 0, 0}.str() + ": cannot read the file: it is " + describeFile(path, st) +
                         ", not a regular file"});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({Origin{path, 0, 0}.str() + ": cannot read the file"});
  // Read at most one byte more than the limit: a huge (or endless) file is refused without reading it all.
  std::string text;
  char buf[1 << 16];
  while (in && text.size() <= kMaxFileBytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > kMaxFileBytes)
    throw ScenarioError({diagnostic(Origin{path, 1, 1}, "",
                                    "file too large: more than " + std::to_string(kMaxFileBytes) +
                                        " bytes (the limit is 16 MiB)")});
  return parseYaml(text, path);
}

void mergeInto(Node& base, const Node& overlay) {
  if (base.isMap() && overlay.isMap()) {
    for (const auto& [k, v] : overlay.entries) {
      if (Node* existing = base.find(k)) {
        mergeInto(*existing, v);
        existing->key_origin = v.key_origin;
      } else {
        base.entries.emplace_back(k, v);
      }
    }
    return;
  }
  base = overlay;
}

std::string emitYaml(const Node& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  out.SetMapFormat(YAML::Block);
  emitNode(out, node);
  return std::string(out.c_str()) + "\n";
}

}  // namespace ccsim::scenario
