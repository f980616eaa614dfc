"""Wire protocol messages: COBS, CRC-32, hello and data layouts, and what is refused (docs/wire-protocol.md)."""

import struct
import zlib
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from glove.hand_model.joints import SEGMENT_NAMES
from glove.hardware.device import (
    ACC_FULL_SCALES_G,
    GLOVE_HANDS,
    GYR_FULL_SCALES_DPS,
    LAYOUT_NAMES,
    MAG_LSB_UT,
    GloveInfo,
)
from glove.protocol import (
    PROTOCOL_MAJOR,
    PROTOCOL_MINOR,
    CrcError,
    DataFrame,
    Hello,
    MalformedError,
    RequestHello,
    StreamDecoder,
    UnknownTypeError,
    VersionError,
    cobs,
    decode_packet,
    encode_data,
    encode_hello,
    encode_request_hello,
    frame,
)
from glove.protocol.messages import HEADER, MAX_PACKET, MSG_DATA, MSG_HELLO, hello_minor
from tests.glove.wire_helpers import glove_info, random_frames


def repack(packet: bytes, **header) -> bytes:
    """``packet`` with header fields replaced and a fresh, valid CRC."""
    major, minor, msg_type, seq, ts = HEADER.unpack_from(packet)
    fields = dict(major=major, minor=minor, msg_type=msg_type, seq=seq, ts=ts) | header
    body = HEADER.pack(fields["major"], fields["minor"], fields["msg_type"], fields["seq"], fields["ts"])
    body += packet[HEADER.size : -4] + header.get("extra", b"")
    return body + struct.pack("<I", zlib.crc32(body))


@settings(max_examples=500, deadline=None)
@given(st.binary(max_size=1200))
def test_cobs_round_trip_and_no_zero_byte(data):
    enc = cobs.encode(data)
    assert 0 not in enc
    assert len(enc) == len(data) + 1 + len(data) // 254
    assert cobs.decode(enc) == data


@pytest.mark.parametrize("bad", [b"", b"\x05ab", b"\x02a\x00", b"\xff" + b"a" * 254])
def test_cobs_rejects_what_no_encoder_produces(bad):
    with pytest.raises(cobs.CobsError):
        cobs.decode(bad)


def test_crc_is_ieee_802_3_crc32():
    # The check value of CRC-32/ISO-HDLC, the parameters the firmware's C table is generated from.
    assert zlib.crc32(b"123456789") == 0xCBF43926


@pytest.mark.parametrize("minor", [1, 0])
def test_golden_data_frame_bytes_match_the_specification(minor):
    f = DataFrame(
        seq=0x1234, device_timestamp_us=0x0102030405,
        imu_status=np.array([0x01], np.uint8),
        raw_gyr=np.array([[1, -1, 256]], np.int16), raw_acc=np.array([[0, 2, 3]], np.int16),
        raw_mag=np.array([[-32768, 32767, 0]], np.int16),
    )
    packet = encode_data(f) if minor == PROTOCOL_MINOR else encode_data(f, minor)
    header = bytes([1, minor, 0x02, 0x34, 0x12, 0x05, 0x04, 0x03, 0x02, 0x01, 0, 0, 0])
    payload = bytes([1, 0x01, 1, 0, 0xFF, 0xFF, 0, 1, 0, 0, 2, 0, 3, 0, 0, 0x80, 0xFF, 0x7F, 0, 0])
    assert packet[:-4] == header + payload
    assert packet[-4:] == struct.pack("<I", zlib.crc32(header + payload))
    wire = frame(packet)
    assert wire[0] == 0 and wire[-1] == 0 and 0 not in wire[1:-1]


@st.composite
def gloves(draw):
    n = draw(st.integers(1, len(SEGMENT_NAMES)))
    segments = ["palm"] + draw(st.permutations(SEGMENT_NAMES[1:]))[: n - 1]
    return GloveInfo(
        serial_number=draw(st.text(st.characters(min_codepoint=0x20, max_codepoint=0x7E), max_size=20)),
        firmware_version=draw(st.text(st.characters(exclude_categories=("C", "Z"), include_characters=" "),
                                      max_size=20)),
        layout=draw(st.sampled_from(LAYOUT_NAMES)),
        sensor_segments=tuple(draw(st.permutations(segments))),
        rate_hz=draw(st.integers(1000, 1_000_000)) / 1000.0,
        gyr_full_scale_dps=draw(st.sampled_from(GYR_FULL_SCALES_DPS)),
        acc_full_scale_g=draw(st.sampled_from(ACC_FULL_SCALES_G)),
        mag_lsb_uT=draw(st.sampled_from(MAG_LSB_UT)),
        hand=draw(st.sampled_from(GLOVE_HANDS)),
    )


