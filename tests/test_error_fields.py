"""Structured bad-input errors: every :class:`~uavtools.errors.InputError` that names a field
carries it in ``field`` (the command line maps it to its option without reading the message), the
text stays what it was, and the field survives pickling."""

from __future__ import annotations

import ast
import pickle
import re
import subprocess
import sys
from pathlib import Path

import pytest

import uavtools
from uavtools.campaigns.spec import load_spec
from uavtools.cli.parser import command_table, error_message
from uavtools.describe.sections import DescriptionError
from uavtools.errors import InputError
from uavtools.simulation.settings import SimulationError
from uavtools.trimming.target import TrimTargetError

PACKAGE = Path(uavtools.__file__).parent
#: "<name>: " at the start of a message: up to three words of name characters or placeholders
FIELD_PREFIX = re.compile(r"^((?:[\w.\-\[\]]|\{\})+(?: (?:[\w.\-\[\]]|\{\})+){0,2}): ")
#: message openings that are a sentence, not a field (an expression's own text)
NOT_FIELDS = {"in {}", "cannot parse {}"}


def _family(trees) -> set[str]:
    """InputError and the classes derived from it, by name."""
    family, grown = {"InputError"}, True
    while grown:
        grown = False
        for tree in trees:
            for node in ast.walk(tree):
                if isinstance(node, ast.ClassDef) and node.name not in family and any(
                        getattr(b, "id", getattr(b, "attr", None)) in family for b in node.bases):
                    family.add(node.name)
                    grown = True
    return family


def _leading_text(node: ast.expr):
    """The text a message argument starts with, placeholders as ``{}`` (None if not a string)."""
    while isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        node = node.left
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.JoinedStr):
        return "".join(v.value if isinstance(v, ast.Constant) else "{}" for v in node.values)
    return None


def unnamed_field_sites(root: Path = PACKAGE) -> list[str]:
    """``file:line`` of each InputError-family call whose message starts with ``"<name>: "`` and
    that does not pass ``field=``."""
    trees = {path: ast.parse(path.read_text(encoding="utf-8")) for path in sorted(root.rglob("*.py"))}
    family = _family(trees.values())
    sites = []
    for path, tree in trees.items():
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and len(node.args) == 1
                    and getattr(node.func, "id", getattr(node.func, "attr", None)) in family):
                continue
            if any(k.arg == "field" for k in node.keywords):
                continue
            text = _leading_text(node.args[0])
            match = FIELD_PREFIX.match(text) if text is not None else None
            if match and match.group(1) not in NOT_FIELDS:
                sites.append(f"{path.relative_to(root.parent)}:{node.lineno}: {text[:50]!r}")
    return sites


def test_every_raising_site_names_its_field():
    assert unnamed_field_sites() == []


def test_the_site_check_finds_an_unnamed_field(tmp_path):
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "m.py").write_text(
        "from uavtools.errors import InputError\n"
        "class SettingError(InputError):\n    pass\n"
        "def f(x, name):\n"
        "    if x:\n        raise SettingError(f'tolerance: must be > 0, not {x}')\n"
        "    if name:\n        raise InputError(f'{name}: unknown')\n"
        "    raise InputError('must be > 0', field='tolerance')\n", encoding="utf-8")
    assert [s.split(":")[1] for s in unnamed_field_sites(package)] == ["6", "8"]


def test_trim_target_error_carries_the_field():
    with pytest.raises(TrimTargetError) as info:
        uavtools.trim("UltraStick25e", {"V_s": -1})
    assert info.value.field == "V_s"
    assert str(info.value) == "V_s: airspeed must be > 0 m/s, not -1.0"


def test_simulation_error_carries_the_field():
    with pytest.raises(SimulationError) as info:
        uavtools.simulate("UltraStick25e", duration=-1)
    assert info.value.field == "duration"
    assert str(info.value) == f"duration: {info.value.problem}"
    assert info.value.problem.startswith("must be a number in (0, ")


@pytest.mark.parametrize("raw, field", [
    ({"campaign": {"name": "", "aircraft": "UltraStick25e"}}, "campaign.name"),
    ({"campaign": {"name": "c", "aircraft": "UltraStick25e"}, "case": {"frame_rate_hz": -1}},
     "case.frame_rate_hz"),
])
def test_campaign_spec_error_carries_the_field(raw, field):
    with pytest.raises(InputError) as info:
        load_spec(raw)
    assert info.value.field == field
    assert str(info.value).startswith(f"{field}: ")


def test_text_is_field_then_problem():
    error = InputError("must be > 0, not -1", field="tolerance")
    assert str(error) == "tolerance: must be > 0, not -1"
    assert (error.field, error.problem) == ("tolerance", "must be > 0, not -1")
    plain = InputError("no field here")
    assert (str(plain), plain.field) == ("no field here", None)


@pytest.mark.parametrize("error", [
    InputError("must be > 0", field="tolerance"),
    SimulationError("starts at 5 s", field="env.gust"),
    TrimTargetError(["V_s", "alpha"], "cannot both be held"),
    DescriptionError("a.toml", "mass_properties.mass_kg", "must be > 0"),
], ids=lambda e: type(e).__name__)
def test_pickling_keeps_the_field(error):
    copy = pickle.loads(pickle.dumps(error))
    assert type(copy) is type(error)
    assert str(copy) == str(error)
    assert copy.field == error.field
    assert copy.__dict__ == error.__dict__


def test_cli_maps_the_field_to_its_option():
    simulate = command_table()["simulate"]
    assert error_message(simulate, SimulationError("must be > 0", field="duration")) == "--time: must be > 0"
    # the message is not read: an error without a field keeps its text
    assert error_message(simulate, InputError("duration: must be > 0")) == "duration: must be > 0"
    # a field the command has no option for keeps its name
    assert error_message(simulate, InputError("odd", field="planet")) == "planet: odd"


def test_cli_names_the_option_of_a_run_shorter_than_a_frame():
    run = subprocess.run([sys.executable, "-m", "uavtools", "simulate", "--time", "0.001"],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 2, run.stderr
    assert run.stderr.startswith("uavtools: error: --time: "), run.stderr
    assert "shorter than one frame" in run.stderr
