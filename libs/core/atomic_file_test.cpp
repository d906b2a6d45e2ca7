#include "core/atomic_file.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "testing/catch.h"

namespace cairn {
namespace {

std::filesystem::path tempFolder() {
  const auto folder = std::filesystem::temp_directory_path() / ("cairn_atomic_file_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

std::string readAll(std::istream& in) { return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}; }

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return readAll(in);
}

int numFiles(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

}  // namespace

TEST_CASE("an atomic write replaces the file whole and leaves no temporary file") {
  const auto folder = tempFolder();
  const auto path = folder / "state";
  writeFileAtomically(path, "first");
  CHECK(readFile(path) == "first");
  writeFileAtomically(path, std::string(100'000, 'x'));
  CHECK(readFile(path) == std::string(100'000, 'x'));
  writeFileAtomically(path, "");
  CHECK(readFile(path).empty());
  CHECK(numFiles(folder) == 1);
  std::filesystem::remove_all(folder);
}

TEST_CASE("a reader that opened the old file keeps reading the old bytes after an atomic write") {
  const auto folder = tempFolder();
  const auto path = folder / "state";
  const std::string old_bytes(50'000, 'o');
  writeFileAtomically(path, old_bytes);
  std::ifstream reader(path, std::ios::binary);
  REQUIRE(reader);
  writeFileAtomically(path, "new");  // written in place, the reader would see "new" or a truncated file
  CHECK(readAll(reader) == old_bytes);
  CHECK(readFile(path) == "new");
  std::filesystem::remove_all(folder);
}

TEST_CASE("a write that fails part-way leaves the old file whole and no temporary file") {
  const auto folder = tempFolder();
  const auto path = folder / "state";
  writeFileAtomically(path, "old state");
  // A child whose files may not grow beyond 4 KiB (as root, permissions would not stop it):
  // the 1 MB write fails with EFBIG after the first 4 KiB.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      writeFileAtomically(path, std::string(1'000'000, 'n'));
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()).find("write failed") != std::string::npos ? 0 : 3);
    }
    _exit(1);  // no error: the limit did not bite
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(readFile(path) == "old state");
  CHECK(numFiles(folder) == 1);
  std::filesystem::remove_all(folder);
}

TEST_CASE("an atomic write into a folder that does not exist fails naming the file") {
  const auto folder = tempFolder();
  const std::string path = (folder / "missing" / "state").string();
  try {
    writeFileAtomically(path, "bytes");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
  CHECK(numFiles(folder) == 0);
  std::filesystem::remove_all(folder);
}

}  // namespace cairn
