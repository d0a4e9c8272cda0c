"""The hostile-input catalogue: bad or extreme inputs to the command line, the description format and
the Python API, one row per case.

Every CLI row must end with the documented exit status (2 bad input, 3 no trim, 1 other failure) and
exactly one line on stderr that names the option or description field and says what is allowed; no
traceback. Every API row must raise the named uavtools error with the field in its message. The
tests after the catalogue cover what needs a file system or a second process: files the build must
not read, hostile aircraft folders, concurrent builds, interrupted writes, Ctrl-C, an hour's run.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import uavtools as ut
from uavtools import cli
from uavtools.errors import InputError, UavtoolsError

from conftest import ROOT

DATA = Path(str(resources.files("uavtools.describe.data")))
IN_RUN = dict(duration=2.0)


def run_cli(argv, capsys):
    code = cli.main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, [line for line in captured.err.splitlines() if line.strip()]


def assert_one_line(code, err, status, words):
    assert code == status, err
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    for w in words if isinstance(words, tuple) else (words,):
        assert w in err[0], err[0]


# ------------------------------------------------------------------------------------------------
# 1. the command line: options and their values

CLI_CASES = [
    # a unit of another dimension is refused, not converted
    ("speed with an angle unit", ["trim", "--V_s", "17deg"], 2, ("--V_s", "not a unit of V_s [m/s]")),
    ("height with an angle unit", ["trim", "--h", "100deg"], 2, ("--h", "[m]")),
    ("elevator with a misspelt unit", ["trim", "--elevator", "5degs"], 2, ("--elevator", "'degs'")),
    ("elevator with a length unit", ["trim", "--elevator", "5m"], 2, ("--elevator", "[rad]")),
    ("throttle in percent", ["trim", "--throttle", "50%"], 2, ("--throttle", "plain number")),
    ("time with a speed unit", ["simulate", "--time", "10m/s"], 2, ("--time", "[s]")),
    ("wind with an angle unit", ["simulate", "--wind-speed", "5deg"], 2, ("--wind-speed", "[m/s]")),
    ("gust with a length unit", ["simulate", "--gust", "1m", "0", "0"], 2, ("--gust", "[m/s]")),
    ("sweep step with an angle unit", ["sweep", "--V_s", "12:13:0.5deg"], 2, ("--V_s step", "[m/s]")),
    # held inputs outside their range
    ("throttle above full", ["trim", "--throttle", "1.5", "--V_s", "none"], 2, ("throttle", "0..1")),
    ("throttle below idle", ["trim", "--throttle", "-0.1", "--V_s", "none"], 2, ("throttle", "0..1")),
    ("elevator beyond its stop", ["trim", "--elevator", "1", "--V_s", "none"], 2,
     ("elevator", "-0.436332..0.436332")),
    ("flap beyond its stop", ["trim", "--flap", "40deg"], 2, ("flap", "outside its range")),
    # tolerances and solver settings
    ("infinite tolerance", ["trim", "--tolerance", "inf"], 2, "--tolerance"),
    ("NaN tolerance", ["trim", "--tolerance", "nan"], 2, "--tolerance"),
    ("negative tolerance", ["trim", "--tolerance=-1"], 2, ("--tolerance", "(0, 0.01]")),
    ("zero tolerance", ["trim", "--tolerance", "0"], 2, ("--tolerance", "(0, 0.01]")),
    ("loose tolerance", ["linearize", "--tolerance", "0.5"], 2, ("--tolerance", "(0, 0.01]")),
    ("zero linearization step", ["linearize", "--step", "0"], 2, ("--step", "(0, 0.1]")),
    ("huge linearization step", ["linearize", "--step", "10"], 2, "--step"),
    # flight fields out of range
    ("NaN airspeed", ["trim", "--V_s", "nan"], 2, "--V_s"),
    ("airspeed beyond Mach 5", ["trim", "--V_s", "1e9"], 2, ("V_s", "at most 1701.5 m/s (Mach 5 at sea level)")),
    ("airspeed beyond Mach 5 at the height", ["trim", "--V_s", "1600", "--h", "11000"], 2,
     ("V_s", "Mach 5.42 at 11000 m", "up to Mach 5")),
    ("negative airspeed", ["trim", "--V_s=-5"], 2, ("V_s", "> 0 m/s")),
    ("height in orbit", ["trim", "--h", "1e9"], 2, ("h", "(0, 86000] m")),
    ("height below ground", ["trim", "--h=-10"], 2, ("h", "(0, 86000] m")),
    ("heading beyond two turns", ["trim", "--psi", "100"], 2, ("psi", "-2 pi..2 pi")),
    ("bank beyond 90 deg", ["trim", "--phi", "100deg"], 2, ("phi", "pi/2")),
    ("roll rate of 10 turns a second", ["trim", "--p", "60", "--V_s", "none"], 2, ("p", "rad/s")),
    ("over-determined target", ["trim", "--alpha", "0.1", "--theta", "0.1"], 2, "alpha, theta, gamma"),
    ("unknown option", ["trim", "--nonsense", "1"], 2, "--nonsense"),
    # infeasible trims: exit 3
    ("no trim at 89 deg of bank", ["trim", "--phi", "89deg"], 3, ("no trim", "phi 89 deg")),
    ("no trim below the stall", ["trim", "--V_s", "3"], 3, "no trim"),
    # aircraft, roots, aero parameters
    ("unknown aircraft", ["trim", "NoSuchPlane"], 1, ("aircraft", "available")),
    ("aircraft name with a path", ["trim", "../../etc/passwd"], 1, ("aircraft", "name of a folder")),
    ("root that is missing", ["trim", "--root", "/nonexistent-uavtools"], 1, ("root", "not a folder")),
    ("root that is a device", ["trim", "--root", "/dev/null"], 1, ("root", "not a folder")),
    ("aero parameter not a number", ["trim", "FASER", "--aero-parameter", "J_input=abc"], 2,
     "--aero-parameter J_input"),
    ("aero parameter unknown", ["trim", "FASER", "--aero-parameter", "nosuch=1"], 2,
     ("--aero-parameter", "AsymmetryOn")),
    ("aero parameter without value", ["trim", "FASER", "--aero-parameter", "J_input"], 2,
     ("--aero-parameter", "NAME=VALUE")),
    ("aero parameter overflowing", ["trim", "FASER", "--aero-parameter", "J_input=1e400"], 2,
     ("--aero-parameter J_input", "finite")),
    # simulate: runs that cannot be flown or held
    ("run shorter than a frame", ["simulate", "--time", "0.001"], 2, ("--time", "shorter than one frame")),
    ("run too long for the memory", ["simulate", "--time", "3e7"], 2, ("--time", "GB", "longest run")),
    ("infinite run", ["simulate", "--time", "inf"], 2, "--time"),
    ("negative run", ["simulate", "--time=-1"], 2, "--time"),
    ("hurricane wind", ["simulate", "--wind-speed", "1e9"], 2, ("--wind-speed", "[0, 100] m/s")),
    ("negative wind", ["simulate", "--wind-speed=-3"], 2, "--wind-speed"),
    ("wind direction of a million turns", ["simulate", "--wind-speed", "3", "--wind-from", "1e7"], 2,
     "--wind-from"),
    ("turbulence beyond severe", ["simulate", "--turbulence", "1e6"], 2, ("--turbulence", "46.3")),
    ("negative turbulence", ["simulate", "--turbulence=-1"], 2, "--turbulence"),
    ("gust of 1e9 m/s", ["simulate", "--gust", "1e9", "0", "0"], 2, ("--gust", "[-100, 100]")),
    ("NaN gust", ["simulate", "--gust", "nan", "0", "0"], 2, "--gust"),
    ("negative gust length", ["simulate", "--gust", "1", "0", "0", "--gust-length=-1"], 2, "--gust-length"),
    ("gust after the run", ["simulate", "--gust", "1", "0", "0", "--gust-start", "100"], 2,
     ("--gust-start", "after the run ends")),
    ("doublet amplitude misspelt", ["simulate", "--doublet", "elevator", "5degs"], 2, "--doublet amplitude"),
    ("doublet beyond the travel", ["simulate", "--doublet", "elevator", "90deg"], 2,
     ("--doublet", "whole travel")),
    ("doublet on no input", ["simulate", "--doublet", "nosuch", "1deg"], 2, ("--doublet", "inputs")),
    ("doublet after the run", ["simulate", "--doublet", "elevator", "1deg", "--doublet-start", "100"], 2,
     ("--doublet", "after the run ends")),
    ("doublet before the run", ["simulate", "--doublet", "elevator", "1deg", "--doublet-start=-1"], 2,
     "--doublet-start"),
    ("doublet of no length", ["simulate", "--doublet", "elevator", "1deg", "--doublet-duration", "0"], 2,
     "--doublet-duration"),
    ("negative seed", ["simulate", "--seed=-1"], 2, "--seed"),
    ("fractional seed", ["simulate", "--seed", "1.5"], 2, "--seed"),
    ("log written to a device", ["simulate", "--time", "0.1", "--csv", "/dev/full"], 1,
     ("/dev/full", "regular file")),
    ("log written over a folder", ["simulate", "--time", "0.1", "--npz", "/tmp"], 1, ("/tmp", "folder")),
    # doublet workflow: the doublet must be flown, unsaturated
    ("doublet workflow starting after the run", ["doublet", "--start", "1e9"], 2, "--start"),
    ("doublet workflow longer than the run", ["doublet", "--duration", "20"], 2, ("--duration", "s")),
    ("doublet workflow run shorter than its start", ["doublet", "--time", "0.5"], 2, "--start"),
    ("doublet workflow of 1e9 rad", ["doublet", "--amplitude", "1e9"], 2, "--amplitude"),
    ("doublet workflow into the stop", ["doublet", "--amplitude", "24deg"], 2, ("--amplitude", "leaves the range")),
    ("doublet workflow of zero", ["doublet", "--amplitude", "0"], 2, ("--amplitude", "not be 0")),
    ("doublet workflow on no input", ["doublet", "--surface", "nosuch"], 2, "--surface"),
    # sweep: sizes checked before anything runs
    ("sweep of 1e10 points", ["sweep", "--V_s", "12:30:1e-9"], 2, ("--V_s", "at most 1000")),
    ("sweep to 1e12 m/s", ["sweep", "--V_s", "12:1e12:1"], 2, ("--V_s", "(0, 1701.47]")),
    ("sweep to infinity", ["sweep", "--V_s", "12:inf:1"], 2, "--V_s"),
    ("sweep to NaN", ["sweep", "--V_s", "12:nan:1"], 2, "--V_s"),
    ("sweep backwards", ["sweep", "--V_s", "30:12:1"], 2, ("--V_s", "stop below start")),
    ("sweep of words", ["sweep", "--V_s", "a:b:c"], 2, "--V_s"),
    ("sweep of nothing", ["sweep", "--V_s", ""], 2, "--V_s"),
    ("sweep with a negative speed", ["sweep", "--V_s=-5,10"], 2, ("--V_s", "(0, 1701.47]")),
    # files named on the command line
    ("description that is missing", ["build", "--description", "/nonexistent.toml", "--out", "{tmp}"], 2,
     ("/nonexistent.toml", "cannot read")),
    ("description that is a device", ["build", "--description", "/dev/zero", "--out", "{tmp}"], 2,
     ("/dev/zero", "not a regular file")),
    ("description that is a folder", ["build", "--description", "/etc", "--out", "{tmp}"], 2,
     ("/etc", "not a regular file")),
    ("check of an unknown aircraft", ["check", "NoSuch"], 1, ("aircraft", "available")),
    ("check of a root without aircraft", ["check", "--root", "/tmp"], 1, ("root", "aircraft/")),
    ("inputs of an unknown aircraft", ["inputs", "NoSuch"], 1, "aircraft"),
]


@pytest.mark.parametrize("argv, status, words", [pytest.param(a, s, w, id=i) for i, a, s, w in CLI_CASES])
def test_cli_refuses_with_one_line(argv, status, words, capsys, tmp_path):
    argv = [a.replace("{tmp}", str(tmp_path / "out")) for a in argv]
    code, _, err = run_cli(argv, capsys)
    assert_one_line(code, err, status, words)


# ------------------------------------------------------------------------------------------------
# 2. the description format (built through the command line: exit 2, the field named)

def _mutated(tmp_path: Path, old: str, new: str, base: str = "UltraStick25e") -> Path:
    text = (DATA / f"{base}.toml").read_text(encoding="utf-8")
    assert old in text, old
    path = tmp_path / f"{base}.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    if base == "FASER":
        shutil.copy(DATA / "FASER_aero_tables.json", tmp_path)
    return path


_CL_ALPHA = '{ regressor = "alpha", value = 4.58,'
_CL_FIELD = "aerodynamics.coefficients.CL[1]"
_TABLE_FILE = 'file = "FASER_aero_tables.json"'

DESCRIPTION_CASES = [
    ("mass of 1e-300 kg", 'mass = { value = 1.959,', 'mass = { value = 1e-300,', "mass_properties.mass"),
    ("mass of 1e308 kg", 'mass = { value = 1.959,', 'mass = { value = 1e308,', "mass_properties.mass"),
    ("mass in grams", 'mass = { value = 1.959,', 'mass = { value = 1959.0,',
     ("mass_properties.Ixx", "radius of gyration")),
    ("mass in tonnes", 'mass = { value = 1.959,', 'mass = { value = 0.001959,',
     ("mass_properties.Ixx", "radius of gyration")),
    ("initial height 1000 m underground", 'altitude = { value = 100.0,', 'altitude = { value = -1000.0,',
     "initial_condition.altitude"),
    ("initial speed zero", 'u = { value = 17.0,', 'u = { value = 0.0,', "initial_condition.u"),
    ("initial pitch of 4 rad", 'theta = { value = 0.0217,', 'theta = { value = 4.0,', "initial_condition.theta"),
    ("span in millimetres", 'span = { value = 1.27,', 'span = { value = 1270.0,', "geometry.span"),
    ("area in cm^2", 'area = { value = 0.3097,', 'area = { value = 3097.0,', "geometry.area"),
    ("chord in cm", 'chord = { value = 0.25,', 'chord = { value = 25.0,', "geometry.area"),
    ("propeller far from the aircraft", 'location = { value = [-0.075, 0.0, 0.0]',
     'location = { value = [-75.0, 0.0, 0.0]', "propulsion.propeller.location"),
    ("location of 1e300 m", 'cg = { value = [0.222, 0.0, 0.046]', 'cg = { value = [1e300, 0.0, 0.046]',
     "mass_properties.cg.value[0]"),
    ("propeller radius of 15 m", 'radius = { value = 0.1524,', 'radius = { value = 15.0,',
     "propulsion.propeller.radius"),
    ("propeller heavier than the aircraft", 'inertia = { value = 0.00012991,', 'inertia = { value = 10.0,',
     "propulsion.propeller.inertia"),
    ("motor of 1e12 W", 'power_max = { value = 400.0,', 'power_max = { value = 1e12,',
     "propulsion.motor.power_max"),
    ("servo of 1e5 Hz", 'elevator = { bandwidth = 8.0,', 'elevator = { bandwidth = 1e5,',
     "actuators.elevator.bandwidth"),
    ("surface travel of 10 rad", 'rudder = { bandwidth = 8.0, rate_limit = 2.6179938779914944, '
     'position_min = -0.4363323129985824', 'rudder = { bandwidth = 8.0, rate_limit = 2.6179938779914944, '
     'position_min = -10.0', "actuators.rudder.position_min"),
    ("derivative of 1e12", _CL_ALPHA, '{ regressor = "alpha", value = 4.58e12,', f"{_CL_FIELD}.value"),
    # expressions
    ("regressor 1/0", _CL_ALPHA, '{ regressor = "1/0", value = 4.58,', f"{_CL_FIELD}.regressor"),
    ("regressor 10**10000000000", _CL_ALPHA, '{ regressor = "10**10000000000", value = 4.58,',
     f"{_CL_FIELD}.regressor"),
    ("regressor (-1)^0.5", _CL_ALPHA, '{ regressor = "(-1)^0.5", value = 4.58,', "no finite real value"),
    ("regressor 1e400*alpha", _CL_ALPHA, '{ regressor = "1e400*alpha", value = 4.58,', "not a finite double"),
    ("regressor with a 400-digit number", _CL_ALPHA,
     '{ regressor = "1' + "0" * 400 + '*alpha", value = 4.58,', "not a finite double"),
    ("regressor sqrt(-1)", _CL_ALPHA, '{ regressor = "sqrt(-1)", value = 4.58,', "no finite real value"),
    ("regressor of 50000 minus signs", _CL_ALPHA, '{ regressor = "' + "-" * 50000 + 'alpha", value = 4.58,',
     "at most 1000"),
    ("regressor of 100000 terms", _CL_ALPHA, '{ regressor = "' + "+".join(["alpha"] * 100000) + '", value = 4.58,',
     "at most 1000"),
    ("regressor nested 100 deep", _CL_ALPHA, '{ regressor = "' + "-(" * 100 + "alpha" + ")" * 100 + '", value = 4.58,',
     ("nested more than", f"{_CL_FIELD}.regressor")),
    ("regressor with a huge exponent", _CL_ALPHA, '{ regressor = "alpha^100", value = 4.58,', "exponent 100"),
    ("regressor calling Python", _CL_ALPHA, '{ regressor = "__import__(\'os\').system(\'true\')", value = 4.58,',
     "not allowed"),
    # strings
    ("control character in a source", 'source = "r765 AC.Mass (\'Thor\')"',
     'source = "r765 AC.Mass \\u0007(\'Thor\')"', ("mass_properties.mass.source", "control character")),
    ("NUL in the title", 'title = "Ultra Stick 25e (UMN \'Thor\')"', 'title = "Ultra\\u0000Stick"',
     ("aircraft.title", "control character")),
    # variants
    ("variant that is not a table", "[variants.doc2011]\n", '[variants]\nbroken = "a string"\n\n[variants.doc2011]\n',
     "variants.broken"),
    ("variants that are a number", "[variants.doc2011]\n", 'variants = 5\n[not_variants.doc2011]\n', "variants"),
    # table data files: only regular files inside the description's folder
    ("table data by absolute path", _TABLE_FILE, 'file = "/etc/passwd"', ("data.file", "absolute paths")),
    ("table data up the tree", _TABLE_FILE, 'file = "../FASER_aero_tables.json"', ("data.file", "'..'")),
    ("table data that is missing", _TABLE_FILE, 'file = "missing.json"', ("data.file", "cannot read")),
    # syntax and unknown fields
    ("TOML syntax error", "[geometry]", "[geometry", "(syntax)"),
    ("unknown field", 'span = { value = 1.27,', 'spam = 1\nspan = { value = 1.27,', ("geometry.spam", "unknown field")),
]


@pytest.mark.parametrize("old, new, words", [pytest.param(o, n, w, id=i) for i, o, n, w in DESCRIPTION_CASES])
def test_description_is_refused_naming_the_field(old, new, words, tmp_path, capsys):
    base = "FASER" if old == _TABLE_FILE else "UltraStick25e"
    path = _mutated(tmp_path, old, new, base)
    code, _, err = run_cli(["build", "--description", path, "--out", tmp_path / "out"], capsys)
    assert_one_line(code, err, 2, words)
    assert not (tmp_path / "out" / "aircraft").exists()


def test_a_source_note_with_dashes_builds_into_well_formed_xml(tmp_path, capsys):
    path = _mutated(tmp_path, 'source = "r765 AC.Mass (\'Thor\')"', 'source = "r765 --- AC.Mass -- (\'Thor\') -"')
    code, _, err = run_cli(["build", "--description", path, "--out", tmp_path / "out"], capsys)
    assert code == 0, err
    from uavtools.xmlio import parse_xml
    text = (tmp_path / "out/aircraft/UltraStick25e/UltraStick25e.xml").read_text()
    parse_xml(tmp_path / "out/aircraft/UltraStick25e/UltraStick25e.xml")
    assert "r765 - - - AC.Mass - - ('Thor') -" in text


# ------------------------------------------------------------------------------------------------
# 3. the Python API: the named error, not a coercion or a deep exception

@pytest.fixture(scope="module")
def plant():
    return ut.open_plant("UltraStick25e")


@pytest.fixture(scope="module")
def level(plant):
    return ut.trim(plant, {"V_s": 17.0})


@pytest.fixture(scope="module")
def not_converged(plant):
    with pytest.raises(ut.TrimError) as error:
        ut.trim(plant, {"V_s": 3.0})
    return error.value.best


def _api_cases():
    from uavtools.campaigns import campaign
    from uavtools.control.sil import controller_from
    from uavtools.describe import DescriptionError
    from uavtools.describe.importer import import_derivatives
    from uavtools.describe.loader import loads_description
    from uavtools.environment import DiscreteGust, Environment, SteadyWind, Turbulence
    from uavtools.files import OutputFileError, write_atomic
    from uavtools.simulation import Doublet, SimulationError
    from uavtools.simulation.workflows import airspeed_sweep, doublet_response
    from uavtools.trimming import TrimTargetError
    return [
        ("target value a string", lambda p, t, b: ut.trim(p, {"V_s": "17"}), TrimTargetError, "V_s"),
        ("target value a bool", lambda p, t, b: ut.trim(p, {"V_s": True}), TrimTargetError, "V_s"),
        ("target key a number", lambda p, t, b: ut.trim(p, {1: 2}), TrimTargetError, "unknown trim target field"),
        ("target not a mapping", lambda p, t, b: ut.trim(p, [("V_s", 17.0)]), TrimTargetError, "mapping"),
        ("held input out of range", lambda p, t, b: ut.trim(p, {"throttle": 1.5, "V_s": None}),
         TrimTargetError, "throttle"),
        ("aircraft None", lambda p, t, b: ut.trim(None), InputError, "aircraft"),
        ("aircraft a number", lambda p, t, b: ut.trim(17), InputError, "aircraft"),
        ("tolerance infinite", lambda p, t, b: ut.trim(p, tolerance=math.inf), InputError, "tolerance"),
        ("tolerance a string", lambda p, t, b: ut.trim(p, tolerance="1e-9"), InputError, "tolerance"),
        ("max_evaluations zero", lambda p, t, b: ut.trim(p, max_evaluations=0), InputError, "max_evaluations"),
        ("max_evaluations a float", lambda p, t, b: ut.trim(p, max_evaluations=2.5), InputError,
         "max_evaluations"),
        ("initial guess a string", lambda p, t, b: ut.trim(p, initial="level"), InputError, "initial"),
        ("simulate inputs a string", lambda p, t, b: ut.simulate(trim=t, inputs="elevator", **IN_RUN),
         SimulationError, "inputs"),
        ("simulate an unconverged trim", lambda p, t, b: ut.simulate(trim=b, **IN_RUN), SimulationError,
         "not converged"),
        ("simulate shorter than a frame", lambda p, t, b: ut.simulate(trim=t, duration=0.001),
         SimulationError, "duration"),
        ("simulate beyond the memory", lambda p, t, b: ut.simulate(trim=t, duration=3e7), SimulationError,
         "GB"),
        ("simulate a bool seed", lambda p, t, b: ut.simulate(trim=t, seed=True, **IN_RUN), SimulationError,
         "seed"),
        ("simulate env a string", lambda p, t, b: ut.simulate(trim=t, env="calm", **IN_RUN), SimulationError,
         "env"),
        ("simulate a frame rate of 1 GHz", lambda p, t, b: ut.simulate(trim=t, frame_rate=1e9, **IN_RUN),
         SimulationError, "frame_rate"),
        ("simulate a doublet after the run", lambda p, t, b: ut.simulate(
            trim=t, inputs=Doublet("elevator", 20.0, 1.0, 0.01), **IN_RUN), SimulationError, "after the run"),
        ("simulate a doublet beyond the travel", lambda p, t, b: ut.simulate(
            trim=t, inputs=Doublet("elevator", 0.5, 1.0, 2.0), **IN_RUN), SimulationError, "whole travel"),
        ("simulate a gust after the run", lambda p, t, b: ut.simulate(
            trim=t, env=Environment(gust=DiscreteGust(start_time_s=50.0)), **IN_RUN), SimulationError, "env.gust"),
        ("doublet amplitude NaN", lambda p, t, b: Doublet("elevator", 1.0, 1.0, math.nan), InputError,
         "amplitude"),
        ("doublet starting before zero", lambda p, t, b: Doublet("elevator", -1.0, 1.0, 0.01), InputError,
         "start"),
        ("steady wind of 1e9 m/s", lambda p, t, b: SteadyWind(1e9), InputError, "speed_mps"),
        ("turbulence of 1e6 m/s", lambda p, t, b: Turbulence(1e6), InputError, "wind20_mps"),
        ("gust of 1e9 m/s", lambda p, t, b: DiscreteGust(amplitude_mps=(1e9, 0.0, 0.0)), InputError,
         "amplitude_mps"),
        ("gust lengths a string", lambda p, t, b: DiscreteGust(length_m="abc"), InputError, "length_m"),
        ("linearize None", lambda p, t, b: ut.linearize(None), InputError, "trim"),
        ("linearize an unconverged trim", lambda p, t, b: ut.linearize(b), InputError, "did not converge"),
        ("sweep speeds a number", lambda p, t, b: airspeed_sweep(p, 12.0), InputError, "speeds"),
        ("sweep speed NaN", lambda p, t, b: airspeed_sweep(p, [math.nan]), InputError, "speeds[0]"),
        ("sweep of 10^6 points", lambda p, t, b: airspeed_sweep(p, [15.0] * 10 ** 6), InputError,
         "1..1000"),
        ("doublet workflow after the run", lambda p, t, b: doublet_response(p, start=1e9), InputError, "start"),
        ("doublet workflow into the stops", lambda p, t, b: doublet_response(p, amplitude=0.5), InputError,
         "amplitude"),
        ("description path None", lambda p, t, b: ut.load_description(None), DescriptionError, "(file)"),
        ("description text bytes", lambda p, t, b: loads_description(b"[aircraft]"), DescriptionError,
         "TOML text"),
        ("write over a device", lambda p, t, b: write_atomic("/dev/null", b"x"), OutputFileError,
         "regular file"),
        # second round: wrong types give InputError naming the argument, never a raw TypeError
        ("trim root a number", lambda p, t, b: ut.trim("UltraStick25e", root=123), InputError, "root"),
        ("load_builtin None", lambda p, t, b: ut.load_builtin(None), InputError, "name"),
        ("build descriptions a string", lambda p, t, b: ut.build("/nonexistent-uavtools", descriptions="UltraStick25e"),
         InputError, "descriptions"),
        ("environment wind a string", lambda p, t, b: Environment(wind="x"), InputError, "wind"),
        ("save_mat None", lambda p, t, b: t.save_mat(None), InputError, "path"),
        ("open_plant dt_s a string", lambda p, t, b: ut.open_plant("UltraStick25e", dt_s="0.01"), InputError, "dt_s"),
        ("open_plant dt_s zero", lambda p, t, b: ut.open_plant("UltraStick25e", dt_s=0), InputError, "dt_s"),
        ("open_plant dt_s NaN", lambda p, t, b: ut.open_plant("UltraStick25e", dt_s=math.nan), InputError, "dt_s"),
        ("campaign out a number", lambda p, t, b: campaign({"case": {"kind": "trim"}}, out=123), InputError, "out"),
        ("campaign allow_code a string", lambda p, t, b: campaign({"case": {"kind": "trim"}}, allow_code="yes"),
         InputError, "allow_code"),
        ("import table None", lambda p, t, b: import_derivatives(None, "Aerosonde", "/nonexistent-uavtools.toml"),
         InputError, "table"),
        ("simulate planet a number", lambda p, t, b: ut.simulate(trim=t, planet=3, **IN_RUN), InputError, "planet"),
        ("simulate a flat trim on another planet", lambda p, t, b: ut.simulate(trim=t, planet="wgs84", **IN_RUN),
         SimulationError, "planet"),
        ("simulate at a pace that never returns", lambda p, t, b: ut.simulate(trim=t, pace=1e-9, **IN_RUN),
         SimulationError, "pace"),
        ("linearize inputs a number", lambda p, t, b: ut.linearize(t, inputs=3), InputError, "inputs"),
        ("linearize inputs one string", lambda p, t, b: ut.linearize(t, inputs="elevator"), InputError, "inputs"),
        ("initial condition path None", lambda p, t, b: t.write_initial_condition(None), InputError, "path"),
        ("controller allow_code a string", lambda p, t, b: controller_from("baseline", allow_code="no"),
         InputError, "allow_code"),
        ("import base None", lambda p, t, b: import_derivatives(str(ROOT.parent / "examples" / "rauf.csv"), None,
                                                                "/nonexistent-uavtools.toml"), InputError, "base"),
        ("controller os:abort", lambda p, t, b: controller_from("os:abort"), InputError, "allow_code"),
        ("controller sys:exit with consent", lambda p, t, b: controller_from("sys:exit", allow_code=True), InputError,
         "not a controller class"),
    ]


@pytest.mark.parametrize("case", range(len(_api_cases())), ids=[c[0] for c in _api_cases()])
def test_api_refuses_with_the_named_error(case, plant, level, not_converged):
    _, call, error, words = _api_cases()[case]
    with pytest.raises(error) as raised:
        call(plant, level, not_converged)
    assert isinstance(raised.value, UavtoolsError)
    assert words in str(raised.value)
    assert "\n" not in str(raised.value)


def test_aero_parameter_refuses_a_string_with_the_documented_value_error():
    faser = ut.open_plant("FASER")
    with pytest.raises(ValueError, match="J_input"):
        faser.set_aero_parameter("J_input", "abc")


def test_an_unconverged_trim_flies_when_asked(not_converged):
    log = ut.simulate(trim=not_converged, allow_unconverged_trim=True, duration=0.1, sensors=None)
    assert len(log) == 5


#: the commands that trim first, and so take the trim-target options
TRIMMING_COMMANDS = ("trim", "linearize", "simulate", "doublet", "sweep")


def _target_options(command: str, capsys) -> list[str]:
    """The trim-target options (``[--NAME X]``) that ``uavtools COMMAND --help`` lists."""
    code, out, _ = run_cli([command, "--help"], capsys)
    assert code == 0
    return re.findall(r"\[(--\w+) X\]", out.split("\n\n", 1)[0])


def test_every_target_option_of_every_trimming_command_refuses_hostile_values(capsys):
    """The catalogue samples the options; this walks one kind of them whole, as the command line
    lists them: every trim-target option of every command that trims is there for every target
    field of the API, and refuses a NaN, an infinity and a unit of another dimension with exit 2
    and one line that names the option and says what it takes (a number, in which unit)."""
    from uavtools.trimming.target import target_fields
    fields = set(target_fields(ut.open_plant("UltraStick25e").registry))
    for command in TRIMMING_COMMANDS:
        options = _target_options(command, capsys)
        offered = {option[2:] for option in options}
        required = fields - {"V_s"} if command == "sweep" else fields      # sweep: --V_s is a range
        assert required <= offered, (command, required - offered)
        for option in options:
            for value in ("nan", "inf", "1kg"):
                code, out, err = run_cli([command, option, value], capsys)
                assert_one_line(code, err, 2, "number")
                assert re.search(rf"{re.escape(option)}(?!\w)", err[0]), (command, option, value, err[0])
                assert out == "", (command, option, value)


# ------------------------------------------------------------------------------------------------
# 4. files the build must not read

def _faser_copy(tmp_path: Path, file_name: str) -> Path:
    return _mutated(tmp_path, _TABLE_FILE, f'file = "{file_name}"', "FASER")


def _build_in_thread(path: Path, out: Path, capsys) -> tuple:
    """Build in a thread with a deadline, so that a build that blocks fails the test."""
    result = {}
    thread = threading.Thread(target=lambda: result.update(
        code=cli.main(["build", "--description", str(path), "--out", str(out)])), daemon=True)
    thread.start()
    thread.join(20.0)
    assert not thread.is_alive(), "the build blocked"
    return result["code"], [line for line in capsys.readouterr().err.splitlines() if line.strip()]


def test_a_fifo_as_table_data_is_refused_without_blocking(tmp_path, capsys):
    os.mkfifo(tmp_path / "tables.json")
    code, err = _build_in_thread(_faser_copy(tmp_path, "tables.json"), tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("data.file", "not a regular file"))


def test_a_link_to_dev_zero_as_table_data_is_refused(tmp_path, capsys):
    os.symlink("/dev/zero", tmp_path / "tables.json")
    code, err = _build_in_thread(_faser_copy(tmp_path, "tables.json"), tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("data.file", "leads out of the description's folder"))


def test_an_oversized_table_data_file_is_refused_unread(tmp_path, capsys):
    from uavtools.describe.loader import MAX_TABLE_DATA_BYTES
    with open(tmp_path / "tables.json", "wb") as f:
        f.truncate(MAX_TABLE_DATA_BYTES + 1)           # sparse: no disk used
    code, err = _build_in_thread(_faser_copy(tmp_path, "tables.json"), tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("data.file", f"at most {MAX_TABLE_DATA_BYTES}"))


def test_table_data_in_a_sub_folder_is_read(tmp_path, capsys):
    (tmp_path / "data").mkdir()
    shutil.copy(DATA / "FASER_aero_tables.json", tmp_path / "data" / "tables.json")
    code, err = _build_in_thread(_faser_copy(tmp_path, "data/tables.json"), tmp_path / "out", capsys)
    assert code == 0, err
    reference = ut.load_builtin("FASER").aerodynamics.tables
    loaded = ut.load_description(tmp_path / "FASER.toml").aerodynamics.tables
    assert all(np.array_equal(reference[k].data, loaded[k].data) for k in reference)


def test_a_fifo_or_an_oversized_file_as_description_is_refused(tmp_path, capsys):
    from uavtools.describe.loader import MAX_DESCRIPTION_BYTES
    os.mkfifo(tmp_path / "fifo.toml")
    code, err = _build_in_thread(tmp_path / "fifo.toml", tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("fifo.toml", "not a regular file"))
    with open(tmp_path / "big.toml", "wb") as f:
        f.truncate(MAX_DESCRIPTION_BYTES + 1)
    code, err = _build_in_thread(tmp_path / "big.toml", tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("big.toml", f"at most {MAX_DESCRIPTION_BYTES}"))


def test_a_description_that_is_not_utf8_is_refused(tmp_path, capsys):
    (tmp_path / "latin1.toml").write_bytes("title = 'Düse'".encode("latin-1"))
    code, err = _build_in_thread(tmp_path / "latin1.toml", tmp_path / "out", capsys)
    assert_one_line(code, err, 2, ("latin1.toml", "not UTF-8"))


# ------------------------------------------------------------------------------------------------
# 5. hostile aircraft folders: each problem reported, exit 1, nothing handed to JSBSim

_BOMB = """<?xml version="1.0"?>
<!DOCTYPE fdm_config [
 <!ENTITY a "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa">
 <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
 <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
 <!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
 <!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">
 <!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
]>
"""


@pytest.fixture(scope="module")
def hostile_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("hostile")
    source = ROOT / "aircraft" / "UltraStick25e"
    edits = {
        "bomb": lambda s: _BOMB + s.split("\n", 1)[1].replace("<author>", "<author>&f;", 1),
        "undefined": lambda s: s.replace("<author>", "<author>&undefined;", 1),
        "external": lambda s: ('<?xml version="1.0"?>\n<!DOCTYPE fdm_config [ <!ENTITY x SYSTEM '
                               '"file:///etc/passwd"> ]>\n' + s.split("\n", 1)[1].replace(
                                   "<author>", "<author>&x;", 1)),
        "malformed": lambda s: s[: len(s) // 2],
        "link": lambda s: s,
    }
    for name, edit in edits.items():
        folder = root / "aircraft" / name
        shutil.copytree(source, folder)
        main = (folder / "UltraStick25e.xml").read_text()
        (folder / "UltraStick25e.xml").unlink()
        (folder / f"{name}.xml").write_text(edit(main).replace('name="UltraStick25e"', f'name="{name}"'))
    (root / "aircraft" / "link" / "Systems" / "motor.xml").unlink()
    os.symlink("/etc/passwd", root / "aircraft" / "link" / "Systems" / "motor.xml")
    shutil.copytree(source, root / "aircraft" / "UltraStick25e")
    return root


@pytest.mark.parametrize("name, words", [
    ("bomb", "amplification"), ("undefined", "'undefined' not defined"),
    ("external", "document type declaration"), ("malformed", "not well-formed XML"),
    ("link", "symbolic link (to /etc/passwd)")])
def test_check_reports_a_hostile_folder_as_problems(hostile_root, name, words, capsys):
    code, out, err = run_cli(["check", "--root", hostile_root, name, "UltraStick25e"], capsys)
    assert code == 1 and err == [], err
    problems = [line for line in out.splitlines() if line.startswith("  problem:")]
    assert any(words in line for line in problems), out
    assert f"{name}: not loaded in JSBSim" in out
    assert "UltraStick25e: ok" in out                # the next aircraft is still checked


def test_trim_of_a_malformed_aircraft_is_one_line(hostile_root, capsys):
    code, _, err = run_cli(["trim", "--root", hostile_root, "malformed"], capsys)
    assert_one_line(code, err, 1, ("JSBSim could not load 'malformed'", "XML parse error"))


# ------------------------------------------------------------------------------------------------
# 6. concurrent builds, interrupted writes, Ctrl-C

def _uavtools(*args, **kwargs):
    return subprocess.Popen([sys.executable, "-m", "uavtools", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)


def test_a_second_build_into_the_same_folder_waits_for_the_first(tmp_path):
    from uavtools.generate.build import root_lock
    out = tmp_path / "root"
    with root_lock(out):
        second = _uavtools("build", "--out", out)
        time.sleep(2.0)
        assert second.poll() is None, "the second build did not wait for the lock"
        assert not (out / "aircraft").exists()
    assert second.wait(60) == 0, second.stderr.read()
    assert (out / "aircraft" / "UltraStick25e" / "UltraStick25e.xml").is_file()


def test_a_rebuild_removes_the_files_an_earlier_build_of_the_aircraft_wrote(tmp_path):
    out = tmp_path / "root"
    ut.build(out, [ut.load_builtin("UltraStick25e")])
    other = _mutated(tmp_path, 'name = "APC12x6E"', 'name = "APC12x6E_other"')
    report = ut.build(out, [ut.load_description(other)])
    engines = sorted(p.name for p in (out / "aircraft" / "UltraStick25e" / "Engines").iterdir())
    assert engines == ["APC12x6E_other.xml", "EFlitePower25.xml"]
    assert report.removed == ("aircraft/UltraStick25e/Engines/APC12x6E.xml",)


def test_a_killed_write_leaves_a_temporary_that_the_next_write_removes(tmp_path):
    target = tmp_path / "trim.json"
    target.write_text("old")
    script = ("import os, sys, time; import uavtools.files as f; os.fsync = lambda fd: time.sleep(60); "
              f"f.write_atomic({str(target)!r}, b'new' * 1000)")
    writer = subprocess.Popen([sys.executable, "-c", script])
    deadline = time.time() + 20
    while time.time() < deadline and not list(tmp_path.glob(".trim.json.*.uavtools.tmp")):
        time.sleep(0.05)
    writer.send_signal(signal.SIGKILL)
    writer.wait(10)
    left = list(tmp_path.glob(".trim.json.*.uavtools.tmp"))
    assert len(left) == 1 and f".{writer.pid}." in left[0].name
    assert target.read_text() == "old"                # the target is untouched
    ours = tmp_path / f".other.{os.getpid()}.0123456789ab.uavtools.tmp"
    ours.write_text("being written by this process")
    from uavtools.files import write_text_atomic
    write_text_atomic(tmp_path / "other.json", "{}")
    assert not left[0].exists()                       # the dead writer's temporary is gone
    assert ours.exists()                              # a live writer's is kept


def test_ctrl_c_exits_130_with_one_line_and_no_file(tmp_path):
    # 901 trims and linearizations: about a minute, interrupted after the first few
    run = _uavtools("sweep", "--V_s", "12:30:0.02", "--plot", tmp_path / "plots")
    time.sleep(4.0)
    run.send_signal(signal.SIGINT)
    code = run.wait(60)
    err = [line for line in run.stderr.read().splitlines() if line.strip()]
    assert code == 130 and err == ["uavtools: interrupted"], err
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------------------------
# 7. an hour in turbulence

def test_an_hour_in_turbulence_finishes_without_nan_and_holds_the_log_once():
    from uavtools.environment import Environment
    from uavtools.simulation.runner import log_memory_bytes
    result = ut.trim("UltraStick25e", {"V_s": 17.0, "h": 250.0})
    log = ut.simulate(trim=result, env=Environment.umn(turbulence=True), duration=3600.0)
    assert log.status == "completed", log.message
    assert len(log) == 180000
    assert all(np.all(np.isfinite(v)) for v in log.signals.values())
    assert np.std(log["gust_w"]) > 0.1                # turbulence did act
    # the log holds each value once: its arrays' memory is one double per signal and frame
    buffers = {}
    for values in log.signals.values():
        owner = values
        while isinstance(owner.base, np.ndarray):
            owner = owner.base
        key = id(owner.base) if owner.base is not None else id(owner)
        buffers[key] = owner.nbytes if owner.base is None else len(memoryview(owner.base).cast("B"))
    held = sum(buffers.values()) + log.time.nbytes
    channels = len(log.signals) + 1
    assert held <= 1.25 * 8 * channels * len(log)
    assert log_memory_bytes(len(log), channels) < 0.5e9  # the estimate the memory check uses


# ------------------------------------------------------------------------------------------------
# 3. the second round: surfaces added since (campaign, sil, flightcode, simulate): each row writes
# its files into a folder of its own, runs the command there and expects the exit status and one
# line naming the field; the security rows also show that the named code never ran

_RAUF = (ROOT.parent / "examples" / "rauf.csv").read_text()
_LATERAL = (ROOT.parent / "examples" / "lateral.csv").read_text()
_DATCOM_PER_RADIAN = (ROOT.parent / "examples" / "for006.dat").read_text().replace(
    "DERIVATIVE (PER DEGREE)", "DERIVATIVE (PER RADIAN)")


def _per_degree(name: str) -> str:
    """Rauf et al.'s table with ``name`` given per degree but labelled per radian."""
    lines = []
    for line in _RAUF.splitlines():
        fields = line.split(",")
        if fields[0] == name:
            fields[1] = repr(float(fields[1]) / (180.0 / math.pi))
        lines.append(",".join(fields))
    return "\n".join(lines) + "\n"
