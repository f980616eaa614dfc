"""The streaming decoder against damage: garbage, bit flips, lost and extra bytes, any chunking.

Whatever the damage, the decoder never raises, never accepts a frame that differs from one that was sent,
always decodes a frame whose bytes (both delimiters included) arrived intact, and counts lost frames exactly.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from glove.protocol import DataFrame, Hello, StreamDecoder, encode_data, encode_hello, frame
from glove.protocol.decoder import MAX_ENCODED
from glove.protocol.sequence import SequenceTracker
from tests.glove.wire_helpers import glove_info, random_frames, wire_of

HELLO = Hello(glove_info("reduced", hand="left"), seq=0, device_timestamp_us=0)


def feed_in_chunks(dec: StreamDecoder, data: bytes, sizes: list[int]) -> list:
    out, pos, k = [], 0, 0
    while pos < len(data):
        n = sizes[k % len(sizes)] if sizes else len(data)
        out += dec.feed(data[pos : pos + n])
        pos += n
        k += 1
    return out


def data_frames(msgs) -> list[DataFrame]:
    return [m for m in msgs if isinstance(m, DataFrame)]


def test_frames_survive_any_chunking_one_byte_at_a_time():
    frames = random_frames(50, 6, 0, small=True)
    wire, _ = wire_of(frames, HELLO)
    dec = StreamDecoder()
    out = feed_in_chunks(dec, wire, [1])
    assert out[0] == HELLO
    assert all(a.equals(b) for a, b in zip(frames, data_frames(out), strict=True))
    c = dec.counters
    assert (c.frames_ok, c.hellos, c.crc_errors, c.decode_errors, c.lost_frames) == (50, 1, 0, 0, 0)
    assert dec.buffered_bytes == 0


damage_op = st.tuples(
    st.sampled_from(["flip", "delete", "insert", "replace"]),
    st.floats(0.0, 1.0, exclude_max=True),  # where, as a fraction of the stream
    st.integers(1, 255),  # bit mask / replacement byte
    st.binary(min_size=1, max_size=8),  # inserted bytes
)


def damage(wire: bytes, ops) -> tuple[bytes, set[int], set[int]]:
    """Apply ``ops``; returns the damaged stream, byte positions hit, and insertion points (before a byte).

    Every op addresses a position of the original stream, so ops at the same place compose predictably.
    """
    cells = [[b] for b in wire]  # cells[p]: what original byte p became (empty once deleted)
    before = [b""] * (len(wire) + 1)  # bytes inserted before original byte p
    hit, inserted_before = set(), set()
    for kind, where, value, extra in ops:
        p = int(where * len(wire))
        if kind == "insert":
            before[p] += extra
            inserted_before.add(p)
        elif not cells[p]:
            continue  # already deleted
        elif kind == "delete":
            cells[p] = []
            hit.add(p)
        elif kind == "flip":
            cells[p] = [cells[p][0] ^ value]
            hit.add(p)
        elif cells[p][0] != value:  # replace
            cells[p] = [value]
            hit.add(p)
    out = bytearray()
    for p, cell in enumerate(cells):
        out += before[p]
        out += bytes(cell)
    out += before[len(wire)]
    return bytes(out), hit, inserted_before


@settings(max_examples=1500, deadline=None)
@given(
    n_frames=st.integers(1, 8),
    n_imus=st.sampled_from([1, 6, 12, 16]),
    seed=st.integers(0, 2**32 - 1),
    small=st.booleans(),
    with_hello=st.booleans(),
    garbage=st.binary(max_size=600),
    ops=st.lists(damage_op, max_size=6),
    chunks=st.lists(st.integers(1, 300), max_size=5),
)
def test_damage_never_raises_never_accepts_a_corrupted_frame_and_spares_clean_frames(
    n_frames, n_imus, seed, small, with_hello, garbage, ops, chunks
):
    frames = random_frames(n_frames, n_imus, seed, small=small)
    hello = Hello(glove_info("full") if n_imus == 12 else glove_info("reduced"), 0,
                  0) if with_hello and n_imus in (6, 12) else None
    wire, spans = wire_of(frames, hello)
    damaged, hit, inserted = damage(wire, ops)
    dec = StreamDecoder()
    out = data_frames(feed_in_chunks(dec, garbage + damaged, chunks))

    # Every accepted frame is one that was sent, in the order sent.
    originals = iter(enumerate(frames))
    accepted_idx = []
    for f in out:
        for i, g in originals:
            if g.equals(f):
                accepted_idx.append(i)
                break
        else:
            raise AssertionError(f"accepted a frame that was never sent (seq {f.seq})")
    # Every frame whose bytes all arrived untouched decodes.
    for i, (start, end) in enumerate(spans):
        clean = not any(start <= p < end for p in hit) and not any(start < p < end for p in inserted)
        if clean:
            assert i in accepted_idx, f"clean frame {i} was not decoded"
    # Lost frames: counted from the hello's announcement when it arrived, else from the first frame decoded.
    c = dec.counters
    assert c.frames_ok == len(out)
    if accepted_idx:
        first = 0 if c.hellos else accepted_idx[0]
        assert c.lost_frames == accepted_idx[-1] + 1 - first - len(accepted_idx)


@settings(max_examples=300, deadline=None)
@given(st.binary(min_size=0, max_size=3000), st.lists(st.integers(1, 700), min_size=1, max_size=6))
def test_pure_garbage_never_raises_and_memory_stays_bounded(garbage, chunks):
    dec = StreamDecoder()
    feed_in_chunks(dec, garbage, chunks)
    assert dec.buffered_bytes <= MAX_ENCODED
    f = random_frames(1, 6, 0)[0]
    assert data_frames(dec.feed(frame(encode_data(f))))[0].equals(f)  # the next clean frame decodes


def test_overrun_is_counted_once_and_the_next_frame_decodes():
    dec = StreamDecoder()
    assert dec.feed(b"\x01" * (3 * MAX_ENCODED)) == []
    assert dec.counters.overruns == 1 and dec.buffered_bytes == 0
    f = random_frames(1, 12, 5)[0]
    out = dec.feed(b"\x01" * 10 + frame(encode_data(f)))  # the overrun's tail, then a frame
    assert len(out) == 1 and out[0].equals(f)
    assert dec.counters.overruns == 1


def test_data_frame_of_another_size_than_the_hello_is_refused():
    dec = StreamDecoder()
    dec.feed(frame(encode_data(random_frames(1, 6, 0)[0])))  # before any hello: accepted as it is
    wire, _ = wire_of(random_frames(2, 12, 1), HELLO)  # the hello says 6 IMUs
    assert [type(m) for m in dec.feed(wire)] == [Hello]
    assert dec.counters.decode_errors == 2 and "12 IMUs" in dec.last_error


# --- lost-frame counting ---


@settings(max_examples=1000, deadline=None)
@given(
    gaps=st.lists(st.one_of(st.integers(0, 3), st.integers(0, 70_000), st.integers(65_530, 200_000)), min_size=1,
                  max_size=12),
    start_seq=st.integers(0, 65535),
    jitter=st.lists(st.integers(-2500, 2500), min_size=1, max_size=5),
)
def test_lost_frames_exact_across_the_16_bit_wrap(gaps, start_seq, jitter):
    """Gaps of any length, including several multiples of 65536: with the rate known, the count is exact."""
    rate_hz, period = 100.0, 10_000
    k = 0
    tracker = SequenceTracker(rate_hz)
    tracker.expect(start_seq, 0)
    plain = SequenceTracker()  # no rate: gaps are known modulo 65536 only
    for i, gap in enumerate([0] + gaps):
        k += gap
        ts = k * period + jitter[i % len(jitter)] + 5_000  # clock jitter up to a quarter period
        tracker.frame((start_seq + k) % 65536, ts)
        plain.frame((start_seq + k) % 65536, ts)
        k += 1
    assert tracker.lost_frames == sum(gaps)
    assert tracker.seq_gaps == sum(1 for g in gaps if g)
    assert plain.lost_frames == sum(g % 65536 for g in gaps)


def test_device_restart_is_not_counted_as_loss():
    t = SequenceTracker(100.0)
    for k in range(5):
        t.frame(1000 + k, 10_000 * k + 1)
    t.frame(0, 3)  # the clock went back: the glove rebooted
    t.frame(1, 10_003)
    assert (t.lost_frames, t.seq_gaps, t.restarts) == (0, 0, 1)


def test_decoder_counts_frames_lost_across_a_hello_and_across_resync():
    frames = random_frames(300, 6, 7, rate_hz=100.0, first_seq=65_400)
    hello = Hello(glove_info("reduced"), seq=65_400, device_timestamp_us=500)
    dec = StreamDecoder()
    dec.feed(frame(encode_hello(hello)))
    kept = frames[:10] + frames[150:]  # 140 lost, straddling the wrap at 65536
    wire = b"".join(frame(encode_data(f)) for f in kept)
    dec.feed(wire[:1000])
    dec.resync()  # the port was reopened mid-frame
    dec.feed(wire[1000:])
    c = dec.counters
    # The frame cut by the resync is lost too (7 whole 135-byte frames fit in 1000 bytes); the count stays exact.
    assert c.frames_ok == len(kept) - 1
    assert c.lost_frames == 300 - c.frames_ok
    assert c.seq_gaps == 2


def test_one_hundred_thousand_frames_one_percent_damaged():
    """Zero corrupted frames accepted, zero undamaged frames lost."""
    n, n_imus = 100_000, 12
    rng = np.random.default_rng(2024)
    status = rng.integers(0, 16, (n, n_imus)).astype(np.uint8)
    counts = rng.integers(-600, 600, (n, 3, n_imus, 3)).astype(np.int16)
    ts = 1_000 + 10_000 * np.arange(n, dtype=np.int64)
    seq = (np.arange(n) % 65536).astype(np.uint16)
    wires = [
        frame(encode_data(DataFrame(int(seq[k]), int(ts[k]), status[k], counts[k, 0], counts[k, 1], counts[k, 2])))
        for k in range(n)
    ]
    damaged = rng.choice(n, size=n // 100, replace=False)
    for k in damaged:
        w = bytearray(wires[k])
        p = int(rng.integers(len(w)))
        kind = k % 4
        if kind == 0:
            w[p] ^= 1 << int(rng.integers(8))
        elif kind == 1:
            del w[p]
        elif kind == 2:
            w.insert(p, int(rng.integers(256)))
        else:
            w[p] = (w[p] + int(rng.integers(1, 256))) % 256
        wires[k] = bytes(w)
    stream = b"".join(wires)
    dec = StreamDecoder()
    out = []
    for pos in range(0, len(stream), 4096):
        out += dec.feed(stream[pos : pos + 4096])
    got_ts = np.array([f.device_timestamp_us for f in out])
    k = (got_ts - 1_000) // 10_000  # which frame each one claims to be
    assert np.all((got_ts - 1_000) % 10_000 == 0) and np.all(np.diff(k) > 0)
    got_status = np.stack([f.imu_status for f in out])
    got_counts = np.stack([np.stack([f.raw_gyr, f.raw_acc, f.raw_mag]) for f in out])
    assert np.array_equal(np.array([f.seq for f in out]), seq[k])
    assert np.array_equal(got_status,
                          status[k]) and np.array_equal(got_counts, counts[k]), "a corrupted frame was accepted"
    undamaged = np.setdiff1d(np.arange(n), damaged)
    assert np.isin(undamaged, k).all(), "an undamaged frame was lost"
    c = dec.counters
    assert c.lost_frames == n - len(out)
    assert c.crc_errors + c.decode_errors >= n - len(out) - 1
