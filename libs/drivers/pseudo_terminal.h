#pragma once

// The device side of an emulated serial device: a pseudo-terminal master from
// posix_openpt, with a stable symlink to its slave path so a driver can be pointed at
// one name across unplug (close) and replug (reopen, possibly a new /dev/pts/N).

#include <cstddef>
#include <cstdint>
#include <string>

namespace cairn::drivers {

class PseudoTerminal {
 public:
  PseudoTerminal() = default;
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  // Opens a new master, puts the slave in raw mode and points `link_path` at it (when
  // not empty). Throws std::runtime_error when the system has no ptys.
  void open(const std::string& link_path);
  // "Unplugs": closes the master (the driver's reads fail with EIO) and removes the link.
  void close();
  bool isOpen() const { return master_ >= 0; }
  const std::string& slavePath() const { return slave_path_; }

  // Non-blocking; returns bytes read, 0 when none (or no reader yet).
  size_t readSome(uint8_t* buffer, size_t capacity);
  // Writes what fits; bytes that do not fit are dropped, as a UART without flow
  // control would drop them. Returns the number written.
  size_t write(const uint8_t* data, size_t size);

 private:
  int master_ = -1;
  int slave_keepalive_ = -1;  // keeps the slave's settings while no driver has it open
  std::string slave_path_, link_path_;
};

}  // namespace cairn::drivers
