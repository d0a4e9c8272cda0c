"""The simulation's end of a PIL link: a controller (the protocol of
:mod:`uavtools.simulation.controller`) whose commands come from flight software over a link.

Every controller sample it sends the sensor packet (the 19 SIL sensors and the 12 references) and
applies the latest command packet received:

* **lock-step** (``paced=False``): it waits for the command that answers this very sensor packet
  (up to ``answer_timeout_s``), so the run is the SIL run of the same controller, bit for bit;
* **paced** (``paced=True``, with the runner paced to the wall clock): it waits at most
  ``answer_wait_s`` for that answer, then goes on with the latest command it has.

Faults: with no new command the last one is held (reported after ``hold_frames`` frames);
``failsafe_after_s`` of simulated time without a new command (from the start of the run, or from
the last command, in time or late) sets every command to its trim (perturbation 0) and the
throttle to ``failsafe_throttle`` (absolute; default its trim value); a new command ends it. A packet that does not decode is
dropped and counted by reason, never applied. Every change of state is an event of the report.

The session is bound to its peer (:class:`PeerGuard`): the address of the first hello. Packets
from any other address are dropped, counted (``packets_rejected["foreign"]``) and reported once per
sender as an event, so another process on the machine cannot take the run over. A flight software
that restarted (a new address) is picked up only with ``allow_reconnect``, and only once the link is
lost (the failsafe): its hello then moves the session to it, with an event.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict
from typing import Optional

import numpy as np

from ..errors import InputError
from ..sensors import SIL_SENSORS
from ..simulation.controller import SIL_REFERENCES, ControllerConfig
from . import packets as pk

__all__ = ["LinkController", "LinkStatistics", "LinkWatch", "PeerGuard", "failsafe_throttle_offset", "config_to_json",
           "config_from_json", "receive_packets", "LINK_STATES"]

#: link states, as logged in ``link_state``
LINK_STATES = {"ok": 0, "hold": 1, "failsafe": 2}


def config_to_json(config: ControllerConfig) -> str:
    """The controller configuration the flight software is reset with (the 19 SIL sensors)."""
    d = asdict(config)
    d["sensor_names"] = list(SIL_SENSORS)
    d["trim_sensors"] = {k: v for k, v in config.trim_sensors.items() if k in SIL_SENSORS}
    return json.dumps(d)


def config_from_json(text: str) -> ControllerConfig:
    """The inverse of :func:`config_to_json`."""
    d = json.loads(text)
    for key in ("input_names", "sensor_names", "command_names", "reference_names"):
        d[key] = tuple(d[key])
    d["input_ranges"] = {k: tuple(v) for k, v in d["input_ranges"].items()}
    return ControllerConfig(**d)


def receive_packets(link, framer: Optional[pk.StreamFramer], rejected: dict) -> list[tuple]:
    """Every packet waiting on ``link`` as ``(packet, sender, receive time)``; the ones that do not
    decode are counted in ``rejected`` by reason."""
    out = []
    for data, sender in link.receive():
        now = time.perf_counter()
        if framer is not None:
            for packet in framer.feed(data):
                out.append((packet, sender, now))
            for reason, n in framer.rejected.items():
                rejected[reason] = rejected.get(reason, 0) + n
            framer.rejected.clear()
            continue
        try:
            out.append((pk.decode(data), sender, now))
        except pk.PacketError as exc:
            rejected[exc.reason] = rejected.get(exc.reason, 0) + 1
    return out


class LinkStatistics:
    """What a PIL user needs to trust a run (all times in seconds)."""

    def __init__(self):
        self.sent = 0
        self.answered = 0
        self.late = 0
        self.out_of_order = 0
        self.duplicates = 0
        self.rejected: dict[str, int] = {}
        self.latencies: list[float] = []
        self.lateness: list[float] = []
        self.events: list[tuple[float, str]] = []

    def to_dict(self, frame_period_s: float) -> dict:
        lat = np.array(self.latencies) if self.latencies else np.array([np.nan])
        late = np.array(self.lateness) if self.lateness else np.array([0.0])
        return {"sensor_packets": self.sent, "commands_answered": self.answered,
                "commands_lost": max(0, self.sent - self.answered), "commands_late": self.late,
                "commands_out_of_order": self.out_of_order, "commands_duplicate": self.duplicates,
                "packets_rejected": dict(self.rejected),
                "latency_s": {"median": float(np.median(lat)), "p99": float(np.percentile(lat, 99)),
                              "max": float(np.max(lat))},
                "frame_lateness_s": {"p99": float(np.percentile(late, 99)), "max": float(np.max(late))},
                "frames_late": int(np.sum(late > frame_period_s)),
                "events": [{"t": t, "event": e} for t, e in self.events]}


def failsafe_throttle_offset(config: ControllerConfig, failsafe_throttle: Optional[float]) -> float:
    """The failsafe's throttle as a perturbation of the trim (``failsafe_throttle`` absolute, None:
    the trim value).

    Raises
    ------
    InputError
        If it is outside the throttle's range.
    """
    trim = config.trim_inputs.get("throttle", 0.0)
    safe = trim if failsafe_throttle is None else failsafe_throttle
    low, high = config.input_ranges.get("throttle", (-np.inf, np.inf))
    if not low <= safe <= high:
        raise InputError(f"{safe} is outside the throttle's range [{low:g}, {high:g}]", field="--failsafe-throttle")
    return safe - trim


class LinkWatch:
    """The link's state frame by frame, the same on both wires: the frame lateness, the hold and the
    failsafe timer (see the module notes), the events, and ``states`` (per frame: 0 its own answer
    in time, 1 a command held, 2 the failsafe).

    Parameters
    ----------
    stats : LinkStatistics
        Where the lateness and the events go.
    failsafe_after_s : float
    hold_frames : int
    messages : mapping
        The event text of each state (``ok hold failsafe``).
    """

    def __init__(self, stats: LinkStatistics, failsafe_after_s: float, hold_frames: int, messages):
        self.stats, self.failsafe_after_s, self.hold_frames = stats, failsafe_after_s, hold_frames
        self.messages = dict(messages)
        self.states: list[int] = []
        self.reset()

    def reset(self) -> None:
        self.state, self.misses, self.last_command_t, self.wall_start = "ok", 0, None, None

    def frame_started(self, t: float) -> None:
        """Record how late the frame of simulated time ``t`` started on the wall clock."""
        now = time.perf_counter()
        if self.wall_start is None:
            self.wall_start = now - t
        self.stats.lateness.append(max(0.0, now - self.wall_start - t))

    def advance(self, t: float, fresh: bool, new_command: bool) -> str:
        """The state after the frame at ``t``. Any new command (in time or late) restarts the
        failsafe timer, which starts with the run; only a frame with no new command counts as
        missed."""
        if self.last_command_t is None:
            self.last_command_t = t                  # the timer starts at the first frame
        if new_command:
            self.last_command_t, self.misses = t, 0
            self._set("ok", t)
        elif t - self.last_command_t < self.failsafe_after_s - 1e-9:
            self.misses += 1
            if self.misses >= self.hold_frames:
                self._set("hold", t)
        else:
            self._set("failsafe", t)
        self.states.append(0 if fresh else LINK_STATES["failsafe" if self.state == "failsafe" else "hold"])
        return self.state

    def _set(self, state: str, t: float) -> None:
        if state != self.state:
            self.stats.events.append((t, self.messages[state]))
            self.state = state


#: senders refused that are reported one by one (a flood from many ports is counted, not listed)
MAX_REPORTED_SENDERS = 10


class PeerGuard:
    """The one peer a PIL session listens to (the same on both wires).

    The first hello binds the session to its sender. Afterwards a packet from another sender is
    admitted only if it is a hello, ``allow_reconnect`` is set and the link is lost (the failsafe),
    which moves the session to the new sender; every other packet of another sender is refused:
    counted as ``foreign`` and reported once per sender. A stream link (a serial line) has one peer.

    Parameters
    ----------
    stats : LinkStatistics
    allow_reconnect : bool
    stream : bool
        The link is a point-to-point stream (every packet is the peer's).
    """

    def __init__(self, stats: "LinkStatistics", allow_reconnect: bool = False, stream: bool = False):
        self.stats, self.allow_reconnect, self.stream = stats, allow_reconnect, stream
        self.reset()

    def reset(self) -> None:
        self.peer, self._reported = None, set()

    def admit(self, sender, t: float, hello: bool, link_lost: bool) -> bool:
        """Whether a packet of ``sender`` (a hello or not) at simulated time ``t`` may be used."""
        if self.stream or sender == self.peer:
            return True
        if self.peer is None:
            if hello:
                self.peer = sender
            else:               # before any hello: nobody's session, dropped and counted
                self.stats.rejected["foreign"] = self.stats.rejected.get("foreign", 0) + 1
            return hello
        if hello and self.allow_reconnect and link_lost:
            self.stats.events.append((t, f"hello from {sender} after the link was lost: the session "
                                         f"moves to it from {self.peer} (allow_reconnect)"))
            self.peer = sender
            return True
        self.stats.rejected["foreign"] = self.stats.rejected.get("foreign", 0) + 1
        if sender not in self._reported and len(self._reported) <= MAX_REPORTED_SENDERS:
            self._reported.add(sender)
            if len(self._reported) > MAX_REPORTED_SENDERS:
                text = (f"refused packets from more senders than {MAX_REPORTED_SENDERS}: the others are "
                        "counted (foreign), not reported one by one")
            else:
                text = (f"refused packets from {sender}: the session is bound to {self.peer}"
                        + ("" if self.allow_reconnect else " (a restarted flight software is picked up after "
                           "the failsafe with --allow-reconnect)"))
            self.stats.events.append((t, text))
        return False


class LinkController:
    """A controller whose commands come from flight software over ``link`` (see the module notes).

    Parameters
    ----------
    link : UdpLink or SerialLink
        Opened with ``serve=True``.
    paced : bool
        Paced (wait at most ``answer_wait_s`` for an answer) or lock-step (wait for it).
    answer_wait_s : float
        Paced: the longest wait for the answer to this frame's sensor packet, s.
    answer_timeout_s : float
        Lock-step: the longest wait for an answer, s (then the frame goes on without one).
    connect_timeout_s : float
        How long :meth:`reset` waits for the flight software, s.
    failsafe_after_s : float
        Simulated time without a fresh command before the failsafe, s.
    failsafe_throttle : float, optional
        The throttle (absolute) of the failsafe; default its trim value.
    hold_frames : int
        Frames without a fresh command before the hold is reported (the last command is held
        from the first).
    allow_reconnect : bool
        Pick up a flight software that says hello from a new address once the link is lost
        (:class:`PeerGuard`); otherwise the session stays with its first peer.
    """

    name = "pil"

    def __init__(self, link, paced: bool = False, answer_wait_s: float = 0.005,
                 answer_timeout_s: float = 2.0, connect_timeout_s: float = 30.0,
                 failsafe_after_s: float = 0.5, failsafe_throttle: Optional[float] = None,
                 hold_frames: int = 3, allow_reconnect: bool = False):
        self.link, self.paced = link, paced
        self.answer_wait_s, self.answer_timeout_s = answer_wait_s, answer_timeout_s
        self.connect_timeout_s, self.failsafe_throttle = connect_timeout_s, failsafe_throttle
        self.framer = pk.StreamFramer() if link.stream else None
        self.stats = LinkStatistics()
        self.guard = PeerGuard(self.stats, allow_reconnect, link.stream)
        self.watch = LinkWatch(self.stats, failsafe_after_s, hold_frames, {
            "ok": "commands received again", "hold": "no new command: holding the last one",
            "failsafe": f"no new command for {failsafe_after_s:g} s: failsafe (surfaces to trim, "
                        "throttle to its safe value)"})

    @property
    def states(self) -> list[int]:
        """The link state of every frame (:class:`LinkWatch`)."""
        return self.watch.states

    # --- set-up ---------------------------------------------------------------------------------------
    def reset(self, config: ControllerConfig) -> None:
        self.config = config
        self.commands_order = tuple(config.command_names)
        self.n_commands = len(self.commands_order)
        self.config_text = config_to_json(config)
        self.config_sequence = 0
        self.sequence, self.sent_at = 0, {}
        self.latest = [0.0] * self.n_commands
        self.latest_ack, self.new_command = 0, False
        self.watch.reset()
        self.guard.reset()
        self.failsafe = [0.0] * self.n_commands
        if "throttle" in self.commands_order:
            self.failsafe[self.commands_order.index("throttle")] = failsafe_throttle_offset(
                config, self.failsafe_throttle)
        deadline = time.perf_counter() + self.connect_timeout_s
        configured = False
        while time.perf_counter() < deadline and not configured:
            hello = None
            for packet, sender, _ in receive_packets(self.link, self.framer, self.stats.rejected):
                if not self.guard.admit(sender, 0.0, packet.kind == pk.HELLO and packet.ack == 0, False):
                    continue
                if packet.kind == pk.HELLO and packet.ack == 0:
                    hello = sender                 # several may wait: one configuration for them
                elif packet.kind == pk.HELLO and packet.ack == self.config_sequence and self.config_sequence:
                    configured = True
            if hello is not None and not configured:
                self._configure(hello)
            if not configured:
                time.sleep(0.002)
        if not configured:
            raise InputError(f"no flight software answered on {self.link.address} within "
                             f"{self.connect_timeout_s:g} s (start 'uavtools flightcode --link "
                             f"{self.link.address}')", field="--link")

    def _configure(self, sender) -> None:
        if not self.link.stream:
            self.link.peer = sender
        self.config_sequence += 1
        self.link.send(pk.encode(pk.CONFIG, self.config_sequence, text=self.config_text))

    # --- one sample -----------------------------------------------------------------------------------
    def step_vector(self, t: float, sensors, references):
        self.watch.frame_started(t)
        self.sequence += 1
        seq = self.sequence
        values = [sensors[i] for i in self._sensor_columns] + list(references)
        self.link.send(pk.encode(pk.SENSORS, seq, t, values))
        self.sent_at[seq] = time.perf_counter()
        self.stats.sent += 1
        wait = self.answer_wait_s if self.paced else self.answer_timeout_s
        deadline = time.perf_counter() + wait
        self.new_command = False
        fresh = self._drain(seq, t)
        while not fresh and time.perf_counter() < deadline:
            time.sleep(0.0001 if self.paced else 0.00002)
            fresh = self._drain(seq, t)
        for old in [k for k in self.sent_at if k < seq - 1000]:
            del self.sent_at[old]
        state = self.watch.advance(t, fresh, self.new_command)
        return self.failsafe if state == "failsafe" else self.latest

    def _drain(self, seq: int, t: float) -> bool:
        """Apply what has arrived; True when the answer to sensor packet ``seq`` is among it."""
        fresh = False
        for packet, sender, received in receive_packets(self.link, self.framer, self.stats.rejected):
            if not self.guard.admit(sender, t, packet.kind == pk.HELLO and packet.ack == 0,
                                    self.watch.state == "failsafe"):
                continue
            if packet.kind == pk.HELLO:
                if packet.ack == 0:               # flight software (re)started: configure it
                    self._configure(sender)
                    self.stats.events.append((t, f"flight software said hello from {sender}: configured"))
                continue
            if packet.kind != pk.COMMANDS:
                continue
            if len(packet.values) != self.n_commands:
                self.stats.rejected["count"] = self.stats.rejected.get("count", 0) + 1
                continue
            if packet.ack <= self.latest_ack:
                if packet.ack == self.latest_ack:
                    self.stats.duplicates += 1
                else:
                    self.stats.out_of_order += 1
                continue
            if packet.ack not in self.sent_at:
                self.stats.rejected["ack"] = self.stats.rejected.get("ack", 0) + 1
                continue
            self.latest_ack = packet.ack
            self.latest = list(packet.values)
            self.new_command = True
            self.stats.answered += 1
            self.stats.latencies.append(received - self.sent_at[packet.ack])
            if packet.ack == seq:
                fresh = True
            else:
                self.stats.late += 1
        return fresh

    def step(self, t, sensors, references):
        vector = self.step_vector(t, [sensors[n] for n in self.config.sensor_names],
                                  [references[n] for n in self.config.reference_names])
        return dict(zip(self.commands_order, vector))

    @property
    def _sensor_columns(self):
        cols = getattr(self, "_columns", None)
        if cols is None:
            names = list(self.config.sensor_names)
            cols = self._columns = [names.index(n) for n in SIL_SENSORS]
        return cols

    def close(self) -> None:
        """Tell the flight software the run is over (best effort)."""
        try:
            self.link.send(pk.encode(pk.BYE, getattr(self, "sequence", 0) + 1))
        except OSError:
            pass


assert len(SIL_SENSORS) == 19 and len(SIL_REFERENCES) == 12
