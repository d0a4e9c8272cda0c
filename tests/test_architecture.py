"""The shape that carries the aircraft: inputs as data, propulsion kinds, engine treatments, results
that travel between processes, messages kept apart, the error root, and the layering rules."""

from __future__ import annotations

import ast
import math
import pickle
import re
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

import numpy as np
import pytest

import uavtools as ut
from uavtools.describe import load_description
from uavtools.describe.loader import _builtin_path
from uavtools.fdm import PlantSpec, open_plant
from uavtools.fdm.engines import NoEngine, PlacedPropeller, QuasiSteadyEngine
from uavtools.fdm.jsbsim_trim import jsbsim_trim
from uavtools.generate import build
from uavtools.simulation import Doublet, SimulationLog, simulate

from conftest import PROJECT

PACKAGE = PROJECT / "uavtools"
DEG = math.pi / 180
#: the Ultra Stick's inputs renamed the FDC way (the physics is the same aircraft)
RENAMED = {"throttle": "dt", "elevator": "deltae", "rudder": "deltar", "l_aileron": "da_l",
           "r_aileron": "da_r", "l_flap": "df_l", "r_flap": "df_r", "aileron": "deltaa", "flap": "deltaf"}


def _ultrastick_text() -> str:
    text = _builtin_path("UltraStick25e").read_text()
    return text[:text.index("[variants.doc2011]")]


@pytest.fixture(scope="module")
def renamed_root(tmp_path_factory):
    """The Ultra Stick with its inputs renamed (deltae, deltaa, ...), built into its own root."""
    text = _ultrastick_text().replace('name = "UltraStick25e"', 'name = "Renamed"', 1)
    head, rest = text.split("\n[inputs]\n", 1)
    block, tail = rest.split("\n[sensors]\n", 1)
    for old, new in RENAMED.items():
        block = re.sub(rf"^{old} = ", f"{new} = ", block, flags=re.M)
    folder = tmp_path_factory.mktemp("renamed")
    (folder / "Renamed.toml").write_text(head + "\n[inputs]\n" + block + "\n[sensors]\n" + tail)
    build(folder / "root", [load_description(folder / "Renamed.toml")])
    return folder / "root"


@pytest.fixture(scope="module")
def glider_root(tmp_path_factory):
    """The Ultra Stick airframe without its motor: propulsion kind "none", no throttle."""
    text = _ultrastick_text().replace('name = "UltraStick25e"', 'name = "Glider"', 1)
    start, end = text.index("[propulsion]"), text.index("[actuators]")
    text = (text[:start] + '[propulsion]\nkind = "none"\nnote = "test glider"\n\n' + text[end:])
    text = re.sub(r"\nthrottle = \{ position_min[^\n]*\n", "\n", text)
    text = re.sub(r"\nthrottle = \{ drives[^\n]*\n", "\n", text)
    folder = tmp_path_factory.mktemp("glider")
    (folder / "Glider.toml").write_text(text)
    build(folder / "root", [load_description(folder / "Glider.toml")])
    return folder / "root"


# --- inputs are data of the aircraft ----------------------------------------------------------------

def test_an_aircraft_with_other_input_names_needs_no_code_change(renamed_root):
    """Same airframe, inputs named as FDC names them: the same trim, linear model and run, under
    the new names (the registry, not code, decides the vocabulary)."""
    original = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    renamed = ut.trim(open_plant("Renamed", renamed_root), ut.straight_and_level(17.0))
    assert renamed.input_names == tuple(RENAMED[n] for n in original.input_names)
    assert np.array_equal(renamed.u, original.u) and np.array_equal(renamed.x, original.x)
    assert renamed.inputs["deltaa"] == original.inputs["aileron"] != 0.0
    a, b = ut.linearize(original), ut.linearize(renamed)
    assert list(b.full.input_labels) == [RENAMED[n] for n in a.full.input_labels]
    assert np.allclose(b.full.A, a.full.A, rtol=1e-9, atol=1e-9)
    assert list(b.longitudinal.input_labels) == ["deltae", "dt"]
    assert list(b.lateral.input_labels) == ["deltaa", "deltar"]
    assert "theta/deltae" in b.transfer_functions() and "phi/deltaa" in b.transfer_functions()
    run_a = simulate(trim=original, inputs=Doublet("aileron", 0.2, 0.4, 2 * DEG), duration=1.0)
    run_b = simulate(trim=renamed, inputs=Doublet("deltaa", 0.2, 0.4, 2 * DEG), duration=1.0)
    assert np.array_equal(run_a["p"], run_b["p"]) and np.array_equal(run_a["sensor_q"], run_b["sensor_q"])
    assert np.array_equal(run_a["cmd_aileron"], run_b["cmd_deltaa"])
    # the UMN 2011 TrimCondition spreads the combined inputs onto their components, whatever the names
    tc = renamed.to_trim_condition()["Inputs"]
    assert tc["da_l"] == -renamed.inputs["deltaa"] and tc["da_r"] == renamed.inputs["deltaa"]
    assert tc["deltaa"] == 0.0


