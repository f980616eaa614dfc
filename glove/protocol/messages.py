"""The messages of the glove link and their packets (specification: ``docs/wire-protocol.md``).

A packet is a 13-byte header, a payload and a CRC-32; on the wire it travels COBS-encoded between 0x00
delimiters (:func:`frame`). All integers are little-endian.

Header::

    offset size field
    0      1    protocol major     (PROTOCOL_MAJOR; any other value is refused)
    1      1    protocol minor     (a newer minor only appends fields, which older readers ignore)
    2      1    message type       (MSG_HELLO, MSG_DATA, MSG_REQUEST_HELLO)
    3      2    sequence number    (u16, numbers data frames, wraps at 65536)
    5      8    device timestamp   (u64, microseconds of the device clock)
    13     ...  payload
    n-4    4    CRC-32 (IEEE 802.3, as zlib.crc32) of bytes 0 .. n-5

Decoding checks the CRC first, then the major version, then the message type, then the payload's exact
layout, and only then builds a message: nothing is ever half-parsed.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

import numpy as np

from glove.hand_model.joints import SEGMENT_INDEX, SEGMENT_NAMES
from glove.hardware.device import GloveInfo
from glove.messages import QT_TRANSLATE_NOOP
from glove.protocol import cobs

PROTOCOL_MAJOR = 1
PROTOCOL_MINOR = 1  # 1.1: the hello ends with the side the glove is made for (1.0 hellos are still read)

MSG_HELLO = 0x01  # device -> host: who the glove is
MSG_DATA = 0x02  # device -> host: one sample of every IMU
MSG_REQUEST_HELLO = 0x10  # host -> device: send a hello before the next data frame
MESSAGE_NAMES = {MSG_HELLO: "hello", MSG_DATA: "data", MSG_REQUEST_HELLO: "request-hello"}

HEADER = struct.Struct("<BBBHQ")
HEADER_SIZE = HEADER.size  # 13
CRC_SIZE = 4
MIN_PACKET = HEADER_SIZE + CRC_SIZE
MAX_PACKET = 512  # longest packet a receiver accepts (a 16-IMU data frame is 322 bytes, a hello at most 239)
MAX_IMUS = len(SEGMENT_NAMES)  # one IMU per segment at most (16)
MAX_TEXT = 64  # bytes of UTF-8 in each hello string
TIMESTAMP_LIMIT_US = 1 << 63  # device timestamps must fit the recordings' int64

# One IMU in a data frame (19 bytes): status bits, then gyroscope, accelerometer, magnetometer counts.
IMU_RECORD = np.dtype([("status", "u1"), ("gyr", "<i2", (3,)), ("acc", "<i2", (3,)), ("mag", "<i2", (3,))])
IMU_RECORD_SIZE = IMU_RECORD.itemsize  # 19

# Fixed part of the hello payload after the segment indices: rate (mHz), gyro full scale (dps),
# accelerometer full scale (g), magnetometer resolution (nT per LSB).
HELLO_SCALES = struct.Struct("<IHBH")
# The side byte that ends a hello from minor 1 on; a 1.0 hello has none (the glove's side is 'unknown').
HELLO_SIDES = {1: "right", 2: "left"}
HELLO_SIDE_CODES = {side: code for code, side in HELLO_SIDES.items()}
MINOR_WITH_SIDE = 1

_crc32 = zlib.crc32


# --- errors -------------------------------------------------------------------------------------------


class ProtocolError(ValueError):
    """A packet that is not a valid message of this protocol."""


class CrcError(ProtocolError):
    """The CRC-32 does not match: the packet was damaged on the way."""


class MalformedError(ProtocolError):
    """Undamaged by the CRC's judgement, yet not laid out as its message type requires (a sender bug)."""


class RefusedError(ProtocolError):
    """A well-formed packet this program must not interpret: another major version or an unknown type."""


class VersionError(RefusedError):
    """The sender speaks another major version of the protocol."""

    def __init__(self, major: int, minor: int):
        self.major, self.minor = major, minor
        super().__init__(
            (QT_TRANSLATE_NOOP("glove", "the glove speaks wire protocol {version}; this program reads {major}.x "
                                        "(update the glove firmware)") if major < PROTOCOL_MAJOR
             else QT_TRANSLATE_NOOP("glove", "the glove speaks wire protocol {version}; this program reads {major}.x "
                                             "(update glove-rehab)")).format(version=f"{major}.{minor}",
                                                                             major=PROTOCOL_MAJOR)
        )


