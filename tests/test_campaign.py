"""Campaigns: expansion, determinism across executors, resume, failures, the results folder."""

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from uavtools.campaigns import campaign, load_spec
from uavtools.campaigns.cases import _Plants, case_environment, dispersed_description
from uavtools.campaigns.flight import case_sensors
from uavtools.campaigns.store import read_records
from uavtools.cli import main
from uavtools.describe import load_builtin
from uavtools.errors import InputError

HERE = Path(__file__).parent


def _sil_spec(samples=3, chunk_size=2, controller="baseline", **extra):
    return {"campaign": {"name": "t", "samples": samples, "seed": 11, "chunk_size": chunk_size, **extra},
            "case": {"kind": "sil", "duration_s": 2.0, "controller": controller,
                     "environment": {"turbulence_wind20_mps": 2.0}},
            "dispersions": {"target.V_s": {"grid": [15.0, 19.0]},
                            "wind_speed_mps": {"distribution": "uniform", "low": 0.0, "high": 3.0},
                            "sensor_bias.p": {"distribution": "normal", "mean": 0.0, "sigma": 0.01}}}


def _comparable(records):
    return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in records]


@pytest.fixture(scope="module")
def serial_run():
    return campaign(_sil_spec(), workers=1)


# --- the specification ----------------------------------------------------------------------------
def test_grid_expands_to_the_exact_product():
    spec = load_spec({"case": {"kind": "trim"},
                      "dispersions": {"target.V_s": {"grid": [14.0, 17.0, 20.0]},
                                      "target.h": {"grid": {"start": 50.0, "stop": 250.0, "num": 3}}}})
    cases = spec.cases()
    got = [(c.parameters["target.V_s"], c.parameters["target.h"]) for c in cases]
    assert got == [(v, h) for v in (14.0, 17.0, 20.0) for h in (50.0, 150.0, 250.0)]
    assert [c.case_id for c in cases] == [f"c{i:06d}" for i in range(9)]


def test_normal_and_uniform_draws_have_their_moments():
    n = 4000
    spec = load_spec({"campaign": {"samples": n, "seed": 3}, "case": {"kind": "trim"},
                      "dispersions": {"mass_scale": {"distribution": "normal", "mean": 1.0, "sigma": 0.05},
                                      "cg_shift_x_m": {"distribution": "uniform", "low": -0.02, "high": 0.04}}})
    cases = spec.cases()
    m = np.array([c.parameters["mass_scale"] for c in cases])
    x = np.array([c.parameters["cg_shift_x_m"] for c in cases])
    # sampling error of the mean sigma/sqrt(n), of the standard deviation about sigma/sqrt(2n): 4 of each
    assert abs(m.mean() - 1.0) < 4 * 0.05 / math.sqrt(n)
    assert abs(m.std(ddof=1) - 0.05) < 4 * 0.05 / math.sqrt(2 * n)
    assert x.min() >= -0.02 and x.max() < 0.04
    assert abs(x.mean() - 0.01) < 4 * (0.06 / math.sqrt(12)) / math.sqrt(n)
    assert abs(x.std(ddof=1) - 0.06 / math.sqrt(12)) < 4 * 0.06 / math.sqrt(12) / math.sqrt(2 * n)


def test_adding_a_dispersion_does_not_move_the_others_draws():
    one = load_spec({"campaign": {"samples": 5}, "case": {"kind": "trim"},
                     "dispersions": {"mass_scale": {"distribution": "normal", "mean": 1.0, "sigma": 0.05}}})
    two = load_spec({"campaign": {"samples": 5}, "case": {"kind": "trim"},
                     "dispersions": {"inertia_scale": {"distribution": "normal", "mean": 1.0, "sigma": 0.05},
                                     "mass_scale": {"distribution": "normal", "mean": 1.0, "sigma": 0.05}}})
    assert [c.parameters["mass_scale"] for c in one.cases()] == [c.parameters["mass_scale"] for c in two.cases()]


