"""The registry of propulsion kinds: walkable (every kind has its model, loader and generator part, known
by one string), and open (a toy kind defined in one unit loads, builds, flies in JSBSim and trims; the
same toy installed as a package's entry point reaches the command line in a new process)."""

from __future__ import annotations

import ast
import dataclasses
import inspect
import json
import math
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

import pytest
from lxml import etree

import uavtools as ut
from uavtools.describe import builtin_descriptions, load_description
from uavtools.describe.loader import _builtin_path
from uavtools.describe.propulsion import (
    GENERATOR_METHODS,
    PROPULSION_KIND_ENTRY_POINTS,
    PropulsionKind,
    PropulsionModel,
    loaded_propulsion_kinds,
    propulsion_kind,
    propulsion_kind_names,
    propulsion_kinds,
    register,
    registry,
    throttle_kinds,
    unregister,
)
from uavtools.describe.sections import PLAUSIBLE, Section, within
from uavtools.describe.values import Location, Scalar
from uavtools.errors import EXIT_BAD_INPUT
from uavtools.fdm import open_plant
from uavtools.fdm import properties as P
from uavtools.fdm.units import KG_PER_LBM
from uavtools.generate import build
from uavtools.generate.aircraft import aircraft_files
from uavtools.generate.propulsion import PropulsionPart, propulsion_part
from uavtools.generate.xmltree import comment, location, sub

from conftest import PROJECT

PACKAGE = PROJECT / "uavtools"
BUILT_IN = ("coefficient_terms", "electric_propeller", "none", "table_engine_propeller")
N_PER_LBF = KG_PER_LBM * 9.80665
DEG = math.pi / 180


# --- the registry is walkable -----------------------------------------------------------------------

def test_every_kind_has_its_model_loader_and_generator_part_under_one_name():
    kinds = propulsion_kinds()
    assert set(BUILT_IN) <= set(kinds)
    for name, kind in kinds.items():
        assert kind.name == name == kind.model.kind
        assert dataclasses.is_dataclass(kind.model) and issubclass(kind.model, PropulsionModel)
        assert dataclasses.fields(kind.model), name          # a model holds data
        assert callable(kind.load)
        part = kind.generator_part()
        assert part is kind.generator_part()                  # resolved once
        for method in GENERATOR_METHODS:
            assert callable(getattr(part, method, None)), f"{name}: generator part lacks {method}"
        assert getattr(part, "kind", name) == name
        assert kind.throttle == (name in throttle_kinds())
    assert throttle_kinds() == ("electric_propeller", "table_engine_propeller")


def test_every_built_in_description_names_a_registered_kind_in_its_files():
    """The description's kind, its model's class, the generator part and the interface file agree."""
    seen = set()
    for d in builtin_descriptions():
        kind = propulsion_kind(d.propulsion.kind)
        assert type(d.propulsion) is kind.model
        assert propulsion_part(d) is kind.generator_part()
        assert (d.throttle is not None) == kind.throttle
        interface = json.loads(aircraft_files(d)[f"aircraft/{d.name}/uavtools.json"])
        assert interface["interface"]["propulsion_kind"] == d.propulsion.kind
        seen.add(d.propulsion.kind)
    assert seen == set(BUILT_IN) - {"none"}                 # the glider is a test aircraft


def test_an_unknown_kind_is_refused_with_the_registered_names():
    text = _ultrastick_text().replace('kind = "electric_propeller"', 'kind = "rocket"', 1)
    with pytest.raises(ut.DescriptionError) as info:
        ut.describe.loads_description(text, file="rocket.toml")
    assert info.value.field == "propulsion.kind"
    assert info.value.problem == f"must be one of {', '.join(sorted(propulsion_kinds()))}, got 'rocket'"


