#include "frames.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "crc.h"

namespace cranelab::protocol {
namespace {

// Little-endian writer over a fixed buffer; the sizes are checked by the
// static payload constants, so it never runs past the end.
class Writer {
 public:
  explicit Writer(std::uint8_t* p) : p_(p) {}
  template <class T>
  void put(T value) {
    auto u = static_cast<std::make_unsigned_t<T>>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) *p_++ = static_cast<std::uint8_t>(u >> (8 * i));
  }
  void putBytes(const char* s, std::size_t n) {
    std::memcpy(p_, s, n);
    p_ += n;
  }
  std::uint8_t* pos() const { return p_; }

 private:
  std::uint8_t* p_;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* p) : p_(p) {}
  template <class T>
  T get() {
    std::make_unsigned_t<T> u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      u |= static_cast<std::make_unsigned_t<T>>(static_cast<std::make_unsigned_t<T>>(*p_++)
                                                << (8 * i));
    return static_cast<T>(u);
  }
  void getBytes(char* s, std::size_t n) {
    std::memcpy(s, p_, n);
    p_ += n;
  }

 private:
  const std::uint8_t* p_;
};

FrameType typeOf(const HelloFrame&) {
  return FrameType::kHello;
}
FrameType typeOf(const HelloAckFrame&) {
  return FrameType::kHelloAck;
}
FrameType typeOf(const SensorDataFrame&) {
  return FrameType::kSensor;
}
FrameType typeOf(const CommandFrame&) {
  return FrameType::kCommand;
}
FrameType typeOf(const HeartbeatFrame&) {
  return FrameType::kHeartbeat;
}
FrameType typeOf(const FaultFrame&) {
  return FrameType::kFault;
}

void putPayload(Writer& w, const HelloFrame& f) {
  w.put(f.protocol_version);
}
void putPayload(Writer& w, const HelloAckFrame& f) {
  w.put(f.protocol_version);
  w.put(f.device_id);
  w.putBytes(f.firmware.data(), f.firmware.size());
}
void putPayload(Writer& w, const SensorDataFrame& f) {
  w.put(f.sequence);
  w.put(f.device_time_us);
  for (const std::int32_t c : f.counts) w.put(c);
  w.put(f.flags);
}
void putPayload(Writer& w, const CommandFrame& f) {
  w.put(f.sequence);
  for (const std::int16_t d : f.duty) w.put(d);
}
void putPayload(Writer& w, const HeartbeatFrame& f) {
  w.put(f.sequence);
  w.put(f.time_us);
}
void putPayload(Writer& w, const FaultFrame& f) {
  w.put(static_cast<std::uint16_t>(f.code));
  w.put(f.detail);
}

template <class F>
F getPayload(Reader& r);
template <>
HelloFrame getPayload(Reader& r) {
  return {r.get<std::uint16_t>()};
}
template <>
HelloAckFrame getPayload(Reader& r) {
  HelloAckFrame f;
  f.protocol_version = r.get<std::uint16_t>();
  f.device_id = r.get<std::uint32_t>();
  r.getBytes(f.firmware.data(), f.firmware.size());
  return f;
}
template <>
SensorDataFrame getPayload(Reader& r) {
  SensorDataFrame f;
  f.sequence = r.get<std::uint32_t>();
  f.device_time_us = r.get<std::uint64_t>();
  for (std::int32_t& c : f.counts) c = r.get<std::int32_t>();
  f.flags = r.get<std::uint32_t>();
  return f;
}
template <>
CommandFrame getPayload(Reader& r) {
  CommandFrame f;
  f.sequence = r.get<std::uint32_t>();
  for (std::int16_t& d : f.duty) d = r.get<std::int16_t>();
  return f;
}
template <>
HeartbeatFrame getPayload(Reader& r) {
  HeartbeatFrame f;
  f.sequence = r.get<std::uint32_t>();
  f.time_us = r.get<std::uint64_t>();
  return f;
}
template <>
FaultFrame getPayload(Reader& r) {
  FaultFrame f;
  f.code = static_cast<FaultCode>(r.get<std::uint16_t>());
  f.detail = r.get<std::uint32_t>();
  return f;
}