@settings(max_examples=300, deadline=None)
@given(gloves(), st.integers(0, 65535), st.integers(0, 2**63 - 1))
def test_hello_round_trips(glove, seq, ts):
    # A glove that names its side speaks 1.1; one that cannot say, 1.0 (the decoded hello says which).
    hello = Hello(glove, seq, ts, protocol_minor=hello_minor(glove))
    assert decode_packet(encode_hello(hello)) == hello
    assert decode_packet(cobs.decode(frame(encode_hello(hello))[1:-1])) == hello


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 16), st.integers(0, 2**32 - 1), st.booleans(), st.integers(0, 65535), st.integers(0, 2**63 - 1))
def test_data_frames_round_trip(n_imus, seed, small, seq, ts):
    f = random_frames(1, n_imus, seed, small=small)[0]
    f = DataFrame(seq, ts, f.imu_status, f.raw_gyr, f.raw_acc, f.raw_mag)
    g = decode_packet(encode_data(f))
    assert g.equals(f)
    assert g.raw_gyr.dtype == np.int16 and g.imu_status.dtype == np.uint8 and g.raw_mag.shape == (n_imus, 3)


def test_request_hello_round_trips():
    assert decode_packet(encode_request_hello()) == RequestHello()


@pytest.mark.parametrize("major", [0, 2, 255])
def test_other_major_version_is_refused_with_a_clear_error(major):
    packet = repack(encode_hello(Hello(glove_info())), major=major)
    with pytest.raises(VersionError, match=rf"protocol {major}\.0; this program reads {PROTOCOL_MAJOR}\.x"):
        decode_packet(packet)


def test_unknown_message_type_is_refused():
    packet = repack(encode_data(random_frames(1, 6, 0)[0]), msg_type=0x7E)
    with pytest.raises(UnknownTypeError, match="unknown message type 0x7e"):
        decode_packet(packet)


def test_newer_minor_may_append_fields_older_readers_ignore():
    f = random_frames(1, 6, 1)[0]
    assert decode_packet(repack(encode_data(f), minor=3, extra=b"\x01\x02")).equals(f)
    hello = Hello(glove_info(hand="left"))  # a 1.1 hello: its side byte, then what 1.3 appended
    assert decode_packet(repack(encode_hello(hello), minor=3, extra=b"\x09")).glove == hello.glove
    # The same extra bytes from a sender of this minor are a layout error.
    with pytest.raises(MalformedError):
        decode_packet(repack(encode_data(f), extra=b"\x01"))


def test_damaged_packet_fails_its_crc():
    packet = bytearray(encode_data(random_frames(1, 12, 2)[0]))
    packet[20] ^= 0x10
    with pytest.raises(CrcError):
        decode_packet(bytes(packet))
    with pytest.raises(CrcError):
        decode_packet(b"\x01\x00\x02")


@pytest.mark.parametrize("payload, match", [
    (b"", "without an IMU count"),
    (b"\x00", "announces 0 IMUs"),
    (b"\x02" + bytes(19), "2 IMUs has 20 payload bytes, expected 39"),
])
def test_malformed_data_frames_are_refused_not_half_parsed(payload, match):
    body = HEADER.pack(1, 0, MSG_DATA, 0, 0) + payload
    with pytest.raises(MalformedError, match=match):
        decode_packet(body + struct.pack("<I", zlib.crc32(body)))


def test_hello_with_an_unknown_segment_or_impossible_scale_is_refused():
    good = encode_hello(Hello(glove_info("reduced")))
    body = bytearray(good[:-4])
    body[HEADER.size + 1] = 40  # first segment index beyond SEGMENT_NAMES
    with pytest.raises(MalformedError, match="segment indices"):
        decode_packet(bytes(body) + struct.pack("<I", zlib.crc32(bytes(body))))
    body = bytearray(good[:-4])
    pos = HEADER.size + 1 + 6 + 4  # the gyroscope full scale after the rate
    body[pos : pos + 2] = struct.pack("<H", 300)
    with pytest.raises(MalformedError, match="impossible glove"):
        decode_packet(bytes(body) + struct.pack("<I", zlib.crc32(bytes(body))))


