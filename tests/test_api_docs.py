"""Every argument of the public API is documented (the python-control convention)."""

import inspect
import re

import pytest

import uavtools.trimming as trim_api
from uavtools.actuators import ServoBank
from uavtools.campaigns import campaign, load_spec
from uavtools.campaigns.cases import case_environment, check_case, dispersed_description, run_case, run_chunk
from uavtools.campaigns.report import summarize
from uavtools.campaigns.report import write_plots as write_campaign_plots
from uavtools.campaigns.spec import spec_from_dict
from uavtools.campaigns.store import open_folder, read_records, write_table
from uavtools.checkcases import run_checkcases
from uavtools.control import Baseline, FlightCode, Heading, Lqr, gains_for
from uavtools.control.blocks import LowPass, PILoop, Washout
from uavtools.control.cbuild import flightcode_library
from uavtools.control.metrics import step_metrics, tracking_metrics
from uavtools.control.references import parse_reference
from uavtools.control.sil import controller_from, run_sil
from uavtools.describe import load_description
from uavtools.describe.datcom import parse_datcom, read_datcom
from uavtools.describe.derivatives import parse_derivative_table, read_derivative_table
from uavtools.describe.expressions import evaluate, parse_expression
from uavtools.describe.importer import (
    datcom_description,
    derivatives_description,
    import_datcom,
    import_derivatives,
    write_description,
)
from uavtools.describe.input_registry import ControlRegistry
from uavtools.describe.model import AeroTable, MassProperties, Table2D, TableAxis, TableEngine
from uavtools.earth import flat_planet, normal_gravity
from uavtools.environment import DrydenTurbulence, Environment
from uavtools.equality import same_values
from uavtools.fdm import open_plant
from uavtools.fdm.frame import AirWriter, FrameReader, InputWriter
from uavtools.fdm.jsbsim_trim import jsbsim_trim
from uavtools.fdm.plant import Plant
from uavtools.fdm.session import open_fdm
from uavtools.files import remove_stale_temporaries, write_atomic, write_text_atomic
from uavtools.generate.initial_condition import initial_condition_xml
from uavtools.generate.tables import TableLookups
from uavtools.linearization import LinearModels, identify_modes, jacobians, linearize, step_sizes
from uavtools.linearization.plots import write_plots
from uavtools.pil import parse_link, run_pil
from uavtools.pil.bridge import LinkController
from uavtools.pil.flightcode import serve_flightcode
from uavtools.pil.mavlink import MavlinkController
from uavtools.pil.packets import decode, encode
from uavtools.quantities import parse_quantity
from uavtools.sensors import SensorSuite
from uavtools.simulation import RunSettings, SimulationLog, simulate
from uavtools.simulation.icd import icd_rows, write_icd
from uavtools.simulation.runner import signal_catalog
from uavtools.simulation.settings import merged_settings
from uavtools.simulation.workflows import DoubletResponse, SweepResult, airspeed_sweep, doublet_response
from uavtools.state_derivatives import derivatives
from uavtools.trimming.result import TrimResult
from uavtools.validate import real_number, whole_number

PUBLIC = [trim_api.trim, trim_api.trim_plant, trim_api.resolve_target, trim_api.straight_and_level,
          trim_api.climb, trim_api.level_turn, trim_api.climbing_turn, trim_api.sideslip,
          trim_api.pull_up, trim_api.steady_roll, trim_api.skidding_turn, open_fdm, Plant,
          Plant.evaluate, Plant.apply, jsbsim_trim, TrimResult.save_mat, TrimResult.save_json,
          TrimResult.write_initial_condition, TrimResult.initial_condition_xml, linearize,
          LinearModels.save_mat, LinearModels.save_json, write_plots, identify_modes, jacobians,
          step_sizes, simulate, doublet_response, airspeed_sweep, write_icd, SimulationLog.save_csv,
          SimulationLog.save_npz, DoubletResponse.write_plots, SweepResult.write_plots, ServoBank,
          SensorSuite, DrydenTurbulence, Environment, load_description, parse_expression, evaluate,
          AeroTable.__call__, TableAxis.weights, TableLookups, Plant.set_aero_parameter, open_plant,
          icd_rows, signal_catalog, InputWriter, AirWriter, FrameReader, ControlRegistry,
          flat_planet, normal_gravity, initial_condition_xml, parse_quantity, write_atomic,
          write_text_atomic, SensorSuite.draw_noise, SensorSuite.measure, remove_stale_temporaries,
          real_number, whole_number, Baseline, Heading, Lqr, FlightCode, gains_for, LowPass, PILoop,
          Washout, flightcode_library, step_metrics, tracking_metrics, parse_reference,
          controller_from, run_sil, run_checkcases, derivatives, campaign, load_spec, case_environment,
          check_case, dispersed_description, run_case, run_chunk, spec_from_dict, open_folder,
          read_records, write_table, summarize, write_campaign_plots, parse_link, run_pil, LinkController,
          serve_flightcode, MavlinkController, decode, encode, parse_datcom, read_datcom,
          parse_derivative_table, read_derivative_table, datcom_description, derivatives_description,
          import_datcom, import_derivatives, write_description, MassProperties.with_fuel,
          Table2D.__call__, TableEngine.shaft_power_W, TableEngine.fuel_flow_kg_s,
          Plant.set_fuel_mass_kg, RunSettings, merged_settings, same_values]


