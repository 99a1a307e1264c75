// Tests of the wire protocol (hal/protocol): CRC, COBS, frame layouts, the
// stream decoder's resynchronisation and the sequence bookkeeping.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

#include "protocol/cobs.h"
#include "protocol/crc.h"
#include "protocol/encoder_scale.h"
#include "protocol/frames.h"
#include "protocol/link_statistics.h"
#include "protocol/printable_text.h"
#include "protocol/stream_decoder.h"
#include "runtime/safety_supervisor.h"
#include "sim/simulated_crane_defaults.h"

namespace cranelab::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes wire(const Frame& frame) {
  WireBuffer buffer{};
  const std::size_t n = encodeFrame(frame, buffer);
  return Bytes(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
}

Bytes cobs(const Bytes& in) {
  Bytes out(cobsMaxEncodedSize(in.size()));
  out.resize(cobsEncode(in, out).value());
  return out;
}

std::optional<Bytes> uncobs(const Bytes& in) {
  Bytes out(in.size());
  const auto n = cobsDecode(in, out);
  if (!n) return std::nullopt;
  out.resize(*n);
  return out;
}

/// Feeds bytes in chunks of the given size; returns every frame decoded.
std::vector<Frame> decodeAll(StreamDecoder& decoder, const Bytes& bytes, std::size_t chunk) {
  std::vector<Frame> frames;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    std::span<const std::uint8_t> input(bytes.data() + at, std::min(chunk, bytes.size() - at));
    Frame frame;
    while (decoder.next(input, &frame)) frames.push_back(frame);
  }
  return frames;
}

// ---- CRC --------------------------------------------------------------------

TEST(Crc32, CatalogueCheckValue) {
  constexpr std::string_view kText = "123456789";
  const Bytes bytes(kText.begin(), kText.end());
  EXPECT_EQ(crc32(bytes), kCrc32Check);
  EXPECT_EQ(kCrc32Check, 0xCBF43926u);
}

TEST(Crc32, EmptyInputIsZero) {
  EXPECT_EQ(crc32({}), 0u);
}

// ---- COBS -------------------------------------------------------------------

TEST(Cobs, EmptyInputIsOneCodeByte) {
  EXPECT_EQ(cobs({}), Bytes({0x01}));
  EXPECT_EQ(uncobs({0x01}), Bytes());
  EXPECT_FALSE(uncobs({}).has_value());
}

TEST(Cobs, ZerosBecomeCodeBytes) {
  EXPECT_EQ(cobs({0x00}), Bytes({0x01, 0x01}));
  EXPECT_EQ(cobs({0x00, 0x00}), Bytes({0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs({0x11, 0x22, 0x00, 0x33}), Bytes({0x03, 0x11, 0x22, 0x02, 0x33}));
  const Bytes zeros(300, 0x00);
  const Bytes encoded = cobs(zeros);
  EXPECT_EQ(encoded, Bytes(301, 0x01));
  EXPECT_EQ(uncobs(encoded), zeros);
}

Bytes counting(std::size_t n, std::uint8_t first) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(first + i % 255);
  return b;
}

TEST(Cobs, Exactly254NonZeroBytesNeedNoTrailingBlock) {
  const Bytes in = counting(254, 0x01);  // 01..FE
  Bytes expected{0xFF};
  expected.insert(expected.end(), in.begin(), in.end());
  EXPECT_EQ(cobs(in), expected);
  EXPECT_EQ(uncobs(expected), in);
}

TEST(Cobs, Exactly255NonZeroBytesStartASecondBlock) {
  const Bytes in = counting(255, 0x01);  // 01..FF
  Bytes expected{0xFF};
  expected.insert(expected.end(), in.begin(), in.begin() + 254);
  expected.insert(expected.end(), {0x02, 0xFF});
  EXPECT_EQ(cobs(in), expected);
  EXPECT_EQ(uncobs(expected), in);
}

TEST(Cobs, FullBlockFollowedByZero) {
  Bytes in = counting(254, 0x02);
  in.push_back(0x00);
  const Bytes encoded = cobs(in);
  ASSERT_EQ(encoded.size(), 257u);
  EXPECT_EQ(encoded.front(), 0xFF);
  EXPECT_EQ(encoded[255], 0x01);
  EXPECT_EQ(encoded[256], 0x01);
  EXPECT_EQ(uncobs(encoded), in);
}

TEST(Cobs, EncodedDataNeverContainsZero) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    Bytes in(rng() % 700);
    for (auto& b : in) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());
    const Bytes encoded = cobs(in);
    EXPECT_LE(encoded.size(), cobsMaxEncodedSize(in.size()));
    EXPECT_EQ(std::count(encoded.begin(), encoded.end(), 0), 0);
    EXPECT_EQ(uncobs(encoded), in);
  }
}

