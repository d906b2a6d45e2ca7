#include "core/options.h"

#include <algorithm>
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

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    YAML::Node node = YAML::Load(text);
    if (!node || node.IsNull()) return YAML::Node(YAML::NodeType::Map);
    return node;
  } catch (const YAML::ParserException& e) {
    throw Error(detail::where(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node parseYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseYaml(buffer.str(), path);
}

}  // namespace cairn::options
