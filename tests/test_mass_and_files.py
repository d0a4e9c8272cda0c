"""Mass properties read back from JSBSim; schema validity; warning-free load; byte-identical build."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from uavtools.check import check_aircraft
from uavtools.fdm.session import open_fdm
from uavtools.generate import build
from uavtools.xmlio import SchemaSet

from conftest import PROJECT, ROOT

KG_PER_SLUG = 32.174049 * 0.45359237  # JSBSim: 1 slug = 32.174049 lbm
SLUGFT2_TO_KGM2 = KG_PER_SLUG * 0.3048 ** 2
AIRCRAFT = ("Aerosonde", "Beaver", "FASER", "UltraStick25e", "UltraStick25e_doc2011")


def test_mass_cg_and_inertia_tensor_equal_r765(ultrastick):
    fdm = ultrastick.fdm
    fdm["ic/h-sl-ft"] = 1000.0
    fdm.run_ic()
    J = np.array(fdm.get_mass_balance().get_J()) * SLUGFT2_TO_KGM2
    expected = np.array([[0.07151, 0.0, -0.014], [0.0, 0.08636, 0.0], [-0.014, 0.0, 0.15364]])
    np.testing.assert_allclose(J, expected, rtol=1e-12, atol=1e-15)
    assert fdm["inertia/mass-slugs"] * KG_PER_SLUG == pytest.approx(1.959, rel=1e-12)
    cg_structural_m = np.array(fdm.get_mass_balance().get_xyz_cg()).ravel() * 0.0254
    np.testing.assert_allclose(cg_structural_m, [-0.222, 0.0, -0.046], atol=1e-8)


def test_aero_point_is_aft_of_cg_and_thrust_line_above(ultrastick):
    """The UMN frame trap: AeroCenter - rCG = -4.5 mm (body x fwd) -> 4.5 mm aft in JSBSim."""
    fdm = ultrastick.fdm
    fdm["ic/h-sl-ft"] = 1000.0
    fdm.run_ic()
    rp = np.array(fdm.get_aircraft().get_xyz_rp()).ravel() * 0.0254
    cg = np.array(fdm.get_mass_balance().get_xyz_cg()).ravel() * 0.0254
    # JSBSim's metre -> inch factor has 9 digits, hence 1e-8 m
    assert rp[0] - cg[0] == pytest.approx(0.0045, abs=1e-8)   # structural x is aft
    assert rp[2] - cg[2] == pytest.approx(0.0, abs=1e-8)
    thruster_z_m = fdm["propulsion/engine/z-position"] * 0.0254
    assert thruster_z_m - cg[2] == pytest.approx(0.046, abs=1e-8)   # structural z is up


def test_faser_mass_cg_and_inertia_tensor_equal_r765():
    """FASER r765: Ixz = -0.18981451275 is the product of inertia, so the tensor's (1,3) is +."""
    fdm = open_fdm("FASER", root=ROOT).fdm
    fdm["ic/h-sl-ft"] = 1000.0
    fdm.run_ic()
    J = np.array(fdm.get_mass_balance().get_J()) * SLUGFT2_TO_KGM2
    expected = np.array([[0.8568, 0.0, 0.18981451275], [0.0, 1.0095, 0.0],
                         [0.18981451275, 0.0, 1.7005]])
    np.testing.assert_allclose(J, expected, rtol=1e-12, atol=1e-15)
    assert fdm["inertia/mass-slugs"] * KG_PER_SLUG == pytest.approx(7.411, rel=1e-12)
    cg_structural_m = np.array(fdm.get_mass_balance().get_xyz_cg()).ravel() * 0.0254
    np.testing.assert_allclose(cg_structural_m, [-0.315, 0.0, -0.072], atol=1e-8)


def test_faser_aero_point_is_ahead_of_cg_and_thrust_line_above():
    """FASER: AeroCenter - rCG = +5 mm (body x fwd) -> 5 mm ahead (structural x smaller)."""
    fdm = open_fdm("FASER", root=ROOT).fdm
    fdm["ic/h-sl-ft"] = 1000.0
    fdm.run_ic()
    rp = np.array(fdm.get_aircraft().get_xyz_rp()).ravel() * 0.0254
    cg = np.array(fdm.get_mass_balance().get_xyz_cg()).ravel() * 0.0254
    assert rp[0] - cg[0] == pytest.approx(-0.005, abs=1e-8)
    assert rp[2] - cg[2] == pytest.approx(0.0, abs=1e-8)
    assert fdm["propulsion/engine/z-position"] * 0.0254 - cg[2] == pytest.approx(0.072, abs=1e-8)


def test_every_generated_file_validates_against_the_jsbsim_schemas(schema_dir):
    schemas = SchemaSet(schema_dir)
    files = sorted(ROOT.rglob("*.xml")) + sorted((PROJECT / "scripts").glob("*.xml"))
    assert len(files) >= 15
    errors = [e for f in files for e in schemas.errors(f)]
    assert errors == []


