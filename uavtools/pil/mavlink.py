"""MAVLink 2 HIL on a PIL link (pymavlink): what a flight stack speaking the HIL protocol expects.

Out, every frame: ``HIL_SENSOR`` (specific force m/s^2, body rates rad/s, magnetic field gauss,
static and differential pressure hPa, pressure altitude m, ISA temperature degC),
``HIL_STATE_QUATERNION`` (attitude quaternion, rates, position degE7 and mm, NED velocity cm/s,
airspeeds cm/s, specific force mG); every fifth frame ``HIL_GPS`` (degE7, mm, cm/s, cdeg, fix 3);
``HEARTBEAT`` once a second. In: ``HIL_ACTUATOR_CONTROLS``, whose ``controls[16]`` (-1..1;
throttle 0..1) are mapped to the aircraft's inputs by ``channels`` ``{channel: (input, scale)}``:
a surface input gets ``scale * control * its largest deflection``, an input whose range starts at
0 or above (the throttle) ``min + scale * control * (max - min)``; both clipped to the range. The
session is bound to the address its first ``HEARTBEAT`` came from; another sender's messages are
refused, and a new peer's heartbeat is taken only with ``allow_reconnect`` once the link is lost
(:class:`~uavtools.pil.bridge.PeerGuard`). Each UDP datagram is parsed on its own (junk in one
cannot break the next); a serial line is one stream. Hold and failsafe as on the UMN wire
(:mod:`uavtools.pil.bridge`).
"""

from __future__ import annotations

import math
import time
from typing import Mapping, Optional

from ..errors import InputError
from ..simulation.controller import ControllerConfig
from .bridge import LinkStatistics, LinkWatch, PeerGuard, failsafe_throttle_offset

__all__ = ["MavlinkController", "DEFAULT_CHANNELS", "euler_to_quaternion", "new_mavlink"]

#: PX4's fixed-wing HIL outputs: roll, pitch, yaw, throttle
DEFAULT_CHANNELS = {0: ("aileron", 1.0), 1: ("elevator", 1.0), 2: ("rudder", 1.0), 3: ("throttle", 1.0)}
_GAUSS_PER_NT = 1e-5
_G = 9.80665
_GPS_EVERY = 5


def new_mavlink(system: int = 1, component: int = 1):
    """A pymavlink MAVLink 2 encoder/parser (robust parsing: bad frames come back as bad data)."""
    try:
        from pymavlink.dialects.v20 import common
    except ImportError:
        raise InputError("needs pymavlink (pip install pymavlink)", field="--wire mavlink") from None
    mav = common.MAVLink(None, srcSystem=system, srcComponent=component)
    mav.robust_parsing = True
    return mav, common


