""":func:`run_pil`: the plant paced to the wall clock (or in lock-step), flight software on a link."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Optional

import numpy as np

from ..errors import InputError
from ..fdm.plant import plant_for
from ..simulation import SimulationLog, simulate
from ..simulation.settings import RunSettings, SimulationError, merged_settings
from ..trimming import TrimResult, trim
from . import packets as pk
from .bridge import LinkController
from .links import LinkAddress, open_link, parse_link

#: bytes of a sensor packet (19 sensors and 12 references)
SENSOR_PACKET_BYTES = pk.HEADER_BYTES + 8 * 31 + 2

__all__ = ["run_pil", "PilResult", "PIL_SETTINGS"]

#: run_pil's own defaults: a 60 s run, the rest as simulate's
PIL_SETTINGS = RunSettings(duration=60.0)
#: what run_pil takes besides the run settings (RunSettings fields)
PIL_PARAMETERS = ("aircraft", "link", "wire", "target", "references", "paced", "failsafe_after_s",
                  "failsafe_throttle", "connect_timeout_s", "answer_wait_s", "mavlink_channels", "root",
                  "allow_reconnect", "settings")


@dataclass
class PilResult:
    """A PIL run: the trim, the log (with ``link_state`` per frame: 0 a fresh command, 1 the last
    one held, 2 the failsafe) and the link's statistics (:meth:`LinkStatistics.to_dict`).

    Attributes
    ----------
    trim : TrimResult
        The point the run started from.
    log : SimulationLog
        The run, with ``link_state`` per frame.
    link : dict
        The link's statistics.
    wire : str
        ``umn`` or ``mavlink``.
    paced : bool
        Whether the run was paced to the wall clock (False: lock-step).
    """

    trim: TrimResult
    log: SimulationLog
    link: dict
    wire: str
    paced: bool

    def to_dict(self) -> dict:
        return {"aircraft": self.trim.aircraft, "wire": self.wire, "paced": self.paced,
                "status": self.log.status, "message": self.log.message, "frames": len(self.log),
                "link": self.link}


def run_pil(aircraft="UltraStick25e", link="udp:127.0.0.1:5600", *, wire: str = "umn",
            target: Optional[Mapping] = None, references=None, paced: bool = True,
            failsafe_after_s: float = 0.5, failsafe_throttle: Optional[float] = None,
            connect_timeout_s: float = 30.0, answer_wait_s: float = 0.005, mavlink_channels=None,
            root=None, allow_reconnect: bool = False, settings: Optional[RunSettings] = None,
            **options) -> PilResult:
    """Trim, then fly with the flight software on ``link`` closing the loop.

    Parameters
    ----------
    aircraft : str or Plant
    link : str or LinkAddress
        ``udp:HOST:PORT`` (bound here; default loopback) or ``serial:DEVICE:BAUD``.
    wire : {"umn", "mavlink"}
        The UMN-style packet (:mod:`uavtools.pil.packets`) or MAVLink 2 HIL (:mod:`uavtools.pil.mavlink`).
    target : mapping, optional
        Trim target (default straight and level at the initial speed).
    references : Signal or mapping, optional
        Reference commands sent to the flight software (default: UMN phi steps; UMN wire only).
    paced : bool
        Paced to the wall clock (True: the run's ``pace`` is 1, real time), or lock-step: every
        frame waits for the answer to its sensor packet, which gives the SIL run of the same
        controller (UMN wire only).
    failsafe_after_s : float
        Simulated time without a fresh command before the failsafe, s.
    failsafe_throttle : float, optional
        Failsafe throttle (absolute; default its trim value).
    connect_timeout_s : float
        How long to wait for the flight software, s.
    answer_wait_s : float
        Paced: the longest wait for this frame's answer, s.
    mavlink_channels : mapping, optional
        MAVLink: ``{channel: (input, scale)}`` (default :data:`uavtools.pil.mavlink.DEFAULT_CHANNELS`).
    root : str or pathlib.Path, optional
        JSBSim root when ``aircraft`` is a name.
    allow_reconnect : bool
        Pick up flight software that restarted (a hello or heartbeat from a new address), once the
        link is lost; without it the session stays bound to its first peer and every other
        sender's packets are refused (:class:`~uavtools.pil.bridge.PeerGuard`).
    settings : RunSettings, optional
        How the run flies (default :data:`PIL_SETTINGS`: 60 s at 50 Hz; the sensor packet goes out
        every frame; JSBSim at the smallest whole multiple of the frame rate of at least 100 Hz).
        Its ``pace`` must be None: ``paced`` sets it.
    **options : RunSettings fields
        Fields of :class:`~uavtools.simulation.settings.RunSettings` (``duration``, ``env``,
        ``seed``, ``frame_rate``, ``jsbsim_rate``, ``sensor_delay_frames`` (the SIL sensor delay the
        run adds before the link), ...), each replacing that field of ``settings``.

    Returns
    -------
    PilResult
    """
    from ..control.references import umn_phi_steps
    settings = merged_settings(settings, options, default=PIL_SETTINGS, caller="run_pil",
                               parameters=PIL_PARAMETERS)
    if settings.pace is not None:
        raise SimulationError(f"run_pil sets the pace from paced (real time, or lock-step with "
                              f"none); leave the settings' pace None, not {settings.pace:g}", field="pace")
    address = link if isinstance(link, LinkAddress) else parse_link(link)
    if wire not in ("umn", "mavlink"):
        raise InputError(f"umn or mavlink, not {wire!r}", field="--wire")
    if wire == "mavlink" and not paced:
        raise InputError("the MAVLink HIL protocol has no lock-step; use the UMN wire", field="--lockstep")
    frame_rate = settings.frame_rate
    plant = plant_for(aircraft, root)
    result = trim(plant, dict(target or {}))
    if address.kind == "serial" and paced:
        carried = address.baud / (10.0 * SENSOR_PACKET_BYTES)
        if carried < frame_rate:
            raise InputError(f"a serial line at {address.baud} baud carries {carried:.0f} sensor "
                             f"packets ({SENSOR_PACKET_BYTES} bytes) a second, fewer than the {frame_rate:g} Hz "
                             "frame rate; raise the baud rate or lower --frame-rate", field="--link")
    channel = open_link(address, serve=True)
    try:
        if wire == "umn":
            controller = LinkController(channel, paced=paced, failsafe_after_s=failsafe_after_s,
                                        failsafe_throttle=failsafe_throttle,
                                        connect_timeout_s=connect_timeout_s, answer_wait_s=answer_wait_s,
                                        allow_reconnect=allow_reconnect)
        else:
            from .mavlink import MavlinkController
            controller = MavlinkController(channel, failsafe_after_s=failsafe_after_s,
                                           failsafe_throttle=failsafe_throttle,
                                           connect_timeout_s=connect_timeout_s, channels=mavlink_channels,
                                           answer_wait_s=answer_wait_s, allow_reconnect=allow_reconnect)
        try:
            log = simulate(trim=result, plant=plant, controller=controller,
                           references=umn_phi_steps() if references is None else references,
                           settings=settings, pace=1.0 if paced else None)
        finally:
            controller.close()              # bye, also when the run fails or is interrupted
    finally:
        channel.close()
    states = np.array(controller.states[:len(log)], dtype=float)
    if len(states) < len(log):
        states = np.concatenate([states, np.full(len(log) - len(states), np.nan)])
    log.signals["link_state"] = states
    log.units["link_state"] = "1"
    log.descriptions["link_state"] = "PIL link: 0 a fresh command this frame, 1 the last one held, 2 failsafe"
    return PilResult(result, log, controller.stats.to_dict(1.0 / frame_rate), wire, paced)