@pytest.mark.parametrize("raw, field", [
    ({"dispersions": {"mass": {"grid": [1.0]}}}, "dispersions.mass: unknown parameter"),
    ({"dispersions": {"mass_scale": {"distribution": "gauss"}}}, "dispersions.mass_scale: needs grid"),
    ({"dispersions": {"mass_scale": {"distribution": "normal", "mean": 1.0}}}, "dispersions.mass_scale.sigma"),
    ({"dispersions": {"mass_scale": {"distribution": "normal", "mean": 1.0, "sigma": 2.0}}}, "leaves the allowed"),
    ({"dispersions": {"target.speed": {"grid": [1.0]}}}, "target has no member 'speed'"),
    ({"dispersions": {"sensor_bias.q": {"grid": [0.0, 0.0]}}}, "repeats a value"),
    ({"case": {"kind": "fly"}}, "case.kind: one of trim"),
    ({"case": {"kind": "trim", "duration_s": 3.0}}, "case.duration_s"),
    ({"case": {"kind": "trim"}, "dispersions": {"wind_speed_mps": {"grid": [1.0]}}}, "does not fly"),
    ({"campaign": {"chunk_size": 0}}, "campaign.chunk_size"),
    ({"campaign": {"colour": 1}}, "campaign.colour: unknown key"),
    ({"campaign": {"planet": "fdc", "terrain_elevation_m": 300.0}}, "campaign.terrain_elevation_m: the fdc planet has no ground"),
    ({"campaign": {"terrain_elevation_m": 20000.0}}, "campaign.terrain_elevation_m"),
])
def test_a_wrong_spec_names_its_field(raw, field):
    with pytest.raises(InputError, match=field.replace("(", r"\(").replace("[", r"\[")):
        load_spec(raw)


def test_a_misnamed_aero_term_fails_before_any_case_runs():
    with pytest.raises(InputError, match="has no term with regressor 'pee'"):
        campaign({"case": {"kind": "trim"},
                  "dispersions": {"aero_scale.Cl.pee": {"grid": [1.0]}}}, workers=1)