def euler_to_quaternion(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    """3-2-1 Euler angles -> the body-to-NED quaternion (w, x, y, z)."""
    cr, sr = math.cos(phi / 2), math.sin(phi / 2)
    cp, sp = math.cos(theta / 2), math.sin(theta / 2)
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def _i16(x: float) -> int:
    return max(-32768, min(32767, int(round(x))))


class MavlinkController:
    """A controller whose commands are a MAVLink peer's ``HIL_ACTUATOR_CONTROLS``.

    Parameters
    ----------
    link : UdpLink or SerialLink
    failsafe_after_s : float
    failsafe_throttle : float, optional
    connect_timeout_s : float
    channels : mapping, optional
        ``{channel: (input, scale)}`` (default :data:`DEFAULT_CHANNELS`).
    answer_wait_s : float
        The longest wait for the actuator controls that answer this frame's HIL_SENSOR, s.
    hold_frames : int
        Frames without fresh controls before the hold is reported.
    allow_reconnect : bool
        Take a new peer's heartbeat once the link is lost (:class:`~uavtools.pil.bridge.PeerGuard`).
    """

    name = "mavlink"

    def __init__(self, link, failsafe_after_s: float = 0.5, failsafe_throttle: Optional[float] = None,
                 connect_timeout_s: float = 30.0, channels: Optional[Mapping[int, tuple]] = None,
                 answer_wait_s: float = 0.005, hold_frames: int = 3, allow_reconnect: bool = False):
        self.link = link
        self.answer_wait_s, self.failsafe_throttle = answer_wait_s, failsafe_throttle
        self.connect_timeout_s = connect_timeout_s
        self.channels = dict(DEFAULT_CHANNELS if channels is None else channels)
        self.mav, self.dialect = new_mavlink()
        self.stats = LinkStatistics()
        self.guard = PeerGuard(self.stats, allow_reconnect, link.stream)
        self.watch = LinkWatch(self.stats, failsafe_after_s, hold_frames, {
            "ok": "actuator controls received again",
            "hold": "no new actuator controls: holding the last ones",
            "failsafe": "failsafe: surfaces to trim, throttle to its safe value"})

    @property
    def states(self) -> list[int]:
        """The link state of every frame (:class:`~uavtools.pil.bridge.LinkWatch`)."""
        return self.watch.states

    def reset(self, config: ControllerConfig) -> None:
        self.config = config
        for channel, (name, _) in self.channels.items():
            if name not in config.input_names:
                raise InputError(f"{channel}={name}: {name!r} is not an input of "
                                 f"{config.aircraft}; its inputs: {', '.join(config.input_names)}",
                                 field="--mavlink-channels")
        self.index = {n: i for i, n in enumerate(config.sensor_names)}
        self.latest = {name: 0.0 for name, _ in self.channels.values()}
        self.frame, self.last_heartbeat = 0, -math.inf
        self.watch.reset()
        self.guard.reset()
        self.safe = {name: 0.0 for name, _ in self.channels.values()}
        if "throttle" in self.safe:
            self.safe["throttle"] = failsafe_throttle_offset(config, self.failsafe_throttle)
        deadline = time.perf_counter() + self.connect_timeout_s
        while time.perf_counter() < deadline:
            for msg, sender in self._receive():
                if self.guard.admit(sender, 0.0, msg.get_type() == "HEARTBEAT", False) and \
                        msg.get_type() == "HEARTBEAT":
                    if not self.link.stream:
                        self.link.peer = sender
                    return
            time.sleep(0.002)
        raise InputError(f"no MAVLink heartbeat on {self.link.address} within "
                         f"{self.connect_timeout_s:g} s", field="--link")

    def _receive(self):
        out = []
        for data, sender in self.link.receive():
            parser = self.mav if self.link.stream else self._datagram_parser()
            try:
                messages = parser.parse_buffer(data) or []
            except Exception:           # pymavlink raises on some malformed frames
                self.stats.rejected["mavlink"] = self.stats.rejected.get("mavlink", 0) + 1
                continue
            for m in messages:
                if m.get_type() == "BAD_DATA":
                    self.stats.rejected["mavlink"] = self.stats.rejected.get("mavlink", 0) + 1
                else:
                    out.append((m, sender))
            if parser is not self.mav and parser.buf_len() > 0:     # a datagram ending in a part frame
                self.stats.rejected["mavlink"] = self.stats.rejected.get("mavlink", 0) + 1
        return out

    def _datagram_parser(self):
        """A fresh parser (about 9 us): a datagram is whole, so junk in one cannot desynchronise the
        parsing of the next."""
        parser = self.dialect.MAVLink(None)
        parser.robust_parsing = True
        return parser

    def _send(self, message) -> None:
        self.link.send(message.pack(self.mav))

    def _inputs(self, controls) -> dict:
        out = {}
        for channel, (name, scale) in self.channels.items():
            low, high = self.config.input_ranges[name]
            value = float(controls[channel])
            if not math.isfinite(value):
                return {}
            if low >= 0.0:
                absolute = low + scale * value * (high - low)
            else:
                absolute = scale * value * max(abs(low), abs(high))
            out[name] = min(max(absolute, low), high) - self.config.trim_inputs.get(name, 0.0)
        return out

    def step(self, t: float, sensors, references):
        self.watch.frame_started(t)
        d = self.dialect
        usec = int(round(t * 1e6))
        s = sensors
        if t - self.last_heartbeat >= 1.0:
            self._send(self.mav.heartbeat_encode(d.MAV_TYPE_GENERIC, d.MAV_AUTOPILOT_INVALID, 0, 0,
                                                 d.MAV_STATE_ACTIVE))
            self.last_heartbeat = t
        late = self._drain(None, t)       # what arrived since the last frame answers an earlier one
        h = s["h"]
        self._send(self.mav.hil_sensor_encode(
            usec, s["ax"], s["ay"], s["az"], s["p"], s["q"], s["r"], s["hx"] * _GAUSS_PER_NT,
            s["hy"] * _GAUSS_PER_NT, s["hz"] * _GAUSS_PER_NT, s["Ps"] * 10.0, s["Pd"] * 10.0, h,
            15.0 - 0.0065 * h, 0x1FFF))
        q = euler_to_quaternion(s["phi"], s["theta"], s["psi"])
        lat, lon = int(round(math.degrees(s["lat"]) * 1e7)), int(round(math.degrees(s["lon"]) * 1e7))
        alt_mm = int(round(s["alt"] * 1000))
        self._send(self.mav.hil_state_quaternion_encode(
            usec, q, s["p"], s["q"], s["r"], lat, lon, alt_mm, _i16(s["vn"] * 100), _i16(s["ve"] * 100),
            _i16(s["vd"] * 100), max(0, min(65535, int(round(s["ias"] * 100)))),
            max(0, min(65535, int(round(s["ias"] * 100)))), _i16(s["ax"] / _G * 1000),
            _i16(s["ay"] / _G * 1000), _i16(s["az"] / _G * 1000)))
        if self.frame % _GPS_EVERY == 0:
            speed = math.hypot(s["vn"], s["ve"])
            cog = int(round(math.degrees(math.atan2(s["ve"], s["vn"])) * 100)) % 36000
            self._send(self.mav.hil_gps_encode(usec, 3, lat, lon, alt_mm, 100, 100,
                                               min(65535, int(round(speed * 100))), _i16(s["vn"] * 100),
                                               _i16(s["ve"] * 100), _i16(s["vd"] * 100), cog, 10))
        self.frame += 1
        self.stats.sent += 1
        sent = time.perf_counter()
        deadline = sent + self.answer_wait_s
        fresh = self._drain(sent, t)
        while not fresh and time.perf_counter() < deadline:
            time.sleep(0.0001)
            fresh = self._drain(sent, t)
        state = self.watch.advance(t, fresh, fresh or late)
        return dict(self.safe if state == "failsafe" else self.latest)

    def _drain(self, sent: Optional[float], t: float) -> bool:
        """Apply the controls that have arrived (``sent`` None: before this frame's sensors went
        out, so late); True if any did."""
        fresh = False
        for msg, sender in self._receive():
            if not self.guard.admit(sender, t, msg.get_type() == "HEARTBEAT", self.watch.state == "failsafe"):
                continue
            if msg.get_type() == "HIL_ACTUATOR_CONTROLS":
                inputs = self._inputs(msg.controls)
                if inputs:
                    self.latest, fresh = inputs, True
                    self.stats.answered += 1
                    if sent is None:
                        self.stats.late += 1
                    else:
                        self.stats.latencies.append(time.perf_counter() - sent)
                else:
                    self.stats.rejected["values"] = self.stats.rejected.get("values", 0) + 1
            elif msg.get_type() == "HEARTBEAT" and not self.link.stream:
                self.link.peer = sender
        return fresh

    def close(self) -> None:
        pass
