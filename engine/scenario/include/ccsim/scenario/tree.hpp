#pragma once
// A YAML document as a plain tree that remembers where every key and value came from
// (file, line, column), so that composed scenarios (extends, --set overrides, defaults)
// still report errors at the place the user wrote them.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ccsim::scenario {

// Where a node was written. line and col are 1-based; 0 means "unknown".
struct Origin {
  std::string file;
  int line = 0;
  int col = 0;
  std::string str() const;  // "file:line:col"
};

struct Node {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;     // Scalar only: the text as written
  bool quoted = false;    // Scalar only: written in quotes (never a number or a bool)
  std::vector<Node> items;                          // Sequence
  std::vector<std::pair<std::string, Node>> entries;  // Map, in document order
  Origin origin;          // where the value starts
  Origin key_origin;      // for a map entry's value: where its key starts

  // Declared here, defaulted below the class: the containers of Node hold Node itself, and clang (16) with GCC 12's
  // libstdc++ in C++20 mode instantiates an implicit member's constexpr container code where Node is still
  // incomplete. The fuzz build (clang) compiles the scenario layer as C++20 thanks to this.
  Node();
  Node(const Node&);
  Node(Node&&) noexcept;
  Node& operator=(const Node&);
  Node& operator=(Node&&) noexcept;
  ~Node();

  bool isMap() const { return kind == Kind::Map; }
  bool isSeq() const { return kind == Kind::Sequence; }
  bool isScalar() const { return kind == Kind::Scalar; }
  bool isNull() const { return kind == Kind::Null; }

  const Node* find(const std::string& key) const;  // Map only; nullptr when absent
  Node* find(const std::string& key);
  // Inserts or replaces a map entry; returns the stored value.
  Node& set(const std::string& key, Node value);
  bool erase(const std::string& key);
};

inline Node::Node() = default;
inline Node::Node(const Node&) = default;
inline Node::Node(Node&&) noexcept = default;
inline Node& Node::operator=(const Node&) = default;
inline Node& Node::operator=(Node&&) noexcept = default;
inline Node::~Node() = default;

// Thrown for problems that stop loading before validation (syntax errors, missing files).
// Each entry is already formatted as "file:line:col: key.path: message".
class ScenarioError : public std::exception {
 public:
  explicit ScenarioError(std::vector<std::string> messages);
  const char* what() const noexcept override { return joined_.c_str(); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
  std::string joined_;
};

// Formats one diagnostic the way every ccsim tool prints it.
std::string diagnostic(const Origin& where, const std::string& key_path, const std::string& message);

// Limits on what parseYaml accepts (documented in docs/scenarios.md, "Limits"); each is refused with a
// diagnostic at file:line:col, while reading, before the input can use much time or memory.
inline constexpr std::size_t kMaxFileBytes = std::size_t{16} << 20;  // 16 MiB of YAML text per file
inline constexpr std::size_t kMaxNodes = 250000;  // nodes per file, after expanding aliases (~70 MB)
inline constexpr std::size_t kMaxListItems = 100000;  // items in one list (above every schema max_items)

// Parses YAML text into a Node tree (one document; a second one is an error). `file` is used for origins and messages.
// Throws ScenarioError on a syntax error (with the line and column yaml-cpp reports).
Node parseYaml(const std::string& text, const std::string& file);
// Reads and parses a file; throws ScenarioError naming the file if it cannot be read.
Node parseYamlFile(const std::string& path);

// Deep merge: maps merge key by key (overlay wins), anything else is replaced by the overlay.
void mergeInto(Node& base, const Node& overlay);

// Emits the tree as YAML (block style, keys in order).
std::string emitYaml(const Node& node);

}  // namespace ccsim::scenario
