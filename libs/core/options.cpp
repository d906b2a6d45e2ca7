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

std::optional<std::string> detail::closestWord(const std::string& word, const std::vector<std::string>& known) {
  // Optimal string alignment distance: insertions, deletions, substitutions and swaps of
  // two neighbouring letters ("rnage") each count one.
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      for (size_t j = 1; j <= b.size(); ++j) {
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
    return d[a.size()][b.size()];
  };
  std::optional<std::string> best;
  size_t best_distance = 0;
  for (const auto& candidate : known) {
    // A third of the letters may be wrong, at least one: "x_m" may be "y_m", "speed" is not "seed_m".
    const size_t limit = std::max<size_t>(1, candidate.size() / 3);
    const size_t d = distance(word, candidate);
    if (d > limit || d >= std::max(word.size(), candidate.size())) continue;
    if (!best || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

void Origins::add(const YAML::Node& node, const std::string& file) {
  nodes_.emplace_back(node, file);
  if (node.IsSequence()) {
    for (const auto& element : node) add(element, file);
  } else if (node.IsMap()) {
    for (const auto& entry : node) {
      nodes_.emplace_back(entry.first, file);
      add(entry.second, file);
    }
  }
}

const std::string* Origins::fileOf(const YAML::Node& node) const {
  for (const auto& [known, file] : nodes_) {
    if (known.is(node)) return &file;
  }
  return nullptr;
}

Reader::Reader(std::string file, YAML::Node node, std::string path, const Origins* origins)
    : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)), origins_(origins) {}

void Reader::finish() const {
  std::vector<std::pair<std::string, YAML::Node>> unknown;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(seen_.begin(), seen_.end(), key) == seen_.end()) unknown.emplace_back(key, entry.first);
  }
  // A misspelt key is both unknown and missing: name it where it is written, with the key
  // it was meant to be, rather than only the key that is missing.
  for (const auto& [key, at] : unknown) {
    const auto meant = detail::closestWord(key, missing_);
    if (meant) fail(at, key, "unknown key; did you mean `" + *meant + "`?");
  }
  if (!missing_.empty()) fail(node_, missing_.front(), "missing key");
  for (const auto& [key, at] : unknown) {
    const auto meant = detail::closestWord(key, seen_);
    fail(at, key, meant ? "unknown key; did you mean `" + *meant + "`?" : "unknown key");
  }
}

void Reader::failAt(const YAML::Node& at, const std::string& path, const std::string& reason) const {
  const std::string* base = origins_ ? origins_->fileOf(at) : nullptr;
  throw Error(detail::where(base ? *base : file_, at.Mark()) + ": " + (path.empty() ? "<root>" : path) + ": " + reason);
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

// Lays `base` under `over`: keys of `over` keep their values, maps merge key by key. The
// nodes keep their marks (and, through `origins`, their files), so that an error names
// where a key was written.
void mergeUnder(YAML::Node over, const YAML::Node& base) {
  if (!over.IsMap() || !base.IsMap()) return;
  const YAML::Node& lookup = over;  // const: looking a key up must not insert it
  for (const auto& entry : base) {
    const std::string key = entry.first.Scalar();
    if (lookup[key]) {
      mergeUnder(over[key], entry.second);
    } else {
      over.force_insert(entry.first, entry.second);
    }
  }
}

YAML::Node parseYamlFileDepth(const std::string& path, int depth, Origins* origins) {
  YAML::Node node = parseYaml(readFile(path), path);
  if (origins && depth > 0) origins->add(node, path);
  const YAML::Node extends = node.IsMap() ? node["extends"] : YAML::Node();
  if (!extends) return node;
  const std::string at = detail::where(path, extends.Mark()) + ": extends: ";
  if (!extends.IsScalar()) throw Error(at + "expected a file name");
  if (depth > 8) throw Error(at + "nested too deeply");
  const std::string dir = path.find('/') == std::string::npos ? "" : path.substr(0, path.rfind('/') + 1);
  const std::string base_path = extends.Scalar().front() == '/' ? extends.Scalar() : dir + extends.Scalar();
  node.remove("extends");
  YAML::Node base;
  try {
    base = parseYamlFileDepth(base_path, depth + 1, origins);
  } catch (const Error& e) {
    // The base's own errors name its file and line already; a base that cannot be read
    // is named where the extends: is.
    if (std::string(e.what()).rfind(base_path + ": ", 0) == 0) throw Error(at + e.what());
    throw;
  }
  mergeUnder(node, base);
  return node;
}

}  // namespace

YAML::Node parseYamlFile(const std::string& path, Origins* origins) { return parseYamlFileDepth(path, 0, origins); }

}  // namespace cairn::options