_SIL_SPEC = '[campaign]\nsamples = 1\n[case]\nkind = "sil"\nduration_s = 1.0\ncontroller = "{controller}"\n'

SECOND_ROUND_CLI = [
    # a specification is data: it names no code unless the command line consents
    ("spec loading a library", {"s.toml": _SIL_SPEC.format(controller="{tmp}/evil.so")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.controller", "--allow-code")),
    ("spec calling os:abort", {"s.toml": _SIL_SPEC.format(controller="os:abort")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.controller", "--allow-code")),
    ("spec calling sys:exit", {"s.toml": _SIL_SPEC.format(controller="sys:exit")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.controller", "--allow-code")),
    ("spec with os:abort even with consent", {"s.toml": _SIL_SPEC.format(controller="os:abort")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1", "--allow-code"], 2,
     ("os:abort", "not a controller class")),
    ("spec with an unknown controller", {"s.toml": _SIL_SPEC.format(controller="baseline2")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.controller", "baseline2")),
    ("sil with a module:callable, no consent", {}, ["sil", "--controller", "os:abort", "--time", "1"], 2,
     ("controller", "--allow-code")),
    ("sil with os:abort and consent", {}, ["sil", "--controller", "os:abort", "--time", "1", "--allow-code"], 2,
     ("os:abort", "not a controller class")),
    ("sil with sys:exit and consent", {}, ["sil", "--controller", "sys:exit", "--time", "1", "--allow-code"], 2,
     ("sys:exit", "not a controller class")),
    ("sil with a library, no consent", {"lib.so": "not a library"},
     ["sil", "--controller", "{tmp}/lib.so", "--time", "1"], 2, ("controller", "--allow-code")),
    ("flightcode with a module:callable, no consent", {}, ["flightcode", "--controller", "os:abort"], 2,
     ("controller", "--allow-code")),
    # a script's signals stay within each input's travel, as simulate's do
    ("script doublet of 1e308", {}, ["script", "UltraStick25e", "-o", "{tmp}/s.xml", "--doublet", "elevator:1e308@5"],
     2, ("--doublet", "elevator", "outside its range")),
    ("script throttle step to 5.57", {}, ["script", "UltraStick25e", "-o", "{tmp}/s.xml", "--step", "throttle:5@5"],
     2, ("--step", "throttle", "outside its range")),
    # a per-degree value labelled per radian, inside its own range, is caught by what physics ties
    # it to (the six: each 57.3 times too small)
] + [
    (f"{name} per degree labelled per radian", {"t.csv": _per_degree(name)},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "Aerosonde", "-o", "{tmp}/n.toml"], 2,
     ("t.csv", "do not fit together", name)) for name in ("Cmq", "Clp", "Cnr", "Cma", "Cnbeta", "Cmde")
] + [
    ("DATCOM unit line PER RADIAN over per-degree numbers", {"f.dat": _DATCOM_PER_RADIAN, "l.csv": _LATERAL},
     ["import", "datcom", "{tmp}/f.dat", "--base", "Aerosonde", "--derivatives", "{tmp}/l.csv", "-o", "{tmp}/n.toml"],
     2, ("f.dat", "CLA column", "PER RADIAN where they are per degree")),
    # what can be checked before the first case is checked there
    ("campaign at a frame rate over 1000 Hz", {"s.toml": '[campaign]\n[case]\nkind = "simulate"\n'
                                                        'frame_rate_hz = 5000.0\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.frame_rate_hz", "1000")),
    ("campaign at a frame rate of 5e-324 Hz", {"s.toml": '[campaign]\n[case]\nkind = "simulate"\n'
                                                        'frame_rate_hz = 5e-324\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.frame_rate_hz",)),
    ("campaign at a frame rate giving no frame", {"s.toml": '[campaign]\n[case]\nkind = "simulate"\n'
                                                           'frame_rate_hz = 1e-3\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("case.frame_rate_hz", "no frame")),
    ("spec with a missing library and consent", {"s.toml": _SIL_SPEC.format(controller="{tmp}/missing.so")},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1", "--allow-code"], 2,
     ("case.controller", "not a file")),
    ("campaign of an airspeed of 1e9 m/s", {"s.toml": '[campaign]\n[case]\nkind = "trim"\n[dispersions]\n'
                                                      '"target.V_s" = { grid = [17.0, 1e9] }\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/o", "--workers", "1"], 2, ("target.V_s", "at most")),
    # a campaign none of whose cases can work exits non-zero, naming the first failure
    ("campaign whose every case fails", {"s.toml": '[campaign]\nseed = 1\n[case]\nkind = "trim"\n[dispersions]\n'
                                                   'aircraft = { grid = ["Beaver"] }\n"target.V_s" = { grid = [300.0] }\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/r", "--workers", "1", "--no-plots"], 1,
     ("every case failed", "no trim of Beaver")),
    # the importers' base description goes through the capped reader
    ("import with a FIFO as the base", {"fifo.toml": None, "t.csv": _RAUF},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "{tmp}/fifo.toml", "-o", "{tmp}/n.toml"], 2,
     ("--base", "not a regular file")),
    ("import with a huge base", {"big.toml": "#" * (4 * 2 ** 20 + 1), "t.csv": _RAUF},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "{tmp}/big.toml", "-o", "{tmp}/n.toml"], 2,
     ("--base", "at most")),
    # nothing the command did not create is overwritten
    ("campaign into a folder that is not a campaign's", {"r/summary.json": '{"mine": 1}',
                                                          "s.toml": '[campaign]\n[case]\nkind = "trim"\n'},
     ["campaign", "{tmp}/s.toml", "--out", "{tmp}/r", "--workers", "1"], 2, ("--out", "not a campaign's")),
    ("import over an existing file", {"n.toml": "# mine\n", "t.csv": _RAUF},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "Aerosonde", "-o", "{tmp}/n.toml"], 2,
     ("-o", "exists", "--force")),
    ("import over its own base, even with --force", {"b.toml": (DATA / "Aerosonde.toml").read_text(), "t.csv": _RAUF},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "{tmp}/b.toml", "-o", "{tmp}/b.toml", "--force"], 2,
     ("-o", "an input of the import")),
    ("import over its table", {"t.csv": _RAUF},
     ["import", "derivatives", "{tmp}/t.csv", "--base", "Aerosonde", "-o", "{tmp}/t.csv", "--force"], 2,
     ("-o", "an input of the import")),
    ("script over an initial condition it did not write", {"s_ic.xml": "<initialize name='mine'/>"},
     ["script", "UltraStick25e", "-o", "{tmp}/s.xml"], 2, ("-o", "s_ic.xml", "--force")),
    # a campaign specification that is a FIFO is refused, not waited on
    ("spec that is a FIFO", {"fifo.toml": None}, ["campaign", "{tmp}/fifo.toml", "--out", "{tmp}/o"], 2,
     ("fifo.toml", "not a regular file")),
]


@pytest.mark.parametrize("files, argv, status, words",
                         [pytest.param(f, a, s, w, id=i) for i, f, a, s, w in SECOND_ROUND_CLI])
def test_second_round_cli_refuses_with_one_line(files, argv, status, words, capsys, tmp_path):
    before = {}
    for name, content in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        if content is None:
            os.mkfifo(tmp_path / name)
        else:
            (tmp_path / name).write_text(content.replace("{tmp}", str(tmp_path)))
            before[name] = (tmp_path / name).read_bytes()
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    code, _, err = run_cli(argv, capsys)
    assert_one_line(code, err, status, words)
    assert not (tmp_path / "o" / "cases").exists() or not any((tmp_path / "o" / "cases").iterdir())
    for name, content in before.items():                     # nothing the user had is changed
        assert (tmp_path / name).read_bytes() == content, name


def test_a_spec_never_loads_the_library_it_names(tmp_path, capsys):
    """The library's constructor would write a marker: it never runs, with or without a compiler."""
    from uavtools.control.cbuild import find_compiler
    marker = tmp_path / "ran"
    library = tmp_path / "evil.so"
    if find_compiler():
        (tmp_path / "evil.c").write_text('#include <stdio.h>\n__attribute__((constructor)) static void ran(void) '
                                         f'{{ FILE *f = fopen("{marker}", "w"); if (f) fclose(f); }}\n')
        subprocess.run([find_compiler(), "-shared", "-fPIC", "-o", str(library), str(tmp_path / "evil.c")],
                       check=True)
    else:
        library.write_text("not a library")
    (tmp_path / "s.toml").write_text(_SIL_SPEC.format(controller=library))
    code, _, err = run_cli(["campaign", tmp_path / "s.toml", "--out", tmp_path / "o", "--workers", "1"], capsys)
    assert_one_line(code, err, 2, ("case.controller", "--allow-code"))
    assert not marker.exists()


def test_a_library_that_crashes_in_its_step_is_one_line(tmp_path, capsys):
    """SIGSEGV in the user library's step: the run is in a child process, the parent reports it."""
    from uavtools.control.cbuild import HEADER, find_compiler
    if not find_compiler():
        pytest.skip("no C compiler (apt-get install gcc): the crashing library cannot be built")
    source = tmp_path / "crash.c"
    source.write_text('#include "uavtools_controller.h"\n#include <stddef.h>\n'
                      'int uavtools_controller_abi(void) { return UAVTOOLS_CONTROLLER_ABI; }\n'
                      'static int state;\n'
                      'void *uavtools_controller_create(const uavtools_controller_config *c, char *e, int n) '
                      '{ (void)c; (void)e; (void)n; return &state; }\n'
                      'int uavtools_controller_step(void *s, double t, const double *in, const double *ref, '
                      'double *out) { (void)s; (void)t; (void)in; (void)ref; '
                      'out[0] = *(volatile double *)NULL; return 0; }\n'
                      'const char *uavtools_controller_error(void *s) { (void)s; return ""; }\n'
                      'void uavtools_controller_destroy(void *s) { (void)s; }\n')
    library = tmp_path / "libcrash.so"
    build = subprocess.run([find_compiler(), "-shared", "-fPIC", f"-I{HEADER.parent}", "-o", str(library),
                            str(source)], capture_output=True, text=True)
    if build.returncode != 0:
        pytest.fail(f"the crashing library does not build against the ABI header: {build.stderr[:500]}")
    code, out, err = run_cli(["sil", "--controller", library, "--time", "1", "--allow-code"], capsys)
    assert_one_line(code, err, 2, ("libcrash.so", "crashed the run", "SIGSEGV"))


def test_simulate_refuses_a_pace_that_would_never_return(plant_trim):
    from uavtools.simulation import SimulationError, simulate
    with pytest.raises(SimulationError, match="pace"):
        simulate(trim=plant_trim, duration=2.0, pace=1e-9)


@pytest.fixture(scope="module")
def plant_trim():
    return ut.trim("UltraStick25e")


def test_file_names_from_user_text_stay_in_their_folder():
    """A dispersion name holding '/' (or '..') names a plot file in the plots folder, never a
    sub-folder or a file elsewhere."""
    from uavtools.campaigns.report import safe_file_name
    for name in ("aero_scale.Cl.p/2.png", "../../etc/passwd", "/abs/path.png", ".hidden", "a\x00b"):
        safe = safe_file_name(name)
        assert "/" not in safe and "\x00" not in safe and not safe.startswith(".") and safe
    assert safe_file_name("metric_vs_aero_scale.Cl.p.png") == "metric_vs_aero_scale.Cl.p.png"


def test_a_campaign_of_the_c_law_without_a_compiler_fails_before_the_first_case(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))           # no cc, gcc or clang
    monkeypatch.delenv("CC", raising=False)
    (tmp_path / "s.toml").write_text(_SIL_SPEC.format(controller="baseline-c"))
    code, _, err = run_cli(["campaign", tmp_path / "s.toml", "--out", tmp_path / "o", "--workers", "1"], capsys)
    assert_one_line(code, err, 2, ("case.controller", "no C compiler"))
    assert not (tmp_path / "o").exists()
