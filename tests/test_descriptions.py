"""Descriptions load into typed objects; each kind of bad description gets one clear message."""

import json
import re
import subprocess
import sys

import pytest

from uavtools.describe import DescriptionError, load_builtin, loads_description
from uavtools.describe.loader import _builtin_path

BASE = _builtin_path("UltraStick25e").read_text()


def mutate(old: str, new: str) -> str:
    assert old in BASE, old
    return BASE.replace(old, new, 1)


def error_of(text: str, variant=None) -> DescriptionError:
    with pytest.raises(DescriptionError) as info:
        loads_description(text, file="bad.toml", variant=variant)
    return info.value


def test_builtin_description_carries_r765():
    d = load_builtin("UltraStick25e")
    assert d.mass_properties.mass.value == 1.959
    assert d.mass_properties.Ixz.value == 0.014
    assert [t.value for t in d.aerodynamics.coefficients["CL"]][:4] == [0.1086, 4.58, 6.1639, 0.0983]
    assert d.propulsion.motor.power.coefficients == (174.46, 70.135, -4.39)
    assert all(t.source for terms in d.aerodynamics.coefficients.values() for t in terms)


def test_doc2011_variant_changes_only_what_the_document_prints():
    d = load_builtin("UltraStick25e_doc2011")
    values = {t.regressor_text: t.value for t in d.aerodynamics.coefficients["CL"]}
    assert values["1"] == 0.23 and values["elevator"] == 0.13 and values["qhat"] == 7.9543
    assert d.propulsion.propeller.radius.value == 0.1778
    assert len(d.propulsion.propeller.thrust_coefficient.breakpoints) == 11
    assert len(d.propulsion.motor.power.breakpoints) == 21
    assert "INCOMPLETE" in d.variant_note
    base = load_builtin("UltraStick25e")
    assert d.aerodynamics.coefficients["Cm"] == base.aerodynamics.coefficients["Cm"]


def test_unknown_field_is_named():
    e = error_of(mutate('[geometry]\n', '[geometry]\nwing_sweep = 3\n'))
    assert e.field == "geometry.wing_sweep" and "unknown field" in e.problem
    assert "allowed here: area, chord, span" in str(e)
    assert str(e).startswith("bad.toml: ")


def test_missing_value_is_named():
    e = error_of(re.sub(r'\nspan = \{[^\n]*\n', '\n', BASE, count=1))
    assert e.field == "geometry.span" and e.problem == "missing value"


def test_negative_mass_is_refused():
    e = error_of(mutate('mass = { value = 1.959,', 'mass = { value = -1.959,'))
    assert e.field == "mass_properties.mass.value" and "positive" in e.problem


def test_negative_inertia_is_refused():
    e = error_of(mutate('Iyy = { value = 0.08636,', 'Iyy = { value = -0.08636,'))
    assert e.field == "mass_properties.Iyy.value" and "positive" in e.problem


def test_non_positive_area_is_refused():
    e = error_of(mutate('area = { value = 0.3097,', 'area = { value = 0.0,'))
    assert e.field == "geometry.area.value" and "positive" in e.problem


def test_breakpoints_not_increasing_are_refused():
    e = error_of(mutate('J = [0, 0.1, 0.2, 0.3,', 'J = [0, 0.1, 0.3, 0.2,'), variant="doc2011")
    assert e.field.endswith("thrust_coefficient.table.J") and "strictly increasing" in e.problem


def test_table_of_the_wrong_shape_is_refused():
    e = error_of(mutate('value = [0.0947, 0.1, 0.0974,', 'value = [0.1, 0.0974,'), variant="doc2011")
    assert e.field.endswith("thrust_coefficient.table.value")
    assert "10 entries but J has 11 breakpoints" in e.problem


def test_wrong_unit_is_refused():
    e = error_of(mutate('chord = { value = 0.25, unit = "m"', 'chord = { value = 25, unit = "cm"'))
    assert e.field == "geometry.chord.unit" and "'m'" in e.problem


def test_number_without_source_is_refused():
    e = error_of(mutate('span = { value = 1.27, unit = "m", source = "r765 AC.Geometry.b" }',
                        'span = { value = 1.27, unit = "m" }'))
    assert e.field == "geometry.span.source"


def test_unknown_regressor_name_is_refused():
    e = error_of(mutate('regressor = "alpha", value = 4.58', 'regressor = "alfa", value = 4.58'))
    assert e.field == "aerodynamics.coefficients.CL[1].regressor" and "'alfa'" in e.problem


def test_regressor_with_code_is_refused():
    e = error_of(mutate('regressor = "alpha", value = 4.58',
                        'regressor = "__import__(\'os\')", value = 4.58'))
    assert e.field == "aerodynamics.coefficients.CL[1].regressor" and "not allowed" in e.problem


def test_cli_reports_a_bad_description_in_one_line(tmp_path):
    bad = tmp_path / "Bad.toml"
    bad.write_text(mutate('mass = { value = 1.959,', 'mass = { value = -1.959,'))
    result = subprocess.run([sys.executable, "-m", "uavtools", "build", "--out", str(tmp_path / "o"),
                             "--description", str(bad)], capture_output=True, text=True)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1
    assert "mass_properties.mass.value: must be positive" in result.stderr
    assert "Traceback" not in result.stderr


def test_cli_build_json_lists_the_files(tmp_path):
    result = subprocess.run([sys.executable, "-m", "uavtools", "build", "--out", str(tmp_path),
                             "--json"], capture_output=True, text=True, check=True)
    report = json.loads(result.stdout)
    paths = {f["path"] for f in report["files"]}
    assert "aircraft/UltraStick25e/UltraStick25e.xml" in paths
    assert (tmp_path / "aircraft/UltraStick25e/Engines/APC12x6E.xml").is_file()


def test_cli_check_json(schema_dir):
    result = subprocess.run([sys.executable, "-m", "uavtools", "check", "UltraStick25e", "--json",
                             "--schema-dir", str(schema_dir)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["ok"] and report["aircraft"][0]["mass_kg"] == pytest.approx(1.959, rel=1e-12)
