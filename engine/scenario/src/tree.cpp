#include "ccsim/scenario/tree.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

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

Node convert(const YAML::Node& y, const std::string& file, const std::string& path) {
  Node n;
  n.origin = originOf(y.Mark(), file);
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      n.kind = Node::Kind::Null;
      break;
    case YAML::NodeType::Scalar:
      n.kind = Node::Kind::Scalar;
      n.scalar = y.Scalar();
      n.quoted = (y.Tag() == "!");
      break;
    case YAML::NodeType::Sequence: {
      n.kind = Node::Kind::Sequence;
      int i = 0;
      for (const auto& item : y) {
        n.items.push_back(convert(item, file, path + "." + std::to_string(i)));
        ++i;
      }
      break;
    }
    case YAML::NodeType::Map:
      n.kind = Node::Kind::Map;
      for (auto it = y.begin(); it != y.end(); ++it) {
        Origin key_origin = originOf(it->first.Mark(), file);
        if (!it->first.IsScalar())
          throw ScenarioError({diagnostic(key_origin, path, "a key must be a plain name")});
        std::string key = it->first.Scalar();
        std::string child_path = path.empty() ? key : path + "." + key;
        if (n.find(key) != nullptr)
          throw ScenarioError({diagnostic(key_origin, child_path, "duplicate key")});
        Node value = convert(it->second, file, child_path);
        value.key_origin = key_origin;
        if (value.origin.line == 0) value.origin = key_origin;
        n.entries.emplace_back(key, std::move(value));
      }
      break;
  }
  return n;
}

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
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({diagnostic(originOf(e.mark, file), "", "YAML syntax error: " + e.msg)});
  }
  Node root = convert(y, file, "");
  if (root.isNull()) {  // an empty file is an empty map
    root.kind = Node::Kind::Map;
    root.origin = Origin{file, 1, 1};
  }
  return root;
}

Node parseYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({Origin{path, 0, 0}.str() + ": cannot read the file"});
  std::ostringstream s;
  s << in.rdbuf();
  return parseYaml(s.str(), path);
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
