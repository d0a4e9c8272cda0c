"""The ``navaids`` command (ILS, VOR and DME signals at one position) and the ``approach`` command (an
ILS approach flown by the autopilot)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Sequence

from ..errors import InputError
from ..quantities import parse_quantity
from .options import add_json_option, print_json
from .table import Command

__all__ = ["commands"]


def _values(option: str, text: str, units: Sequence[str], names: Sequence[str]) -> list[float]:
    """``A,B,C``: each a number in its unit or with a unit of its dimension."""
    parts = [p.strip() for p in str(text).split(",")]
    if len(parts) != len(units):
        raise InputError(f"must be {','.join(names)} ({len(units)} values separated by commas), not {text!r}",
                         field=option)
    return [parse_quantity(part, unit, f"{option} {name}") for part, unit, name in zip(parts, units, names)]


def _add_runway_options(p: argparse.ArgumentParser, required: bool, default_text: str = "") -> None:
    """``--runway``, ``--glide-path`` and ``--localizer-distance``."""
    p.add_argument("--runway", required=required, default=None, metavar="LAT,LON,HDG,ELEV",
                   help="the threshold (latitude, longitude, rad or deg), the landing heading (true) "
                        f"and its height (m), e.g. 52.36deg,4.71deg,60deg,-3m{default_text}")
    p.add_argument("--glide-path", default="3deg", metavar="ANGLE", help="glide path angle (default 3deg)")
    p.add_argument("--localizer-distance", default="3300m", metavar="M",
                   help="localizer antenna beyond the threshold (default 3300 m)")


def _add_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    _add_runway_options(p, True)
    p.add_argument("--vor", default=None, metavar="LAT,LON,ELEV", help="a VOR (with a DME) to read too")
    p.add_argument("--course", default="0", metavar="ANGLE", help="the VOR course selected (true; default 0)")
    p.add_argument("--position", required=True, metavar="LAT,LON,ALT",
                   help="the aircraft: latitude, longitude (rad or deg) and height above the ellipsoid (m)")
    add_json_option(p)


def _cmd_navaids(args) -> int:
    from ..navigation import Vor, navaid_signals
    runway = _runway_from(args)
    vor = Vor(*_values("--vor", args.vor, ("rad", "rad", "m"), ("LAT", "LON", "ELEV"))) if args.vor else None
    position = _values("--position", args.position, ("rad", "rad", "m"), ("LAT", "LON", "ALT"))
    signals = navaid_signals(runway, position, vor, parse_quantity(args.course, "rad", "--course"))
    if args.json:
        print_json(signals)
        return 0
    loc, gs = signals["localizer"], signals["glide_slope"]
    print(f"ILS at {signals['threshold_distance_m']:.1f} m from the threshold "
          f"(DME {signals['ils_dme_m']:.1f} m):")
    print(f"  localizer   {'valid' if loc['valid'] else 'NO SIGNAL':<9} angle {loc['angle_rad']:+.6f} rad "
          f"({math.degrees(loc['angle_rad']):+.3f} deg), DDM {loc['ddm']:+.4f}, {loc['current_uA']:+.1f} uA, "
          f"{loc['dots']:+.2f} dots, {loc['lateral_m']:+.1f} m right of the centreline")
    print(f"  glide slope {'valid' if gs['valid'] else 'NO SIGNAL':<9} deviation {gs['deviation_rad']:+.6f} rad "
          f"({math.degrees(gs['deviation_rad']):+.3f} deg), DDM {gs['ddm']:+.4f}, {gs['current_uA']:+.1f} uA, "
          f"{gs['dots']:+.2f} dots, {gs['vertical_m']:+.1f} m above the path")
    if vor is not None:
        v = signals["vor"]
        print(f"VOR {'valid' if v['valid'] else 'NO BEARING (cone of silence)'}: radial "
              f"{math.degrees(v['radial_rad']):.2f} deg, {v['to_from']}, course deviation "
              f"{math.degrees(v['deviation_rad']):+.2f} deg ({v['dots']:+.2f} dots); DME "
              f"{signals['vor_dme_m']:.1f} m")
    return 0


def _runway_from(args):
    from ..navigation import Runway
    lat, lon, heading, elevation = _values("--runway", args.runway, ("rad", "rad", "rad", "m"),
                                           ("LAT", "LON", "HDG", "ELEV"))
    return Runway(lat, lon, heading, elevation,
                  glide_path_rad=parse_quantity(args.glide_path, "rad", "--glide-path"),
                  localizer_distance_m=parse_quantity(args.localizer_distance, "m", "--localizer-distance"))


def _add_approach_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    from .options import add_environment_options, quantity_type, whole_type
    p.add_argument("aircraft", nargs="?", default="Beaver", help="an aircraft with autopilot gains "
                   "(Beaver, UltraStick25e; default Beaver)")
    _add_runway_options(p, False, "; default 10 km north of the aircraft's initial position, heading "
                                  "north, 0 m")
    p.add_argument("--start-distance", default="10km", metavar="M",
                   help="start before the threshold (default 10km; 1-30 km)")
    p.add_argument("--start-height", default=None, metavar="M",
                   help="start height above the threshold (default 80%% of the glide path's there)")
    p.add_argument("--start-offset", default="0", metavar="M",
                   help="start right of the extended centreline, m (negative: left, written "
                        "--start-offset=-1km; default 0)")
    p.add_argument("--intercept", default=None, metavar="ANGLE",
                   help="start heading towards the centreline (default 30deg with an offset)")
    p.add_argument("--V_s", dest="airspeed", default=None, metavar="V",
                   help="approach airspeed, m/s (default the autopilot's design speed)")
    p.add_argument("--beam-noise", action="store_true", help="fly beams with the ICAO CAT I bends (seeded)")
    p.add_argument("--planet", choices=("flat", "wgs84", "fdc"), default="flat")
    p.add_argument("--seed", type=whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the turbulence, sensor noise and beam noise")
    add_environment_options(p)
    p.add_argument("--plot", type=Path, metavar="DIR",
                   help="write approach_vertical.png, approach_horizontal.png and approach_deviations.png")
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    add_json_option(p)
    del quantity_type


def _optional(text, unit: str, option: str):
    return None if text is None else parse_quantity(text, unit, option)


def _cmd_approach(args) -> int:
    from ..control.approach import fly_approach
    from ..describe.autopilot import design_spec
    from .options import environment_from, trim_error_exits
    design_spec(args.aircraft)                 # an aircraft without an autopilot: one line, exit 2
    if args.runway:
        runway = _runway_from(args)
    else:
        import dataclasses

        from ..control.approach import default_runway
        runway = dataclasses.replace(
            default_runway(args.aircraft, args.planet),
            glide_path_rad=parse_quantity(args.glide_path, "rad", "--glide-path"),
            localizer_distance_m=parse_quantity(args.localizer_distance, "m", "--localizer-distance"))
    with trim_error_exits():
        result = fly_approach(
            args.aircraft, runway, start_distance_m=parse_quantity(args.start_distance, "m", "--start-distance"),
            start_height_m=_optional(args.start_height, "m", "--start-height"),
            start_offset_m=parse_quantity(args.start_offset, "m", "--start-offset"),
            intercept_rad=_optional(args.intercept, "rad", "--intercept"),
            airspeed_mps=_optional(args.airspeed, "m/s", "--V_s"), env=environment_from(args),
            seed=args.seed, beam_noise=args.beam_noise, planet=args.planet)
    if args.csv:
        result.log.save_csv(args.csv)
    if args.plot:
        result.write_plots(args.plot)
    if args.json:
        print_json(result.to_dict())
    else:
        print(result.format())
    return 0 if result.reached_decision_height else 1


def commands() -> tuple[Command, ...]:
    """The ``navaids`` and ``approach`` commands."""
    return (Command("approach", "fly an ILS approach with the autopilot to the decision height",
                    _add_approach_arguments, _cmd_approach,
                    description="The autopilot (uavtools.control.autopilot) flies an aircraft from a trimmed "
                                "start below the glide path, localizer and glide slope armed, captured and "
                                "tracked, down to 200 ft above the threshold, in the wind and turbulence "
                                "given. Reports the deviations (dots, uA, angles, metres) at 1000, 500 and "
                                "200 ft, the capture times and the surface activity, and whether the aircraft "
                                "is within one dot of both beams at 200 ft. Exit 0 when it reached the decision "
                                "height, 1 when it did not, 2 for bad input, 3 if the start cannot be trimmed.",
                    field_options={"runway glide path": "--glide-path", "start distance": "--start-distance",
                                   "start height": "--start-height", "start offset": "--start-offset",
                                   "intercept": "--intercept", "airspeed": "--V_s", "aircraft": "aircraft",
                                   "runway elevation": "--runway ELEV", "runway": "--runway"}),
            Command("navaids", "ILS localizer and glide slope, VOR and DME signals at a position",
                    _add_arguments, _cmd_navaids,
                    description="The signals of a runway's ILS (ICAO Annex 10 CAT I: angles, DDM, indicator "
                                "current and dots, signal valid) and of a VOR and DME, at one aircraft "
                                "position. Angles in rad (or with a unit: 52.3deg), heights in m above the "
                                "WGS84 ellipsoid. Exit 2 for bad station geometry or a bad position.",
                    field_options={"position": "--position", "runway glide path": "--glide-path"}),)