TEST(Cobs, RejectsMalformedInput) {
  EXPECT_FALSE(uncobs({0x00}).has_value());              // a delimiter inside
  EXPECT_FALSE(uncobs({0x03, 0x11}).has_value());        // code points past the end
  EXPECT_FALSE(uncobs({0x03, 0x11, 0x00}).has_value());  // zero inside a block
  Bytes small(1);
  const Bytes in{0x03, 0x11, 0x22};
  EXPECT_FALSE(cobsDecode(in, small).has_value());  // output too small
  EXPECT_FALSE(cobsEncode(in, small).has_value());
}

// ---- Frames -----------------------------------------------------------------

HelloAckFrame sampleAck() {
  HelloAckFrame ack;
  ack.device_id = 0xC0FFEE01u;
  ack.setFirmwareText("cranelab-emulator 0.1.0");
  return ack;
}

std::vector<Frame> oneOfEachType() {
  return {HelloFrame{},
          sampleAck(),
          SensorDataFrame{
              0xFFFFFFFEu, 0x0123456789ABCDEFull, {-1, 2147483647, -2147483647 - 1, 0}, 0x21u},
          CommandFrame{7, {32767, -32767}},
          HeartbeatFrame{3, 1234567},
          FaultFrame{FaultCode::kVersionMismatch, 2}};
}

TEST(Frames, EveryTypeRoundTrips) {
  for (const Frame& frame : oneOfEachType()) {
    StreamDecoder decoder;
    const auto decoded = decodeAll(decoder, wire(frame), 1000);
    ASSERT_EQ(decoded.size(), 1u) << "type index " << frame.index();
    EXPECT_EQ(decoded[0], frame) << "type index " << frame.index();
  }
}

TEST(Frames, WireSizesMatchTheDocumentedLayout) {
  // type + payload + CRC + COBS code byte + delimiter (no frame reaches 254 bytes)
  EXPECT_EQ(wire(HelloFrame{}).size(), 1 + 2 + 4 + 2u);
  EXPECT_EQ(wire(sampleAck()).size(), 1 + 38 + 4 + 2u);
  EXPECT_EQ(wire(SensorDataFrame{}).size(), 1 + 32 + 4 + 2u);
  EXPECT_EQ(wire(CommandFrame{}).size(), 1 + 8 + 4 + 2u);
  EXPECT_EQ(wire(HeartbeatFrame{}).size(), 1 + 12 + 4 + 2u);
  EXPECT_EQ(wire(FaultFrame{}).size(), 1 + 6 + 4 + 2u);
}

TEST(Frames, CommandLayoutIsLittleEndianWithCrcLast) {
  // The worked example of docs/serial-protocol.md.
  const Bytes w = wire(CommandFrame{1, {dutyToWire(0.5), dutyToWire(-0.25)}});
  const auto raw = uncobs(Bytes(w.begin(), w.end() - 1));
  ASSERT_TRUE(raw.has_value());
  const Bytes body{0x11, 0x01, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00, 0xE0};
  ASSERT_EQ(raw->size(), body.size() + 4);
  EXPECT_TRUE(std::equal(body.begin(), body.end(), raw->begin()));
  const std::uint32_t crc = crc32(body);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ((*raw)[body.size() + i], static_cast<std::uint8_t>(crc >> (8 * i)));
  EXPECT_EQ(w.back(), 0x00);
}

