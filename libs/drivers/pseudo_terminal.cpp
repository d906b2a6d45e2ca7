#include "drivers/pseudo_terminal.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace cairn::drivers {

PseudoTerminal::~PseudoTerminal() { close(); }

void PseudoTerminal::open(const std::string& link_path) {
  close();
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    if (master >= 0) ::close(master);
    throw std::runtime_error(std::string("posix_openpt: ") + std::strerror(errno));
  }
  char name[128] = {0};
  if (ptsname_r(master, name, sizeof name) != 0) {
    ::close(master);
    throw std::runtime_error(std::string("ptsname: ") + std::strerror(errno));
  }
  // Raw mode on the slave so that no byte (0x0D, 0x11, ...) is translated or swallowed
  // before the driver configures the port itself.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave >= 0) {
    termios tio{};
    if (tcgetattr(slave, &tio) == 0) {
      cfmakeraw(&tio);
      tcsetattr(slave, TCSANOW, &tio);
    }
  }
  master_ = master;
  slave_keepalive_ = slave;
  slave_path_ = name;
  link_path_ = link_path;
  if (!link_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_path_, ec);
    std::filesystem::create_symlink(slave_path_, link_path_, ec);
    if (ec) throw std::runtime_error("symlink " + link_path_ + ": " + ec.message());
  }
}

void PseudoTerminal::close() {
  if (!link_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_path_, ec);
  }
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
  if (master_ >= 0) ::close(master_);
  master_ = slave_keepalive_ = -1;
}

size_t PseudoTerminal::readSome(uint8_t* buffer, size_t capacity) {
  if (master_ < 0) return 0;
  const ssize_t n = ::read(master_, buffer, capacity);
  return n > 0 ? static_cast<size_t>(n) : 0;
}

size_t PseudoTerminal::write(const uint8_t* data, size_t size) {
  if (master_ < 0) return 0;
  const ssize_t n = ::write(master_, data, size);
  return n > 0 ? static_cast<size_t>(n) : 0;
}

}  // namespace cairn::drivers
