"""The UMN-style PIL packet: a small versioned binary frame with a CRC, the same on UDP and serial.

Layout (little-endian), 24 bytes plus the payload::

    offset size  field
    0      2     magic        b"UV"
    2      1     version      1
    3      1     type         1 sensors, 2 commands, 3 hello, 4 config, 5 bye
    4      4     sequence     uint32, counts the sender's packets of this type from 1
    8      4     ack          uint32: a command packet names the sensor packet it answers
                              (a hello the config it was reset with); 0 otherwise
    12     8     time_s       float64, the simulation time of the sensor packet (a command copies it)
    20     2     count        uint16: payload values (float64) or, for a config, payload bytes
    22     8*n   payload      sensors: the 19 SIL sensors (phi theta psi p q r ax ay az h ias alpha
                              beta lat lon alt vn ve vd; SI, rad) then the 12 SIL references
                              (perturbations from trim); commands: the aircraft's command vector
                              (UMN: throttle elevator rudder l_aileron r_aileron l_flap r_flap,
                              perturbations from trim); config: UTF-8 JSON of the controller
                              configuration
    22+p   2     crc          CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) of bytes 0 .. 22+p-1

A packet that is too short or too long for its count, has another magic, version or type, a bad
CRC, or non-finite values is rejected with the reason (:class:`PacketError`), never applied.
"""

from __future__ import annotations

import binascii
import math
import struct
from dataclasses import dataclass
from typing import Optional, Sequence

from ..errors import InputError, UavtoolsError

__all__ = ["Packet", "PacketError", "encode", "decode", "StreamFramer", "MAGIC", "VERSION",
           "SENSORS", "COMMANDS", "HELLO", "CONFIG", "BYE", "HEADER_BYTES", "MAX_VALUES",
           "MAX_CONFIG_BYTES", "crc16"]