def test_schema_check_catches_an_engine_location(schema_dir, tmp_path):
    """Negative control: JSBSim only warns about an engine <location>; the schema rejects it."""
    src = ROOT / "aircraft/UltraStick25e/UltraStick25e.xml"
    bad = tmp_path / "bad.xml"
    text = src.read_text().replace('<engine file="EFlitePower25">',
                                   '<engine file="EFlitePower25">\n<location unit="M"><x>0</x>'
                                   '<y>0</y><z>0</z></location>')
    bad.write_text(text)
    assert SchemaSet(schema_dir).errors(bad)


@pytest.mark.parametrize("aircraft", AIRCRAFT)
def test_loads_in_fgfdmexec_without_any_warning(aircraft):
    session = open_fdm(aircraft, root=ROOT)
    session.fdm["ic/h-sl-ft"] = 300.0
    session.fdm.run_ic()
    for _ in range(20):
        session.fdm.run()
    assert session.log.problems() == []
    assert [level for level, _ in session.log.records if level not in ("DEBUG", "INFO", "BULK")] == []


def test_warning_detector_sees_jsbsim_warnings(tmp_path):
    """Negative control: a copy with an engine <location> makes JSBSim print 'ignored'."""
    root = tmp_path / "root"
    shutil.copytree(ROOT, root)
    path = root / "aircraft/UltraStick25e/UltraStick25e.xml"
    path.write_text(path.read_text().replace(
        '<engine file="EFlitePower25">',
        '<engine file="EFlitePower25">\n<location unit="M"><x>0</x><y>0</y><z>0</z></location>'))
    session = open_fdm("UltraStick25e", root=root)
    assert any("ignored" in p.lower() for p in session.log.problems())


@pytest.mark.parametrize("script", ["UltraStick25e_motor_start", "FASER_motor_start", "Aerosonde_engine_start"])
def test_jsbsim_command_line_runs_the_script_cleanly(script):
    jsbsim_cli = Path(sys.executable).with_name("jsbsim")
    result = subprocess.run([str(jsbsim_cli), "--root", str(ROOT), "--script",
                             f"../scripts/{script}.xml", "--nohighlight"],
                            capture_output=True, text=True, timeout=120)
    output = result.stdout + result.stderr
    assert result.returncode == 0, output[-2000:]
    lowered = output.lower()
    for word in ("warning", "ignored", "failed to tie", "nan", "error"):
        assert word not in lowered, f"{word!r} in jsbsim output"
    assert "executed at time: 10" in output


def test_regeneration_is_byte_identical_to_the_committed_tree(tmp_path):
    report = build(tmp_path)
    generated = {str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file()}
    committed = {str(p.relative_to(ROOT)) for p in ROOT.rglob("*") if p.is_file()}
    assert generated == committed
    for rel in sorted(generated):
        assert (tmp_path / rel).read_bytes() == (ROOT / rel).read_bytes(), rel
    assert set(report.aircraft) == set(AIRCRAFT)


def test_check_reports_description_values():
    results = check_aircraft(["UltraStick25e"], root=ROOT)
    assert results[0].ok
    assert results[0].mass_kg == pytest.approx(1.959, rel=1e-12)


@pytest.mark.parametrize("planet, earth_rate", [("flat", False), ("wgs84", True)])
def test_flat_planet_has_no_earth_rotation(planet, earth_rate):
    session = open_fdm("UltraStick25e", root=ROOT, planet=planet)
    fdm = session.fdm
    fdm["ic/h-sl-ft"] = 300.0
    fdm["ic/lat-geod-rad"] = 0.78
    fdm["ic/u-fps"] = 50.0
    fdm.run_ic()
    inertial_minus_relative = abs(fdm["velocities/ri-rad_sec"] - fdm["velocities/r-rad_sec"])
    assert (inertial_minus_relative > 1e-5) == earth_rate


def test_atomic_write_syncs_before_the_rename_and_keeps_the_mode(tmp_path, monkeypatch):
    import os
    import stat

    from uavtools import files
    events = []
    real_fsync, real_replace = os.fsync, os.replace
    monkeypatch.setattr(files.os, "fsync", lambda fd: (events.append("fsync"), real_fsync(fd))[1])
    monkeypatch.setattr(files.os, "replace", lambda a, b: (events.append("replace"), real_replace(a, b))[1])
    target = tmp_path / "out.txt"
    files.write_atomic(target, b"first")
    assert events[:2] == ["fsync", "replace"] and stat.S_IMODE(target.stat().st_mode) == 0o644
    target.chmod(0o600)
    files.write_atomic(target, b"second")
    assert target.read_bytes() == b"second" and stat.S_IMODE(target.stat().st_mode) == 0o600
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_the_planet_files_the_plant_loads_are_valid(schema_dir, tmp_path):
    from uavtools.earth import WGS84, flat_planet
    from uavtools.fdm.planets import planet_xml
    path = tmp_path / "flat.xml"
    path.write_bytes(planet_xml(flat_planet(0.7806)))
    assert SchemaSet(schema_dir).errors(path) == []
    assert WGS84.builtin     # JSBSim's own Earth: nothing to load