def test_no_code_outside_a_kind_s_own_modules_tests_for_its_name():
    """A kind's name appears as a string only in its model module (``kind = "..."``); no ``if kind ==``
    chains elsewhere. ("none" is also an ordinary word of the format, so only comparisons of a
    ``kind`` with it count.)"""
    names = set(propulsion_kinds())
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE).as_posix()
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if rel.startswith("describe/propulsion/"):
                continue
            if isinstance(node, ast.Constant) and node.value in names - {"none"}:
                offenders.append(f"{rel}:{node.lineno} {node.value!r}")
            if isinstance(node, ast.Compare):
                sides = [node.left, *node.comparators]
                about_kind = any(isinstance(s, ast.Attribute) and s.attr == "kind" for s in sides)
                constants = {c.value for s in sides for c in ast.walk(s) if isinstance(c, ast.Constant)}
                if about_kind and constants & names:
                    offenders.append(f"{rel}:{node.lineno} compares a kind with {constants & names}")
    assert offenders == [], offenders


def test_a_kind_must_be_well_formed_to_register():
    @dataclass(frozen=True)
    class Nameless(PropulsionModel):
        note: str = ""
    with pytest.raises(TypeError, match="class attribute 'kind'"):
        register(PropulsionKind(Nameless, lambda s: Nameless(), PropulsionPart(), throttle=False))
    with pytest.raises(KeyError, match="already registered"):
        register(dataclasses.replace(propulsion_kind("none"), throttle=True))
    assert propulsion_kind("none").throttle is False
    with pytest.raises(ut.InputError, match="^propulsion kind none: its generator part 'no_such_module:Part' "
                                            "cannot be loaded: ModuleNotFoundError"):
        dataclasses.replace(propulsion_kind("none"), generator="no_such_module:Part").generator_part()


# --- a toy kind, defined in one unit: thrust = thrust_max x throttle along body x ---------------------

@dataclass(frozen=True)
class FixedThrust(PropulsionModel):
    """``kind = "fixed_thrust"``: a force ``thrust_max * throttle`` along body x at ``location``."""

    thrust_max: Scalar
    location: Location
    note: str = ""
    kind = "fixed_thrust"

    def thrust_N(self, throttle: float) -> float:
        """The thrust at a throttle position (0..1), N."""
        return self.thrust_max.value * min(max(throttle, 0.0), 1.0)


def load_fixed_thrust(s: Section) -> FixedThrust:
    """``[propulsion]``: ``thrust_max = {value, unit = "N", source}``, ``location`` (a point)."""
    model = FixedThrust(s.quantity("thrust_max", "N", positive=True), s.vector3("location", "m"),
                        s.string("note", ""))
    s.finish()
    within(s, "thrust_max", model.thrust_max.value, 0.0, PLAUSIBLE["torque"], "N", "thrust")
    return model


class FixedThrustPart(PropulsionPart):
    """An ``<external_reactions>`` force driven by the saturated throttle (no JSBSim engine)."""

    kind = FixedThrust.kind
    THROTTLE_POSITION = "fcs/fixed-thrust-throttle-norm"

    def aircraft_elements(self, d):
        reactions = etree.Element("external_reactions")
        force = sub(reactions, "force", name="fixed-thrust", frame="BODY")
        comment(force, f"thrust_max = {d.propulsion.thrust_max.value} N: {d.propulsion.thrust_max.source}")
        product = sub(sub(force, "function"), "product")
        sub(product, "property", self.THROTTLE_POSITION)
        sub(product, "value", d.propulsion.thrust_max.value / N_PER_LBF)
        location(force, d.propulsion.location.structural_m())
        direction = sub(force, "direction")
        for axis, value in zip("xyz", (1.0, 0.0, 0.0)):        # body x (forward)
            sub(direction, axis, value)
        return [reactions]

    def files(self, d):
        system = etree.Element("system", name=f"{d.name} fixed thrust")
        f = sub(sub(system, "channel", name="fixed thrust"), "fcs_function", name=self.THROTTLE_POSITION)
        sub(sub(f, "function"), "property", P.THROTTLE_CMD)
        clip = sub(f, "clipto")
        sub(clip, "min", d.throttle.position_min)
        sub(clip, "max", d.throttle.position_max)
        return {"Systems/fixed-thrust.xml": system}

    def systems(self, d):
        return ["fixed-thrust"]

    def input_properties(self, spec):
        return [P.THROTTLE_CMD]

    def throttle_position_property(self) -> Optional[str]:
        return self.THROTTLE_POSITION


FIXED_THRUST = PropulsionKind(FixedThrust, load_fixed_thrust, FixedThrustPart(), throttle=True)


# --- the toy kind in use ------------------------------------------------------------------------------