def test_the_cli_rejects_a_bad_spec_with_one_line(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text("[campaign]\nsamples = -1\n")
    assert main(["campaign", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "campaign.samples" in err[0]
    path.write_text("[campaign\n")
    assert main(["campaign", str(path)]) == 2
    assert "not valid TOML" in capsys.readouterr().err


# --- dispersions reach the model -------------------------------------------------------------------
def test_airframe_dispersions_reach_jsbsim():
    spec = load_spec({"case": {"kind": "trim"},
                      "dispersions": {"mass_scale": {"grid": [1.1]}, "cg_shift_x_m": {"grid": [0.01]},
                                      "inertia_scale.Iyy": {"grid": [1.2]}}})
    case = spec.cases()[0]
    plants = _Plants(spec)
    try:
        plant = plants.get(case)
        from uavtools.fdm.mass import mass_properties
        measured = mass_properties(plant.session)
    finally:
        plants.close()
    d = load_builtin("UltraStick25e")
    assert measured["mass_kg"] == pytest.approx(1.1 * d.mass_properties.mass.value, rel=1e-9)
    assert measured["inertia_kgm2"][1][1] == pytest.approx(1.2 * d.mass_properties.Iyy.value, rel=1e-9)
    # structural x is aft: a forward CG shift of 1 cm lowers it by 0.01 m
    assert measured["cg_structural_m"][0] == pytest.approx(-(d.mass_properties.cg.body_m[0] + 0.01), abs=1e-9)


def test_aero_scale_multiplies_one_term():
    d = load_builtin("UltraStick25e")
    scaled = dispersed_description(d, {"aero_scale.Cl.phat": 0.5})
    before = {t.regressor_text: t.value for t in d.aerodynamics.coefficients["Cl"]}
    after = {t.regressor_text: t.value for t in scaled.aerodynamics.coefficients["Cl"]}
    assert after == {k: (0.5 * v if k == "phat" else v) for k, v in before.items()}
    assert scaled.aerodynamics.coefficients["Cm"] == d.aerodynamics.coefficients["Cm"]


def test_sensor_and_environment_dispersions():
    from uavtools import open_plant
    plant = open_plant("UltraStick25e")
    suite = case_sensors(plant, {"sensor_bias.p": 0.01, "sensor_scale.q": 1.05})
    from uavtools.sensors import SensorSuite
    plain = SensorSuite.from_description(plant.interface)
    assert suite.channels["p"].bias == plain.channels["p"].bias + 0.01
    assert suite.channels["q"].scale_factor == plain.channels["q"].scale_factor * 1.05
    env = case_environment({"turbulence_wind20_mps": 2.0}, {"wind_speed_mps": 3.0, "wind_from_rad": 1.0,
                                                            "gust_w_mps": 2.0})
    assert env.turbulence.wind20_mps == 2.0 and env.wind.speed_mps == 3.0 and env.wind.from_direction_rad == 1.0
    assert tuple(env.gust.amplitude_mps) == (0.0, 0.0, 2.0)


# --- determinism across executors ------------------------------------------------------------------
@pytest.mark.parametrize("workers", [2, 3])
def test_local_workers_give_the_serial_bits(serial_run, workers):
    assert serial_run.executor == "serial" and len(serial_run.records) == 6
    assert all(r["status"] == "ok" for r in serial_run.records)
    parallel = campaign(_sil_spec(), workers=workers)
    assert parallel.executor == "processes"
    assert _comparable(parallel.records) == _comparable(serial_run.records)


def test_dask_gives_the_serial_bits(serial_run):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        result = campaign(_sil_spec(), dask=cluster.scheduler_address)
    assert result.executor == "dask"
    assert _comparable(result.records) == _comparable(serial_run.records)


def test_a_dask_run_reports_the_cluster_s_workers():
    """Not this machine's cores: one worker on a 2-core machine is one."""
    distributed = pytest.importorskip("distributed")
    spec = {"campaign": {"name": "t"}, "case": {"kind": "trim"},
            "dispersions": {"target.V_s": {"grid": [15.0, 17.0]}}}
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        result = campaign(spec, dask=cluster.scheduler_address)
    assert (result.executor, result.workers, result.ran) == ("dask", 1, 2)


def test_every_case_differs_in_its_seed(serial_run):
    seeds = [r["parameters"]["seed"] for r in serial_run.records]
    assert len(set(seeds)) == len(seeds)


def test_the_chunk_size_does_not_change_a_record(serial_run):
    """A plant per case, or one plant for all six: a record does not depend on the cases flown
    before it on the same plant (no re-fly of earlier cases is needed anywhere)."""
    for chunk_size in (1, 6):
        run = campaign(_sil_spec(chunk_size=chunk_size), workers=1)
        assert [r["chunk"] for r in run.records] == [i // chunk_size for i in range(6)]
        unchunked = [[{k: v for k, v in r.items() if k != "chunk"} for r in _comparable(records)]
                     for records in (run.records, serial_run.records)]
        assert unchunked[0] == unchunked[1], chunk_size


# --- nothing lost -------------------------------------------------------------------------------------
def test_a_resumed_campaign_equals_an_uninterrupted_one(tmp_path, serial_run):
    out = tmp_path / "out"
    first = campaign(_sil_spec(), out, workers=1, plots=False)
    assert _comparable(first.records) == _comparable(serial_run.records)
    # stopped after k = 3 cases: the others' records are gone (c000003 is the second of its chunk)
    for case_id in ("c000003", "c000004", "c000005"):
        (out / "cases" / f"{case_id}.json").unlink()
    resumed = campaign(_sil_spec(), out, workers=2, resume=True, plots=False)
    assert resumed.ran == 3
    assert _comparable(resumed.records) == _comparable(serial_run.records)
    import pyarrow.parquet as pq
    table = pq.read_table(out / "results.parquet")
    assert table.num_rows == 6 and table.column("case_id").to_pylist() == [f"c{i:06d}" for i in range(6)]
    assert json.loads((out / "campaign.json").read_text())["digest"] == first.spec.digest


def test_resume_refuses_another_spec_and_a_rerun_refuses_the_folder(tmp_path):
    out = tmp_path / "out"
    spec = {"case": {"kind": "trim"}, "dispersions": {"target.V_s": {"grid": [17.0]}}}
    campaign(spec, out, workers=1, plots=False)
    with pytest.raises(InputError, match="pass --resume"):
        campaign(spec, out, workers=1)
    other = {"case": {"kind": "trim"}, "dispersions": {"target.V_s": {"grid": [18.0]}}}
    with pytest.raises(InputError, match="another specification"):
        campaign(other, out, workers=1, resume=True)


def test_temporaries_are_never_read_back(tmp_path):
    from uavtools.files import temporary_name
    (tmp_path / "cases").mkdir()
    # a whole record still under its temporary name (the rename has not happened) is not read
    (tmp_path / "cases" / temporary_name("c000001.json")).write_text('{"case_id": "c000001"}')
    (tmp_path / "cases" / temporary_name("c000003.json", hidden=False)).write_text('{"case_id": "c000003"}')
    (tmp_path / "cases" / "c000002.json").write_text('{"case_id": "c000002", "status": "ok"}')
    assert list(read_records(tmp_path)) == ["c000002"]


def test_a_killed_worker_loses_only_its_case_and_resume_reruns_it(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(HERE))
    marker = tmp_path / "killed"
    spec = _sil_spec(samples=2, chunk_size=1, controller="campaign_controllers:KillOnce")
    reference = campaign(spec, workers=1, allow_code=True)   # no marker variable: it never kills
    assert all(r["status"] == "ok" for r in reference.records)
    monkeypatch.setenv("UAVTOOLS_TEST_KILL_MARKER", str(marker))
    out = tmp_path / "out"
    broken = campaign(spec, out, workers=2, plots=False, allow_code=True)
    assert marker.exists() and broken.missing           # one worker died mid-case
    assert "a worker process died" in broken.reasons
    on_disk = sorted(p.name for p in (out / "cases").iterdir())
    assert all(n.endswith(".json") and not n.startswith(".") for n in on_disk)   # nothing half-written
    assert len(on_disk) == len(broken.records) < 4
    resumed = campaign(spec, out, workers=2, resume=True, plots=False, allow_code=True)   # no kill now
    assert not resumed.missing
    assert _comparable(resumed.records) == _comparable(reference.records)


def test_ctrl_c_keeps_the_finished_cases(tmp_path):
    spec = tmp_path / "long.toml"
    spec.write_text('[campaign]\nsamples = 300\nchunk_size = 1\n[case]\nkind = "sil"\nduration_s = 10.0\n'
                    '[dispersions]\nwind_speed_mps = { distribution = "uniform", low = 0.0, high = 3.0 }\n')
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "uavtools", "campaign", str(spec), "--out", str(out),
                             "--workers", "2", "--no-plots"], stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(read_records(out) if (out / "cases").is_dir() else ()) < 2:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "--resume" in err
    done = read_records(out)
    assert 2 <= len(done) < 300
    assert not [p for p in (out / "cases").iterdir() if not p.name.endswith(".json")]


def test_workers_exit_when_the_campaign_process_is_killed(tmp_path):
    """SIGKILL of the campaign's process (it cannot tell its workers): the workers notice their
    parent is gone and exit within a second, instead of waiting for work for ever."""
    psutil = pytest.importorskip("psutil")
    spec = tmp_path / "long.toml"
    spec.write_text('[campaign]\nsamples = 300\nchunk_size = 1\n[case]\nkind = "sil"\nduration_s = 10.0\n'
                    '[dispersions]\nwind_speed_mps = { distribution = "uniform", low = 0.0, high = 3.0 }\n')
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "uavtools", "campaign", str(spec), "--out", str(out),
                             "--workers", "2", "--no-plots"], stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(read_records(out) if (out / "cases").is_dir() else ()) < 1:
        time.sleep(0.1)
    workers = psutil.Process(proc.pid).children(recursive=True)
    assert len(workers) >= 2
    proc.kill()
    proc.wait(timeout=30)
    gone, alive = psutil.wait_procs(workers, timeout=10)
    for p in alive:
        p.kill()
    assert alive == []


# --- failures are recorded -----------------------------------------------------------------------------
def test_a_failing_case_is_recorded_and_the_others_complete(tmp_path, capsys):
    spec = tmp_path / "sweep.toml"
    spec.write_text('[case]\nkind = "linearize"\n[dispersions]\n"target.V_s" = { grid = [4.0, 17.0, 20.0] }\n')
    assert main(["campaign", str(spec), "--out", str(tmp_path / "out"), "--json", "--workers", "1"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["summary"]["status"] == {"no_trim": 1, "ok": 2}
    records = read_records(tmp_path / "out")
    assert records["c000000"]["status"] == "no_trim" and "no trim" in records["c000000"]["reason"].lower()
    assert records["c000001"]["modes"]["longitudinal.short period.wn"] > 0
    for group in ("trim", "modes"):      # one figure per group of results
        assert (tmp_path / "out" / "plots" / f"histograms_{group}.png").stat().st_size > 0


def test_the_example_specs_load():
    for path in sorted((HERE.parent / "campaigns").glob("*.toml")):
        spec = load_spec(path)
        assert spec.case_count >= 1, path


def test_the_digest_follows_the_order_of_the_grids():
    a = load_spec({"case": {"kind": "trim"}, "dispersions": {"target.V_s": {"grid": [15.0, 17.0]},
                                                             "target.h": {"grid": [50.0, 100.0]}}})
    b = load_spec({"case": {"kind": "trim"}, "dispersions": {"target.h": {"grid": [50.0, 100.0]},
                                                             "target.V_s": {"grid": [15.0, 17.0]}}})
    assert a.cases()[1].parameters != b.cases()[1].parameters
    assert a.digest != b.digest


# --- the plots: every metric, by group, with units; constants listed; one envelope panel per aircraft -----
def _rows(n=6, extra_metrics=30):
    rng = np.random.default_rng(5)
    rows = []
    for i in range(n):
        row = {"case_id": f"c{i:06d}", "index": i, "chunk": 0, "status": "ok" if i else "no_trim",
               "param.aircraft": ("UltraStick25e", "FASER")[i % 2], "param.target.V_s": 15.0 + i // 2,
               "param.target.h": 100.0 * (1 + i % 3),
               "trim.alpha": 0.05 + 0.01 * rng.random(), "trim.gamma": 1e-16 * rng.random(),
               "trim.input.n": 2000.0 + rng.random(), "metric.frames": 500,
               "mode.longitudinal.short period.wn": 10 + rng.random()}
        row.update({f"metric.phi.m{k}_s": rng.random() for k in range(extra_metrics)})
        rows.append(row)
    return rows


def test_the_plots_show_every_metric_by_group_with_units(tmp_path):
    from uavtools.campaigns.report import metric_groups, summarize, write_plots
    from uavtools.campaigns.units import column_unit
    rows = _rows()
    summary = summarize(rows)
    # constant over the ok cases (the first is no_trim): listed, with their values
    assert summary["constant"] == {"trim.gamma": pytest.approx(summary["metrics"]["trim.gamma"]["mean"]),
                                   "metric.frames": 500.0}
    groups = metric_groups([c for c in rows[0] if c.startswith(("trim.", "mode.", "metric."))], "sil")
    assert {g: len(cols) for g, (_, cols) in groups.items()} == {"trim": 3, "modes": 1, "metrics": 31}
    assert groups["metrics"][0] == "SIL metrics" and groups["modes"][0] == "linear modes"
    written = {p.name for p in write_plots(tmp_path, rows, ["target.V_s"], [], "t", max_metrics=24,
                                           units={"trim.input.n": "rpm"}, kind="sil")}
    # 30 varying metrics at 24 a figure: two pages; no metric dropped
    assert {"histograms_trim.png", "histograms_modes.png", "histograms_metrics.png",
            "histograms_metrics_2.png", "against_target.V_s_metrics_2.png"} <= written
    assert column_unit("trim.input.n", "sil", {"trim.input.n": "rpm"}) == "rpm"
    assert [column_unit(f"metric.{m}", "sil") for m in ("phi.rise_time_s", "phi.rms_error", "h.max_error",
                                                          "ias.step", "phi.overshoot_pct", "max_abs_p")] == \
        ["s", "rad", "m", "m/s", "%", "rad/s"]
    assert column_unit("mode.longitudinal.short period.wn", "linearize") == "rad/s"
    assert column_unit("param.target.V_s") == "m/s"


def test_the_envelope_map_has_one_panel_per_aircraft(tmp_path, monkeypatch):
    from uavtools.campaigns.report import envelope_points, write_plots
    rows = _rows()
    points = envelope_points(rows, ["target.V_s", "target.h"])
    assert set(points) == {"UltraStick25e", "FASER"}
    # the same grid points, each aircraft's own status: nothing drawn over the other's
    assert points["UltraStick25e"]["no_trim"] == [(15.0, 100.0)]
    assert sorted(points["FASER"]["ok"]) == [(15.0, 200.0), (16.0, 100.0), (17.0, 300.0)]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seen = []
    original = plt.Figure.savefig

    def savefig(fig, *args, **kwargs):
        seen.append([ax for ax in fig.axes if ax.get_title()])
        return original(fig, *args, **kwargs)
    monkeypatch.setattr(plt.Figure, "savefig", savefig)
    written = write_plots(tmp_path, rows, ["aircraft", "target.V_s", "target.h"],
                          ["aircraft", "target.V_s", "target.h"], "t")
    assert written[-1].name == "envelope.png"
    assert [ax.get_title() for ax in seen[-1]] == ["UltraStick25e", "FASER"]
    assert [ax.get_xlabel() for ax in seen[-1]] == ["target.V_s [m/s]"] * 2


def test_a_campaign_flies_the_frame_rates_simulate_flies():
    """30 Hz frames (JSBSim at 120 Hz, the smallest whole multiple of at least 100 Hz), as
    simulate(frame_rate=30) flies them: the same frames and the same largest pitch rate."""
    import uavtools as ut
    from uavtools.simulation import simulate
    result = campaign({"case": {"kind": "simulate", "frame_rate_hz": 30.0, "duration_s": 1.0,
                                "sensors": False, "actuators": False}}, workers=1)
    (record,) = result.records
    assert record["status"] == "ok", record["reason"]
    log = simulate(trim=ut.trim("UltraStick25e", {}), frame_rate=30.0, duration=1.0, sensors=None,
                   actuators=None)
    assert len(log) == record["metrics"]["frames"] == 30 and log.metadata["jsbsim_rate_hz"] == 120.0
    assert record["metrics"]["max_abs_q"] == float(np.max(np.abs(log["q"])))


def test_a_campaign_over_terrain_and_one_on_the_fdc_planet_at_sea_level(tmp_path):
    """campaign.terrain_elevation_m puts every case's ground there (a height refused over it is
    refused before the first case); on the fdc planet, without ground, h = 0 trims."""
    over = campaign({"campaign": {"terrain_elevation_m": 1500.0}, "case": {"kind": "trim", "target": {"h": 100.0}}},
                    tmp_path / "terrain", workers=1)
    assert over.records[0]["status"] == "ok"
    with pytest.raises(InputError, match="over terrain at 1500 m"):
        campaign({"campaign": {"terrain_elevation_m": 1500.0}, "case": {"kind": "trim", "target": {"h": 85000.0}}},
                 tmp_path / "high", workers=1)
    sea = campaign({"campaign": {"aircraft": "Beaver", "planet": "fdc"},
                    "case": {"kind": "trim", "target": {"V_s": 35.0, "h": 0.0}}},
                   tmp_path / "fdc", workers=1)
    assert sea.records[0]["status"] == "ok"
