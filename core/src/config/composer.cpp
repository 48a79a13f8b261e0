#include "mthrl/config/composer.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "mthrl/config/error.hpp"

namespace mthrl {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file, const SourceLocation& referenced_at) {
  std::error_code error;
  if (fs::is_directory(file, error)) {
    throw ConfigError(referenced_at, "",
                      fmt::format("cannot read config file '{}': a directory", file.string()));
  }
  const std::uintmax_t size = fs::file_size(file, error);
  if (!error && size > kMaxConfigBytes) {
    throw ConfigError(referenced_at, "",
                      fmt::format("config file '{}' is {} bytes, more than the limit of {}",
                                  file.string(), size, kMaxConfigBytes));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError(referenced_at, "",
                      fmt::format("cannot read config file '{}': {}", file.string(),
                                  fs::exists(file) ? "permission denied" : "no such file"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The files named by an `include:` value: one scalar or a list of scalars.
std::vector<const ConfigNode*> include_entries(const ConfigNode& value) {
  std::vector<const ConfigNode*> entries;
  if (value.is_scalar()) entries.push_back(&value);
  if (value.is_sequence()) {
    for (const auto& item : value.items()) entries.push_back(&item);
  }
  for (const ConfigNode* entry : entries) {
    if (!entry->is_scalar()) {
      throw ConfigError(entry->where(), "include", "expected a file name");
    }
  }
  if (entries.empty()) {
    throw ConfigError(value.where(), "include", "expected a file name or a list of file names");
  }
  return entries;
}

ConfigNode load_recursive(const fs::path& file, const SourceLocation& referenced_at,
                          std::vector<fs::path>& stack) {
  fs::path canonical = fs::weakly_canonical(file);
  for (const auto& open : stack) {
    if (open == canonical) {
      throw ConfigError(referenced_at, "include",
                        fmt::format("include cycle: '{}' includes itself", file.string()));
    }
  }
  ConfigNode own = parse_yaml(read_text(file, referenced_at), file.string());
  if (own.kind() == ConfigNode::Kind::kNull) own = ConfigNode::map(own.where());
  if (!own.is_map()) {
    throw ConfigError(own.where(), "", "a config file must be a map of sections");
  }
  const ConfigNode* includes = own.find("include");
  if (includes == nullptr) return own;

  stack.push_back(canonical);
  ConfigNode composed = ConfigNode::map(own.where());
  for (const ConfigNode* entry : include_entries(*includes)) {
    composed.merge(load_recursive(file.parent_path() / entry->text(), entry->where(), stack));
  }
  stack.pop_back();
  own.erase("include");
  composed.merge(own);
  return composed;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

}  // namespace

ConfigNode load_config(const fs::path& file) {
  std::vector<fs::path> stack;
  return load_recursive(file, SourceLocation{file.string(), 0, 0}, stack);
}

void apply_override(ConfigNode& root, const std::string& assignment, int index) {
  SourceLocation at{"--set", index, 1};
  std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(at, "", fmt::format("expected KEY.PATH=VALUE, got '{}'", assignment));
  }
  const std::string key_path = assignment.substr(0, eq);
  std::vector<std::string> parts = split_path(key_path);
  for (const auto& part : parts) {
    if (part.empty()) throw ConfigError(at, key_path, "empty name in key path");
  }
  // The value is YAML, positioned at its column within the argument.
  ConfigNode value = parse_yaml(assignment.substr(eq + 1), "--set");
  SourceLocation value_at{"--set", index, static_cast<int>(eq) + 2};
  value.relocate(value_at);

  ConfigNode* node = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + parts[i];
    ConfigNode* child = node->find(parts[i]);
    if (child == nullptr) {
      node->set(parts[i], ConfigNode::map(at), at);
      child = node->find(parts[i]);
    } else if (!child->is_map()) {
      throw ConfigError(at, key_path,
                        fmt::format("cannot set: '{}' (from {}) is not a map", walked,
                                    child->where().to_string()));
    }
    node = child;
  }
  node->set(parts.back(), std::move(value), at);
}

ConfigNode compose_config(const fs::path& file, const std::vector<std::string>& overrides) {
  ConfigNode root = load_config(file);
  int index = 0;
  for (const auto& assignment : overrides) apply_override(root, assignment, ++index);
  return root;
}

}  // namespace mthrl