def _ultrastick_text() -> str:
    text = _builtin_path("UltraStick25e").read_text()
    return text[:text.index("[variants.doc2011]")]


def _thruster_text(name: str = "Thruster") -> str:
    """The Ultra Stick airframe with its motor and propeller replaced by a fixed-thrust engine."""
    text = _ultrastick_text().replace('name = "UltraStick25e"', f'name = "{name}"', 1)
    start, end = text.index("[propulsion]"), text.index("[actuators]")
    cg = re.search(r"^cg = \{ value = \[([^\]]*)\]", text, flags=re.M).group(1)
    return (text[:start] + '[propulsion]\nkind = "fixed_thrust"\nnote = "test thruster"\n'
            'thrust_max = { value = 12.0, unit = "N", source = "test: a constant-thrust toy engine" }\n'
            f'location = {{ value = [{cg}], unit = "m", frame = "body", source = "test: at the CG" }}\n\n'
            + text[end:])


@pytest.fixture(scope="module")
def fixed_thrust_root(tmp_path_factory):
    """The Thruster (:func:`_thruster_text`) built, its kind registered in this process."""
    register(FIXED_THRUST)
    try:
        folder = tmp_path_factory.mktemp("thruster")
        (folder / "Thruster.toml").write_text(_thruster_text())
        d = load_description(folder / "Thruster.toml")
        build(folder / "root", [d])
        yield folder / "root", d
    finally:
        unregister(FixedThrust.kind)


def test_a_toy_kind_loads_and_builds(fixed_thrust_root):
    root, d = fixed_thrust_root
    assert type(d.propulsion) is FixedThrust and d.propulsion.thrust_max.value == 12.0
    folder = root / "aircraft" / "Thruster"
    aircraft = etree.parse(str(folder / "Thruster.xml")).getroot()
    assert aircraft.find("external_reactions/force").get("name") == "fixed-thrust"
    assert [s.get("file") for s in aircraft.iterfind("system")] == [
        "external-inputs", "flight-controls", "fixed-thrust"]
    assert (folder / "Systems" / "fixed-thrust.xml").is_file() and not (folder / "Engines").exists()
    interface = json.loads((folder / "uavtools.json").read_text())
    assert interface["interface"]["propulsion_kind"] == "fixed_thrust"
    assert interface["jsbsim"]["throttle_position"] == FixedThrustPart.THROTTLE_POSITION


def test_a_toy_kind_refuses_bad_input_with_its_field(fixed_thrust_root):
    _, d = fixed_thrust_root
    text = d.source_file.read_text().replace('value = 12.0, unit = "N"', 'value = -1.0, unit = "N"')
    with pytest.raises(ut.DescriptionError) as info:
        ut.describe.loads_description(text, file="bad.toml")
    assert info.value.field == "propulsion.thrust_max.value" and "positive" in info.value.problem


@pytest.mark.parametrize("gamma_deg", [0.0, 3.0])
def test_a_toy_kind_flies_in_jsbsim_and_trims(fixed_thrust_root, gamma_deg):
    """At the trim, JSBSim's external force is the toy's formula thrust_max * throttle, and along the
    flight path it balances JSBSim's drag and the weight: T cos(alpha) cos(beta) = D + W sin(gamma)."""
    root, d = fixed_thrust_root
    plant = open_plant("Thruster", root)
    assert "throttle" in plant.input_names and "engine_speed" not in plant.state_names
    result = ut.trim(plant, {"V_s": 17.0, "gamma": gamma_deg * DEG})
    assert result.converged and result.max_residual < 1e-9
    throttle = result.inputs["throttle"]
    assert 0.05 < throttle < 0.95
    plant.apply(result.x, result.u)
    f = plant.fdm
    thrust_N = f["forces/fbx-external-lbs"] * N_PER_LBF
    assert thrust_N == pytest.approx(d.propulsion.thrust_N(throttle), rel=1e-9)
    alpha, beta = f["aero/alpha-rad"], f["aero/beta-rad"]
    gamma = f["flight-path/gamma-rad"]
    assert gamma == pytest.approx(gamma_deg * DEG, abs=1e-9)
    weight_lbs = f["inertia/mass-slugs"] * f["accelerations/gravity-ft_sec2"]     # the planet's gravity
    along_path_lbs = f["forces/fbx-external-lbs"] * math.cos(alpha) * math.cos(beta)
    assert along_path_lbs == pytest.approx(f["aero/force/drag-lbs"] + weight_lbs * math.sin(gamma), rel=1e-9)
    assert f["aero/force/drag-lbs"] > 0.0


