#!/usr/bin/env python3
"""Writes the seed corpus of the frame decoder, tests/fuzz/corpus/stream_decoder/.

An encoder written from docs/serial-protocol.md alone (CRC-32/ISO-HDLC = zlib.crc32,
COBS, little-endian layouts), independent of hal/protocol: valid frames of every
type as on the wire, streams of several frames, and broken ones (bad CRC, unknown
type, wrong length, torn, overlong, garbage). The JSON seeds are plain files next to
it and are not generated. Run again after a change of the protocol:
    python3 tests/fuzz/make_seeds.py
"""
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "stream_decoder")


def cobs(data: bytes) -> bytes:
    out, block = bytearray(), bytearray()
    for b in data:
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block.clear()
        else:
            block.append(b)
            if len(block) == 254:
                out += b"\xff" + block
                block.clear()
    return bytes(out + bytes([len(block) + 1]) + block)


def raw(frame_type: int, payload: bytes) -> bytes:
    body = bytes([frame_type]) + payload
    return body + struct.pack("<I", zlib.crc32(body))


def wire(frame_type: int, payload: bytes) -> bytes:
    return cobs(raw(frame_type, payload)) + b"\x00"


HELLO = wire(0x01, struct.pack("<H", 1))
HELLO_ACK = wire(0x02, struct.pack("<HI", 1, 0x42) + b"crane-fw 2.3.1".ljust(32, b"\x00"))
HELLO_ACK_FULL = wire(0x02, struct.pack("<HI", 2, 0xFFFFFFFF) + bytes(range(0x40, 0x60)))
SENSOR = wire(0x10, struct.pack("<IQiiiiI", 42, 1_000_000, 30000, 6144, -12, 0, 0x20))
SENSOR_ZERO = wire(0x10, bytes(32))
COMMAND = wire(0x11, struct.pack("<Ihh", 1, 16384, -8192))
COMMAND_EXTREME = wire(0x11, struct.pack("<Ihh", 0xFFFFFFFF, -32768, 32767))
HEARTBEAT = wire(0x20, struct.pack("<IQ", 7, 123456789))
FAULT = wire(0x30, struct.pack("<HI", 1, 99))
FAULT_UNKNOWN_CODE = wire(0x30, struct.pack("<HI", 0xFFFF, 0))

assert COMMAND.hex(" ") == "03 11 01 01 01 01 02 40 06 e0 ba 2d 88 41 00", "docs example"
assert HELLO.hex(" ") == "03 01 01 05 64 82 98 e7 00", "docs example"


def corrupt_crc(frame_type: int, payload: bytes) -> bytes:
    r = bytearray(raw(frame_type, payload))
    r[-1] ^= 0x01
    return cobs(bytes(r)) + b"\x00"


def wrong_length(frame_type: int, payload: bytes) -> bytes:
    return wire(frame_type, payload)


SEEDS = {
    "hello": HELLO,
    "hello_ack": HELLO_ACK,
    "hello_ack_full_text": HELLO_ACK_FULL,
    "sensor": SENSOR,
    "sensor_zero_payload": SENSOR_ZERO,
    "command": COMMAND,
    "command_extreme": COMMAND_EXTREME,
    "heartbeat": HEARTBEAT,
    "fault": FAULT,
    "fault_unknown_code": FAULT_UNKNOWN_CODE,
    "stream_all_types": b"\x00" + HELLO + HELLO_ACK + SENSOR + COMMAND + HEARTBEAT + FAULT,
    "stream_sensors_idle": b"\x00\x00" + SENSOR + SENSOR + b"\x00" + SENSOR,
    "broken_crc": corrupt_crc(0x10, bytes(32)),
    "broken_unknown_type": wire(0x7F, b"\x01\x02\x03"),
    "broken_wrong_length": wrong_length(0x11, struct.pack("<Ih", 1, 2)),
    "broken_too_short": cobs(b"\x01\x02\x03") + b"\x00",
    "broken_cobs": b"\x05\x11\x01\x00",
    "broken_overlong": b"\x7f" * 60 + b"\x00" + HELLO,
    "broken_torn_then_resync": SENSOR[:20] + HEARTBEAT + SENSOR[20:] + COMMAND,
    "broken_garbage_between": b"\xde\xad\xbe\xef" + HELLO + b"\x13\x37" + FAULT + b"\xff" * 3,
    "broken_garbage_delimited": b"\xde\xad\xbe\xef\x00" + HELLO + b"\x13\x37\x00" + FAULT,
    "broken_no_delimiter": SENSOR[:-1],
}


def main() -> None:
    os.makedirs(OUT, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(OUT, name + ".bin"), "wb") as f:
            f.write(data)
    print(f"make_seeds: wrote {len(SEEDS)} seeds to {OUT}")


if __name__ == "__main__":
    main()
