// The fuzz targets as ordinary tests: runs LLVMFuzzerTestOneInput once on every file
// given (directories: every file in them, sorted), as libFuzzer would on a crash file.
// A crash, an exception that escapes or an allocation beyond the address-space limit
// fails the test; ctest's timeout catches hangs.

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_files.h"

namespace {

std::vector<std::string> inputsOf(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const auto& arg : args) {
    if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg)) {
        if (entry.is_regular_file()) files.push_back(entry.path().string());
      }
    } else {
      files.push_back(arg);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

#if defined(__SANITIZE_ADDRESS__)
#define CAIRN_REPLAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAIRN_REPLAY_ASAN 1
#endif
#endif

// Without a sanitizer (which reserves terabytes of address space) cap the address space,
// so that an input of a few kB that makes a reader allocate hundreds of MB fails with
// bad_alloc, which no target catches.
void limitMemory() {
#ifndef CAIRN_REPLAY_ASAN
  const rlim_t limit = rlim_t{512} << 20;  // the process's own needs, and scripts/fuzz.sh's -malloc_limit_mb=256
  const rlimit r{limit, limit};
  setrlimit(RLIMIT_AS, &r);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  limitMemory();
  const auto files = inputsOf(std::vector<std::string>(argv + 1, argv + argc));
  for (const auto& path : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot read\n", path.c_str());
      return 1;
    }
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("%zu inputs replayed\n", files.size());
  return files.empty() ? 1 : 0;
}