# --- the toy kind installed as a user's package: an entry point, seen by every process -----------------

#: the installed package's module: this file's toy, verbatim (inspect.getsource), registering itself too;
#: its pyproject.toml would say [project.entry-points."uavtools.propulsion_kinds"]
#: fixed_thrust = "toy_propulsion:KIND"
TOY_MODULE = "\n".join([
    '"""The fixed-thrust toy propulsion kind, as a package of its own."""',
    "from dataclasses import dataclass",
    "from typing import Optional",
    "from lxml import etree",
    "from uavtools.describe.propulsion import PropulsionKind, PropulsionModel, register",
    "from uavtools.describe.sections import PLAUSIBLE, Section, within",
    "from uavtools.describe.values import Location, Scalar",
    "from uavtools.fdm import properties as P",
    "from uavtools.fdm.units import KG_PER_LBM",
    "from uavtools.generate.propulsion import PropulsionPart",
    "from uavtools.generate.xmltree import comment, location, sub",
    "N_PER_LBF = KG_PER_LBM * 9.80665",
    *(inspect.getsource(part) for part in (FixedThrust, load_fixed_thrust, FixedThrustPart)),
    "KIND = register(PropulsionKind(FixedThrust, load_fixed_thrust, FixedThrustPart(), throttle=True))",
    ""])

#: entry points of other distributions (broken-<name>), each wrong in its own way: (name, value, what the
#: message says)
BROKEN = (("rocket", "no_such_module:KIND", "cannot be loaded: ModuleNotFoundError: No module named "
                                            "'no_such_module'"),
          ("wrong", "toy_propulsion:N_PER_LBF", "must name a PropulsionKind, not float"),
          ("misnamed", "toy_propulsion:KIND", "the entry point's name must be its kind's name, 'fixed_thrust'"))


def _distribution(site: Path, name: str, entry_points: str, module: Optional[str] = None) -> Path:
    """A folder a Python path entry makes an installed distribution of: ``<name>-1.0.dist-info`` with
    its entry points (and the module ``module.py``, if given)."""
    info = site / f"{name.replace('-', '_')}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[{PROPULSION_KIND_ENTRY_POINTS}]\n{entry_points}\n")
    if module is not None:
        (site / f"{module}.py").write_text(TOY_MODULE)
    return site


@pytest.fixture
def sites(tmp_path):
    """The toy kind's distribution (``good``) and the broken ones (``broken-<name>``), not yet on the path."""
    good = _distribution(tmp_path / "good", "toy-propulsion", "fixed_thrust = toy_propulsion:KIND",
                         module="toy_propulsion")
    return {"good": good, **{f"broken-{name}": _distribution(tmp_path / name, f"broken-{name}", f"{name} = {value}")
                             for name, value, _ in BROKEN}}


@pytest.fixture
def installed(sites, monkeypatch):
    """The toy's distribution on this process's path; the registry without a fixed_thrust kind (the
    module fixture's in-process toy) and as it was afterwards, the toy's module forgotten."""
    monkeypatch.syspath_prepend(str(sites["good"]))
    monkeypatch.setattr(registry, "_KINDS", {k: v for k, v in registry._KINDS.items() if k != "fixed_thrust"})
    monkeypatch.setattr(registry, "_FROM_ENTRY_POINT", {})
    yield sites
    sys.modules.pop("toy_propulsion", None)


def test_an_installed_kind_loads_from_its_entry_point_when_named_and_registers_once(installed, tmp_path):
    assert "fixed_thrust" in propulsion_kind_names() and "fixed_thrust" not in loaded_propulsion_kinds()
    assert "toy_propulsion" not in sys.modules                 # not loaded before it is named
    description = tmp_path / "toy.toml"
    description.write_text(_thruster_text("Toy"))
    d = load_description(description)
    kind = propulsion_kind("fixed_thrust")
    toy = sys.modules["toy_propulsion"]
    # the module registered its KIND on import, the entry point named the same object: one entry
    assert kind is toy.KIND and type(d.propulsion) is toy.FixedThrust and d.propulsion.thrust_max.value == 12.0
    assert propulsion_kind("fixed_thrust") is kind and list(propulsion_kinds()).count("fixed_thrust") == 1
    assert "fixed_thrust" in throttle_kinds()
    assert propulsion_part(d) is kind.generator_part()


