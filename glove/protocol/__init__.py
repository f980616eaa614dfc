"""The glove's wire protocol: COBS framing, messages with CRC-32, and a streaming decoder.

Specified in ``docs/wire-protocol.md``; the reference firmware's C encoder (``firmware/src``) produces
the same bytes, which ``tests/glove/test_firmware_encoder.py`` checks.
"""

from glove.protocol.decoder import DecoderCounters, StreamDecoder
from glove.protocol.messages import (
    PROTOCOL_MAJOR,
    PROTOCOL_MINOR,
    CrcError,
    DataFrame,
    Hello,
    MalformedError,
    ProtocolError,
    RefusedError,
    RequestHello,
    UnknownTypeError,
    VersionError,
    decode_packet,
    encode_data,
    encode_hello,
    encode_message,
    encode_request_hello,
    frame,
)
from glove.protocol.sequence import SequenceTracker

__all__ = [
    "PROTOCOL_MAJOR",
    "PROTOCOL_MINOR",
    "CrcError",
    "DataFrame",
    "DecoderCounters",
    "Hello",
    "MalformedError",
    "ProtocolError",
    "RefusedError",
    "RequestHello",
    "SequenceTracker",
    "StreamDecoder",
    "UnknownTypeError",
    "VersionError",
    "decode_packet",
    "encode_data",
    "encode_hello",
    "encode_message",
    "encode_request_hello",
    "frame",
]
