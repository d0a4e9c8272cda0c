"""The command line's paths: every command's readable table and JSON, the output files, units on
the options, and the build that leaves unchanged files alone."""

from __future__ import annotations

import json
import math
import os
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


def test_linearize_table(tmp_path):
    text = uavtools("linearize", "--V_s", "17", "--mat", str(tmp_path / "l.mat")).stdout
    assert "linear models of UltraStick25e at V_s 17 m/s" in text
    assert "longitudinal  states u, w, q, theta, Ze, engine_speed; inputs elevator, throttle" in text
    assert "short period" in text and "Dutch roll" in text
    assert loadmat(tmp_path / "l.mat")["linmodel"].size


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
    text = uavtools("doublet", "--surface", "rudder", "--amplitude", "1deg", "--time", "2").stdout
    assert text.startswith("rudder doublet on UltraStick25e at V_s 17 m/s")
    assert "full" in text and "lateral" in text and "%" in text
    text = uavtools("sweep", "--V_s", "15,40").stdout
    assert "alpha deg" in text and "throttle" in text and "elevator deg" in text
    assert "no trim:" in text         # 40 m/s is beyond the motor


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

    def broken(args):
        raise BrokenPipeError(32, "Broken pipe")
    monkeypatch.setattr(cli, "_cmd_inputs", broken)
    assert cli.main(["inputs"]) == 1
    assert capsys.readouterr().err.startswith("uavtools: error: [Errno 32] Broken pipe")
