"""The flight computer's end of a PIL link: any SIL controller as external flight software.

It says hello until the simulation sends the configuration, resets the controller with it, then
answers every sensor packet with a command packet (``ack`` = the sensor packet's sequence). A bye
packet, ``idle_timeout_s`` without packets, or ``max_packets`` ends it; a new configuration resets
the controller again (a new run); after ``reconnect_after_s`` without a packet it says hello again,
so a simulation started later finds it.
"""

from __future__ import annotations

import time
from typing import Optional

from ..sensors import SIL_SENSORS
from ..simulation.controller import SIL_REFERENCES
from . import packets as pk
from .bridge import config_from_json, receive_packets
from .links import LinkAddress, open_link, same_address

__all__ = ["serve_flightcode", "FlightcodeReport"]


class FlightcodeReport(dict):
    """What a flight-code session did: ``configs``, ``answered``, ``rejected``, ``reason``."""


def serve_flightcode(address: LinkAddress, controller, *, idle_timeout_s: float = 10.0,
                     hello_period_s: float = 0.1, max_packets: Optional[int] = None,
                     reconnect_after_s: float = 1.0, on_configured=None) -> FlightcodeReport:
    """Run ``controller`` as the flight software on the link at ``address``.

    Parameters
    ----------
    address : LinkAddress
        The simulation's link (``uavtools pil --link``).
    controller : controller object
        With ``reset(config)`` and ``step`` or ``step_vector`` (:func:`uavtools.control.sil.controller_from`).
    idle_timeout_s : float
        Stop after this long without a packet, s.
    hello_period_s : float
        Time between hellos while waiting for the configuration, s.
    max_packets : int, optional
        Stop after answering this many sensor packets.
    reconnect_after_s : float
        After this long without a packet, say hello again (a new simulation may start), s.
    on_configured : callable, optional
        Called with the configuration each time the simulation configures the controller.

    Packets from any other sender than the simulation's address (UDP) are dropped and counted
    (``rejected["foreign"]``); a configuration that does not decode is dropped and counted
    (``rejected["config"]``), never applied.

    Returns
    -------
    FlightcodeReport
    """
    link = open_link(address, serve=False)
    framer = pk.StreamFramer() if link.stream else None
    report = FlightcodeReport(configs=0, answered=0, rejected={}, reason="")
    config, last_packet, last_hello = None, time.perf_counter(), 0.0
    n_sensors, n_references = len(SIL_SENSORS), len(SIL_REFERENCES)
    vector = callable(getattr(controller, "step_vector", None))
    sequence = 0
    try:
        while True:
            now = time.perf_counter()
            if config is None and now - last_hello >= hello_period_s:
                link.send(pk.encode(pk.HELLO, 0))
                last_hello = now
            incoming = receive_packets(link, framer, report["rejected"])
            if not incoming:
                if now - last_packet > idle_timeout_s:
                    report["reason"] = f"no packet for {idle_timeout_s:g} s"
                    return report
                if config is not None and now - last_packet > reconnect_after_s:
                    config = None             # the simulation went quiet: say hello to the next one
                time.sleep(0.00005)
                continue
            for packet, sender, _ in incoming:
                if not link.stream and not same_address(sender, link.peer):
                    report["rejected"]["foreign"] = report["rejected"].get("foreign", 0) + 1
                    continue
                last_packet = now
                if packet.kind == pk.CONFIG:
                    try:
                        new_config = config_from_json(packet.text)
                        controller.reset(new_config)
                    except Exception:     # untrusted text: any failure to decode or apply it is a reject
                        report["rejected"]["config"] = report["rejected"].get("config", 0) + 1
                        continue
                    config = new_config
                    report["configs"] += 1
                    link.send(pk.encode(pk.HELLO, 0, ack=packet.sequence))
                    if on_configured is not None:
                        on_configured(config)
                elif packet.kind == pk.BYE:
                    report["reason"] = "the simulation said bye"
                    return report
                elif packet.kind == pk.SENSORS and config is not None:
                    if len(packet.values) != n_sensors + n_references:
                        report["rejected"]["count"] = report["rejected"].get("count", 0) + 1
                        continue
                    sensors = packet.values[:n_sensors]
                    references = packet.values[n_sensors:]
                    if vector:
                        commands = [float(c) for c in controller.step_vector(packet.time_s, sensors, references)]
                    else:
                        out = controller.step(packet.time_s, dict(zip(SIL_SENSORS, sensors)),
                                              dict(zip(SIL_REFERENCES, references)))
                        commands = [float(out.get(n, 0.0)) for n in config.command_names]
                    sequence += 1
                    link.send(pk.encode(pk.COMMANDS, sequence, packet.time_s, commands, ack=packet.sequence))
                    report["answered"] += 1
                    if max_packets is not None and report["answered"] >= max_packets:
                        report["reason"] = f"answered {max_packets} packets"
                        return report
    finally:
        link.close()
