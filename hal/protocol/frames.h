#pragma once
// The frames of the CraneLab serial protocol and their byte layout
// (docs/serial-protocol.md is the normative description; keep both in step).
//
// On the wire a frame is  COBS(type, payload..., crc32) 0x00  where the payload
// is little-endian and has a fixed size per type, and crc32 (crc.h) covers the
// type byte and the payload and is itself sent little-endian.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "cobs.h"

namespace cranelab::protocol {

/// Bumped on every incompatible change of a layout, a rate or the encoder scale.
inline constexpr std::uint16_t kProtocolVersion = 1;

enum class FrameType : std::uint8_t {
  kHello = 0x01,      ///< host -> device: start of the version handshake
  kHelloAck = 0x02,   ///< device -> host: handshake answer
  kSensor = 0x10,     ///< device -> host, every 1 ms
  kCommand = 0x11,    ///< host -> device, every 1 ms
  kHeartbeat = 0x20,  ///< either direction, when nothing else is sent
  kFault = 0x30,      ///< device -> host: something went wrong
};

struct HelloFrame {
  std::uint16_t protocol_version = kProtocolVersion;
  friend bool operator==(const HelloFrame&, const HelloFrame&) = default;
};

/// Bytes of the firmware text in HelloAckFrame: printable ASCII (0x20..0x7E), NUL-padded.
/// A host escapes anything else before showing it (printable_text.h).
inline constexpr std::size_t kFirmwareTextSize = 32;

struct HelloAckFrame {
  std::uint16_t protocol_version = kProtocolVersion;
  std::uint32_t device_id = 0;
  std::array<char, kFirmwareTextSize> firmware{};  ///< NUL-padded, not necessarily terminated

  /// The firmware text without its padding.
  std::string_view firmwareText() const;
  /// Stores the text, cut to kFirmwareTextSize bytes.
  void setFirmwareText(std::string_view text);
  friend bool operator==(const HelloAckFrame&, const HelloAckFrame&) = default;
};

/// The flag bits protocol version 1 defines (bits 0-5, the SensorFlag bits of
/// core/runtime/hardware_interface.h). Bits 6-31 are reserved: a device sends them as
/// zero and a host ignores them (docs/serial-protocol.md 4.3).
inline constexpr std::uint32_t kDefinedSensorFlags = 0x3Fu;

struct SensorDataFrame {
  std::uint32_t sequence = 0;        ///< +1 per frame, wraps; restarts at 0 after a HelloAck
  std::uint64_t device_time_us = 0;  ///< device clock at sampling
  std::array<std::int32_t, 4>
      counts{};             ///< encoder counts [x, theta, alpha, beta] (encoder_scale.h)
  std::uint32_t flags = 0;  ///< cranelab::SensorFlag bits; the others are reserved (zero)
  friend bool operator==(const SensorDataFrame&, const SensorDataFrame&) = default;
};

struct CommandFrame {
  std::uint32_t sequence = 0;          ///< +1 per frame, wraps
  std::array<std::int16_t, 2> duty{};  ///< [U_x, U_theta], +-32767 = +-1.0 (dutyToWire)
  friend bool operator==(const CommandFrame&, const CommandFrame&) = default;
};

struct HeartbeatFrame {
  std::uint32_t sequence = 0;  ///< the sender's own heartbeat counter
  std::uint64_t time_us = 0;   ///< the sender's clock
  friend bool operator==(const HeartbeatFrame&, const HeartbeatFrame&) = default;
};

enum class FaultCode : std::uint16_t {
  kWatchdogExpired = 1,         ///< no command for 50 ms: PWM zeroed; detail = sequence of the last
                                ///< command applied since the last Hello
  kVersionMismatch = 2,         ///< Hello had another version; detail = the host's version
  kUnknownFrameType = 3,        ///< valid CRC, unknown type; detail = the type byte
  kCommandBeforeHandshake = 4,  ///< command ignored; detail = its sequence
  kAmplifierFault = 5,          ///< drive amplifier fault; detail = device specific
  kEncoderFault = 6,            ///< encoder signal lost; detail = axis index 0..3
};

struct FaultFrame {
  FaultCode code = FaultCode::kWatchdogExpired;
  std::uint32_t detail = 0;
  friend bool operator==(const FaultFrame&, const FaultFrame&) = default;
};

/// The name of a fault code as the protocol document writes it ("WatchdogExpired"), or
/// nullptr for a code version 1 does not define (a Fault frame may carry any u16).
const char* faultCodeName(FaultCode code);

using Frame = std::variant<HelloFrame, HelloAckFrame, SensorDataFrame, CommandFrame, HeartbeatFrame,
                           FaultFrame>;

/// Payload bytes of each type (the type byte and the CRC not included).
inline constexpr std::size_t kHelloPayload = 2;
inline constexpr std::size_t kHelloAckPayload = 2 + 4 + kFirmwareTextSize;
inline constexpr std::size_t kSensorPayload = 4 + 8 + 4 * 4 + 4;
inline constexpr std::size_t kCommandPayload = 4 + 2 * 2;
inline constexpr std::size_t kHeartbeatPayload = 4 + 8;
inline constexpr std::size_t kFaultPayload = 2 + 4;
inline constexpr std::size_t kMaxPayload = kHelloAckPayload;

inline constexpr std::size_t kCrcSize = 4;
/// Largest decoded frame: type + payload + CRC.
inline constexpr std::size_t kMaxRawFrame = 1 + kMaxPayload + kCrcSize;
/// Largest COBS-encoded frame without its delimiter.
inline constexpr std::size_t kMaxEncodedFrame = cobsMaxEncodedSize(kMaxRawFrame);
/// Largest frame on the wire, delimiter included.
inline constexpr std::size_t kMaxWireFrame = kMaxEncodedFrame + 1;

using WireBuffer = std::array<std::uint8_t, kMaxWireFrame>;

/// Encodes a frame for the wire (COBS, trailing 0x00 delimiter). Returns its size.
std::size_t encodeFrame(const Frame& frame, WireBuffer& out);

enum class DecodeError {
  kNone,
  kCobs,         ///< malformed byte stuffing
  kLength,       ///< too short for a CRC, or the wrong size for its type
  kCrc,          ///< checksum mismatch
  kUnknownType,  ///< valid checksum but a type this version does not know
};

/// Decodes one frame from its raw bytes (type, payload, CRC: already un-stuffed).
DecodeError decodeRawFrame(std::span<const std::uint8_t> raw, Frame* out);

/// Duty in [-1, 1] to the wire's i16; saturates, and maps NaN to 0 (safe stop).
std::int16_t dutyToWire(double duty);
/// Wire i16 to a duty in [-1, 1]; -32768 saturates to -1.
double dutyFromWire(std::int16_t wire);

}  // namespace cranelab::protocol
