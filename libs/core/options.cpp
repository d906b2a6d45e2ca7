#include "core/options.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cairn::options {

std::optional<std::string> OneOf::check(const std::string& value) const {
  if (std::find(words.begin(), words.end(), value) != words.end()) return std::nullopt;
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  return "'" + value + "' is not one of: " + list;
}

std::string detail::where(const std::string& file, const YAML::Mark& mark) {
  std::ostringstream out;
  out << file;
  if (!mark.is_null()) out << ":" << mark.line + 1 << ":" << mark.column + 1;
  return out.str();
}

Reader::Reader(std::string file, YAML::Node node, std::string path)
    : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)) {}

void Reader::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(seen_.begin(), seen_.end(), key) == seen_.end()) fail(entry.first.Mark(), key, "unknown key");
  }
}

void Reader::failAt(const YAML::Mark& mark, const std::string& path, const std::string& reason) const {
  throw Error(detail::where(file_, mark) + ": " + (path.empty() ? "<root>" : path) + ": " + reason);
}

namespace {

// Throws for a key given twice in any map under `node`.
void checkUniqueKeys(const YAML::Node& node, const std::string& file) {
  if (node.IsSequence()) {
    for (const auto& element : node) checkUniqueKeys(element, file);
  } else if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      const auto [first, inserted] = seen.emplace(key, entry.first.Mark());
      if (!inserted) {
        throw Error(detail::where(file, entry.first.Mark()) + ": " + key + ": duplicate key (first at line " +
                    std::to_string(first->second.line + 1) + ")");
      }
      checkUniqueKeys(entry.second, file);
    }
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(detail::where(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!node || node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  checkUniqueKeys(node, file);
  return node;
}

std::string readFile(const std::string& path, size_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw Error(path + ": cannot open file");
  if (!std::filesystem::is_regular_file(path, error)) throw Error(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) throw Error(path + ": larger than " + std::to_string(max_bytes) + " bytes");
  }
  if (in.bad()) throw Error(path + ": read failed");
  return text;
}

namespace {

// Values of `over` replace those of `base`; maps merge key by key.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return over;
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& entry : base) merged[entry.first.Scalar()] = entry.second;
  for (const auto& entry : over) {
    const std::string key = entry.first.Scalar();
    merged[key] = base[key] ? merge(base[key], entry.second) : entry.second;
  }
  return merged;
}

YAML::Node parseYamlFileDepth(const std::string& path, int depth) {
  YAML::Node node = parseYaml(readFile(path), path);
  const YAML::Node extends = node.IsMap() ? node["extends"] : YAML::Node();
  if (!extends) return node;
  if (!extends.IsScalar()) throw Error(detail::where(path, extends.Mark()) + ": extends: expected a file name");
  if (depth > 8) throw Error(detail::where(path, extends.Mark()) + ": extends: nested too deeply");
  const std::string dir = path.find('/') == std::string::npos ? "" : path.substr(0, path.rfind('/') + 1);
  const std::string base_path = extends.Scalar().front() == '/' ? extends.Scalar() : dir + extends.Scalar();
  node.remove("extends");
  return merge(parseYamlFileDepth(base_path, depth + 1), node);
}

}  // namespace

YAML::Node parseYamlFile(const std::string& path) { return parseYamlFileDepth(path, 0); }

}  // namespace cairn::options