@pytest.mark.parametrize("name, value, problem", BROKEN, ids=[b[0] for b in BROKEN])
def test_a_broken_entry_point_is_one_line_naming_it(installed, monkeypatch, tmp_path, name, value, problem):
    monkeypatch.syspath_prepend(str(installed[f"broken-{name}"]))
    # the broken distribution's entry points fail only where they are named: a built-in still loads
    assert load_description(_builtin_path("UltraStick25e")).propulsion.kind == "electric_propeller"
    where = f"propulsion kind entry point {name} = {value} ({PROPULSION_KIND_ENTRY_POINTS}, broken-{name} 1.0)"
    with pytest.raises(ut.InputError) as info:
        propulsion_kind(name)
    assert str(info.value) == f"{where}: {problem}"
    with pytest.raises(ut.InputError, match=re.escape(where)):       # listing every kind loads it too
        propulsion_kinds()
    description = tmp_path / "bad.toml"
    description.write_text(_thruster_text().replace('kind = "fixed_thrust"', f'kind = "{name}"'))
    with pytest.raises(ut.DescriptionError) as info:
        load_description(description)
    assert info.value.field == "propulsion.kind" and info.value.problem == f"{where}: {problem}"
    assert name not in loaded_propulsion_kinds()


def _uavtools(*args: str, path: Sequence[Path]) -> subprocess.CompletedProcess:
    """``python -m uavtools ARGS`` in a new process whose Python path starts with ``path``."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([*map(str, path), os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-m", "uavtools", *args], capture_output=True, text=True,
                          env=env, cwd=path[0], timeout=300)


def test_the_command_line_builds_and_trims_an_installed_kind(sites, tmp_path):
    """No import in the process: the entry point alone brings the kind to ``uavtools build``."""
    description, out = tmp_path / "toy.toml", tmp_path / "out"
    description.write_text(_thruster_text("Toy"))
    built = _uavtools("build", "--description", str(description), "--out", str(out), "--json",
                      path=[sites["good"]])
    assert built.returncode == 0, built.stderr
    assert json.loads(built.stdout)["aircraft"] == ["Toy"]
    interface = json.loads((out / "aircraft" / "Toy" / "uavtools.json").read_text())
    assert interface["interface"]["propulsion_kind"] == "fixed_thrust"
    assert (out / "aircraft" / "Toy" / "Systems" / "fixed-thrust.xml").is_file()
    trimmed = _uavtools("trim", "Toy", "--root", str(out), "--V_s", "17", "--json", path=[sites["good"]])
    assert trimmed.returncode == 0, trimmed.stderr
    result = json.loads(trimmed.stdout)
    assert result["converged"] and result["aircraft"] == "Toy"
    assert result["state"]["V_s"] == pytest.approx(17.0, abs=1e-6)
    assert 0.05 < result["inputs"]["throttle"] < 0.95          # the toy's thrust holds the flight
    assert max(abs(v) for v in result["residuals"].values()) < 1e-9


def test_the_command_line_refuses_a_malformed_entry_point_in_one_line(sites, tmp_path):
    description = tmp_path / "bad.toml"
    description.write_text(_thruster_text().replace('kind = "fixed_thrust"', 'kind = "wrong"'))
    run = _uavtools("build", "--description", str(description), "--out", str(tmp_path / "out"),
                    path=[sites["good"], sites["broken-wrong"]])
    assert run.returncode == EXIT_BAD_INPUT and run.stdout == ""
    assert run.stderr.splitlines() == [
        f"uavtools: error: {description}: propulsion.kind: propulsion kind entry point wrong = "
        f"toy_propulsion:N_PER_LBF ({PROPULSION_KIND_ENTRY_POINTS}, broken-wrong 1.0): must name a "
        "PropulsionKind, not float"]
    assert not (tmp_path / "out").exists()