TEST(Frames, DecodeRejectsWrongLengthAndUnknownType) {
  Frame out;
  Bytes raw{0x11, 0x01, 0x02};  // a command cut short, with a valid CRC
  std::uint32_t crc = crc32(raw);
  for (int i = 0; i < 4; ++i) raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  EXPECT_EQ(decodeRawFrame(raw, &out), DecodeError::kLength);
  Bytes unknown{0x7E, 0x01};
  crc = crc32(unknown);
  for (int i = 0; i < 4; ++i) unknown.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  EXPECT_EQ(decodeRawFrame(unknown, &out), DecodeError::kUnknownType);
  Bytes stream = cobs(unknown);
  stream.push_back(0x00);
  StreamDecoder decoder;
  EXPECT_TRUE(decodeAll(decoder, stream, 100).empty());
  EXPECT_EQ(decoder.stats().unknown_types, 1u);
  EXPECT_EQ(decoder.stats().last_unknown_type, 0x7E);
  EXPECT_EQ(decoder.stats().rejected, 1u) << "every rejected frame";
  // Not corrupted in the protocol's sense (docs/serial-protocol.md 8): its CRC is valid.
  EXPECT_EQ(decoder.stats().corruptedFrames(), 0u);
  EXPECT_EQ(decoder.stats().invalid_bytes, 0u);
  EXPECT_EQ(decoder.stats().unknown_type_bytes, stream.size());
  EXPECT_EQ(decodeRawFrame(Bytes{0x11, 0, 0}, &out), DecodeError::kLength);
}

TEST(Frames, DutyScaling) {
  EXPECT_EQ(dutyToWire(1.0), 32767);
  EXPECT_EQ(dutyToWire(-1.0), -32767);
  EXPECT_EQ(dutyToWire(2.0), 32767);
  EXPECT_EQ(dutyToWire(-7.0), -32767);
  EXPECT_EQ(dutyToWire(0.0), 0);
  EXPECT_EQ(dutyToWire(std::nan("")), 0);
  EXPECT_EQ(dutyToWire(0.5), 16384);
  EXPECT_DOUBLE_EQ(dutyFromWire(32767), 1.0);
  EXPECT_DOUBLE_EQ(dutyFromWire(-32768), -1.0);
  EXPECT_NEAR(dutyFromWire(dutyToWire(0.123)), 0.123, 0.5 / 32767);
}

TEST(Frames, FirmwareTextIsCutAndUnpadded) {
  HelloAckFrame ack;
  ack.setFirmwareText(std::string(40, 'a'));
  EXPECT_EQ(ack.firmwareText(), std::string(32, 'a'));
  ack.setFirmwareText("fw");
  EXPECT_EQ(ack.firmwareText(), "fw");
}

// ---- Device text ------------------------------------------------------------

TEST(PrintableDeviceText, KeepsPrintableAsciiAndEscapesEverythingElse) {
  EXPECT_EQ(printableDeviceText("crane-fw 2.3.1"), "crane-fw 2.3.1");
  EXPECT_EQ(printableDeviceText(" ~"), " ~");
  EXPECT_EQ(printableDeviceText("\x1b[2J\r\nforged"), "\\x1b[2J\\x0d\\x0aforged");
  EXPECT_EQ(printableDeviceText("a\\b"), "a\\\\b");  // a\b: the backslash doubled
  EXPECT_EQ(printableDeviceText(std::string_view("\0\x7f\x80\xff", 4)), "\\x00\\x7f\\x80\\xff");
  EXPECT_EQ(printableDeviceText("\xc3\xa9"), "\\xc3\\xa9");  // UTF-8 too: ASCII only out
  EXPECT_EQ(printableDeviceText(""), "");
}

