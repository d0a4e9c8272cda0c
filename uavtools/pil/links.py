"""Links: UDP datagrams or a serial line, with the same interface.

``udp:HOST:PORT``
    The simulation binds ``HOST:PORT`` (default host 127.0.0.1: nothing listens on another
    interface unless it is named) and answers the address the flight software last spoke from; the
    flight software binds an ephemeral port on the same host and sends to ``HOST:PORT``.
``serial:DEVICE:BAUD``
    A serial line (pyserial), point to point; frames are found in the byte stream
    (:class:`~uavtools.pil.packets.StreamFramer`).
"""

from __future__ import annotations

import ipaddress
import socket
from dataclasses import dataclass
from typing import Optional

from ..errors import InputError

__all__ = ["LinkAddress", "parse_link", "UdpLink", "SerialLink", "open_link", "same_address"]

MAX_DATAGRAM = 65507


@dataclass(frozen=True)
class LinkAddress:
    """A parsed ``--link``: ``kind`` ``udp`` (``host``, ``port``) or ``serial`` (``device``, ``baud``)."""

    kind: str
    host: str = "127.0.0.1"
    port: int = 0
    device: str = ""
    baud: int = 0

    def __str__(self) -> str:
        return f"udp:{self.host}:{self.port}" if self.kind == "udp" else f"serial:{self.device}:{self.baud}"


def parse_link(text: str, field: str = "--link") -> LinkAddress:
    """A :class:`LinkAddress` from ``udp:HOST:PORT``, ``udp:PORT`` or ``serial:DEVICE:BAUD``.

    Parameters
    ----------
    text : str
        The link, e.g. ``udp:127.0.0.1:14550``, ``udp:14550`` or ``serial:/dev/ttyUSB0:115200``.
    field : str
        What messages call it.

    Returns
    -------
    LinkAddress

    Raises
    ------
    InputError
        For text that is no such link (a host that is not an IP address, a port or baud rate out of
        range).

    Examples
    --------
    >>> from uavtools.pil import parse_link
    >>> parse_link("udp:127.0.0.1:14550")
    LinkAddress(kind='udp', host='127.0.0.1', port=14550, device='', baud=0)
    >>> str(parse_link("serial:/dev/ttyUSB0:115200"))
    'serial:/dev/ttyUSB0:115200'
    >>> parse_link("tcp:1")
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: --link: udp:HOST:PORT or serial:DEVICE:BAUD, not 'tcp:1'
    """
    if not isinstance(text, str):
        raise InputError(f"udp:HOST:PORT or serial:DEVICE:BAUD, not {text!r}", field=field)
    kind, _, rest = text.partition(":")
    if kind == "udp":
        host, _, port = rest.rpartition(":")
        host = host or "127.0.0.1"
        try:
            ipaddress.ip_address(host)
        except ValueError:
            if host != "localhost":
                raise InputError(f"{host!r} is not an IP address (udp:127.0.0.1:PORT)", field=field) from None
            host = "127.0.0.1"
        if not port.isdigit() or not 0 < int(port) < 65536:
            raise InputError(f"the UDP port must be 1..65535, not {port!r}", field=field)
        return LinkAddress("udp", host=host, port=int(port))
    if kind == "serial":
        device, _, baud = rest.rpartition(":")
        if not device or not baud.isdigit() or not 300 <= int(baud) <= 10_000_000:
            raise InputError(f"serial:DEVICE:BAUD with a baud rate of 300..10000000, not {text!r}", field=field)
        return LinkAddress("serial", device=device, baud=int(baud))
    raise InputError(f"udp:HOST:PORT or serial:DEVICE:BAUD, not {text!r}", field=field)


def same_address(sender, peer) -> bool:
    """Whether a datagram from ``sender`` (as ``recvfrom`` gives it: an IPv6 sender has four
    fields) comes from ``peer`` (host, port as configured): the same port and IP address, compared
    as addresses (``::1`` and ``0:0::1`` alike); a peer configured as the unspecified address
    (``0.0.0.0``, ``::``: the local host) answers from any local address."""
    if not isinstance(sender, tuple) or not isinstance(peer, tuple) or len(sender) < 2 or len(peer) < 2:
        return sender == peer
    if sender[1] != peer[1]:
        return False
    try:
        a, b = ipaddress.ip_address(sender[0]), ipaddress.ip_address(peer[0])
    except ValueError:
        return sender[0] == peer[0]
    return a == b or (b.is_unspecified and (a.is_loopback or a.is_private or a.is_link_local))


