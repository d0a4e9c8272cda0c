"""JSBSim command-line runs from trimmed starts: trim on the rotating WGS84 Earth the ``jsbsim``
program uses (its ``--planet`` option crashes in 1.3.3), then write a script and its
initial-condition file (:mod:`uavtools.generate.script`).

Run a script from the project folder with the rate it was trimmed and compared at (the wheel's
``jsbsim`` ignores a script's own ``dt`` and steps at 1/120 s unless ``--simulation-rate`` is
given; it finds ``--script`` relative to ``--root``; and ``--outputpath`` is taken relative to the
root too and must exist, so give an absolute one)::

    mkdir -p out
    jsbsim --root aircraft_xml --script ../scripts/UltraStick25e_cruise.xml \\
           --outputpath "$PWD/out" --simulation-rate 100 --nohighlight

:data:`PROJECT_SCRIPTS` are the scripts committed under ``scripts/`` (``uavtools script --catalog``
writes them again).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional, Sequence, Union

import numpy as np

from ..errors import InputError
from ..fdm.plant import plant_for
from ..files import write_atomic
from ..generate.script import ScriptCase, ScriptSignal, script_xml
from ..layout import project_scripts as project_scripts_folder
from ..sensors import ned_to_body
from ..trimming import trim

__all__ = ["make_script", "ScriptFiles", "PROJECT_SCRIPTS", "write_project_scripts", "parse_signal",
           "run_command", "SCRIPT_RATE_HZ"]

#: JSBSim steps per second of the scripts (the Python runner's default)
SCRIPT_RATE_HZ = 100.0
_DEG = math.pi / 180.0


@dataclass(frozen=True)
class ScriptFiles:
    """What :func:`make_script` wrote, and the trim it flies from."""

    script: Path
    initial_condition: Path
    trim: object
    case: ScriptCase
    #: the shell command that runs the script with the ``jsbsim`` program, from any folder
    run_command: str = ""


def run_command(root, script: Path, rate_hz: float) -> str:
    """``jsbsim --root ROOT --script SCRIPT ...`` with absolute, shell-quoted paths (JSBSim reads a
    relative ``--script`` from the root, not from the working folder)."""
    import shlex
    return (f"mkdir -p out; jsbsim --root {shlex.quote(str(Path(root).resolve()))} --script "
            f"{shlex.quote(str(Path(script).resolve()))} --outputpath \"$PWD/out\" --simulation-rate "
            f"{rate_hz:g} --nohighlight")


#: how the committed catalogue's descriptions say to run a script (from the project folder)
_PROJECT_RUN = ("Run from the project folder: mkdir -p out; jsbsim --root aircraft_xml --script ../scripts/{name} "
                "--outputpath \"$PWD/out\" --simulation-rate {rate:g} --nohighlight")


def parse_signal(kind: str, text: str, units: Mapping[str, str]) -> ScriptSignal:
    """``INPUT:AMPLITUDE@START[:DURATION]`` (a doublet) or ``INPUT:AMPLITUDE@START`` (a step).

    Parameters
    ----------
    kind : {"doublet", "step"}
    text : str
    units : mapping
        Input name -> unit (the amplitude may carry a unit of it, e.g. ``elevator:2deg@1:1``).

    Returns
    -------
    ScriptSignal
    """
    from ..quantities import parse_quantity
    name, sep, rest = text.partition(":")
    amplitude_text, at, timing = rest.partition("@")
    form = f"--{kind} INPUT:AMPLITUDE@START" + (":DURATION" if kind == "doublet" else "")
    if not (sep and at and name):
        raise InputError(f"{text!r}: give {form}, e.g. elevator:2deg@1" + (":1" if kind == "doublet" else ""),
                         field=f"--{kind}")
    if name not in units:
        raise InputError(f"{name!r} is not an input; inputs: {', '.join(units)}", field=f"--{kind}")
    amplitude = parse_quantity(amplitude_text, units[name], f"--{kind} amplitude")
    times = timing.split(":")
    start = parse_quantity(times[0], "s", f"--{kind} start")
    if start < 0:
        raise InputError(f"must be >= 0 s, not {start:g}", field=f"--{kind} start")
    if kind == "step":
        if len(times) != 1:
            raise InputError(f"{text!r}: give {form}", field="--step")
        return ScriptSignal("step", name, amplitude, start)
    duration = parse_quantity(times[1], "s", "--doublet duration") if len(times) == 2 else 1.0
    if len(times) > 2 or not duration > 0:
        raise InputError(f"{text!r}: give {form} with a duration > 0", field="--doublet")
    return ScriptSignal("doublet", name, amplitude, start, duration)


#: how an initial condition written by :func:`make_script` begins its first comment
_IC_MARK = "uavtools trim of "


def _written_by_uavtools(path: Path) -> bool:
    """Whether ``path`` is an initial condition a ``uavtools script`` run wrote (its comment)."""
    try:
        with open(path, "rb") as f:
            return f"<!-- {_IC_MARK}".encode() in f.read(4096)
    except OSError:
        return False


def make_script(aircraft="UltraStick25e", target: Optional[Mapping] = None, output: Union[str, Path] = "",
                *, signals: Sequence[ScriptSignal] = (), wind_speed_mps: float = 0.0,
                wind_from_rad: float = 0.0, turbulence_w20_mps: Optional[float] = None,
                end_s: float = 60.0, rate_hz: float = SCRIPT_RATE_HZ, csv_rate_hz: float = 50.0,
                release_s: float = 4.0, root=None, description: str = "",
                ic_folder: Union[str, Path, None] = None, project_catalogue: bool = False,
                force: bool = False, autopilot: Optional[Mapping[str, float]] = None) -> ScriptFiles:
    """Trim on the rotating WGS84 Earth and write a JSBSim script and its initial condition.

    Parameters
    ----------
    aircraft : str or Plant
        A uavtools aircraft (it needs its interface file: the input properties).
    target : mapping, optional
        Trim target (default straight and level at the initial speed).
    output : str or pathlib.Path
        The script file (``NAME.xml``); the initial condition goes beside it (``NAME_ic.xml``).
    signals : sequence of ScriptSignal
        Doublets and steps, timed from the release.
    wind_speed_mps, wind_from_rad : float
        Steady wind from the release on (the start is the trimmed air-relative motion plus it).
    turbulence_w20_mps : float, optional
        JSBSim's Milspec Dryden turbulence from the release on (wind at 20 ft, m/s).
    end_s : float
        Length of the flight after the release, s.
    rate_hz : float
        JSBSim steps per second (run the script with ``--simulation-rate`` of it).
    csv_rate_hz : float
        Rows per second of the CSV log.
    release_s : float
        Frozen-airframe propeller spin-up before the release, s.
    root : str or pathlib.Path, optional
        JSBSim root of the aircraft (default: the built-in aircraft, :func:`uavtools.layout.default_root`).
    description : str
        A line for the script's description.
    ic_folder : str or pathlib.Path, optional
        Where the script will find its initial condition when it runs (default: beside the script
        as written; :func:`write_project_scripts` names the project's ``scripts/``).
    project_catalogue : bool
        The description says to run the script from the project folder (the committed catalogue);
        otherwise it holds :attr:`ScriptFiles.run_command`.
    force : bool
        Replace an existing ``NAME_ic.xml`` that uavtools did not write (otherwise refused).
    autopilot : mapping, optional
        Engage the aircraft's generated autopilot at the release (:mod:`uavtools.generate.autopilot`):
        ``heading`` (rad, true), ``altitude`` (m above the ground) and ``airspeed`` (m/s, true),
        each default the trim's.

    Returns
    -------
    ScriptFiles
    """
    from ..environment.winds import MAX_WIND_MPS, SteadyWind
    from ..validate import real_number
    if not str(output).endswith(".xml"):
        raise InputError(f"the script file must end in .xml, not {str(output)!r}", field="-o")
    end_s = real_number("--end", end_s, low=0.0, low_open=True, high=86400.0, unit="s")
    rate_hz = real_number("--rate", rate_hz, low=1.0, high=10000.0, unit="Hz")
    csv_rate_hz = real_number("--csv-rate", csv_rate_hz, low=0.0, low_open=True, high=rate_hz, unit="Hz")
    real_number("--wind-speed", wind_speed_mps, low=0.0, high=MAX_WIND_MPS, unit="m/s")
    plant = plant_for(aircraft, root, "wgs84")
    if plant.session.link is None:
        raise InputError(f"{plant.aircraft} has no uavtools interface file (its input "
                         "properties); scripts are written for uavtools aircraft", field="aircraft")
    for s in signals:
        if s.input not in plant.inputs:
            raise InputError(f"{s.input!r} is not an input of {plant.aircraft}", field="signal")
        if s.start_s + s.duration_s > end_s:
            raise InputError(f"the {s.kind} on {s.input} ends at {s.start_s + s.duration_s:g} s, "
                             f"after the flight (--end {end_s:g} s)", field="signal")
    autopilot_settings = _autopilot_settings(plant, autopilot)
    result = trim(plant, dict(target or {}))
    for s in signals:           # what the script writes is trim + amplitude (and - for a doublet)
        spec = plant.inputs[s.input].spec
        trimmed = float(result.inputs[s.input])
        values = (trimmed + s.amplitude,) + ((trimmed - s.amplitude,) if s.kind == "doublet" else ())
        if not all(math.isfinite(v) and spec.minimum <= v <= spec.maximum for v in values):
            unit = "" if spec.unit == "1" else f" {spec.unit}"
            raise InputError(f"the {s.kind} on {s.input} would set it to "
                             f"{', '.join(f'{v:g}' for v in values)}{unit} from its trim {trimmed:g}{unit}, "
                             f"outside its range {spec.minimum:g}..{spec.maximum:g}{unit}", field=f"--{s.kind}")
    script = Path(output)
    ic_path = script.with_name(script.stem + "_ic.xml")
    if ic_path.exists() and not force and not _written_by_uavtools(ic_path):
        raise InputError(f"{ic_path} exists and is not an initial condition uavtools wrote for a script; "
                         "the script's initial condition would replace it: give another -o, or --force", field="-o")
    state = dict(result.state)
    wind_ned = SteadyWind(wind_speed_mps, wind_from_rad).ned_mps() if wind_speed_mps else np.zeros(3)
    if wind_speed_mps:          # the ground velocity = the trimmed air velocity + the wind
        # plain floats: the committed scripts must come out byte for byte
        wind_body = ned_to_body(state["phi"], state["theta"], state["psi"], wind_ned)
        for name, component in zip(("u", "v", "w"), wind_body):
            state[name] = float(state[name]) + component
    from ..generate.initial_condition import initial_condition_xml
    values = {k: float(state[k]) for k in ("u", "v", "w", "latitude", "longitude", "phi", "theta",
                                            "psi", "p", "q", "r")}
    values["altitude"] = float(state["h"])
    if plant.session.terrain_elevation_m:            # the jsbsim program flies over the same ground
        values["elevation"] = float(plant.session.terrain_elevation_m)
    comments = [f"{_IC_MARK}{result.aircraft} on the rotating WGS84 Earth: V_s {state['V_s']:.6g} m/s, "
                f"gamma {state['gamma']:.6g} rad, h {state['h']:.6g} m, max residual "
                f"{result.max_residual:.1e}" + (f"; plus a steady wind of {wind_speed_mps:g} m/s" if wind_speed_mps else "")]
    aircraft_dir = Path(plant.session.root) / "aircraft" / plant.aircraft
    command = run_command(plant.session.root, script, rate_hz)
    ic_final = (Path(ic_folder) if ic_folder is not None else ic_path.parent) / ic_path.stem
    initialize = os.path.relpath(ic_final.resolve(), aircraft_dir.resolve())
    link = plant.session.link
    case = ScriptCase(
        plant.aircraft, script.stem,
        (description or f"{plant.aircraft} from a trim") + f". Trim: V_s {state['V_s']:.6g} m/s, "
        f"h {state['h']:.6g} m; released at t = {release_s:g} s after the propeller spin-up. "
        + (_PROJECT_RUN.format(name=script.name, rate=rate_hz) if project_catalogue
           else f"Run it: {command}"),
        initialize, {k: float(v) for k, v in result.inputs.items()},
        {k: tuple(v) for k, v in link.input_properties.items()}, release_s + end_s, 1.0 / rate_hz,
        csv_rate_hz, release_s, tuple(signals), tuple(wind_ned) if wind_speed_mps else None,
        turbulence_w20_mps, logged_extra=_extra_columns(plant),
        autopilot=None if autopilot_settings is None else {
            "heading_rad": autopilot_settings.get("heading", float(state["psi"])),
            "altitude_m": autopilot_settings.get("altitude", float(state["h"])) + (plant.session.terrain_elevation_m or 0.0),
            "theta_rad": float(state["theta"]), "beta_rad": float(result.state["beta"]), "phi_rad": float(state["phi"]),
            "airspeed_mps": autopilot_settings.get("airspeed", float(result.state["V_s"])),
            "thrust": (float(result.inputs[plant.registry.by_role("thrust")])
                       if plant.registry.by_role("thrust") else None)})
    write_atomic(ic_path, initial_condition_xml(script.stem + "_ic", values, comments))
    write_atomic(script, script_xml(case))
    return ScriptFiles(script, ic_path, result, case, command)


def _autopilot_settings(plant, autopilot: Optional[Mapping[str, float]]) -> Optional[dict]:
    """The autopilot settings checked: the aircraft has the generated autopilot, the keys are
    ``heading`` (rad) and ``altitude`` (m), finite."""
    if autopilot is None:
        return None
    from ..describe.autopilot import has_autopilot
    from ..generate.autopilot import AUTOPILOT_SYSTEM
    from ..layout import aircraft_folder
    from ..validate import real_number
    system = aircraft_folder(Path(plant.session.root), plant.aircraft) / "Systems" / f"{AUTOPILOT_SYSTEM}.xml"
    if not has_autopilot(plant.aircraft) or not system.is_file():
        raise InputError(f"{plant.aircraft} has no generated autopilot (uavtools.generate.autopilot: the "
                         "aircraft with autopilot gains, Beaver and UltraStick25e and their variants)",
                         field="--autopilot")
    unknown = sorted(set(autopilot) - {"heading", "altitude", "airspeed"})
    if unknown:
        raise InputError(f"{', '.join(unknown)}: the settings are heading, altitude and airspeed",
                         field="--autopilot")
    out = {}
    if "heading" in autopilot:
        out["heading"] = real_number("--autopilot heading", autopilot["heading"], low=-2 * math.pi,
                                     high=2 * math.pi, unit="rad")
    if "airspeed" in autopilot:
        out["airspeed"] = real_number("--autopilot airspeed", autopilot["airspeed"], low=1.0, high=300.0,
                                      low_open=True, unit="m/s")
    if "altitude" in autopilot:
        out["altitude"] = real_number("--autopilot altitude", autopilot["altitude"], low=1.0, high=30000.0,
                                      unit="m")
    return out


def _extra_columns(plant) -> tuple:
    """The surfaces and the propeller speed of the log (the adapter's properties, from the plant)."""
    return tuple(plant.log_columns())


#: the committed scripts: file stem -> (aircraft, keyword arguments of make_script)
PROJECT_SCRIPTS = {}
for _aircraft, _speed in (("UltraStick25e", 17.0), ("FASER", 23.0), ("Aerosonde", 20.0)):
    _level = {"V_s": _speed}
    PROJECT_SCRIPTS.update({
        f"{_aircraft}_cruise": (_aircraft, dict(target=_level, description=f"{_aircraft}: trimmed cruise, hands off")),
        f"{_aircraft}_elevator_doublet": (_aircraft, dict(
            target=_level, end_s=20.0, signals=(ScriptSignal("doublet", "elevator", 2 * _DEG, 1.0, 1.0),),
            description=f"{_aircraft}: 2 deg elevator doublet (1 s) from the trim")),
        f"{_aircraft}_aileron_doublet": (_aircraft, dict(
            target=_level, end_s=20.0, signals=(ScriptSignal("doublet", "aileron", 2 * _DEG, 1.0, 1.0),),
            description=f"{_aircraft}: 2 deg aileron doublet (1 s) from the trim")),
        f"{_aircraft}_rudder_doublet": (_aircraft, dict(
            target=_level, end_s=20.0, signals=(ScriptSignal("doublet", "rudder", 2 * _DEG, 1.0, 1.0),),
            description=f"{_aircraft}: 2 deg rudder doublet (1 s) from the trim")),
        f"{_aircraft}_wind": (_aircraft, dict(
            target=_level, wind_speed_mps=3.0, wind_from_rad=30 * _DEG,
            description=f"{_aircraft}: trimmed cruise in a steady 3 m/s wind from 030")),
        f"{_aircraft}_turbulence": (_aircraft, dict(
            target=_level, turbulence_w20_mps=2.0,
            description=f"{_aircraft}: trimmed cruise in JSBSim's Milspec Dryden turbulence, W20 2 m/s (UMN's)")),
    })


def write_project_scripts(folder: Union[str, Path, None] = None, root=None) -> list[Path]:
    """Write every script of :data:`PROJECT_SCRIPTS` (and its initial condition) into ``folder``
    (default the project's ``scripts/``).

    Parameters
    ----------
    folder : str or pathlib.Path, optional
    root : str or pathlib.Path, optional
        JSBSim root (default the built-in aircraft, :func:`uavtools.layout.default_root`).

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    project_scripts = project_scripts_folder()
    if folder is None and project_scripts is None:
        raise InputError("the project's scripts/ exists only in a source tree; give the folder "
                         "to write the catalogue into (--out-folder)", field="folder")
    folder = Path(folder) if folder is not None else project_scripts
    project_scripts = project_scripts or folder
    plants = {}
    written = []
    for stem, (aircraft, kwargs) in PROJECT_SCRIPTS.items():
        if aircraft not in plants:
            plants[aircraft] = plant_for(aircraft, root, "wgs84")
        files = make_script(plants[aircraft], output=folder / f"{stem}.xml", root=root,
                            ic_folder=project_scripts, project_catalogue=True, **kwargs)
        written += [files.script, files.initial_condition]
    return written
