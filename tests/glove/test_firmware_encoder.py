"""The firmware's C encoder against the Python one: the same messages give the same bytes.

The C sources (firmware/src/glove_protocol.c) are compiled with gcc on the host, with warnings as
errors and, when the compiler has them, the address and undefined-behaviour sanitizers; a small harness
(firmware/test/host_vectors.c) encodes test vectors made here and the bytes are compared.
"""

import shutil
import struct
import subprocess
import zlib
from pathlib import Path

import numpy as np
import pytest

from glove.hand_model.joints import SEGMENT_INDEX, SEGMENT_NAMES
from glove.hardware.device import ACC_FULL_SCALES_G, GYR_FULL_SCALES_DPS, LAYOUT_NAMES, MAG_LSB_UT, GloveInfo
from glove.protocol import DataFrame, Hello, encode_data, encode_hello, encode_request_hello, frame
from glove.protocol.messages import MSG_DATA, MSG_HELLO, MSG_REQUEST_HELLO
from tests.glove.test_protocol_messages import repack

ROOT = Path(__file__).resolve().parents[2]
FIRMWARE = ROOT / "firmware"
RX_ERR = {"cobs": -1, "crc": -2, "version": -3, "type": -4, "overrun": -5, "layout": -6}


def _compile(out: Path, sanitize: bool) -> subprocess.CompletedProcess:
    cmd = ["gcc", "-std=c99", "-D_POSIX_C_SOURCE=200809L", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
           f"-I{FIRMWARE / 'src'}", str(FIRMWARE / "src" / "glove_protocol.c"),
           str(FIRMWARE / "test" / "host_vectors.c"),
           "-o", str(out)]
    if sanitize:
        cmd.insert(1, "-fsanitize=address,undefined")
    return subprocess.run(cmd, capture_output=True, text=True)


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.skip("gcc is not installed: the C encoder cannot be built on this host")
    exe = tmp_path_factory.mktemp("firmware") / "host_vectors"
    built = _compile(exe, sanitize=True)
    if built.returncode != 0 and "sanitize" in built.stderr:
        built = _compile(exe, sanitize=False)  # a gcc without libasan still checks the bytes
    assert built.returncode == 0, built.stderr

    def run(lines: list[str]) -> list[str]:
        res = subprocess.run([str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stderr
        return res.stdout.splitlines()

    return run


def _hex(b: bytes) -> str:
    return b.hex() or "-"


def _data_line(f: DataFrame) -> str:
    fields = [str(f.seq), str(f.device_timestamp_us), str(f.n_imus)]
    for i in range(f.n_imus):
        fields += [str(int(f.imu_status[i]))] + [str(int(v)) for v in (*f.raw_gyr[i], *f.raw_acc[i], *f.raw_mag[i])]
    return "D " + " ".join(fields)


def _hello_line(h: Hello) -> str:
    g = h.glove
    fields = [str(h.seq), str(h.device_timestamp_us),
              str(g.n_imus)] + [str(SEGMENT_INDEX[s]) for s in g.sensor_segments]
    fields += [str(round(g.rate_hz * 1000)), str(int(g.gyr_full_scale_dps)), str(int(g.acc_full_scale_g)),
               str(round(g.mag_lsb_uT * 1000))]
    fields += [_hex(t.encode()) for t in (g.firmware_version, g.serial_number, g.layout)]
    fields.append(str({"right": 1, "left": 2}.get(g.hand, 0)))  # 0: a side the firmware refuses to send
    return "H " + " ".join(fields)


def test_crc32_matches_zlib(harness):
    rng = np.random.default_rng(0)
    blobs = [b"", b"123456789"] + [rng.bytes(int(n)) for n in rng.integers(1, 600, 50)]
    out = harness([f"C {_hex(b)}" for b in blobs])
    assert out == [f"{zlib.crc32(b):08x}" for b in blobs]


def test_data_frames_byte_identical(harness):
    rng = np.random.default_rng(1)
    frames = []
    for k in range(400):
        n = int(rng.integers(1, 17))
        # Small counts give zero bytes and COBS blocks of every length; extremes test sign handling.
        lo, hi = [(-2, 3), (-32768, 32768), (0, 1)][k % 3]
        frames.append(DataFrame(
            seq=int(rng.integers(0, 65536)),
            device_timestamp_us=int(rng.integers(0, 2**63)),
            imu_status=rng.integers(0, 256, n).astype(np.uint8),
            raw_gyr=rng.integers(lo, hi, (n, 3)).astype(np.int16),
            raw_acc=rng.integers(lo, hi, (n, 3)).astype(np.int16),
            raw_mag=rng.integers(lo, hi, (n, 3)).astype(np.int16),
        ))
    out = harness([_data_line(f) for f in frames])
    for f, line in zip(frames, out, strict=True):
        assert line == frame(encode_data(f)).hex(), f"C and Python differ for seq {f.seq} with {f.n_imus} IMUs"


def test_hellos_byte_identical(harness):
    rng = np.random.default_rng(2)
    hellos = []
    for k in range(200):
        n = int(rng.integers(1, 17))
        segments = ["palm"] + list(rng.permutation(SEGMENT_NAMES[1:])[: n - 1])

        def text(chars, m):
            return "".join(rng.choice(list(chars), int(rng.integers(0, m))))

        glove = GloveInfo(
            serial_number=text("abcXYZ-0123 ", 20) if k else "", firmware_version=text("abcXYZ-0123 äé✓", 12),
            layout=str(rng.choice(LAYOUT_NAMES)),
            sensor_segments=tuple(rng.permutation(segments)), rate_hz=int(rng.integers(1000, 1_000_001)) / 1000,
            gyr_full_scale_dps=float(rng.choice(GYR_FULL_SCALES_DPS)),
            acc_full_scale_g=float(rng.choice(ACC_FULL_SCALES_G)),
            mag_lsb_uT=float(rng.choice(MAG_LSB_UT)),
            hand=("right", "left")[k % 2],  # the firmware always names its side (protocol 1.1)
        )
        hellos.append(Hello(glove, int(rng.integers(0, 65536)), int(rng.integers(0, 2**63))))
    out = harness([_hello_line(h) for h in hellos])
    for h, line in zip(hellos, out, strict=True):
        assert line == frame(encode_hello(h)).hex()


def test_encoder_refuses_what_the_protocol_cannot_carry(harness):
    zero = DataFrame(0, 0, np.zeros(0, np.uint8), *(np.zeros((0, 3), np.int16),) * 3)
    assert harness([_data_line(zero), "D 0 0 17" + " 0" * 170]) == ["-", "-"]
    # A hello without a valid side (the Python side of the check: the decoder refuses it too).
    no_side = _hello_line(Hello(GloveInfo("S", "f", "reduced", ("palm",), 100.0)))
    assert harness([no_side, no_side[:-1] + "3"]) == ["-", "-"]


def test_receiver_accepts_a_request_and_refuses_what_python_refuses(harness):
    request = frame(encode_request_hello())
    damaged = bytearray(request)
    damaged[-2] ^= 0x40 if damaged[-2] != 0x40 else 0x20  # a CRC byte, left non-zero: COBS stays valid
    other_major = frame(repack(encode_request_hello(), major=2))
    unknown = frame(repack(encode_request_hello(), msg_type=0x55))
    body = encode_request_hello()[:-4] + b"\x01"
    with_payload = frame(body + struct.pack("<I", zlib.crc32(body)))
    newer_minor = frame(repack(encode_request_hello(), minor=2, extra=b"\x01"))
    cases = {
        "request": (request, [MSG_REQUEST_HELLO]),
        "garbage then request": (b"\x13\x37\xff" * 50 + request, [RX_ERR["cobs"], MSG_REQUEST_HELLO]),
        "damaged": (bytes(damaged), [RX_ERR["crc"]]),
        "other major": (other_major, [RX_ERR["version"]]),
        "unknown type": (unknown, [RX_ERR["type"]]),
        "payload on a request": (with_payload, [RX_ERR["layout"]]),
        "newer minor appends": (newer_minor, [MSG_REQUEST_HELLO]),
        "overrun then request": (b"\x01" * 600 + request, [RX_ERR["overrun"], MSG_REQUEST_HELLO]),
        "hello and data are valid": (
            frame(encode_hello(Hello(GloveInfo("S", "f", "reduced", ("palm",), 100.0, hand="left"))))
            + frame(encode_data(DataFrame(1, 2, np.zeros(1, np.uint8), *(np.zeros((1, 3), np.int16),) * 3))),
            [MSG_HELLO, MSG_DATA],
        ),
        "nothing": (b"\x00\x00\x00", []),
    }
    out = harness([f"R {_hex(wire)}" for wire, _ in cases.values()])
    for (name, (_, expected)), line in zip(cases.items(), out, strict=True):
        got = [] if line == "none" else [int(x) for x in line.split(",")]
        assert got == expected, name


@pytest.mark.parametrize("layout", ["full", "reduced"])
def test_firmware_layout_tables_match_the_shipped_layouts(layout):
    """The firmware's wire order of segments is the layout the program reconstructs with."""
    import re

    from glove.hardware.layouts import layout_segments

    text = (FIRMWARE / "src" / "glove_config.h").read_text()
    block = re.search(rf'#(?:el)?if defined\(GLOVE_LAYOUT_{layout.upper()}\)(.*?)#(?:elif|else)', text, re.S).group(1)
    assert f'#define GLOVE_LAYOUT "{layout}"' in block
    rows = re.findall(r"\{(\d+), (0x6[89]), (\d+)\}", block)
    assert [SEGMENT_NAMES[int(seg)] for _, _, seg in rows] == list(layout_segments(layout))
    slots = [(int(ch), int(addr, 16)) for ch, addr, _ in rows]
    assert len(set(slots)) == len(slots) and all(ch < 8 for ch, _ in slots)  # one IMU per address, 8 channels


@pytest.mark.parametrize("flags, side", [(["-DGLOVE_HAND_RIGHT"], 1), (["-DGLOVE_HAND_LEFT"], 2), ([], None),
                                         (["-DGLOVE_HAND_RIGHT", "-DGLOVE_HAND_LEFT"], None)])
def test_firmware_config_names_the_side_it_is_built_for(tmp_path, flags, side):
    """The build flag of platformio.ini picks the hello's side; no flag (or both) does not build."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc is not installed")
    src = tmp_path / "side.c"
    src.write_text('#include <stdio.h>\n#include "glove_protocol.h"\n#include "glove_config.h"\n'
                   "int main(void) { printf(\"%d %d\\n\", GLOVE_SIDE, GLOVE_SIDE == GP_SIDE_LEFT ? 2 : 1); "
                   "return GLOVE_SLOTS[0].segment; }\n")
    exe = tmp_path / "side"
    built = subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", f"-I{FIRMWARE / 'src'}", "-DGLOVE_LAYOUT_REDUCED",
                            *flags, str(src), "-o", str(exe)], capture_output=True, text=True)
    if side is None:
        assert built.returncode != 0 and "GLOVE_HAND_RIGHT or GLOVE_HAND_LEFT" in built.stderr
        return
    assert built.returncode == 0, built.stderr
    assert subprocess.run([str(exe)], capture_output=True, text=True).stdout.split() == [str(side), str(side)]
    ini = (FIRMWARE / "platformio.ini").read_text()
    assert ini.count("-D GLOVE_HAND_LEFT") == 2 and ini.count("-D GLOVE_HAND_RIGHT") == 2  # both layouts, both hands