TEST(PrintableDeviceText, EveryByteComesOutPrintable) {
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  const std::string shown = printableDeviceText(all);
  for (const char c : shown) EXPECT_TRUE(c >= 0x20 && c <= 0x7E) << static_cast<int>(c);
  // 95 printable bytes kept (the backslash doubled), 161 others as four characters each.
  EXPECT_EQ(shown.size(), 94u + 2u + 161u * 4u);
}

TEST(EncoderScale, DefaultsAndRoundTrip) {
  const EncoderScale& s = kEncoderScaleV1;
  EXPECT_EQ(s.toCounts({1.0, 0, 0, 0})[0], 100000);
  EXPECT_EQ(s.toCounts({0, 2 * 3.141592653589793, 0, 0})[1], 16384);
  EXPECT_EQ(s.toCounts({0, 0, 3.141592653589793, 0})[2], 2048);
  EXPECT_EQ(s.toCounts({0, 0, 0, -3.141592653589793 / 2})[3], -1024);
  const auto si = s.toSi(s.toCounts({0.3, 2.356, 0.1, -0.05}));
  EXPECT_NEAR(si[0], 0.3, 0.5e-5);
  EXPECT_NEAR(si[1], 2.356, 3.1416 / 16384);
  EXPECT_NEAR(si[2], 0.1, 3.1416 / 4096);
  EXPECT_NEAR(si[3], -0.05, 3.1416 / 4096);
  EXPECT_EQ(s.toCounts({1e9, std::nan(""), 0, 0})[0], 2147483647);
  EXPECT_EQ(s.toCounts({1e9, std::nan(""), 0, 0})[1], 0);
}

// Item 10 of issue 12: the facts docs/serial-protocol.md 5 states about the counts.
TEST(EncoderScale, RoundingTiesGoAwayFromZero) {
  EncoderScale unit;  // one count per metre: the products below are exact
  unit.x_counts_per_m = 1.0;
  EXPECT_EQ(unit.toCounts({0.5, 0, 0, 0})[0], 1);
  EXPECT_EQ(unit.toCounts({-0.5, 0, 0, 0})[0], -1);
  EXPECT_EQ(unit.toCounts({2.5, 0, 0, 0})[0], 3);
  EXPECT_EQ(unit.toCounts({-2.5, 0, 0, 0})[0], -3);
  EXPECT_EQ(unit.toCounts({2.4999999, 0, 0, 0})[0], 2);
  EXPECT_EQ(kEncoderScaleV1.toCounts({-1e9, 0, 0, 0})[0], -2147483647 - 1) << "saturates";
}

TEST(EncoderScale, ThetaIsMultiTurnAndNeverWrapped) {
  const EncoderScale& s = kEncoderScaleV1;
  constexpr double kPi = 3.141592653589793;
  EXPECT_EQ(s.toCounts({0, 2.5 * kPi, 0, 0})[1], 20480) << "a turn and a quarter";
  EXPECT_EQ(s.toCounts({0, -2.5 * kPi, 0, 0})[1], -20480);
  EXPECT_DOUBLE_EQ(s.toSi({0, 20480, 0, 0})[1], 2.5 * kPi) << "not reduced to (-pi, pi]";
  EXPECT_DOUBLE_EQ(s.toSi({0, -16384 * 3, 0, 0})[1], -6 * kPi);
}