class UdpLink:
    """A UDP socket: ``send(data)`` to the peer, ``receive()`` every datagram waiting.

    Parameters
    ----------
    address : LinkAddress
    serve : bool
        True (the simulation): bind the address and answer the last sender. False (the flight
        software): bind an ephemeral port on the same host and send to the address.
    """

    stream = False

    def __init__(self, address: LinkAddress, serve: bool):
        family = socket.AF_INET6 if ":" in address.host else socket.AF_INET
        self.sock = socket.socket(family, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
        # the flight software's own port: on the loopback when the simulation is there, else on
        # every interface (a board cannot bind the simulation's address)
        loopback = ipaddress.ip_address(address.host).is_loopback
        client = address.host if loopback else ("::" if family == socket.AF_INET6 else "0.0.0.0")
        try:
            self.sock.bind((address.host, address.port) if serve else (client, 0))
        except OSError as exc:
            self.sock.close()
            raise InputError(f"cannot bind {address}: {exc.strerror}", field="--link") from None
        self.sock.setblocking(False)
        self.peer: Optional[tuple] = None if serve else (address.host, address.port)
        self.address = address

    def fileno(self) -> int:
        return self.sock.fileno()

    def send(self, data: bytes) -> bool:
        """Send to the peer; False when there is none yet (or the send failed)."""
        if self.peer is None:
            return False
        try:
            self.sock.sendto(data, self.peer)
            return True
        except OSError:         # e.g. the peer's port is closed (ICMP unreachable): it is lost
            return False

    def receive(self) -> list[tuple[bytes, tuple]]:
        """Every datagram waiting, with its sender."""
        out = []
        while True:
            try:
                out.append(self.sock.recvfrom(MAX_DATAGRAM))
            except (BlockingIOError, InterruptedError):
                return out
            except (ConnectionRefusedError, ConnectionResetError):
                continue             # ICMP port unreachable of an earlier send, on some systems
            except OSError:
                return out

    def close(self) -> None:
        self.sock.close()


class SerialLink:
    """A serial line through pyserial (``receive()`` gives the bytes read, as one chunk)."""

    stream = True

    def __init__(self, address: LinkAddress):
        try:
            import serial
        except ImportError:
            raise InputError("needs pyserial (pip install pyserial)", field="--link serial") from None
        try:
            self.port = serial.Serial(address.device, address.baud, timeout=0, write_timeout=0.05)
        except (serial.SerialException, OSError) as exc:
            raise InputError(f"cannot open {address.device}: {exc}", field="--link") from None
        self.address = address
        self.peer = address.device

    def fileno(self) -> int:
        return self.port.fileno()

    def send(self, data: bytes) -> bool:
        """Write a whole frame, or nothing: a frame is dropped (False) while more than two frames
        still wait in the output buffer, so that a line too slow for the rate loses frames, never
        halves of them."""
        try:
            if self.port.out_waiting > 2 * len(data):
                return False
            return self.port.write(data) == len(data)
        except Exception:            # the write timed out: what went out is resynchronised by the framer
            return False

    def frames_per_second(self, frame_bytes: int) -> float:
        """How many frames of ``frame_bytes`` the line carries a second (8N1: 10 bits a byte)."""
        return self.address.baud / (10.0 * frame_bytes)

    def receive(self) -> list[tuple[bytes, str]]:
        waiting = self.port.in_waiting
        return [(self.port.read(waiting), self.peer)] if waiting else []

    def close(self) -> None:
        self.port.close()


def open_link(address: LinkAddress, serve: bool):
    """The :class:`UdpLink` or :class:`SerialLink` of ``address``."""
    return UdpLink(address, serve) if address.kind == "udp" else SerialLink(address)