def test_cli_takes_the_aircraft_s_own_input_names_with_units(renamed_root):
    run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "Renamed", "--root", str(renamed_root),
                          "--deltaa", "0.5deg", "--beta", "none", "--json"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    import json
    data = json.loads(run.stdout)
    assert data["inputs"]["deltaa"] == pytest.approx(0.5 * DEG, rel=1e-12)
    assert data["converged"] and abs(data["state"]["beta"]) > 1e-4
    bad = subprocess.run([sys.executable, "-m", "uavtools", "trim", "Renamed", "--root", str(renamed_root),
                          "--aileron", "0.01"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert "not an input of Renamed" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1


def test_combined_input_rules_follow_the_registry():
    """The UMN aileron rule for any combined input: targeting a component holds the combined input
    at 0 and frees the other component; the flaps (held by default) stay held."""
    plant = open_plant("UltraStick25e")
    result = ut.trim(plant, {"V_s": 17.0, "l_aileron": 0.01})
    assert result.target["aileron"] == 0.0 and result.inputs["aileron"] == 0.0
    assert result.inputs["l_aileron"] == 0.01 and "r_aileron" not in result.target
    assert abs(result.inputs["r_aileron"]) > 1e-4
    flapped = ut.trim(plant, {"V_s": 17.0, "l_flap": 0.05})
    assert flapped.inputs["r_flap"] == 0.0 and flapped.inputs["flap"] == 0.0
    with pytest.raises(ut.TrimTargetError, match="combined aileron"):
        ut.trim(plant, {"V_s": 17.0, "aileron": 0.0, "r_aileron": 0.0})


# --- propulsion kinds and engine treatments ------------------------------------------------------------

def test_engine_treatment_follows_the_jsbsim_engine_kind(glider_root):
    assert isinstance(open_plant("UltraStick25e").engine, PlacedPropeller)
    assert isinstance(open_plant("c172x", "jsbsim").engine, QuasiSteadyEngine)
    assert isinstance(open_plant("SGS", "jsbsim").engine, NoEngine)
    assert isinstance(open_plant("Glider", glider_root).engine, NoEngine)


def test_a_uavtools_glider_trims_linearizes_and_simulates(glider_root):
    """Propulsion kind "none": no engine files, no throttle, no engine-speed state; a glide trims
    with gamma free and the steady glide satisfies L/D = 1/tan(-gamma) (no thrust)."""
    files = sorted(p.relative_to(glider_root).as_posix() for p in glider_root.rglob("*") if p.is_file())
    assert not any("Engines/" in f or f.endswith("motor.xml") for f in files)
    plant = open_plant("Glider", glider_root)
    assert "throttle" not in plant.input_names and "engine_speed" not in plant.state_names
    glide = ut.trim(plant, {"V_s": 15.0, "gamma": None})
    assert glide.converged and glide.max_residual < 1e-9
    plant.apply(glide.x, glide.u)
    lift, drag = plant.fdm["aero/force/lift-lbs"], plant.fdm["aero/force/drag-lbs"]
    assert lift / drag == pytest.approx(1.0 / math.tan(-glide.state["gamma"]), rel=1e-9)
    models = ut.linearize(glide)
    assert list(models.longitudinal.input_labels) == ["elevator"]
    assert {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral"} <= {
        m.name for m in models.modes() if m.model == "full"}
    log = simulate(trim=glide, inputs=Doublet("elevator", 0.5, 1.0, 1 * DEG), duration=3.0)
    assert log.status == "completed" and len(log) == 150
    assert "engine_speed" not in log.names and np.all(np.isfinite(log["sensor_ax"]))


def test_a_stock_glider_simulates_past_the_first_frame():
    """JSBSim's SGS has no engine: the run used to stop at t = 0 with 'NaN in the state' (it read a
    missing propeller rpm)."""
    glide = ut.trim("SGS", {"V_s": 25.0, "gamma": None}, root="jsbsim")
    log = simulate(trim=glide, duration=2.0, sensors=None, actuators=None)
    assert log.status == "completed", log.message
    assert len(log) == 100 and "engine_speed" not in log.names
    # a steady glide stays one: the airspeed moves by less than 1 % in 2 s
    assert np.max(np.abs(log["V_s"] - 25.0)) < 0.25


def test_description_refuses_a_throttle_without_an_engine():
    text = _ultrastick_text()
    start, end = text.index("[propulsion]"), text.index("[actuators]")
    text = text[:start] + '[propulsion]\nkind = "none"\n\n' + text[end:]
    from uavtools.describe import DescriptionError, loads_description
    with pytest.raises(DescriptionError, match="actuators.throttle"):
        loads_description(text, file="bad.toml")


# --- results travel between processes --------------------------------------------------------------

def test_results_pickle_and_a_trim_reopens_its_plant_with_its_aero_parameters():
    plant = open_plant("FASER", aero_parameters={"J_from_propeller": 1.0})
    result = ut.trim(plant, {})
    models = ut.linearize(result)
    log = simulate(trim=result, duration=0.2)
    back = pickle.loads(pickle.dumps(result))
    assert back.plant is None and back.plant_spec.aero_parameters == plant.spec.aero_parameters
    assert np.array_equal(back.x, result.x) and back.residuals == result.residuals
    relinearized = ut.linearize(back)           # opens a fresh plant from the spec
    assert dict(relinearized.trim.open_plant().aero_parameters())["J_from_propeller"] == 1.0
    ours = sorted((m.real, m.imag) for m in models.modes() if m.wn > 1e-3)
    theirs = sorted((m.real, m.imag) for m in relinearized.modes() if m.wn > 1e-3)
    assert np.allclose(ours, theirs, rtol=1e-7, atol=1e-9)
    copy = pickle.loads(pickle.dumps(models))
    assert np.array_equal(copy.full.A, models.full.A) and copy.modes() == models.modes()
    assert list(copy.lateral.state_labels) == ["v", "p", "r", "phi", "psi"]
    logged = pickle.loads(pickle.dumps(log))
    assert isinstance(logged, SimulationLog) and np.array_equal(logged["q"], log["q"])
    with pytest.raises(TypeError, match="plant.spec"):
        pickle.dumps(plant)


_WORKER = {}


def _worker_open(spec):
    _WORKER["plant"] = spec.open()
    _WORKER["opened"] = _WORKER.get("opened", 0) + 1


def _worker_trim(V):
    result = ut.trim(_WORKER["plant"], ut.straight_and_level(V))
    return result, _WORKER["opened"]


def test_a_worker_opens_one_plant_and_reuses_it_across_cases():
    spec = PlantSpec("UltraStick25e", str(PROJECT / "aircraft_xml"))
    speeds = [15.0, 17.0, 19.0, 21.0]
    with ProcessPoolExecutor(2, mp_context=get_context("spawn"), initializer=_worker_open,
                             initargs=(spec,)) as pool:
        outcomes = list(pool.map(_worker_trim, speeds))
    local = open_plant("UltraStick25e")
    for V, (result, opened) in zip(speeds, outcomes):
        assert opened == 1 and result.converged and result.plant is None
        expected = ut.trim(local, ut.straight_and_level(V))
        assert np.allclose(result.x, expected.x, rtol=1e-10, atol=1e-12)
        assert ut.linearize(result, plant=local).full.A.shape == (13, 13)


def test_two_plants_in_one_process_keep_their_messages_apart():
    first = open_plant("UltraStick25e")
    second = open_plant("FASER")
    before = list(second.session.log.records)
    outcome = jsbsim_trim(first.session, {"V_s": 17.0, "h": 100.0})   # JSBSim's trim fails here
    assert not outcome.success
    assert any("trimmable" in text for _, text in first.session.log.records)
    assert second.session.log.records == before
    ut.trim(second, {})                                                  # and the other way round
    assert not any("trimmable" in text for _, text in second.session.log.records)


# --- the error root -------------------------------------------------------------------------------

def test_every_error_uavtools_raises_on_purpose_has_the_root():
    from uavtools.describe import DescriptionError, ExpressionError
    from uavtools.fdm import LoadError, PlantError
    from uavtools.pil.packets import PacketError
    from uavtools.simulation import SimulationError
    from uavtools.trimming import TrimError, TrimTargetError
    for cls, code in ((DescriptionError, 2), (ExpressionError, 2), (TrimTargetError, 2),
                      (SimulationError, 2), (TrimError, 3), (PlantError, 1), (LoadError, 1),
                      (PacketError, 1)):
        assert issubclass(cls, ut.UavtoolsError) and cls.exit_code == code, cls


def test_no_bare_value_or_runtime_error_is_raised():
    """Bad input raises an InputError (a ValueError), failures a UavtoolsError."""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call) and \
                    getattr(node.exc.func, "id", "") in ("ValueError", "RuntimeError"):
                offenders.append(f"{path.relative_to(PROJECT)}:{node.lineno}")
    assert offenders == [], offenders


def test_the_cli_shows_a_bug_s_traceback_instead_of_hiding_it(monkeypatch):
    from uavtools import cli
    from uavtools.cli import aircraft

    def broken(args):
        raise RuntimeError("a bug")
    monkeypatch.setattr(aircraft, "_cmd_inputs", broken)
    with pytest.raises(RuntimeError, match="a bug"):
        cli.main(["inputs"])


def test_an_interrupt_exits_130_with_one_line(monkeypatch, capsys):
    from uavtools import cli
    from uavtools.cli import aircraft

    def interrupted(args):
        raise KeyboardInterrupt
    monkeypatch.setattr(aircraft, "_cmd_inputs", interrupted)
    assert cli.main(["inputs"]) == 130
    assert capsys.readouterr().err.strip().splitlines() == ["uavtools: interrupted"]


# --- the layering rules -----------------------------------------------------------------------------

_JSBSIM_PREFIXES = ("aero/", "fcs/", "ic/", "velocities/", "attitude/", "position/", "atmosphere/",
                    "propulsion/", "forces/", "moments/", "accelerations/", "simulation/", "metrics/",
                    "inertia/", "flight-path/", "uavtools/")


def test_only_the_adapter_knows_jsbsim():
    """No JSBSim property string, unit factor or FDM call outside uavtools/fdm and uavtools/generate."""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE).as_posix()
        if rel.startswith(("fdm/", "generate/")):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and \
                    node.value.startswith(_JSBSIM_PREFIXES) and " " not in node.value:
                offenders.append(f"{rel}:{node.lineno} {node.value!r}")
            if isinstance(node, ast.Attribute) and node.attr in ("fdm", "get_property_manager"):
                offenders.append(f"{rel}:{node.lineno} .{node.attr}")
            if isinstance(node, ast.ImportFrom) and node.module and node.module.endswith("fdm.units"):
                offenders.append(f"{rel}:{node.lineno} imports fdm.units")
    assert offenders == [], offenders


