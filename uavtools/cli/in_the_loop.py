"""The flight-software commands: ``sil`` (a control law flies the aircraft in this process),
``pil`` (the plant in real time, the flight software on a link) and ``flightcode`` (a SIL
controller served as that flight software, or built as a board program)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Sequence

from ..errors import InputError, UavtoolsError
from .options import (
    add_environment_options,
    add_json_option,
    add_plant_options,
    add_target_options,
    environment_from,
    plant_from,
    positive_time_type,
    print_json,
    quantity_type,
    run_exit_status,
    target_from,
    trim_error_exits,
    whole_type,
)
from .table import Command

__all__ = ["commands"]

_CONTROLLER_HELP = ("baseline, heading, lqr (Python), baseline-c, heading-c, lqr-c (C), autopilot (heading, "
                    "altitude and airspeed hold at the trim; psi, h and ias references select), a registered "
                    "controller, or with --allow-code a .so path or package.module:Class (default baseline)")


def _in_child(function, args, kwargs, what: str):
    """``function(*args, **kwargs)`` in a forked child process; its result, its UavtoolsError as
    this process's, or one InputError line if the child died (a signal from user code)."""
    import multiprocessing
    import signal as signals
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)

    def child():
        import faulthandler
        faulthandler.disable()              # the parent's one line says it, not a stack dump
        try:
            send.send(("ok", function(*args, **kwargs)))
        except UavtoolsError as exc:
            send.send(("error", exc))
        except BaseException as exc:        # user code's own exception: one line in the parent
            send.send(("error", InputError(f"{type(exc).__name__}: {exc}", field=what)))
    process = context.Process(target=child, daemon=True)
    process.start()
    send.close()
    try:
        outcome = receive.recv()
    except EOFError:
        outcome = None
    process.join()
    if outcome is None:
        code = process.exitcode
        how = (f"signal {signals.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}")
        raise InputError(f"{what} crashed the run ({how}); nothing was written")
    kind, value = outcome
    if kind == "error":
        raise value
    return value


