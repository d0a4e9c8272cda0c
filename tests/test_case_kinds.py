"""The registry of campaign case kinds: a kind added in one module runs in a real campaign, and every
kind has its loader, runner and metrics parts, the specification accepting exactly the registry's."""

from __future__ import annotations

import json
import math
import textwrap

import numpy as np
import pytest

from uavtools.campaigns import campaign, load_spec
from uavtools.campaigns import kinds as kinds_module
from uavtools.campaigns.kinds import CASE_KIND_ENTRY_POINTS, CaseKind, case_kind_names, case_kinds
from uavtools.campaigns.store import flat_row, read_records
from uavtools.campaigns.units import UNKNOWN_UNIT, column_unit, record_units
from uavtools.errors import InputError

#: the whole of a user's case kind: one module (and the entry point naming it, as its package's
#: pyproject.toml would: [project.entry-points."uavtools.case_kinds"] toy = "toy_kind:KIND")
TOY_MODULE = textwrap.dedent('''
    """A toy case kind: the climb rate of the trim, times a scale factor."""
    import math

    from uavtools.campaigns.fields import positive
    from uavtools.campaigns.kinds import CaseKind, CaseOutcome


    def load(raw):
        return {"scale": positive(raw.get("scale", 1.0), "case.scale", 100.0, "1")}


    def run(case):
        s = case.trim.state
        rate = case.spec.case["scale"] * s["V_s"] * math.sin(s["gamma"])
        return CaseOutcome(metrics={"climb_rate_mps": rate, "plant_inputs": len(case.plant.inputs)})


    KIND = CaseKind(name="toy", description="the trim's climb rate, scaled", load=load, run=run,
                    fields={"scale": "a scale factor"},
                    units=(("metric.climb_rate_mps", "m/s"), ("metric.plant_inputs", "1")),
                    metrics_title="toy metrics")
''')


@pytest.fixture
def toy_installed(tmp_path, monkeypatch):
    """The toy kind installed as a user's package is: its module and its entry point on sys.path
    (forked workers see them too); the registry as it was afterwards."""
    site = tmp_path / "site"
    (site / "toy_kind-1.0.dist-info").mkdir(parents=True)
    (site / "toy_kind.py").write_text(TOY_MODULE)
    (site / "toy_kind-1.0.dist-info" / "METADATA").write_text("Metadata-Version: 2.1\nName: toy-kind\nVersion: 1.0\n")
    (site / "toy_kind-1.0.dist-info" / "entry_points.txt").write_text(
        f"[{CASE_KIND_ENTRY_POINTS}]\ntoy = toy_kind:KIND\n")
    monkeypatch.syspath_prepend(str(site))
    monkeypatch.setattr(kinds_module, "_REGISTERED", dict(kinds_module._REGISTERED))
    yield site


def test_a_case_kind_in_one_module_runs_in_a_campaign(tmp_path, toy_installed):
    assert "toy" in case_kind_names()
    spec = {"campaign": {"name": "toy", "chunk_size": 1},
            "case": {"kind": "toy", "scale": 2.0, "target": {"V_s": 17.0}},
            "dispersions": {"target.gamma": {"grid": [0.0, 0.05]}}}
    out = tmp_path / "out"
    result = campaign(spec, out, workers=2)          # in worker processes: the entry point reaches them
    assert result.executor == "processes" and not result.missing
    records = read_records(out)
    assert sorted(records) == ["c000000", "c000001"]
    for record, gamma in zip((records["c000000"], records["c000001"]), (0.0, 0.05)):
        assert record["status"] == "ok", record["reason"]
        # the trim meets its target (1e-6 rad), so the climb rate is 2 x 17 m/s x sin(gamma) to 1e-4
        assert record["metrics"]["climb_rate_mps"] == pytest.approx(2.0 * 17.0 * math.sin(gamma), abs=1e-4)
        assert record["metrics"]["plant_inputs"] == 9          # the Ultra Stick 25e's inputs
        assert record["trim"]["V_s"] == pytest.approx(17.0, abs=1e-6)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["kind"] == "toy" and summary["summary"]["status"] == {"ok": 2}
    assert summary["summary"]["constant"]["metric.plant_inputs"] == 9
    assert (out / "plots" / "histograms_metrics.png").stat().st_size > 0
    assert column_unit("metric.climb_rate_mps", "toy") == "m/s"