class UnknownTypeError(RefusedError):
    """A message type this version of the protocol does not define."""

    def __init__(self, msg_type: int, minor: int):
        self.msg_type = msg_type
        super().__init__(
            f"unknown message type 0x{msg_type:02x} (protocol {PROTOCOL_MAJOR}.{minor}; "
            f"known: {', '.join(f'0x{t:02x} {n}' for t, n in MESSAGE_NAMES.items())})"
        )


# --- messages -----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Hello:
    """Who the glove is: sent on connect and whenever the host asks.

    ``seq`` is the sequence number the next data frame will carry, so a receiver notices frames lost right
    after a hello; ``device_timestamp_us`` is the device clock when the hello was sent. ``protocol_minor``
    of a decoded hello is the sender's; an encoded one is :func:`hello_minor` of its glove.
    """

    glove: GloveInfo
    seq: int = 0
    device_timestamp_us: int = 0
    protocol_major: int = PROTOCOL_MAJOR
    protocol_minor: int = PROTOCOL_MINOR


@dataclass(frozen=True, eq=False)
class DataFrame:
    """One sample of every IMU of the glove.

    Attributes
    ----------
    seq : 0..65535, increments by one per frame sampled (gaps are lost frames).
    device_timestamp_us : device clock at the start of sampling, microseconds.
    imu_status : (S,) uint8 status bits of :mod:`glove.hardware.device`.
    raw_gyr, raw_acc, raw_mag : (S, 3) int16 counts in each IMU's axes.
    """

    seq: int
    device_timestamp_us: int
    imu_status: np.ndarray
    raw_gyr: np.ndarray
    raw_acc: np.ndarray
    raw_mag: np.ndarray

    @property
    def n_imus(self) -> int:
        return int(self.imu_status.shape[0])

    def equals(self, other: "DataFrame") -> bool:
        """Same sequence number, timestamp and counts."""
        return (
            self.seq == other.seq
            and self.device_timestamp_us == other.device_timestamp_us
            and np.array_equal(self.imu_status, other.imu_status)
            and np.array_equal(self.raw_gyr, other.raw_gyr)
            and np.array_equal(self.raw_acc, other.raw_acc)
            and np.array_equal(self.raw_mag, other.raw_mag)
        )


@dataclass(frozen=True)
class RequestHello:
    """Host -> device: please send a hello (the host connected mid-stream or lost the first one)."""

    protocol_major: int = PROTOCOL_MAJOR
    protocol_minor: int = PROTOCOL_MINOR


Message = Hello | DataFrame | RequestHello


# --- encoding -----------------------------------------------------------------------------------------


def _packet(msg_type: int, seq: int, timestamp_us: int, payload: bytes, minor: int = PROTOCOL_MINOR) -> bytes:
    if not 0 <= seq <= 0xFFFF:
        raise ValueError(f"sequence number {seq} outside 0..65535")
    if not 0 <= timestamp_us < TIMESTAMP_LIMIT_US:
        raise ValueError(f"device timestamp {timestamp_us} us outside 0..2^63-1")
    body = HEADER.pack(PROTOCOL_MAJOR, minor, msg_type, seq, timestamp_us) + payload
    if len(body) + CRC_SIZE > MAX_PACKET:
        raise ValueError(f"packet of {len(body) + CRC_SIZE} bytes exceeds the {MAX_PACKET}-byte limit")
    return body + struct.pack("<I", _crc32(body))


def _text(value: str, what: str) -> bytes:
    raw = value.encode("utf-8")
    if len(raw) > MAX_TEXT:
        raise ValueError(f"{what} {value!r} is {len(raw)} bytes of UTF-8; the hello allows {MAX_TEXT}")
    return bytes([len(raw)]) + raw


def hello_minor(glove: GloveInfo) -> int:
    """The protocol minor a hello of ``glove`` is sent with: 1 (with its side), or 0 when it cannot say.

    A glove whose side is ``'unknown'`` is one whose firmware predates the side byte: it speaks 1.0.
    """
    return 0 if glove.hand == "unknown" else PROTOCOL_MINOR


