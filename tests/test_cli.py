"""The command line's paths: every command's readable table and JSON, the output files, units on
the options, and the build that leaves unchanged files alone."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest
from scipy.io import loadmat

from conftest import ROOT

DEG = math.pi / 180


def uavtools(*args, check=True):
    run = subprocess.run([sys.executable, "-m", "uavtools", *args], capture_output=True, text=True)
    if check:
        assert run.returncode == 0, run.stderr
    return run


def test_trim_table_mat_and_ic(tmp_path):
    run = uavtools("trim", "UltraStick25e", "--V_s", "17", "--mat", str(tmp_path / "t.mat"),
                   "--ic", str(tmp_path / "t_ic.xml"))
    text = run.stdout
    assert text.startswith("trim of UltraStick25e (flat Earth): converged in ")
    for line in ("state:", "inputs:", "residuals (max", "  V_s ", "  engine_speed", "rpm)"):
        assert line in text, line
    tc = loadmat(tmp_path / "t.mat", squeeze_me=True, struct_as_record=False)["TrimCondition"]
    assert tc.WindAxesIni[0] == pytest.approx(17.0, abs=1e-9)
    assert "ubody" in (tmp_path / "t_ic.xml").read_text()


def test_the_trim_s_initial_condition_file_is_schema_valid(tmp_path, schema_dir):
    uavtools("trim", "UltraStick25e", "--V_s", "17", "--ic", str(tmp_path / "t_ic.xml"))
    from uavtools.xmlio import SchemaSet
    assert SchemaSet(schema_dir).errors(tmp_path / "t_ic.xml") == []


def test_units_on_options_are_checked_against_the_field(tmp_path):
    """--V_s 17deg used to trim at 0.297 m/s and --h 100deg at 1.745 m."""
    for args, field in ((["--V_s", "17deg"], "V_s"), (["--h", "100deg"], "h"),
                        (["--gamma", "3m/s"], "gamma"), (["--psidot", "20deg"], "psidot")):
        run = uavtools("trim", *args, check=False)
        assert run.returncode == 2, args
        line, = run.stderr.strip().splitlines()
        assert field in line and "is not a unit of" in line and "Traceback" not in run.stderr
    run = uavtools("trim", "--V_s", "33.04535kt", "--h", "328.084ft", "--psidot=10deg/s", "--json")
    data = json.loads(run.stdout)
    assert data["target"]["V_s"] == pytest.approx(17.0, rel=1e-6)
    assert data["target"]["h"] == pytest.approx(100.0, rel=1e-6)
    assert data["target"]["psidot"] == pytest.approx(10 * DEG, rel=1e-12)


#: a mode-table row: model, mode name, eigenvalue (real [imaginary j]), damping, wn rad/s
_MODE_ROW = re.compile(r"^(\w+)\s+(\S(?:.*?\S)?)\s+([+-]\d\.\d+e[+-]\d+)(?:\s*([+-]\d\.\d+e[+-]\d+)j)?"
                       r"\s+(-?\d+\.\d+)\s+(\d+\.\d+)\s")


def _printed_value(text: str, section: str, name: str) -> float:
    """The number printed for ``name`` under ``section:`` of a trim table."""
    block = text.split(f"\n{section}:\n", 1)[1]
    match = re.search(rf"^  {re.escape(name)}\s+(\S+) ", block, re.MULTILINE)
    assert match, (section, name)
    return float(match.group(1))


def test_linearize_table(tmp_path):
    """The table's trim values and modes and the .mat's matrices are the Python API's numbers on
    the same target (a fresh plant each: the same bits), to the table's printed digits and to
    1e-12 in the file."""
    import uavtools as ut
    text = uavtools("linearize", "--V_s", "17", "--mat", str(tmp_path / "l.mat")).stdout
    assert "linear models of UltraStick25e at V_s 17 m/s" in text
    assert "longitudinal  states u, w, q, theta, Ze, engine_speed; inputs elevator, throttle" in text
    assert "short period" in text and "Dutch roll" in text
    assert loadmat(tmp_path / "l.mat")["linmodel"].size
    trim = ut.trim("UltraStick25e", {"V_s": 17.0})
    models = ut.linearize(trim)
    # the trim: 9 significant digits printed
    for name in ("u", "w", "theta", "alpha", "engine_speed"):
        assert _printed_value(text, "state", name) == pytest.approx(trim.state[name], rel=1e-8), name
    for name in ("throttle", "elevator", "rudder", "aileron"):
        assert _printed_value(text, "inputs", name) == pytest.approx(trim.inputs[name], rel=1e-8), name
    # the modes with a dynamics (the near-zero position, heading and altitude eigenvalues are
    # rounding): eigenvalue to its 5 printed digits, damping and wn to their 4 decimals
    rows = {(m[1], m[2]): m for m in (_MODE_ROW.match(line) for line in text.splitlines()) if m}
    expected = [m for m in models.modes() if m.wn > 5e-3]
    assert {(m.model, m.name) for m in expected} <= set(rows)
    assert {("full", "short period"), ("full", "phugoid"), ("full", "Dutch roll"), ("lateral", "spiral"),
            ("longitudinal", "phugoid"), ("short_period", "short period"), ("lateral", "roll subsidence")
            } <= {(m.model, m.name) for m in expected}
    for mode in expected:
        row = rows[(mode.model, mode.name)]
        assert float(row[3]) == pytest.approx(mode.real, rel=1e-4), mode
        assert float(row[4] or 0.0) == pytest.approx(abs(mode.imag), rel=1e-4, abs=1e-12), mode
        assert float(row[5]) == pytest.approx(mode.zeta, abs=1e-4), mode
        assert float(row[6]) == pytest.approx(mode.wn, abs=1e-4), mode
    short_period = rows[("full", "short period")]
    assert 5.0 < float(short_period[6]) < 50.0 and 0.3 < float(short_period[5]) < 1.0   # a real short period
    # the UMN linmodel, longmod, spmod and latmod structures: the API's matrices
    mat = loadmat(tmp_path / "l.mat", struct_as_record=False)
    for key, name in (("linmodel", "full"), ("longmod", "longitudinal"), ("spmod", "short_period"),
                      ("latmod", "lateral")):
        model = models.models[name]
        for matrix in ("A", "B", "C", "D"):
            stored = getattr(mat[key][0, 0], matrix)
            assert stored.shape == getattr(model, matrix).shape, (key, matrix)
            assert np.allclose(stored, getattr(model, matrix), rtol=1e-12, atol=1e-12), (key, matrix)


def test_simulate_json_table_csv_and_npz(tmp_path):
    run = uavtools("simulate", "--time", "2", "--doublet", "elevator", "1deg", "--turbulence", "2",
                   "--wind-speed", "3", "--wind-from", "30deg", "--csv", str(tmp_path / "r.csv"),
                   "--npz", str(tmp_path / "r.npz"), "--json")
    data = json.loads(run.stdout)
    assert data["status"] == "completed" and data["frames"] == 100
    assert set(data["summary"]) == {"V_s", "alpha", "beta", "h", "phi", "theta", "q", "p", "r"}
    assert data["summary"]["q"]["max"] > 0.01
    assert (tmp_path / "r.csv").read_text().startswith("time [s],phi [rad]")
    assert np.load(tmp_path / "r.npz")["V_s"].shape == (100,)
    text = uavtools("simulate", "FASER", "--time", "1", "--no-actuators", "--no-sensors").stdout
    assert text.startswith("FASER: completed") and "  V_s    min" in text


def test_doublet_and_sweep_tables():
    """The doublet's error table and the sweep's rows are the Python API's numbers for the same
    arguments, to the printed digits; the doublet really moved the aircraft (the errors are
    relative to a nonlinear peak of a real size) and 40 m/s is beyond the motor."""
    from uavtools.simulation.workflows import airspeed_sweep, doublet_response
    text = uavtools("doublet", "--surface", "rudder", "--amplitude", "1deg", "--time", "2").stdout
    assert text.startswith("rudder doublet on UltraStick25e at V_s 17 m/s")
    assert "full" in text and "lateral" in text and "%" in text
    response = doublet_response("UltraStick25e", surface="rudder", amplitude=1 * DEG, run_time=2.0)
    printed = {}
    for line in text.splitlines()[1:]:
        model, *pairs = line.split()
        printed[model] = {pairs[i]: float(pairs[i + 1]) for i in range(0, len(pairs), 3)}
        assert pairs[2::3] == ["%"] * (len(pairs) // 3), line
    assert set(printed) == {"full", "lateral"}
    for model, errors in response.errors.items():
        assert set(printed[model]) == set(errors), model
        for output, error in errors.items():
            assert printed[model][output] == pytest.approx(100 * error, abs=0.0051), (model, output)
            assert 0 < error < 0.03, (model, output)
    assert np.max(np.abs(response.responses["nonlinear"]["r"])) > 1 * DEG        # rad/s: it yawed
    text = uavtools("sweep", "--V_s", "15,40").stdout
    assert "alpha deg" in text and "throttle" in text and "elevator deg" in text
    assert "no trim:" in text         # 40 m/s is beyond the motor
    sweep = airspeed_sweep("UltraStick25e", [15.0, 40.0], progress=False)
    rows = {line.split()[0]: line.split() for line in text.splitlines() if re.match(r"^\s*\d+\.\d\d ", line)}
    assert set(rows) == {"15.00", "40.00"}
    ok, beyond = sweep.rows
    assert ok["ok"] and not beyond["ok"] and rows["40.00"][1:3] == ["no", "trim:"]
    V, alpha_deg, throttle, elevator_deg = (float(v) for v in rows["15.00"][:4])
    assert V == 15.0
    assert alpha_deg == pytest.approx(math.degrees(ok["alpha"]), abs=5.1e-4)
    assert throttle == pytest.approx(ok["throttle"], abs=5.1e-5)
    assert elevator_deg == pytest.approx(math.degrees(ok["elevator"]), abs=5.1e-4)
    modes = dict(re.findall(r"([A-Za-z][A-Za-z ]*?) (\d[\d.e+-]*/-?\d\.\d\d)", text.splitlines()[1]))
    assert set(modes) == set(ok["modes"])
    for name, pair in modes.items():
        wn, zeta = (float(v) for v in pair.split("/"))
        assert wn == pytest.approx(ok["modes"][name]["wn"], rel=5.1e-3), name
        assert zeta == pytest.approx(ok["modes"][name]["zeta"], abs=5.1e-3), name


def test_doublet_refuses_an_input_without_a_role():
    run = uavtools("doublet", "--surface", "l_flap", check=False)
    assert run.returncode == 2 and "with a role" in run.stderr


def test_icd_inputs_check_and_build_tables(tmp_path):
    text = uavtools("icd", "FASER", "--out", str(tmp_path)).stdout
    assert "cmd_throttle" in text and "sensor_hz" in text and (tmp_path / "icd.xlsx").is_file()
    text = uavtools("inputs", "UltraStick25e").stdout
    assert "aileron" in text and "drives l_aileron -1, r_aileron +1" in text and "role roll" in text
    data = json.loads(uavtools("inputs", "--json").stdout)
    assert [i["name"] for i in data["inputs"]][:3] == ["throttle", "elevator", "rudder"]
    text = uavtools("check", "UltraStick25e").stdout
    assert text.startswith("UltraStick25e: ok") and "mass 1.9590 kg" in text
    text = uavtools("build", "--out", str(tmp_path / "root")).stdout
    assert "written" in text and "aircraft/FASER/FASER.xml" in text


def test_check_validates_against_the_schemas(schema_dir):
    text = uavtools("check", "UltraStick25e", "--schema-dir", str(schema_dir)).stdout
    assert text.startswith("UltraStick25e: ok") and "files valid" in text


def test_build_leaves_unchanged_files_alone(tmp_path):
    from uavtools.generate import build
    first = build(tmp_path)
    assert set(first.changed) == {path for path, _ in first.files}
    stamps = {p: os.stat(tmp_path / p).st_mtime_ns for p, _ in first.files}
    second = build(tmp_path)
    assert second.changed == ()
    assert {p: os.stat(tmp_path / p).st_mtime_ns for p, _ in second.files} == stamps
    target = tmp_path / "aircraft/UltraStick25e/UltraStick25e.xml"
    target.write_text("edited by hand")
    third = build(tmp_path)
    assert third.changed == ("aircraft/UltraStick25e/UltraStick25e.xml",)
    assert target.read_bytes() == (ROOT / "aircraft/UltraStick25e/UltraStick25e.xml").read_bytes()


def test_cli_build_json_reports_what_changed(tmp_path):
    uavtools("build", "--out", str(tmp_path))
    report = json.loads(uavtools("build", "--out", str(tmp_path), "--json").stdout)
    assert report["changed"] == [] and len(report["files"]) >= 20


def test_a_reader_that_goes_away_ends_the_command_quietly():
    """uavtools ... | head: no traceback, no message, a non-zero exit (the pipe's reader is closed
    before the command writes, so the write always fails)."""
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        run = subprocess.run([sys.executable, "-m", "uavtools", "inputs", "--json"], stdout=write_end,
                             stderr=subprocess.PIPE, text=True, timeout=600)
    finally:
        os.close(write_end)
    assert run.stderr == "" and run.returncode == 1


def test_a_broken_pipe_that_is_not_the_output_is_reported(monkeypatch, capsys):
    from uavtools import cli
    from uavtools.cli import aircraft as cli_aircraft

    def broken(args):
        raise BrokenPipeError(32, "Broken pipe")
    monkeypatch.setattr(cli_aircraft, "_cmd_inputs", broken)
    assert cli.main(["inputs"]) == 1
    assert capsys.readouterr().err.startswith("uavtools: error: [Errno 32] Broken pipe")


def test_a_diverged_run_exits_4_and_a_run_that_completes_0(tmp_path):
    """A divergence is not a missing trim: it has its exit status (4), the time and the cause on
    one error line, and the log up to it still written."""
    from uavtools.errors import EXIT_DIVERGED, EXIT_NO_TRIM
    assert EXIT_DIVERGED == 4 and EXIT_DIVERGED != EXIT_NO_TRIM
    csv = tmp_path / "run.csv"
    run = subprocess.run([sys.executable, "-m", "uavtools", "simulate", "--doublet", "elevator", "5deg",
                          "--doublet-start", "0.5", "--doublet-duration", "14", "--time", "30",
                          "--no-sensors", "--json", "--csv", str(csv)],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 4, run.stderr
    data = json.loads(run.stdout)
    assert data["status"] == "diverged"
    assert run.stderr.strip().splitlines() == [run.stderr.strip()]
    assert re.search(r"stopped at t = (\d+\.\d+) s: height above ground .* \(ground contact\)", run.stderr)
    t_stop = float(re.search(r"t = (\d+\.\d+) s", run.stderr).group(1))
    rows = csv.read_text().splitlines()
    assert 1 < len(rows) and float(rows[-1].split(",")[0]) <= t_stop
    calm = subprocess.run([sys.executable, "-m", "uavtools", "simulate", "--time", "1", "--json"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert calm.returncode == 0 and json.loads(calm.stdout)["status"] == "completed"
