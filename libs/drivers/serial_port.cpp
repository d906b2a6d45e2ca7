#include "drivers/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cairn::drivers {
namespace {

speed_t speedOf(int baud_rate) {
  switch (baud_rate) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 256000: return B230400;  // RPLIDAR A3 rate; termios has no B256000 (see open())
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    default: return B0;
  }
}

}  // namespace

bool isStandardBaudRate(int baud_rate) { return speedOf(baud_rate) != B0; }

bool SerialPort::open(const std::string& path, int baud_rate, std::string* error) {
  close();
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    *error = path + ": not a terminal: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = speedOf(baud_rate);
  if (speed == B0) {
    *error = path + ": unsupported baud rate " + std::to_string(baud_rate);
    ::close(fd);
    return false;
  }
  // A 256000 baud device on a USB adapter needs the adapter's custom divisor; we ask for
  // the nearest standard rate, which CP210x adapters (the RPLIDAR A3's) map to 256000.
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    *error = path + ": cannot configure: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return true;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

long SerialPort::readSome(uint8_t* buffer, size_t capacity, int timeout_ms) {
  if (fd_ < 0) return kDisconnected;
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? 0 : kDisconnected;
  if (ready == 0) return 0;
  if (pfd.revents & POLLNVAL) return kDisconnected;
  const ssize_t n = ::read(fd_, buffer, capacity);
  if (n > 0) return static_cast<long>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // EOF, EIO (pty master closed) or a vanished USB device.
  return kDisconnected;
}

bool SerialPort::writeAll(const uint8_t* data, size_t size) {
  if (fd_ < 0) return false;
  size_t done = 0;
  int waits = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR) && waits++ < 50) {
      pollfd pfd{fd_, POLLOUT, 0};
      ::poll(&pfd, 1, 2);
      continue;
    }
    return false;
  }
  return true;
}

void SerialPort::flushInput() {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

void SerialPort::setDtr(bool on) {
  if (fd_ < 0) return;
  int bits = TIOCM_DTR;
  (void)::ioctl(fd_, on ? TIOCMBIS : TIOCMBIC, &bits);  // ENOTTY/EINVAL on a pty: no modem lines
}

}  // namespace cairn::drivers