TEST(EncoderScale, TheHostsLimitsInCounts) {
  const EncoderScale& s = kEncoderScaleV1;
  constexpr double kPi = 3.141592653589793;
  // The host's travel limits x 0.02..0.55 m, theta -pi..pi and swing limit 30 deg
  // (core/runtime/safety_supervisor.h); the simulated crane's (and so the emulator's)
  // trolley limit switches at x = -0.01 m and 0.60 m (core/sim/simulated_crane_defaults.h).
  const SafetyLimits limits;
  ASSERT_EQ(limits.x_min_m, 0.02);
  ASSERT_EQ(limits.x_max_m, 0.55);
  ASSERT_EQ(limits.theta_min_rad, -kPi);
  ASSERT_EQ(limits.theta_max_rad, kPi);
  ASSERT_DOUBLE_EQ(limits.swing_limit_rad, 30 * kPi / 180);
  ASSERT_EQ(sim_defaults::xLimitSwitches_m(), Vec2(-0.01, 0.60));
  const auto counts = [&](double x, double theta, double swing) {
    return s.toCounts({x, theta, swing, -swing});
  };
  EXPECT_EQ(counts(limits.x_min_m, limits.theta_min_rad, limits.swing_limit_rad),
            (std::array<std::int32_t, 4>{2000, -8192, 341, -341}));
  EXPECT_EQ(counts(limits.x_max_m, limits.theta_max_rad, 0),
            (std::array<std::int32_t, 4>{55000, 8192, 0, 0}));
  EXPECT_EQ(counts(sim_defaults::xLimitSwitches_m()[0], 0, 0)[0], -1000);
  EXPECT_EQ(counts(sim_defaults::xLimitSwitches_m()[1], 0, 0)[0], 60000);
  EXPECT_DOUBLE_EQ(s.countSize()[0], 1e-5);
  EXPECT_DOUBLE_EQ(s.countSize()[1], 2 * kPi / 16384);
  EXPECT_DOUBLE_EQ(s.countSize()[2], 2 * kPi / 4096);
}

TEST(Frames, FaultCodesHaveTheDocumentsNames) {
  EXPECT_STREQ(faultCodeName(FaultCode::kWatchdogExpired), "WatchdogExpired");
  EXPECT_STREQ(faultCodeName(FaultCode::kVersionMismatch), "VersionMismatch");
  EXPECT_STREQ(faultCodeName(FaultCode::kUnknownFrameType), "UnknownFrameType");
  EXPECT_STREQ(faultCodeName(FaultCode::kCommandBeforeHandshake), "CommandBeforeHandshake");
  EXPECT_STREQ(faultCodeName(FaultCode::kAmplifierFault), "AmplifierFault");
  EXPECT_STREQ(faultCodeName(FaultCode::kEncoderFault), "EncoderFault");
  EXPECT_EQ(faultCodeName(static_cast<FaultCode>(0)), nullptr);
  EXPECT_EQ(faultCodeName(static_cast<FaultCode>(7)), nullptr);
  EXPECT_EQ(kDefinedSensorFlags, 0x3Fu);
}

// ---- Stream decoder -----------------------------------------------------------

Frame randomFrame(std::mt19937_64& rng) {
  auto u32 = [&] { return static_cast<std::uint32_t>(rng()); };
  auto i16 = [&] { return static_cast<std::int16_t>(rng()); };
  switch (rng() % 6) {
    case 0:
      return HelloFrame{static_cast<std::uint16_t>(rng())};
    case 1: {
      HelloAckFrame ack;
      ack.protocol_version = static_cast<std::uint16_t>(rng());
      ack.device_id = u32();
      for (char& c : ack.firmware) c = static_cast<char>(rng());
      return ack;
    }
    case 2: {
      SensorDataFrame s{u32(), rng(), {}, u32()};
      for (auto& c : s.counts) c = static_cast<std::int32_t>(u32());
      return s;
    }
    case 3:
      return CommandFrame{u32(), {i16(), i16()}};
    case 4:
      return HeartbeatFrame{u32(), rng()};
    default:
      return FaultFrame{static_cast<FaultCode>(rng() % 7), u32()};
  }
}

