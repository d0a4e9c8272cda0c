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
