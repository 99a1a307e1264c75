#include "pseudo_terminal.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace cranelab::emulator {

std::string PseudoTerminal::open() {
  std::array<char, 256> name{};
  if (::openpty(&master_, &slave_, name.data(), nullptr, nullptr) != 0)
    return std::string("openpty failed: ") + std::strerror(errno);
  slave_path_ = name.data();
  termios tio{};
  // Raw on the slave's line discipline: no echo, no line editing, no CR/LF
  // translation, so every byte value passes unchanged.
  if (::tcgetattr(slave_, &tio) != 0)
    return std::string("tcgetattr failed: ") + std::strerror(errno);
  ::cfmakeraw(&tio);
  if (::tcsetattr(slave_, TCSANOW, &tio) != 0)
    return std::string("tcsetattr failed: ") + std::strerror(errno);
  // The 1 kHz loop must never wait on the host.
  const int flags = ::fcntl(master_, F_GETFL);
  if (flags < 0 || ::fcntl(master_, F_SETFL, flags | O_NONBLOCK) != 0)
    return std::string("fcntl(O_NONBLOCK) failed: ") + std::strerror(errno);
  return {};
}

void PseudoTerminal::close() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

}  // namespace cranelab::emulator