/// Damages the encoded body of a wire frame (not its delimiter) in one of several
/// ways; the result always differs from the original.
void corrupt(Bytes& frame, std::mt19937_64& rng) {
  const std::size_t body = frame.size() - 1;
  const std::size_t at = rng() % body;
  switch (rng() % 5) {
    case 0:  // one bit
      frame[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      break;
    case 1:  // one byte replaced by another value
      frame[at] ^= static_cast<std::uint8_t>(1 + rng() % 255);
      break;
    case 2: {  // a burst of 2..8 bytes, each changed
      const std::size_t n = std::min<std::size_t>(2 + rng() % 7, body - at);
      for (std::size_t i = 0; i < n; ++i)
        frame[at + i] ^= static_cast<std::uint8_t>(1 + rng() % 255);
      break;
    }
    case 3:  // a byte lost
      frame.erase(frame.begin() + static_cast<std::ptrdiff_t>(at));
      break;
    default:  // a byte inserted
      frame.insert(frame.begin() + static_cast<std::ptrdiff_t>(at),
                   static_cast<std::uint8_t>(rng()));
      break;
  }
}

TEST(StreamDecoder, DecodesBackToBackFramesInAnyChunking) {
  std::mt19937_64 rng(11);
  std::vector<Frame> sent;
  Bytes stream;
  for (int i = 0; i < 300; ++i) {
    sent.push_back(randomFrame(rng));
    const Bytes w = wire(sent.back());
    stream.insert(stream.end(), w.begin(), w.end());
    if (i % 7 == 0) stream.push_back(0x00);  // idle delimiters are harmless
  }
  for (std::size_t chunk : {1u, 2u, 3u, 17u, 64u, 100000u}) {
    StreamDecoder decoder;
    EXPECT_EQ(decodeAll(decoder, stream, chunk), sent) << "chunk " << chunk;
    EXPECT_EQ(decoder.stats().rejected, 0u);
    EXPECT_EQ(decoder.stats().frames, sent.size());
  }
}

// Property: over thousands of random corruptions, no damaged frame is ever
// delivered, every intact frame is, and every damaged one is counted.
TEST(StreamDecoder, RejectsEveryCorruptedFrame) {
  std::mt19937_64 rng(20240601);
  constexpr int kFrames = 20000;
  std::vector<Frame> intact;
  Bytes stream;
  int damaged = 0;
  for (int i = 0; i < kFrames; ++i) {
    const Frame frame = randomFrame(rng);
    Bytes w = wire(frame);
    if (rng() % 2 == 0) {
      corrupt(w, rng);
      ++damaged;
    } else {
      intact.push_back(frame);
    }
    stream.insert(stream.end(), w.begin(), w.end());
  }
  StreamDecoder decoder;
  const auto decoded = decodeAll(decoder, stream, 1 + rng() % 50);
  ASSERT_EQ(decoded.size(), intact.size());
  EXPECT_EQ(decoded, intact);
  EXPECT_GT(damaged, kFrames / 3);
  // A damaged frame is rejected at least once (twice if the damage wrote a 0x00).
  EXPECT_GE(decoder.stats().rejected, static_cast<std::uint64_t>(damaged));
  EXPECT_LE(decoder.stats().rejected, static_cast<std::uint64_t>(2 * damaged));
}

// Property: garbage of any content and length costs at most the frame that
// follows it (when the garbage does not end in a delimiter); decoding is back in
// step at the next 0x00 and never yields a frame that was not sent.
TEST(StreamDecoder, ResynchronisesAfterRandomGarbage) {
  std::mt19937_64 rng(99);
  std::vector<Frame> sent;
  std::vector<bool> must_decode;
  Bytes stream;
  for (int i = 0; i < 5000; ++i) {
    if (rng() % 3 == 0) {
      const std::size_t n = 1 + rng() % 400;  // longer than any frame, sometimes
      for (std::size_t k = 0; k < n; ++k)
        stream.push_back(static_cast<std::uint8_t>(rng() % 10 == 0 ? 0 : rng()));
    }
    sent.push_back(randomFrame(rng));
    must_decode.push_back(stream.empty() || stream.back() == 0x00);
    const Bytes w = wire(sent.back());
    stream.insert(stream.end(), w.begin(), w.end());
  }
  StreamDecoder decoder;
  const auto decoded = decodeAll(decoder, stream, 1 + rng() % 80);
  std::size_t next = 0;  // decoded must be a subsequence of sent...
  for (std::size_t i = 0; i < sent.size(); ++i) {
    if (next < decoded.size() && decoded[next] == sent[i]) {
      ++next;
    } else {
      EXPECT_FALSE(must_decode[i]) << "frame " << i << " after a delimiter was lost";
    }
  }
  EXPECT_EQ(next, decoded.size()) << "a frame was decoded that was never sent";
  EXPECT_GT(decoder.stats().rejected, 0u);
  const auto guaranteed = std::count(must_decode.begin(), must_decode.end(), true);
  EXPECT_GE(decoded.size(), static_cast<std::size_t>(guaranteed));
  EXPECT_GT(guaranteed, 3000);
}

TEST(StreamDecoder, CountsValidAndInvalidBytes) {
  const Bytes hb = wire(HeartbeatFrame{1, 2});
  Bytes stream = {0x00};                                  // an idle delimiter: not invalid
  stream.insert(stream.end(), {0x05, 0x11, 0x22, 0x00});  // 4 bytes of a rejected frame
  stream.insert(stream.end(), hb.begin(), hb.end());      // a valid frame
  stream.insert(stream.end(), {0x33, 0x44});              // a frame still being collected
  StreamDecoder decoder;
  ASSERT_EQ(decodeAll(decoder, stream, 3).size(), 1u);
  const DecoderStats& st = decoder.stats();
  EXPECT_EQ(st.bytes, stream.size());
  EXPECT_EQ(st.frame_bytes, hb.size());
  EXPECT_EQ(st.invalid_bytes, 4u);
  EXPECT_EQ(st.bytesOutsideFrames(), 1u + 4u + 2u);
  EXPECT_EQ(decoder.pendingBytes(), 2u);
}

TEST(StreamDecoder, OverlongFrameIsCountedOnceAndSkipped) {
  Bytes stream(kMaxEncodedFrame + 50, 0x55);
  stream.push_back(0x00);
  const Bytes w = wire(HeartbeatFrame{1, 2});
  stream.insert(stream.end(), w.begin(), w.end());
  StreamDecoder decoder;
  const auto decoded = decodeAll(decoder, stream, 7);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0], Frame(HeartbeatFrame{1, 2}));
  EXPECT_EQ(decoder.stats().rejected, 1u);
  EXPECT_EQ(decoder.stats().framing_errors, 1u);
  EXPECT_EQ(decoder.stats().invalid_bytes, kMaxEncodedFrame + 51) << "discarded bytes too";
  EXPECT_EQ(decoder.pendingBytes(), 0u);
}