@pytest.mark.parametrize("function", PUBLIC, ids=lambda f: f.__qualname__)
def test_every_argument_is_documented(function):
    doc = inspect.getdoc(function) or ""
    assert "Parameters\n----------" in doc, f"{function.__qualname__}: no numpydoc Parameters section"
    section = doc.split("Parameters\n----------", 1)[1]
    documented = set()
    for line in section.splitlines():
        match = re.match(r"^(\*{0,2}\w+(?:, \*{0,2}\w+)*) :", line)
        if match:
            documented.update(n.strip("*") for n in match.group(1).split(", "))
    target = function.__init__ if inspect.isclass(function) else function
    missing = [name for name, parameter in inspect.signature(target).parameters.items()
               if name != "self" and name not in documented]
    assert not missing, f"{function.__qualname__}: undocumented {missing}"


def _reference_entries() -> dict[str, set[str]]:
    """The names each autosummary of docs/api/index.md lists, by its current module."""
    from conftest import PROJECT

    text = (PROJECT / "docs" / "api" / "index.md").read_text()
    entries: dict[str, set[str]] = {}
    for module, body in re.findall(r"\.\. currentmodule:: ([\w.]+)\n\n\.\. autosummary::\n(?:   :.*\n)*\n((?:   \w+\n)+)",
                                   text):
        entries.setdefault(module, set()).update(body.split())
    return entries


def test_every_public_name_of_the_package_has_a_reference_page():
    import uavtools

    listed = _reference_entries()
    assert set(uavtools.__all__) - {"__version__"} <= listed["uavtools"]


@pytest.mark.parametrize("module", ["uavtools.describe", "uavtools.fdm", "uavtools.trimming", "uavtools.linearization",
                                    "uavtools.environment", "uavtools.simulation", "uavtools.control",
                                    "uavtools.navigation", "uavtools.pil", "uavtools.campaigns"])
def test_every_public_function_and_class_of_a_subpackage_has_a_reference_page(module):
    import importlib

    import uavtools

    package = importlib.import_module(module)
    listed = _reference_entries()
    public = {name for name in package.__all__ if callable(getattr(package, name))}
    missing = public - listed.get(module, set()) - set(uavtools.__all__)
    assert not missing, f"{module}: no reference page for {sorted(missing)}"
    undocumented = [name for name in listed.get(module, set())
                    if not (inspect.getdoc(getattr(package, name)) or "").strip()]
    assert not undocumented, f"{module}: no docstring: {undocumented}"


def test_every_function_and_class_the_docs_cite_has_a_reference_page():
    """A name the README or a guide writes out (``uavtools.control.sil.run_sil``) is one a user will
    look up: it must be on a reference page, under that module or another that exports it."""
    import importlib

    from test_doc_commands import doc_sources

    listed = {id(getattr(importlib.import_module(module), name))
              for module, names in _reference_entries().items() for name in names}
    cited = set()
    for path in doc_sources():
        cited.update(re.findall(r"`(uavtools(?:\.\w+)+)", path.read_text()))
    missing = []
    for name in sorted(cited):
        module, _, attribute = name.rpartition(".")
        try:
            obj = getattr(importlib.import_module(module), attribute)
        except (ImportError, AttributeError):
            continue                              # a module, or a property of JSBSim, not an object
        if (inspect.isclass(obj) or inspect.isfunction(obj)) and id(obj) not in listed:
            missing.append(name)
    assert len(cited) > 10 and not missing, f"cited in the docs, without a reference page: {missing}"


def test_every_name_on_a_reference_page_has_a_docstring():
    import importlib

    undocumented = [f"{module}.{name}" for module, names in _reference_entries().items() for name in sorted(names)
                    if not (inspect.getdoc(getattr(importlib.import_module(module), name)) or "").strip()]
    assert not undocumented
