#include "static_assets.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "core/options.h"

namespace cairn::dashboard {
namespace {

namespace fs = std::filesystem;

bool readText(const fs::path& path, std::string* out) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream buffer;
  buffer << in.rdbuf();
  *out = buffer.str();
  return true;
}

bool isLocal(const std::string& reference) {
  return !reference.empty() && reference.find("://") == std::string::npos && reference[0] != '#' &&
         reference.rfind("data:", 0) != 0 && reference.rfind("/ws", 0) != 0;
}

}  // namespace

std::vector<std::string> missingAssets(const std::string& static_dir) {
  const fs::path root(static_dir);
  std::vector<std::string> missing;
  std::set<std::string> seen;
  std::vector<std::string> pending{"index.html"};
  static const std::regex html_reference(R"re((?:src|href)\s*=\s*"([^"]+)")re");
  static const std::regex js_import(R"re(\bimport\s*(?:[\w{}\s,*]*\bfrom\s*)?\(?\s*["']([^"']+)["'])re");
  while (!pending.empty()) {
    const std::string relative = pending.back();
    pending.pop_back();
    if (!seen.insert(relative).second) continue;
    std::string text;
    if (!readText(root / relative, &text)) {
      missing.push_back(relative);
      continue;
    }
    const fs::path dir = fs::path(relative).parent_path();
    const bool html = relative.size() > 5 && relative.substr(relative.size() - 5) == ".html";
    const bool js = relative.size() > 3 && relative.substr(relative.size() - 3) == ".js";
    if (!html && !js) continue;
    const std::regex& pattern = html ? html_reference : js_import;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
      std::string reference = (*it)[1].str();
      reference = reference.substr(0, reference.find_first_of("?#"));
      if (!isLocal(reference)) continue;
      const fs::path path = reference[0] == '/' ? fs::path(reference.substr(1)) : dir / reference;
      pending.push_back(path.lexically_normal().string());
    }
  }
  std::sort(missing.begin(), missing.end());
  return missing;
}

void requireAssets(const std::string& static_dir) {
  const auto missing = missingAssets(static_dir);
  if (missing.empty()) return;
  std::string list;
  for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
  throw options::Error("static_dir " + static_dir + ": the page needs files that are missing: " + list +
                       " (a checkout without processes/dashboard/web/ complete?)");
}

}  // namespace cairn::dashboard
