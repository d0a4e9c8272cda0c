"""Shared fixtures: the generated tree, the schema folder, FDMs in SI-friendly form."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from uavtools.fdm.session import open_fdm

PROJECT = Path(__file__).resolve().parents[1]
ROOT = PROJECT / "aircraft_xml"


#: files JSBSim publishes (not carried by this repository): the XSDs of its configuration files
SCHEMA_FILES = ("JSBSim.xsd", "JSBSimCommon.xsd", "JSBSimSystem.xsd", "JSBSimScript.xsd")
SCHEMA_REASON = ("JSBSim's XML schemas (JSBSim.xsd, JSBSimCommon.xsd, JSBSimSystem.xsd, JSBSimScript.xsd, at "
                 "the root of the JSBSim source repository, github.com/JSBSim-Team/jsbsim; the jsbsim wheel "
                 "does not ship them) are not here; set JSBSIM_SCHEMA_DIR to a folder holding them to run "
                 "the schema checks")
REFERENCE_REASON = ("the published-parameter dumps (faser.json etc., each number with its public source, kept "
                    "outside this repository beside the project: ../shared/reference in CI, see its "
                    "README.md) are not here; set UAVTOOLS_REFERENCE_DIR to the folder holding them to "
                    "compare the descriptions' data with them")


def _outside_folder(variable: str, files, reason: str) -> Path:
    """A folder of outside data named by an environment variable; the test skips (with ``reason``)
    where the variable is unset or the folder lacks the files. .ci/run sets every such variable and
    fails if the files are missing, so CI never skips these tests."""
    value = os.environ.get(variable)
    if not value:
        pytest.skip(f"{reason} ({variable} is unset)")
    path = Path(value)
    missing = [f for f in files if not (path / f).is_file()]
    if missing:
        pytest.skip(f"{reason} ({variable}={path} lacks {', '.join(missing)})")
    return path


@pytest.fixture(scope="session")
def schema_dir() -> Path:
    """The JSBSim XSDs (``$JSBSIM_SCHEMA_DIR``)."""
    return _outside_folder("JSBSIM_SCHEMA_DIR", SCHEMA_FILES, SCHEMA_REASON)


@pytest.fixture(scope="session")
def reference_dir() -> Path:
    """The published-parameter dumps (``$UAVTOOLS_REFERENCE_DIR``)."""
    return _outside_folder("UAVTOOLS_REFERENCE_DIR", ("faser.json",), REFERENCE_REASON)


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