def encode_hello(hello: Hello) -> bytes:
    """The packet (header, payload, CRC; not yet framed) of a hello, at :func:`hello_minor` of its glove."""
    g = hello.glove
    if not 1 <= g.n_imus <= MAX_IMUS:
        raise ValueError(f"{g.n_imus} IMUs; the protocol carries 1..{MAX_IMUS}")
    rate_mhz = round(g.rate_hz * 1000.0)
    if abs(rate_mhz - g.rate_hz * 1000.0) > 1e-6 * rate_mhz:
        raise ValueError(f"sample rate {g.rate_hz} Hz is not a whole number of mHz")
    payload = (
        bytes([g.n_imus])
        + bytes(SEGMENT_INDEX[s] for s in g.sensor_segments)
        + HELLO_SCALES.pack(rate_mhz, int(g.gyr_full_scale_dps), int(g.acc_full_scale_g), round(g.mag_lsb_uT * 1000))
        + _text(g.firmware_version, "firmware version")
        + _text(g.serial_number, "serial number")
        + _text(g.layout, "layout")
    )
    minor = hello_minor(g)
    if minor >= MINOR_WITH_SIDE:
        payload += bytes([HELLO_SIDE_CODES[g.hand]])
    return _packet(MSG_HELLO, hello.seq, hello.device_timestamp_us, payload, minor)


def encode_data(frame: DataFrame, minor: int = PROTOCOL_MINOR) -> bytes:
    """The packet of a data frame, sent by a glove speaking 1.``minor``; counts must fit int16 and status uint8."""
    n = frame.n_imus
    if not 1 <= n <= MAX_IMUS:
        raise ValueError(f"{n} IMUs; the protocol carries 1..{MAX_IMUS}")
    rec = np.empty(n, dtype=IMU_RECORD)
    rec["status"] = frame.imu_status
    rec["gyr"] = frame.raw_gyr
    rec["acc"] = frame.raw_acc
    rec["mag"] = frame.raw_mag
    return _packet(MSG_DATA, frame.seq, frame.device_timestamp_us, bytes([n]) + rec.tobytes(), minor)


def encode_request_hello() -> bytes:
    """The packet a host sends to ask for a hello."""
    return _packet(MSG_REQUEST_HELLO, 0, 0, b"")


def frame(packet: bytes) -> bytes:
    """A packet as it travels on the wire: ``00 COBS(packet) 00``.

    The delimiter on both sides means a damaged frame never costs its neighbour: if one delimiter is hit,
    the other still separates the frames.
    """
    return b"\x00" + cobs.encode(packet) + b"\x00"


def encode_message(msg: Message) -> bytes:
    """Any message to its packet."""
    if isinstance(msg, DataFrame):
        return encode_data(msg)
    if isinstance(msg, Hello):
        return encode_hello(msg)
    if isinstance(msg, RequestHello):
        return encode_request_hello()
    raise TypeError(f"not a message: {type(msg).__name__}")


# --- decoding -----------------------------------------------------------------------------------------


def decode_packet(packet: bytes) -> Message:
    """Check and parse one packet (COBS already removed).

    Raises
    ------
    CrcError : the packet was damaged (or is too short to hold a header and CRC).
    VersionError, UnknownTypeError : a valid packet this program refuses to interpret.
    MalformedError : a valid packet whose payload is not laid out as its type requires.
    """
    n = len(packet)
    if n < MIN_PACKET:
        raise CrcError(f"{n}-byte packet is shorter than header and CRC ({MIN_PACKET} bytes)")
    if n > MAX_PACKET:
        raise MalformedError(f"{n}-byte packet exceeds the {MAX_PACKET}-byte limit")
    (crc,) = struct.unpack_from("<I", packet, n - CRC_SIZE)
    if _crc32(memoryview(packet)[: n - CRC_SIZE]) != crc:
        raise CrcError("CRC-32 mismatch")
    major, minor, msg_type, seq, ts = HEADER.unpack_from(packet)
    # The major version is checked before the type: another major may number its types differently.
    if major != PROTOCOL_MAJOR:
        raise VersionError(major, minor)
    payload = memoryview(packet)[HEADER_SIZE : n - CRC_SIZE]
    # A newer minor may append fields; an older or equal one must match the layout exactly.
    exact = minor <= PROTOCOL_MINOR
    if msg_type == MSG_DATA:
        return _decode_data(payload, seq, ts, exact)
    if msg_type == MSG_HELLO:
        return _decode_hello(payload, seq, ts, minor, exact)
    if msg_type == MSG_REQUEST_HELLO:
        if exact and len(payload):
            raise MalformedError(f"request-hello with {len(payload)} payload bytes; it has none")
        return RequestHello(protocol_minor=minor)
    raise UnknownTypeError(msg_type, minor)


