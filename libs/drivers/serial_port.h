#pragma once

// A serial device (or the slave side of a pseudo-terminal) in raw 8N1 mode, non-blocking,
// through POSIX termios. One small class instead of a dependency: open, read what is
// there, write, close. A device that disappears (USB unplug, emulator closing its pty)
// shows up as readSome() returning kDisconnected.

#include <cstddef>
#include <cstdint>
#include <string>

namespace cairn::drivers {

class SerialPort {
 public:
  static constexpr long kDisconnected = -1;

  SerialPort() = default;
  ~SerialPort() { close(); }
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `path` at `baud_rate` (a standard rate; ptys ignore it). Returns false and
  // fills *error when the device is absent or cannot be configured.
  bool open(const std::string& path, int baud_rate, std::string* error);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  // Waits up to timeout_ms for input; then reads what is available. Returns the byte
  // count (0 when nothing arrived) or kDisconnected when the device is gone.
  long readSome(uint8_t* buffer, size_t capacity, int timeout_ms = 0);
  // Writes all bytes (waiting briefly when the output queue is full); false when gone.
  bool writeAll(const uint8_t* data, size_t size);
  // Drops unread input (after a protocol reset).
  void flushInput();
  // Sets or clears DTR where the device has modem lines (RPLIDAR A1 motor enable); a
  // pty has none, which is not an error.
  void setDtr(bool on);

 private:
  int fd_ = -1;
};

// Whether baud_rate is one termios knows.
bool isStandardBaudRate(int baud_rate);

}  // namespace cairn::drivers