def test_the_adapter_does_not_depend_on_the_generator():
    for path in (PACKAGE / "fdm").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and "generate" in node.module:
                pytest.fail(f"{path.name} imports {node.module}")


# --- gravity of the flat planet ---------------------------------------------------------------------

def test_normal_gravity_reproduces_the_published_wgs84_values():
    """NIMA TR8350.2 table 3.4: gamma_e = 9.7803253359, gamma_p = 9.8321849378 m/s^2; and the free-air
    gradient -2 gamma/a (1 + f + m - 2 f sin^2 phi) = -3.0877e-6 1/s^2 at the equator."""
    from uavtools.earth import normal_gravity
    assert normal_gravity(0.0) == pytest.approx(9.7803253359, abs=1e-10)
    assert normal_gravity(math.pi / 2) == pytest.approx(9.8321849378, abs=1e-9)
    gradient = (normal_gravity(0.0, 100.0) - normal_gravity(0.0, -100.0)) / 200.0
    assert gradient == pytest.approx(-3.0877e-6, rel=1e-4)


def test_flat_planet_gravity_is_the_wgs84_normal_gravity_at_the_origin():
    """At the UMN field (44.7258357 deg N) gravity on the ground is the WGS84 normal gravity there
    (9.805950 m/s^2), along the local vertical. Above it the sphere's 1/r^2 falls off by 2 h g / a,
    WGS84's by 2 h g / a (1 + f + m - 2 f sin^2 phi): the remaining difference is
    2 h / a (f + m - 2 f sin^2 phi) g, 1.07e-6 m/s^2 at 100 m."""
    from uavtools.earth import WGS84_A_M, WGS84_F, normal_gravity
    plant = open_plant("UltraStick25e")
    lat = plant.origin_latitude_rad
    assert math.degrees(lat) == pytest.approx(44.7258357, abs=1e-9)
    m = 0.00344978650684                       # omega^2 a^2 b / GM (TR8350.2 table 3.4)
    g0 = normal_gravity(lat, 0.0)
    assert g0 == pytest.approx(9.805950, abs=1e-6)
    for h in (0.01, 100.0, 300.0):
        plant.evaluate([0.0] * 6 + [17.0, 0.0, 0.0, 0.0, 0.0, -h, 900.0], plant.input_vector({}))
        g = plant.fdm["accelerations/gravity-ft_sec2"] * 0.3048
        remaining = 2 * h / WGS84_A_M * (WGS84_F + m - 2 * WGS84_F * math.sin(lat) ** 2) * g0
        assert g - normal_gravity(lat, h) == pytest.approx(remaining, rel=1e-3, abs=1e-12)
    # along the vertical: with theta = phi = 0 the weight has no body x or y component
    assert plant.fdm["forces/fbx-weight-lbs"] == pytest.approx(0.0, abs=1e-12)
    assert plant.fdm["forces/fby-weight-lbs"] == pytest.approx(0.0, abs=1e-12)


