"""Shared fixtures: the generated tree, the schema folder, FDMs in SI-friendly form."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from uavtools.fdm.session import open_fdm

PROJECT = Path(__file__).resolve().parents[1]
ROOT = PROJECT / "aircraft_xml"


@pytest.fixture(scope="session")
def schema_dir() -> Path:
    path = Path(os.environ.get("JSBSIM_SCHEMA_DIR", PROJECT.parent / "shared" / "jsbsim-schema"))
    if not (path / "JSBSim.xsd").is_file():
        pytest.fail(f"JSBSim schemas not found in {path}; set JSBSIM_SCHEMA_DIR")
    return path


@pytest.fixture
def ultrastick():
    """A fresh Ultra Stick 25e on the non-rotating planet, JSBSim step 1/200 s."""
    return open_fdm("UltraStick25e", root=ROOT, planet="flat")


#: the direct surface inputs (rad, UMN signs) under the short names the aero tests use
SURFACE_INPUTS = {"de": "fcs/direct/elevator-rad", "dr": "fcs/direct/rudder-rad",
                  "daL": "fcs/direct/l-aileron-rad", "daR": "fcs/direct/r-aileron-rad",
                  "dfL": "fcs/direct/l-flap-rad", "dfR": "fcs/direct/r-flap-rad"}


def write_flight_state(fdm, uvw, pqr, surfaces, h_m, euler=(0.0, 0.0, 0.0), turbulence=(0.0, 0.0, 0.0)):
    """Impose body velocity (m/s), body rates (rad/s), surfaces (rad), height (m), Euler angles and
    turbulence rates, and evaluate JSBSim there once (run_ic in trim mode: nothing integrates)."""
    ft = 0.3048
    for name, value in zip(("ic/u-fps", "ic/v-fps", "ic/w-fps"), uvw):
        fdm[name] = value / ft
    for name, value in zip(("ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"), pqr):
        fdm[name] = value
    for name, value in zip(("ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad"), euler):
        fdm[name] = value
    fdm["ic/h-sl-ft"] = h_m / ft
    for axis, value in zip("pqr", turbulence):
        fdm[f"atmosphere/external/{axis}-turb-rad_sec"] = value
    for key, prop in SURFACE_INPUTS.items():
        fdm[prop] = surfaces[key]
    fdm.set_trim_status(True)
    try:
        fdm.run_ic()
    finally:
        fdm.set_trim_status(False)