def test_a_kinds_fields_are_checked_by_it_and_refused_elsewhere(toy_installed):
    assert load_spec({"case": {"kind": "toy", "scale": 3.0}}).case == {"kind": "toy", "scale": 3.0, "target": {}}
    with pytest.raises(InputError, match=r"case.scale: must be a number in \(0, 100\] 1, not -1"):
        load_spec({"case": {"kind": "toy", "scale": -1}})
    with pytest.raises(InputError, match="case.scale: only toy cases take a scale factor"):
        load_spec({"case": {"kind": "trim", "scale": 2.0}})
    with pytest.raises(InputError, match="case.duration_s: a toy case does not fly; only simulate and sil"):
        load_spec({"case": {"kind": "toy", "duration_s": 2.0}})
    with pytest.raises(InputError, match="dispersions.wind_speed_mps: a toy case does not fly"):
        load_spec({"case": {"kind": "toy"}, "dispersions": {"wind_speed_mps": {"grid": [1.0]}}})


def test_a_broken_kind_is_refused_with_its_name():
    with pytest.raises(InputError, match="case kind 'Bad name'"):
        CaseKind(name="Bad name", description="", load=dict, run=dict).check()
    with pytest.raises(InputError, match="'target' is common to every kind"):
        CaseKind(name="bad", description="", load=dict, run=dict, fields={"target": "x"}).check()
    with pytest.raises(InputError, match="there is a case kind of that name already"):
        kinds_module.register_case_kind(CaseKind(name="trim", description="", load=dict, run=dict))


def test_the_registry_is_what_the_specification_accepts():
    kinds = case_kinds()
    assert list(kinds)[:4] == ["trim", "linearize", "simulate", "sil"]
    with pytest.raises(InputError) as error:
        load_spec({"case": {"kind": "fly"}})
    assert str(error.value) == f"case.kind: one of {', '.join(kinds)}, not 'fly'"
    every_field = set().union(*(k.fields for k in kinds.values()))
    for name, kind in kinds.items():
        assert kind.name == name and kind.description
        assert callable(kind.load) and callable(kind.run)
        assert kind.preflight is None or callable(kind.preflight)
        assert all(isinstance(p, str) and isinstance(u, str) and u for p, u in kind.units)
        spec = load_spec({"case": {"kind": name}})          # its fields at their defaults (or absent)
        assert spec.kind == name and {"kind", "target"} <= set(spec.case) <= {"kind", "target", *kind.fields}
        for other in sorted(every_field - set(kind.fields)):
            with pytest.raises(InputError, match=f"case.{other}: "):
                load_spec({"case": {"kind": name, other: 1.0}})


@pytest.mark.parametrize("kind", ["trim", "linearize", "simulate", "sil"])
def test_every_built_in_kind_runs_and_its_columns_have_units(kind):
    case = {"kind": kind, "target": {"V_s": 17.0}}
    if kind in ("simulate", "sil"):
        case["duration_s"] = 2.0           # the first UMN roll step is at 1 s
    result = campaign({"case": case}, workers=1, plots=False)
    (record,) = result.records
    assert record["status"] == "ok", record["reason"]
    assert bool(record["modes"]) == (kind == "linearize")
    assert bool(record["metrics"]) == (kind in ("simulate", "sil"))
    if kind == "sil":
        assert record["metrics"]["phi.rms_error"] > 0 and record["metrics"]["frames"] == 100
    units = record_units([record])
    row = flat_row(record)
    columns = [c for c, v in row.items() if c.startswith(("trim.", "mode.", "metric."))
               and isinstance(v, (int, float)) and np.isfinite(v)]
    assert columns
    unknown = [c for c in columns if column_unit(c, kind, units) == UNKNOWN_UNIT]
    assert unknown == []
    assert column_unit("trim.input.throttle", kind, units) == "1"
    assert column_unit("trim.alpha", kind, units) == "rad"