MAGIC = b"UV"
VERSION = 1
SENSORS, COMMANDS, HELLO, CONFIG, BYE = 1, 2, 3, 4, 5
_TYPES = {SENSORS: "sensors", COMMANDS: "commands", HELLO: "hello", CONFIG: "config", BYE: "bye"}
_HEADER = struct.Struct("<2sBBIIdH")
HEADER_BYTES = _HEADER.size            # 22
_CRC = struct.Struct("<H")
MAX_VALUES = 256
MAX_CONFIG_BYTES = 60000


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE of ``data`` (``binascii.crc_hqx`` with the initial value 0xFFFF)."""
    return binascii.crc_hqx(data, 0xFFFF)


class PacketError(UavtoolsError, ValueError):
    """A packet that is not a valid frame; ``reason`` is one of ``short long magic version type
    crc count values``.

    Bytes from the link, not the user's input: a failure (exit status 1,
    :data:`~uavtools.errors.EXIT_FAILURE`). The PIL runs count rejected packets by reason; they do
    not stop on one.
    """

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class Packet:
    """A decoded packet.

    Attributes
    ----------
    kind : int
        ``SENSORS COMMANDS HELLO CONFIG BYE``.
    sequence, ack : int
    time_s : float
    values : tuple of float
        The payload values (empty for hello, config and bye).
    text : str
        A config packet's JSON.
    """

    kind: int
    sequence: int
    ack: int
    time_s: float
    values: tuple = ()
    text: str = ""


def encode(kind: int, sequence: int, time_s: float = 0.0, values: Sequence[float] = (), ack: int = 0,
           text: str = "") -> bytes:
    """One packet as bytes (see the module notes).

    Parameters
    ----------
    kind : int
        ``SENSORS COMMANDS HELLO CONFIG BYE``.
    sequence : int
        uint32.
    time_s : float
    values : sequence of float
        Sensor or command payload.
    ack : int
        uint32.
    text : str
        A config packet's JSON.

    Returns
    -------
    bytes
    """
    if kind == CONFIG:
        payload = text.encode("utf-8")
        if len(payload) > MAX_CONFIG_BYTES:
            raise InputError(f"{len(payload)} bytes, at most {MAX_CONFIG_BYTES}", field="config")
        count = len(payload)
    else:
        if len(values) > MAX_VALUES:
            raise InputError(f"{len(values)}, at most {MAX_VALUES}", field="values")
        payload = struct.pack(f"<{len(values)}d", *values)
        count = len(values)
    body = _HEADER.pack(MAGIC, VERSION, kind, sequence & 0xFFFFFFFF, ack & 0xFFFFFFFF, time_s, count) + payload
    return body + _CRC.pack(crc16(body))


def _length(kind: int, count: int) -> int:
    return HEADER_BYTES + (count if kind == CONFIG else 8 * count) + _CRC.size


def decode(data: bytes, expected_count: Optional[int] = None) -> Packet:
    """The packet in ``data`` (exactly one frame).

    Parameters
    ----------
    data : bytes
    expected_count : int, optional
        The payload values a sensor or command packet must have.

    Returns
    -------
    Packet

    Raises
    ------
    PacketError
        Naming what is wrong (``reason``); the packet must be dropped.
    """
    if len(data) < HEADER_BYTES + _CRC.size:
        raise PacketError("short", f"{len(data)} bytes, a packet has at least {HEADER_BYTES + _CRC.size}")
    magic, version, kind, sequence, ack, time_s, count = _HEADER.unpack_from(data)
    if magic != MAGIC:
        raise PacketError("magic", f"magic {magic!r}, not {MAGIC!r}")
    if version != VERSION:
        raise PacketError("version", f"version {version}, this end speaks {VERSION}")
    if kind not in _TYPES:
        raise PacketError("type", f"type {kind} is none of {sorted(_TYPES)}")
    if (kind == CONFIG and count > MAX_CONFIG_BYTES) or (kind != CONFIG and count > MAX_VALUES):
        raise PacketError("count", f"count {count} is too large")
    length = _length(kind, count)
    if len(data) != length:
        raise PacketError("short" if len(data) < length else "long",
                          f"{len(data)} bytes, a {_TYPES[kind]} packet of count {count} has {length}")
    (crc,) = _CRC.unpack_from(data, length - _CRC.size)
    if crc != crc16(data[:length - _CRC.size]):
        raise PacketError("crc", "CRC mismatch")
    if kind == CONFIG:
        try:
            text = data[HEADER_BYTES:length - _CRC.size].decode("utf-8")
        except UnicodeDecodeError:
            raise PacketError("values", "config payload is not UTF-8") from None
        return Packet(kind, sequence, ack, time_s, (), text)
    values = struct.unpack_from(f"<{count}d", data, HEADER_BYTES)
    if not math.isfinite(time_s) or not all(map(math.isfinite, values)):
        raise PacketError("values", "a value is not a finite number")
    if expected_count is not None and kind in (SENSORS, COMMANDS) and count != expected_count:
        raise PacketError("count", f"{count} values, expected {expected_count}")
    return Packet(kind, sequence, ack, time_s, values)


class StreamFramer:
    """Frames out of a byte stream (serial): resynchronises on the magic after any bad frame.

    ``feed(data)`` returns the packets completed so far; ``rejected`` counts the frames dropped by
    reason, ``skipped`` the bytes thrown away while looking for a frame.
    """

    def __init__(self, expected_count: Optional[int] = None):
        self.buffer = bytearray()
        self.expected_count = expected_count
        self.rejected: dict[str, int] = {}
        self.skipped = 0

    def feed(self, data: bytes) -> list[Packet]:
        self.buffer.extend(data)
        out = []
        buf = self.buffer
        while True:
            start = buf.find(MAGIC)
            if start < 0:
                keep = 1 if buf.endswith(MAGIC[:1]) else 0
                self.skipped += len(buf) - keep
                del buf[:len(buf) - keep]
                return out
            if start:
                self.skipped += start
                del buf[:start]
            if len(buf) < HEADER_BYTES:
                return out
            kind, count = buf[3], struct.unpack_from("<H", buf, 20)[0]
            if buf[2] != VERSION:
                self._reject("version", buf)
                continue
            if kind not in _TYPES or count > (MAX_CONFIG_BYTES if kind == CONFIG else MAX_VALUES):
                self._reject("type" if kind not in _TYPES else "count", buf)
                continue
            length = _length(kind, count)
            if len(buf) < length:
                return out
            try:
                out.append(decode(bytes(buf[:length]), self.expected_count))
                del buf[:length]
            except PacketError as exc:
                self._reject(exc.reason, buf)

    def _reject(self, reason: str, buf: bytearray) -> None:
        self.rejected[reason] = self.rejected.get(reason, 0) + 1
        del buf[:1]                     # resynchronise from the next byte
        self.skipped += 1
