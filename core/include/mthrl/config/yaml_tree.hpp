#pragma once
// ConfigNode: a YAML document as a tree that remembers, for every node, the file and position it
// came from. It is what `include:` merging and `--set` overrides operate on, so that an error
// found after composing several files still points at the right one.

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mthrl/config/source.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

class MTHRL_API ConfigNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };

  ConfigNode() = default;
  static ConfigNode scalar(std::string text, SourceLocation where, bool quoted = false);
  static ConfigNode sequence(SourceLocation where);
  static ConfigNode map(SourceLocation where);
  static ConfigNode null(SourceLocation where);

  Kind kind() const { return kind_; }
  bool is_map() const { return kind_ == Kind::kMap; }
  bool is_scalar() const { return kind_ == Kind::kScalar; }
  bool is_sequence() const { return kind_ == Kind::kSequence; }
  const SourceLocation& where() const { return where_; }

  // Scalars: the text as written, and whether it was quoted (a quoted "3" is a string).
  const std::string& text() const { return text_; }
  bool quoted() const { return quoted_; }

  // Sequences.
  const std::vector<ConfigNode>& items() const { return items_; }
  void push_back(ConfigNode item) { items_.push_back(std::move(item)); }

  // Maps, in the order written. find() returns nullptr when absent.
  const std::vector<std::pair<std::string, ConfigNode>>& entries() const { return entries_; }
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  // Position of a map key itself (for "unknown key" errors).
  SourceLocation key_where(const std::string& key) const;
  // Inserts or replaces; the key keeps its first position.
  void set(const std::string& key, ConfigNode value, SourceLocation key_where);
  void erase(const std::string& key);

  // Overlays `other` onto this node: maps merge key by key (recursively), anything else
  // replaces.
  void merge(const ConfigNode& other);

  // Gives this node, its keys and all its descendants the position `where` (for values parsed out
  // of a command-line argument, whose inner positions mean nothing to the user).
  void relocate(const SourceLocation& where);

  // Back to YAML text (block style), for the resolved config written into run directories.
  std::string to_yaml() const;

 private:
  Kind kind_ = Kind::kNull;
  SourceLocation where_;
  std::string text_;
  bool quoted_ = false;
  std::vector<ConfigNode> items_;
  std::vector<std::pair<std::string, ConfigNode>> entries_;
  std::vector<SourceLocation> key_wheres_;
};

// Parses YAML text. Syntax errors become ConfigError at the reported position of `origin`, and
// so does a tree of more than kMaxYamlNodes nodes or kMaxYamlDepth levels: aliases can make a
// few lines stand for billions of nodes, which the tree would copy out.
inline constexpr std::size_t kMaxYamlNodes = 100'000;
inline constexpr int kMaxYamlDepth = 64;
MTHRL_API ConfigNode parse_yaml(const std::string& text, const std::string& origin);

}  // namespace mthrl
