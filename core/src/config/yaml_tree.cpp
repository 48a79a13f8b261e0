#include "mthrl/config/yaml_tree.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "mthrl/config/error.hpp"

namespace mthrl {
namespace {

SourceLocation location(const std::string& origin, const YAML::Mark& mark) {
  // yaml-cpp counts from 0; editors count from 1.
  if (mark.line < 0) return SourceLocation{origin, 0, 0};
  return SourceLocation{origin, mark.line + 1, mark.column + 1};
}

// The nodes converted so far, against the limits of parse_yaml().
struct Budget {
  std::size_t nodes = 0;
  int depth = 0;
};

ConfigNode convert(const YAML::Node& node, const std::string& origin, Budget& budget);

// convert() one level down, counted.
ConfigNode convert_child(const YAML::Node& node, const std::string& origin, Budget& budget) {
  if (++budget.nodes > kMaxYamlNodes) {
    throw ConfigError(location(origin, node.Mark()), "",
                      fmt::format("the document expands to more than {} nodes (the limit; YAML "
                                  "aliases repeat what they point to)",
                                  kMaxYamlNodes));
  }
  if (++budget.depth > kMaxYamlDepth) {
    throw ConfigError(location(origin, node.Mark()), "",
                      fmt::format("nested more than {} levels deep (the limit)", kMaxYamlDepth));
  }
  ConfigNode out = convert(node, origin, budget);
  --budget.depth;
  return out;
}

ConfigNode convert(const YAML::Node& node, const std::string& origin, Budget& budget) {
  SourceLocation where = location(origin, node.Mark());
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      // yaml-cpp tags plain scalars "?" and quoted ones "!".
      return ConfigNode::scalar(node.Scalar(), where, node.Tag() == "!");
    case YAML::NodeType::Sequence: {
      ConfigNode seq = ConfigNode::sequence(where);
      for (const auto& item : node) seq.push_back(convert_child(item, origin, budget));
      return seq;
    }
    case YAML::NodeType::Map: {
      ConfigNode map = ConfigNode::map(where);
      for (const auto& entry : node) {
        SourceLocation key_where = location(origin, entry.first.Mark());
        if (!entry.first.IsScalar())
          throw ConfigError(key_where, "", "map keys must be plain names");
        const std::string key = entry.first.Scalar();
        if (map.find(key) != nullptr) {
          throw ConfigError(
              key_where, key,
              "duplicate key (first written at " + map.key_where(key).to_string() + ")");
        }
        // yaml-cpp places an empty value at the next token; the key is where the user looks.
        map.set(key,
                entry.second.IsNull() ? ConfigNode::null(key_where)
                                      : convert_child(entry.second, origin, budget),
                key_where);
      }
      return map;
    }
    default:
      return ConfigNode::null(where);
  }
}

void emit(YAML::Emitter& out, const ConfigNode& node) {
  switch (node.kind()) {
    case ConfigNode::Kind::kNull:
      out << YAML::Null;
      break;
    case ConfigNode::Kind::kScalar:
      if (node.quoted()) out << YAML::DoubleQuoted;
      out << node.text();
      break;
    case ConfigNode::Kind::kSequence: {
      bool all_scalars = true;
      for (const auto& item : node.items()) all_scalars = all_scalars && item.is_scalar();
      out << (all_scalars ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const auto& item : node.items()) emit(out, item);
      out << YAML::EndSeq;
      break;
    }
    case ConfigNode::Kind::kMap:
      out << YAML::BeginMap;
      for (const auto& [key, value] : node.entries()) {
        out << YAML::Key << key << YAML::Value;
        emit(out, value);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

ConfigNode ConfigNode::scalar(std::string text, SourceLocation where, bool quoted) {
  ConfigNode node;
  node.kind_ = Kind::kScalar;
  node.text_ = std::move(text);
  node.where_ = std::move(where);
  node.quoted_ = quoted;
  return node;
}

ConfigNode ConfigNode::sequence(SourceLocation where) {
  ConfigNode node;
  node.kind_ = Kind::kSequence;
  node.where_ = std::move(where);
  return node;
}

ConfigNode ConfigNode::map(SourceLocation where) {
  ConfigNode node;
  node.kind_ = Kind::kMap;
  node.where_ = std::move(where);
  return node;
}

ConfigNode ConfigNode::null(SourceLocation where) {
  ConfigNode node;
  node.where_ = std::move(where);
  return node;
}

const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return &value;
  }
  return nullptr;
}

ConfigNode* ConfigNode::find(const std::string& key) {
  for (auto& [name, value] : entries_) {
    if (name == key) return &value;
  }
  return nullptr;
}

SourceLocation ConfigNode::key_where(const std::string& key) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].first == key) return key_wheres_[i];
  }
  return where_;
}

void ConfigNode::set(const std::string& key, ConfigNode value, SourceLocation key_where) {
  if (ConfigNode* existing = find(key)) {
    *existing = std::move(value);
    return;
  }
  entries_.emplace_back(key, std::move(value));
  key_wheres_.push_back(std::move(key_where));
}

void ConfigNode::erase(const std::string& key) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].first == key) {
      entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(i));
      key_wheres_.erase(key_wheres_.begin() + static_cast<std::ptrdiff_t>(i));
      return;
    }
  }
}

void ConfigNode::merge(const ConfigNode& other) {
  if (!is_map() || !other.is_map()) {
    *this = other;
    return;
  }
  for (std::size_t i = 0; i < other.entries_.size(); ++i) {
    const auto& [key, value] = other.entries_[i];
    if (ConfigNode* mine = find(key)) {
      mine->merge(value);
    } else {
      set(key, value, other.key_wheres_[i]);
    }
  }
}

void ConfigNode::relocate(const SourceLocation& where) {
  where_ = where;
  for (auto& item : items_) item.relocate(where);
  for (auto& [key, value] : entries_) value.relocate(where);
  for (auto& key_where : key_wheres_) key_where = where;
}

std::string ConfigNode::to_yaml() const {
  YAML::Emitter out;
  emit(out, *this);
  return std::string(out.c_str()) + "\n";
}

ConfigNode parse_yaml(const std::string& text, const std::string& origin) {
  try {
    Budget budget;
    return convert(YAML::Load(text), origin, budget);
  } catch (const YAML::Exception& e) {
    throw ConfigError(location(origin, e.mark), "", e.msg);
  }
}

}  // namespace mthrl