// ---- Sequence bookkeeping ---------------------------------------------------

TEST(LinkStatistics, CountsGapsAndRepeats) {
  LinkStatistics s;
  EXPECT_EQ(s.accept(10), SequenceVerdict::kFirst);
  EXPECT_EQ(s.accept(11), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.accept(15), SequenceVerdict::kGap);  // 12, 13, 14 lost
  EXPECT_EQ(s.accept(15), SequenceVerdict::kRepeated);
  EXPECT_EQ(s.accept(13), SequenceVerdict::kRepeated);  // stale
  EXPECT_EQ(s.accept(16), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.lost(), 3u);
  EXPECT_EQ(s.repeated(), 2u);
  EXPECT_EQ(s.accepted(), 4u);
  EXPECT_EQ(s.last(), 16u);
}

TEST(LinkStatistics, WrapAroundIsAnOrdinaryStep) {
  LinkStatistics s;
  s.accept(0xFFFFFFFEu);
  EXPECT_EQ(s.accept(0xFFFFFFFFu), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.accept(0u), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.accept(2u), SequenceVerdict::kGap);
  EXPECT_EQ(s.accept(0xFFFFFFFFu), SequenceVerdict::kRepeated);
  EXPECT_EQ(s.lost(), 1u);
}

TEST(LinkStatistics, RestartAcceptsANewSequenceWithoutCountingLoss) {
  LinkStatistics s;
  s.accept(500);
  s.restart();
  EXPECT_EQ(s.accept(0), SequenceVerdict::kFirst);
  EXPECT_EQ(s.lost(), 0u);
  EXPECT_EQ(s.repeated(), 0u);
}