@pytest.mark.parametrize("serial, layout, match", [
    ("GLOVE-0001", "garbage", "layout 'garbage' is not one of full, reduced, custom"),
    ("GLOVE-0001", "", "layout '' is not one of"),
    ("\x01\x7fGL\x1b[2J", "reduced", "serial number .* is not printable ASCII"),
    ("Glöve", "reduced", "serial number .* is not printable ASCII"),
])
def test_a_hello_with_a_valid_crc_but_garbage_text_is_refused(serial, layout, match):
    """The probe's case: 616 garbage layouts and 1,482 non-printable serial numbers were accepted."""
    good = glove_info("reduced")
    body = bytearray(encode_hello(Hello(good))[:-4])
    tail = 1 + len(good.serial_number) + 1 + len(good.layout)  # serial and layout, the last two texts
    raw_serial, raw_layout = serial.encode("utf-8"), layout.encode("utf-8")
    body[-tail:] = bytes([len(raw_serial)]) + raw_serial + bytes([len(raw_layout)]) + raw_layout
    with pytest.raises(MalformedError, match="impossible glove: " + match):
        decode_packet(bytes(body) + struct.pack("<I", zlib.crc32(bytes(body))))


def test_encoder_refuses_what_the_wire_cannot_carry():
    f = random_frames(1, 6, 3)[0]
    with pytest.raises(ValueError, match="sequence number"):
        encode_data(DataFrame(70000, 0, f.imu_status, f.raw_gyr, f.raw_acc, f.raw_mag))
    with pytest.raises(ValueError, match="mHz"):
        encode_hello(Hello(glove_info(rate_hz=100.0004)))
    with pytest.raises(ValueError, match="UTF-8"):
        encode_hello(Hello(replace(glove_info(), firmware_version="é" * 33)))  # 66 bytes of UTF-8
    assert len(encode_data(random_frames(1, 16, 0)[0])) <= MAX_PACKET


def _hello_body(minor: int, side: bytes) -> bytes:
    """A hello of a reduced glove as the specification lays it out, by hand (not through the encoder)."""
    payload = bytes([6]) + bytes(SEGMENT_NAMES.index(s) for s in glove_info("reduced").sensor_segments)
    payload += struct.pack("<IHBH", 100_000, 2000, 8, 150)
    for text in (b"1.0.0", b"GR-0001", b"reduced"):
        payload += bytes([len(text)]) + text
    return HEADER.pack(1, minor, MSG_HELLO, 5, 1000) + payload + side


def _with_crc(body: bytes) -> bytes:
    return body + struct.pack("<I", zlib.crc32(body))


@pytest.mark.parametrize("code, hand", [(b"\x01", "right"), (b"\x02", "left")])
def test_a_1_1_hello_ends_with_the_side_of_the_glove(code, hand):
    packet = _with_crc(_hello_body(1, code))
    hello = decode_packet(packet)
    assert hello.glove.hand == hand and hello.protocol_minor == 1
    assert encode_hello(Hello(glove_info("reduced", hand=hand), 5, 1000)) == packet  # the encoder's bytes too


def test_a_1_0_hello_is_still_read_and_its_side_is_unknown():
    hello = decode_packet(_with_crc(_hello_body(0, b"")))
    assert hello.glove.hand == "unknown" and hello.protocol_minor == 0
    assert hello.glove.sensor_segments == glove_info("reduced").sensor_segments
    # A 1.0 hello carries no side byte: one more is a layout error, not a side.
    with pytest.raises(MalformedError, match="trailing"):
        decode_packet(_with_crc(_hello_body(0, b"\x02")))


@pytest.mark.parametrize("code", [0, 3, 76, 255])
def test_a_hello_with_a_bad_side_is_refused_with_a_clear_message(code):
    packet = _with_crc(_hello_body(1, bytes([code])))
    with pytest.raises(MalformedError, match=f"side byte {code} is neither 1 \\(right hand\\) nor 2 \\(left hand\\)"):
        decode_packet(packet)
    # In a stream: counted and reported, never raised; the next good hello is taken.
    dec = StreamDecoder()
    good = _with_crc(_hello_body(1, b"\x02"))
    out = dec.feed(frame(packet) + frame(good))
    assert [m.glove.hand for m in out] == ["left"]
    assert dec.counters.decode_errors == 1 and "side byte" in dec.last_error


def test_a_1_1_hello_without_its_side_byte_is_truncated():
    with pytest.raises(MalformedError, match="truncated"):
        decode_packet(_with_crc(_hello_body(1, b"")))


def test_this_program_speaks_1_1():
    assert (PROTOCOL_MAJOR, PROTOCOL_MINOR) == (1, 1)