# --- the import graph -------------------------------------------------------------------------------

#: the largest module the house allows, lines
MAX_MODULE_LINES = 700


def _module_name(path) -> str:
    parts = list(path.relative_to(PROJECT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _runtime_imports(path, modules: set) -> set:
    """The uavtools modules ``path`` imports when it runs (at the top or inside a function; not
    under ``if TYPE_CHECKING:``), each ``from X import name`` resolved to the module ``X.name``
    where that is a module, else to ``X``."""
    tree = ast.parse(path.read_text())
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    typing_only = {id(sub) for node in ast.walk(tree) if isinstance(node, ast.If)
                   and getattr(node.test, "id", getattr(node.test, "attr", "")) == "TYPE_CHECKING"
                   for sub in ast.walk(node)}
    found = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name in modules)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            for alias in node.names:
                target = f"{source}.{alias.name}"
                found.add(target if target in modules else source)
    return {m for m in found if m in modules and m != name}


def _import_graph() -> dict:
    paths = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    return {name: _runtime_imports(path, set(paths)) for name, path in paths.items()}


def _cycles(graph: dict) -> list:
    """The strongly connected components of more than one module (Tarjan), i.e. the cycles."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_the_import_graph_sees_lazy_imports_and_resolves_modules():
    graph = _import_graph()
    assert "uavtools.fdm.errors" in graph["uavtools.fdm.session"]
    assert "uavtools.fdm.plant" in graph["uavtools.trimming.solver"]
    # an import inside a function counts (simulate's plant_for, for example)
    assert any("uavtools.fdm.plant" in deps for name, deps in graph.items() if name.startswith("uavtools.control"))


def test_no_import_cycle_in_the_package():
    assert _cycles(_import_graph()) == []


def test_no_module_is_over_700_lines():
    long = {p.relative_to(PROJECT).as_posix(): n for p in PACKAGE.rglob("*.py")
            if (n := len(p.read_text().splitlines())) > MAX_MODULE_LINES}
    assert long == {}


def test_describing_and_generating_do_not_load_jsbsim():
    code = ("import sys, uavtools.generate, uavtools.describe, uavtools.fdm.units, uavtools.fdm.properties; "
            "uavtools.generate.generate_tree([uavtools.describe.load_builtin('UltraStick25e')]); "
            "print('jsbsim' in sys.modules)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=PROJECT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "False"