TEST(LinkStatistics, AForgedJumpIsAResyncNotBillionsOfLostFrames) {
  LinkStatistics s;
  s.accept(0);
  s.accept(1);
  EXPECT_EQ(s.accept(0x7FFFFFFFu), SequenceVerdict::kResync);  // 2^31 - 1, one forged frame
  EXPECT_LE(s.lost(), std::uint64_t{kMaxPlausibleSequenceJump});
  EXPECT_EQ(s.lost(), 0u);
  EXPECT_EQ(s.resyncs(), 1u);
  // The genuine stream goes on: far behind the forged base, so a resync back, not a
  // repeat of every frame from now on.
  EXPECT_EQ(s.accept(2), SequenceVerdict::kResync);
  EXPECT_EQ(s.accept(3), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.lost(), 0u);
  EXPECT_EQ(s.repeated(), 0u);
  EXPECT_EQ(s.resyncs(), 2u);
  EXPECT_EQ(s.accepted(), 5u);
}

TEST(LinkStatistics, JumpsUpToTheBoundAreLossOrRepeats) {
  LinkStatistics s;
  s.accept(5000);
  EXPECT_EQ(s.accept(5000 + kMaxPlausibleSequenceJump), SequenceVerdict::kGap);
  EXPECT_EQ(s.lost(), kMaxPlausibleSequenceJump - 1);
  EXPECT_EQ(s.accept(5000), SequenceVerdict::kRepeated);  // exactly the bound behind
  EXPECT_EQ(s.accept(6000 + kMaxPlausibleSequenceJump + 1), SequenceVerdict::kResync);
  EXPECT_EQ(s.accept(0), SequenceVerdict::kResync);  // a restart without a handshake
  EXPECT_EQ(s.accept(1), SequenceVerdict::kInOrder);
  EXPECT_EQ(s.accept(0x80000001u), SequenceVerdict::kResync);  // 2^31 ahead or behind...
  EXPECT_EQ(s.accept(1), SequenceVerdict::kResync);            // ... and back: int32 minimum
  EXPECT_EQ(s.lost(), kMaxPlausibleSequenceJump - 1);
  EXPECT_EQ(s.repeated(), 1u);
  EXPECT_EQ(s.resyncs(), 4u);
}

TEST(LinkStatistics, MatchesARandomLossyRepeatingChannel) {
  std::mt19937_64 rng(5);
  LinkStatistics s;
  std::uint64_t lost = 0, repeated = 0;
  std::uint32_t seq = 0xFFFFF000u;  // crosses the wrap
  s.accept(seq);
  for (int i = 0; i < 100000; ++i) {
    ++seq;
    if (rng() % 20 == 0) {  // lost
      ++lost;
      continue;
    }
    s.accept(seq);
    if (rng() % 50 == 0) {
      s.accept(seq);
      ++repeated;
    }
  }
  s.accept(++seq);  // a loss at the very end shows only once a later frame arrives
  EXPECT_EQ(s.lost(), lost);
  EXPECT_EQ(s.repeated(), repeated);
}

}  // namespace
}  // namespace cranelab::protocol
