"""The ``navaids`` command: ILS, VOR and DME signals at one position."""

from __future__ import annotations

import argparse
import math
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


def _add_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("--runway", required=True, metavar="LAT,LON,HDG,ELEV",
                   help="the threshold (latitude, longitude, rad or deg), the landing heading (true) "
                        "and its height (m), e.g. 52.36deg,4.71deg,60deg,-3m")
    p.add_argument("--glide-path", default="3deg", metavar="ANGLE", help="glide path angle (default 3deg)")
    p.add_argument("--localizer-distance", default="3300m", metavar="M",
                   help="localizer antenna beyond the threshold (default 3300 m)")
    p.add_argument("--vor", default=None, metavar="LAT,LON,ELEV", help="a VOR (with a DME) to read too")
    p.add_argument("--course", default="0", metavar="ANGLE", help="the VOR course selected (true; default 0)")
    p.add_argument("--position", required=True, metavar="LAT,LON,ALT",
                   help="the aircraft: latitude, longitude (rad or deg) and height above the ellipsoid (m)")
    add_json_option(p)


def _cmd_navaids(args) -> int:
    from ..navigation import Runway, Vor, navaid_signals
    lat, lon, heading, elevation = _values("--runway", args.runway, ("rad", "rad", "rad", "m"),
                                           ("LAT", "LON", "HDG", "ELEV"))
    runway = Runway(lat, lon, heading, elevation,
                    glide_path_rad=parse_quantity(args.glide_path, "rad", "--glide-path"),
                    localizer_distance_m=parse_quantity(args.localizer_distance, "m", "--localizer-distance"))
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


def commands() -> tuple[Command, ...]:
    """The ``navaids`` command."""
    return (Command("navaids", "ILS localizer and glide slope, VOR and DME signals at a position",
                    _add_arguments, _cmd_navaids,
                    description="The signals of a runway's ILS (ICAO Annex 10 CAT I: angles, DDM, indicator "
                                "current and dots, signal valid) and of a VOR and DME, at one aircraft "
                                "position. Angles in rad (or with a unit: 52.3deg), heights in m above the "
                                "WGS84 ellipsoid. Exit 2 for bad station geometry or a bad position.",
                    field_options={"position": "--position", "runway glide path": "--glide-path"}),)