def _add_sil_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--controller", default="baseline", help=_CONTROLLER_HELP)
    p.add_argument("--allow-code", action="store_true",
                   help="let --controller load a library or import a Python module (it runs in a child "
                        "process: a crash in it is reported in one line)")
    p.add_argument("--reference", action="append", default=[], metavar="SPEC",
                   help="reference command (repeatable): NAME=step:AMPLITUDE@START, "
                        "NAME=doublet:AMPLITUDE@START:DURATION (NAME phi, theta, psi, h, ias, ...; "
                        "e.g. phi=step:10deg@1), or umn-phi-steps (the default), doublet-phi-theta")
    p.add_argument("--time", "--duration", dest="time", type=positive_time_type("--time"), default=60.0,
                   help="simulated time, s (default 60)")
    p.add_argument("--controller-rate", type=quantity_type("--controller-rate", "1", False, 0.0, 1e5, True),
                   default=None, help="controller rate, Hz (default the 50 Hz frame rate; 50 must be "
                                      "a whole multiple of it, e.g. 25)")
    p.add_argument("--sensor-delay", type=whole_type("--sensor-delay", 0, 1000), default=2,
                   help="sensor delay in controller samples (UMN: 2)")
    p.add_argument("--seed", type=whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers")
    add_environment_options(p)
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    p.add_argument("--npz", type=Path, help="write the log as NPZ")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write sil_tracking.png and sil_surfaces.png")
    add_json_option(p)


def _cmd_sil(args) -> int:
    from ..control.references import combine, parse_reference
    from ..control.sil import loads_code, run_sil
    plant = plant_from(args)
    references = combine(parse_reference(text) for text in args.reference) if args.reference else None
    run = dict(target=target_from(args, plant), references=references, duration=args.time,
               env=environment_from(args), seed=args.seed, controller_rate=args.controller_rate,
               sensor_delay_frames=args.sensor_delay, allow_code=args.allow_code)
    with trim_error_exits():
        if args.allow_code and loads_code(args.controller):
            # a user library or module: in a child process, so that a crash in it is one line here
            result = _in_child(run_sil, (plant, args.controller), run, f"controller {args.controller!r}")
        else:
            result = run_sil(plant, args.controller, **run)
    log = result.log
    if args.csv:
        log.save_csv(args.csv)
    if args.npz:
        log.save_npz(args.npz)
    if args.plot:
        result.write_plots(args.plot)
    if args.json:
        print_json(result.to_dict())
    else:
        print(f"{result.trim.aircraft} with {result.controller}: {log.status} {log.message} "
              f"({len(log)} frames, {len(log) / log.metadata['frame_rate_hz']:g} s)")
        print(f"  {'loop':<6} {'rms error':>10} {'max error':>10} {'rise s':>8} {'overshoot %':>12} {'settling s':>11}")
        for loop, m in result.metrics.items():
            scale = 180 / math.pi if loop in ("phi", "theta", "psi") else 1.0
            step = m["step"] or {}

            def show(v, fmt):
                return format(v, fmt) if v is not None else "-"
            print(f"  {loop:<6} {m['rms_error'] * scale:>10.4g} {m['max_error'] * scale:>10.4g} "
                  f"{show(step.get('rise_time_s'), '8.3f'):>8} {show(step.get('overshoot_pct'), '12.2f'):>12} "
                  f"{show(step.get('settling_time_s'), '11.3f'):>11}")
        print("  (angles in deg, h in m, ias in m/s; step metrics of each loop's first step)")
    return run_exit_status(log)


def _mavlink_channels(text):
    """``--mavlink-channels 0=aileron,1=elevator:-1,...`` -> {channel: (input, scale)}."""
    if text is None:
        return None
    out = {}
    for item in text.split(","):
        channel, sep, rest = item.partition("=")
        name, _, scale = rest.partition(":")
        try:
            index, factor = int(channel), float(scale) if scale else 1.0
        except ValueError:
            index, factor = -1, 0.0
        if not sep or not name or not 0 <= index < 16 or not math.isfinite(factor):
            raise InputError(f"{item!r}: give CHANNEL=INPUT[:SCALE] with a channel "
                             "0..15, e.g. 0=aileron,1=elevator,2=rudder,3=throttle", field="--mavlink-channels")
        out[index] = (name, factor)
    return out


def _add_pil_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--link", default="udp:127.0.0.1:5600",
                   help="udp:HOST:PORT (bound here; default udp:127.0.0.1:5600, the loopback) or "
                        "serial:DEVICE:BAUD")
    p.add_argument("--wire", choices=("umn", "mavlink"), default="umn", help="wire format (default umn)")
    p.add_argument("--lockstep", action="store_true", help="not paced: every frame waits for its answer "
                   "(the SIL run, bit for bit; UMN wire)")
    p.add_argument("--time", "--duration", dest="time", type=positive_time_type("--time"), default=60.0,
                   help="simulated time, s (default 60)")
    p.add_argument("--frame-rate", type=quantity_type("--frame-rate", "1", False, 0.0, 1000.0, True),
                   default=50.0, help="frames (sensor packets) per second (default 50)")
    p.add_argument("--reference", action="append", default=[], metavar="SPEC",
                   help="reference command sent to the flight code (as for 'sil'; default umn-phi-steps)")
    p.add_argument("--sensor-delay", type=whole_type("--sensor-delay", 0, 1000), default=2,
                   help="sensor delay before the link, frames (UMN: 2)")
    p.add_argument("--failsafe-after", type=quantity_type("--failsafe-after", "s", False, 0.0, 3600.0, True),
                   default=0.5, help="time without a fresh command before the failsafe, s (default 0.5)")
    p.add_argument("--failsafe-throttle", type=quantity_type("--failsafe-throttle", "1", False, 0.0, 1.0),
                   default=None, help="failsafe throttle, 0..1 (default its trim value)")
    p.add_argument("--connect-timeout", type=quantity_type("--connect-timeout", "s", False, 0.0, 3600.0, True),
                   default=30.0, help="how long to wait for the flight software, s (default 30)")
    p.add_argument("--mavlink-channels", default=None, metavar="MAP",
                   help="MAVLink HIL_ACTUATOR_CONTROLS channel -> input: CHANNEL=INPUT[:SCALE],... "
                        "(default 0=aileron,1=elevator,2=rudder,3=throttle)")
    p.add_argument("--allow-reconnect", action="store_true",
                   help="pick up flight software that restarted (a hello from a new address) once the "
                        "link is lost (failsafe); without it the run stays bound to its first peer and "
                        "refuses every other sender")
    p.add_argument("--seed", type=whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers")
    add_environment_options(p)
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    add_json_option(p)


def _cmd_pil(args) -> int:
    from ..control.references import combine, parse_reference
    from ..pil import parse_link, run_pil
    parse_link(args.link)                       # a bad --link fails before the trim
    plant = plant_from(args)
    references = combine(parse_reference(text) for text in args.reference) if args.reference else None
    if not args.json:
        peer = (f"e.g. 'uavtools flightcode --link {args.link}'" if args.wire == "umn"
                else "a MAVLink 2 HIL flight stack: its heartbeat")
        print(f"waiting for the flight software on {args.link} ({peer})", file=sys.stderr)
    with trim_error_exits():
        result = run_pil(plant, args.link, wire=args.wire, target=target_from(args, plant),
                         references=references, duration=args.time, env=environment_from(args), seed=args.seed,
                         frame_rate=args.frame_rate, paced=not args.lockstep,
                         sensor_delay_frames=args.sensor_delay, failsafe_after_s=args.failsafe_after,
                         failsafe_throttle=args.failsafe_throttle, connect_timeout_s=args.connect_timeout,
                         mavlink_channels=_mavlink_channels(args.mavlink_channels),
                         allow_reconnect=args.allow_reconnect)
    if args.csv:
        result.log.save_csv(args.csv)
    if args.json:
        print_json(result.to_dict())
    else:
        link = result.link
        print(f"{result.trim.aircraft} PIL over {args.link} ({result.wire}, "
              f"{'paced' if result.paced else 'lock-step'}): {result.log.status} {result.log.message} "
              f"({len(result.log)} frames)")
        print(f"  sensor packets {link['sensor_packets']}, commands answered {link['commands_answered']}, "
              f"lost {link['commands_lost']}, late {link['commands_late']}, out of order "
              f"{link['commands_out_of_order']}, rejected {sum(link['packets_rejected'].values())}")
        lat, late = link["latency_s"], link["frame_lateness_s"]
        print(f"  loop latency ms: median {lat['median'] * 1e3:.3f}, p99 {lat['p99'] * 1e3:.3f}, max "
              f"{lat['max'] * 1e3:.3f}; frame lateness ms: p99 {late['p99'] * 1e3:.3f}, max "
              f"{late['max'] * 1e3:.3f}; frames late {link['frames_late']}")
        for e in link["events"]:
            print(f"  t = {e['t']:8.3f} s  {e['event']}")
    return run_exit_status(result.log)


def _add_flightcode_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("--link", default="udp:127.0.0.1:5600",
                   help="the simulation's link: udp:HOST:PORT or serial:DEVICE:BAUD (default udp:127.0.0.1:5600)")
    p.add_argument("--controller", default="baseline", help=_CONTROLLER_HELP)
    p.add_argument("--allow-code", action="store_true",
                   help="let --controller load a library or import a Python module")
    p.add_argument("--idle-timeout", type=quantity_type("--idle-timeout", "s", False, 0.0, 1e6, True),
                   default=10.0, help="stop after this long without a packet, s (default 10)")
    p.add_argument("--build-board", type=Path, default=None, metavar="DIR",
                   help="build the C law (--controller baseline-c, heading-c, lqr-c) as a standalone "
                        "program that speaks the UMN-style packet over UDP, as a flight board would, into DIR")
    p.add_argument("--aircraft", default="UltraStick25e", help="--build-board: whose gains (default UltraStick25e)")
    add_json_option(p)


def _cmd_flightcode(args) -> int:
    from ..control.sil import controller_from
    from ..pil.flightcode import serve_flightcode
    from ..pil.links import parse_link
    address = parse_link(args.link)
    if args.build_board is not None:
        from ..control.cbuild import board_program
        law = args.controller[:-2] if args.controller.endswith("-c") else args.controller
        if address.kind != "udp" or ":" in address.host:
            raise InputError("the board program speaks UDP over IPv4; give --link "
                             "udp:HOST:PORT with an IPv4 host", field="--build-board")
        program, parameters = board_program(law, args.build_board, args.aircraft)
        run = [str(program), address.host, str(address.port), str(parameters)]
        if args.json:
            print_json({"program": str(program), "parameters": str(parameters), "run": run})
        else:
            print(f"built {program} with the {args.aircraft} gains in {parameters}; run it:\n  {' '.join(run)}")
        return 0
    controller = controller_from(args.controller, allow_code=args.allow_code)
    if not args.json:
        print(f"flight code {args.controller} on {address}: waiting for the simulation", file=sys.stderr)
    report = serve_flightcode(address, controller, idle_timeout_s=args.idle_timeout, on_configured=lambda c: print(
        f"flight code {args.controller}: configured by the simulation ({c.aircraft}, {1.0 / c.frame_period_s:g} Hz)",
        file=sys.stderr, flush=True))
    if args.json:
        print_json(dict(report))
    else:
        print(f"flight code {args.controller}: {report['configs']} run(s), {report['answered']} sensor "
              f"packets answered, rejected {report['rejected'] or 'none'}; stopped: {report['reason']}")
    return 0


def commands() -> tuple[Command, ...]:
    """The ``sil``, ``pil`` and ``flightcode`` commands."""
    return (
        Command("sil", "software in the loop: a flight-control law flies the aircraft", _add_sil_arguments,
                _cmd_sil,
                description="Trim, then fly with a controller in the loop (UMN SIL_Sim): the UMN baseline, "
                            "heading or LQR law in Python or C, a controller library (.so, the C ABI of "
                            "uavtools_controller.h) or package.module:Class. Prints the tracking metrics; "
                            "writes the log and plots.",
                field_options={"duration": "--time", "controller_rate": "--controller-rate",
                               "env.gust": "--gust-start", "references": "--reference", "tolerance": "--tolerance"}),
        Command("pil", "processor in the loop: the plant in real time, flight software on a link",
                _add_pil_arguments, _cmd_pil,
                description="Trim, then fly paced to the wall clock, sending the sensor packet every frame "
                            "over the link and applying the latest command packet (UMN-style packet or "
                            "MAVLink 2 HIL). Reports jitter, latency and packet loss.",
                field_options={"duration": "--time", "env.gust": "--gust-start", "references": "--reference"}),
        Command("flightcode", "run a SIL controller as external flight software on a PIL link",
                _add_flightcode_arguments, _cmd_flightcode),
    )