def _decode_data(payload: memoryview, seq: int, ts: int, exact: bool) -> DataFrame:
    if ts >= TIMESTAMP_LIMIT_US:
        raise MalformedError(f"device timestamp {ts} us beyond 2^63-1")
    if len(payload) < 1:
        raise MalformedError("data frame without an IMU count")
    n = payload[0]
    need = 1 + n * IMU_RECORD_SIZE
    if not 1 <= n <= MAX_IMUS:
        raise MalformedError(f"data frame announces {n} IMUs; the protocol carries 1..{MAX_IMUS}")
    if len(payload) < need or (exact and len(payload) != need):
        raise MalformedError(f"data frame of {n} IMUs has {len(payload)} payload bytes, expected {need}")
    rec = np.frombuffer(payload, dtype=IMU_RECORD, count=n, offset=1)
    # astype copies into native int16, so the frame owns its memory and its dtype is plain np.int16.
    return DataFrame(
        seq=seq,
        device_timestamp_us=ts,
        imu_status=rec["status"].copy(),
        raw_gyr=rec["gyr"].astype(np.int16),
        raw_acc=rec["acc"].astype(np.int16),
        raw_mag=rec["mag"].astype(np.int16),
    )


def _decode_hello(payload: memoryview, seq: int, ts: int, minor: int, exact: bool) -> Hello:
    if ts >= TIMESTAMP_LIMIT_US:
        raise MalformedError(f"device timestamp {ts} us beyond 2^63-1")
    p = bytes(payload)
    try:
        n = p[0]
        if not 1 <= n <= MAX_IMUS:
            raise MalformedError(f"hello announces {n} IMUs; the protocol carries 1..{MAX_IMUS}")
        seg_idx = p[1 : 1 + n]
        if len(seg_idx) != n:
            raise MalformedError("hello ends inside the segment list")
        bad = [i for i in seg_idx if i >= len(SEGMENT_NAMES)]
        if bad:
            raise MalformedError(f"hello names segment indices {bad}; only 0..{len(SEGMENT_NAMES) - 1} exist")
        pos = 1 + n
        rate_mhz, gyr_dps, acc_g, mag_nt = HELLO_SCALES.unpack_from(p, pos)
        pos += HELLO_SCALES.size
        texts = []
        for what in ("firmware version", "serial number", "layout"):
            length = p[pos]
            raw = p[pos + 1 : pos + 1 + length]
            if len(raw) != length or length > MAX_TEXT:
                raise MalformedError(f"hello {what} of {length} bytes runs past the payload or the limit")
            texts.append(raw.decode("utf-8"))
            pos += 1 + length
        hand = "unknown"  # a 1.0 glove does not say which hand it is for
        if minor >= MINOR_WITH_SIDE:
            code = p[pos]
            if code not in HELLO_SIDES:
                raise MalformedError(f"hello side byte {code} is neither 1 (right hand) nor 2 (left hand)")
            hand = HELLO_SIDES[code]
            pos += 1
    except (IndexError, struct.error) as exc:
        raise MalformedError(f"hello payload of {len(p)} bytes is truncated") from exc
    except UnicodeDecodeError as exc:
        raise MalformedError(f"hello text is not UTF-8: {exc}") from exc
    if exact and pos != len(p):
        raise MalformedError(f"hello has {len(p) - pos} unexpected trailing byte(s)")
    try:
        glove = GloveInfo(
            serial_number=texts[1],
            firmware_version=texts[0],
            layout=texts[2],
            sensor_segments=tuple(SEGMENT_NAMES[i] for i in seg_idx),
            rate_hz=rate_mhz / 1000.0,
            gyr_full_scale_dps=float(gyr_dps),
            acc_full_scale_g=float(acc_g),
            mag_lsb_uT=mag_nt / 1000.0,
            hand=hand,
        )
    except ValueError as exc:
        raise MalformedError(f"hello describes an impossible glove: {exc}") from exc
    return Hello(glove=glove, seq=seq, device_timestamp_us=ts, protocol_major=PROTOCOL_MAJOR, protocol_minor=minor)