/// Payload size of a type, 0 for an unknown type.
std::size_t payloadSize(std::uint8_t type) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kHello:
      return kHelloPayload;
    case FrameType::kHelloAck:
      return kHelloAckPayload;
    case FrameType::kSensor:
      return kSensorPayload;
    case FrameType::kCommand:
      return kCommandPayload;
    case FrameType::kHeartbeat:
      return kHeartbeatPayload;
    case FrameType::kFault:
      return kFaultPayload;
  }
  return 0;
}

Frame parse(std::uint8_t type, Reader& r) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kHello:
      return getPayload<HelloFrame>(r);
    case FrameType::kHelloAck:
      return getPayload<HelloAckFrame>(r);
    case FrameType::kSensor:
      return getPayload<SensorDataFrame>(r);
    case FrameType::kCommand:
      return getPayload<CommandFrame>(r);
    case FrameType::kHeartbeat:
      return getPayload<HeartbeatFrame>(r);
    case FrameType::kFault:
      return getPayload<FaultFrame>(r);
  }
  return HelloFrame{};  // unreachable: payloadSize() rejected the type
}

}  // namespace

const char* faultCodeName(FaultCode code) {
  switch (code) {
    case FaultCode::kWatchdogExpired:
      return "WatchdogExpired";
    case FaultCode::kVersionMismatch:
      return "VersionMismatch";
    case FaultCode::kUnknownFrameType:
      return "UnknownFrameType";
    case FaultCode::kCommandBeforeHandshake:
      return "CommandBeforeHandshake";
    case FaultCode::kAmplifierFault:
      return "AmplifierFault";
    case FaultCode::kEncoderFault:
      return "EncoderFault";
  }
  return nullptr;
}

std::string_view HelloAckFrame::firmwareText() const {
  const auto end = std::find(firmware.begin(), firmware.end(), '\0');
  return {firmware.data(), static_cast<std::size_t>(end - firmware.begin())};
}

void HelloAckFrame::setFirmwareText(std::string_view text) {
  firmware.fill('\0');
  std::copy_n(text.data(), std::min(text.size(), firmware.size()), firmware.data());
}

std::size_t encodeFrame(const Frame& frame, WireBuffer& out) {
  std::array<std::uint8_t, kMaxRawFrame> raw{};
  Writer w(raw.data());
  std::visit(
      [&w](const auto& f) {
        w.put(static_cast<std::uint8_t>(typeOf(f)));
        putPayload(w, f);
      },
      frame);
  const auto body = static_cast<std::size_t>(w.pos() - raw.data());
  w.put(crc32(std::span(raw.data(), body)));
  const std::size_t n =
      cobsEncode(std::span(raw.data(), body + kCrcSize), std::span(out.data(), kMaxEncodedFrame))
          .value();  // cannot fail: out holds the largest frame
  out[n] = 0x00;
  return n + 1;
}

DecodeError decodeRawFrame(std::span<const std::uint8_t> raw, Frame* out) {
  if (raw.size() < 1 + kCrcSize) return DecodeError::kLength;
  const std::size_t body = raw.size() - kCrcSize;
  if (Reader(raw.data() + body).get<std::uint32_t>() != crc32(raw.first(body)))
    return DecodeError::kCrc;
  const std::size_t expected = payloadSize(raw[0]);
  if (expected == 0) return DecodeError::kUnknownType;
  if (body != 1 + expected) return DecodeError::kLength;
  Reader r(raw.data() + 1);
  *out = parse(raw[0], r);
  return DecodeError::kNone;
}

std::int16_t dutyToWire(double duty) {
  if (!std::isfinite(duty)) return std::isnan(duty) ? 0 : (duty > 0 ? 32767 : -32767);
  return static_cast<std::int16_t>(std::lround(std::clamp(duty, -1.0, 1.0) * 32767.0));
}

double dutyFromWire(std::int16_t wire) {
  return std::max(-1.0, static_cast<double>(wire) / 32767.0);
}

}  // namespace cranelab::protocol
