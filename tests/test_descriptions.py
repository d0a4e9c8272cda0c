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


def test_cli_check_json():
    result = subprocess.run([sys.executable, "-m", "uavtools", "check", "UltraStick25e", "--json"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["ok"] and report["aircraft"][0]["mass_kg"] == pytest.approx(1.959, rel=1e-12)


def test_cli_check_json_reports_the_schema_check(schema_dir):
    result = subprocess.run([sys.executable, "-m", "uavtools", "check", "UltraStick25e", "--json",
                             "--schema-dir", str(schema_dir)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    schema = json.loads(result.stdout)["aircraft"][0]["schema"]
    assert schema.endswith("files valid"), schema


# --------------------------------------------------------------------------------------------------
# table aerodynamics (FASER)

FASER_PATH = _builtin_path("FASER")
FASER = FASER_PATH.read_text()


def faser_error_of(old: str, new: str) -> DescriptionError:
    assert old in FASER, old
    with pytest.raises(DescriptionError) as info:
        loads_description(FASER.replace(old, new, 1), file="bad.toml", source_file=FASER_PATH)
    return info.value


def test_faser_tables_load_with_their_published_shapes():
    d = load_builtin("FASER")
    shapes = {name: t.data.shape for name, t in d.aerodynamics.tables.items()}
    assert shapes == {"C6_bas": (16, 13, 6), "dC6_asym": (16, 13, 6), "dC1_ail": (16, 13, 3, 1),
                      "dC3_ele": (16, 3, 3, 3), "dC3_flap": (16, 2, 3, 3),
                      "dC2_rud": (16, 13, 3, 3, 2), "dC6_pow": (16, 13, 3, 6),
                      "dC3_p": (16, 7, 3), "dC3_r": (14, 5, 3)}
    assert d.aerodynamics.parameters["AsymmetryOn"].runtime
    assert d.aerodynamics.parameters["AsymmetryOn"].value == 0.0
    assert not d.aerodynamics.parameters["Cmq"].runtime
    assert list(d.aerodynamics.auxiliary) == ["alpha_deg", "beta_deg", "J", "CD", "CL"]


def test_table_lookup_evaluates_multilinearly_with_linear_extrapolation():
    t = load_builtin("FASER").aerodynamics.tables["dC3_ele"]
    data = t.data[..., 1]
    assert t("dCL", 7.0, 20.0, 0.7) == data[2, 2, 2]
    middle = t("dCL", 9.5, 10.0, 0.7)   # halfway in alpha (7..12) and ele (0..20)
    assert middle == pytest.approx(data[2:4, 1:3, 2].mean(), rel=1e-14)
    beyond = t("dCL", 7.0, -20.0, 0.7)   # 10 deg past the -10 deg end: continues the end slope
    assert beyond == pytest.approx(2 * data[2, 0, 2] - data[2, 1, 2], rel=1e-14)
    assert t("dCL", 7.0, 20.0, 5.0) == t("dCL", 7.0, 20.0, 0.7)   # J held at its end


def test_table_of_the_wrong_shape_names_the_expected_one():
    e = faser_error_of('''outputs = ["dCD", "dCL", "dCm"]''', '''outputs = ["dCD", "dCL"]''')
    assert e.field == "aerodynamics.tables.dC3_ele.data"
    assert "expected (16, 3, 3, 2)" in e.problem and "alpha x ele x J x outputs" in e.problem


def test_regressor_with_an_unknown_table_is_refused():
    e = faser_error_of('"dC3_ele.dCD(alpha_deg, deg(elevator), J)"',
                       '"dC3_elev.dCD(alpha_deg, deg(elevator), J)"')
    assert e.field == "aerodynamics.auxiliary.CD[2].regressor" and "no table 'dC3_elev'" in e.problem


def test_regressor_with_the_wrong_number_of_table_arguments_is_refused():
    e = faser_error_of('"dC3_ele.dCD(alpha_deg, deg(elevator), J)"', '"dC3_ele.dCD(alpha_deg, J)"')
    assert "takes 3 arguments (alpha [deg], ele [deg], J [1]), got 2" in e.problem


def test_regressor_with_an_unknown_table_output_is_refused():
    e = faser_error_of('"dC3_ele.dCD(alpha_deg, deg(elevator), J)"',
                       '"dC3_ele.CD(alpha_deg, deg(elevator), J)"')
    assert "has no output 'CD'; outputs: dCD, dCL, dCm" in e.problem


def test_extension_range_inside_the_breakpoints_is_refused():
    e = faser_error_of('breakpoints = [0.0, 30.0], extend_to = [-90.0, 90.0]',
                       'breakpoints = [0.0, 30.0], extend_to = [5.0, 90.0]')
    assert e.field == "aerodynamics.tables.dC3_flap.axes[1].extend_to" and "low <= 0.0" in e.problem


def test_missing_table_data_file_is_named():
    e = faser_error_of('data = { file = "FASER_aero_tables.json", key = "dC3_r" }',
                       'data = { file = "nowhere.json", key = "dC3_r" }')
    assert e.field == "aerodynamics.tables.dC3_r.data.file" and "nowhere.json" in e.problem


def test_runtime_flag_must_be_a_boolean():
    e = faser_error_of('AsymmetryOn = { value = 0.0, unit = "1", runtime = true,',
                       'AsymmetryOn = { value = 0.0, unit = "1", runtime = "yes",')
    assert e.field == "aerodynamics.parameters.AsymmetryOn.runtime"


@pytest.mark.parametrize("regressor, message", [
    ("min(alpha)", "min() takes 2 argument(s), got 1"),
    ("C6_bas.CD", "is not allowed"),
    ("exp(alpha)", "is not allowed"),
])
def test_bad_function_calls_are_refused(regressor, message):
    e = faser_error_of('"Cmq*qhat"', f'"{regressor}"')
    assert message in e.problem


# --------------------------------------------------------------------------------------------------
# variants

def test_an_unknown_variant_is_named_with_the_defined_ones():
    e = error_of(BASE, variant="doc2012")
    assert e.field == "variants.doc2012" and "no such variant; defined: doc2011" in e.problem


def test_a_variant_that_replaces_nothing_is_refused():
    text = BASE.replace('data_version = "doc2011"', 'data_version = "doc2011"\n"geometry.sweep" = 3.0', 1)
    e = error_of(text, variant="doc2011")
    assert e.field == "variants.doc2011.geometry.sweep" and "no such field" in e.problem


def test_a_variant_path_through_a_value_is_refused():
    text = BASE.replace('data_version = "doc2011"',
                        'data_version = "doc2011"\n"geometry.span.value.x" = 3.0', 1)
    e = error_of(text, variant="doc2011")
    assert e.field == "variants.doc2011.geometry.span.value.x"
    assert "geometry.span.value is not a table" in e.problem


def test_inputs_must_drive_known_actuators_and_cover_every_surface():
    e = error_of(mutate('elevator = { drives = { elevator = 1.0 }', 'elevator = { drives = { elevatr = 1.0 }'))
    assert e.field == "inputs.elevator.drives.elevatr" and "no such actuator" in e.problem
    e = error_of(mutate('rudder = { drives = { rudder = 1.0 }, role = "yaw"',
                        'rudder = { drives = { rudder = 2.0 }, role = "yaw"'))
    assert "surface 'rudder' needs an input that drives it alone with gain 1" in e.problem
    e = error_of(mutate('rudder = { drives = { rudder = 1.0 }, role = "yaw"',
                        'rudder = { drives = { rudder = 1.0 }, role = "pitch"'))
    assert e.field == "inputs.rudder.role" and "already the role of input 'elevator'" in e.problem
    e = error_of(mutate('l_flap = { drives = { l_flap = 1.0 }, trim = 0.0',
                        'l_flap = { drives = { l_flap = 1.0 }, trim = 1.0'))
    assert e.field == "inputs.l_flap.trim" and "within -0.436332..0.436332" in e.problem
    e = error_of(mutate('kind = "electric_propeller"', 'kind = "rocket"'))
    assert e.field == "propulsion.kind" and "electric_propeller, none" in e.problem
