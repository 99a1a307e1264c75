#pragma once
// Text that comes from a device (the HelloAck firmware text, anything else a peer
// sends) is untrusted: printed raw, an escape sequence or a CR/LF from it would clear
// or forge lines on the user's terminal or in the GUI. Every such string is passed
// through printableDeviceText() before it becomes part of a message.
#include <string>
#include <string_view>

namespace cranelab::protocol {

/// `text` with printable ASCII (0x20..0x7E) kept, a backslash written as `\\` and
/// every other byte (controls, DEL, bytes >= 0x80, NUL) written as `\xNN` (two
/// lower-case hex digits). The result is printable ASCII only, and the original
/// bytes can be read back from it unambiguously.
std::string printableDeviceText(std::string_view text);

}  // namespace cranelab::protocol
