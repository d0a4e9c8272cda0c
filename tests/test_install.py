"""uavtools as a user gets it from ``pip install``: a wheel built from the project, installed
(non-editable) into a fresh virtual environment, flies every built-in aircraft from an empty folder.

The fresh environment takes the dependencies of this one (a ``.pth`` line naming this environment's
site-packages, whose own ``.pth`` files, among them an editable install of uavtools, are not
processed) and the wheel alone from pip, so that the test needs no download but setuptools for the
wheel build.
"""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import uavtools as ut

from conftest import PROJECT

#: what pip says when it cannot reach a package index for the build requirements
_NO_INDEX = ("No matching distribution found for setuptools", "Could not find a version that satisfies",
             "NewConnectionError", "Temporary failure in name resolution")
#: what a wheel is built from (the rest of the repository is not part of the package)
WHEEL_SOURCES = ("pyproject.toml", "README.md", "uavtools", "aircraft_xml", "checkcases")


def test_the_package_list_is_every_package_folder_and_the_two_data_folders():
    config = tomllib.loads((PROJECT / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = sorted(p.parent.relative_to(PROJECT).as_posix().replace("/", ".")
                     for p in (PROJECT / "uavtools").rglob("__init__.py"))
    assert sorted(config["packages"]) == sorted(folders + ["uavtools.aircraft_xml", "uavtools.stored_checkcases"])
    assert config["package-dir"] == {"uavtools.aircraft_xml": "aircraft_xml",
                                     "uavtools.stored_checkcases": "checkcases"}


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python of a fresh venv with the wheel installed, an empty working folder, its environment)."""
    base = tmp_path_factory.mktemp("install")
    source = base / "source"
    source.mkdir()
    for name in WHEEL_SOURCES:
        (shutil.copytree if (PROJECT / name).is_dir() else shutil.copy2)(
            PROJECT / name, source / name, *(() if (PROJECT / name).is_file() else ()),
            **({"ignore": shutil.ignore_patterns("__pycache__")} if (PROJECT / name).is_dir() else {}))
    wheels = base / "wheels"
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(wheels),
                            str(source)], capture_output=True, text=True, timeout=600)
    if built.returncode != 0 and any(s in built.stderr for s in _NO_INDEX):
        pytest.skip("building a wheel needs setuptools>=77 from the package index, which cannot be "
                    f"reached here: {built.stderr.strip().splitlines()[-1]}")
    assert built.returncode == 0, built.stdout[-3000:] + built.stderr[-3000:]
    (wheel,) = wheels.glob("uavtools-*.whl")
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    venv_site = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                    capture_output=True, text=True, check=True).stdout.strip())
    (venv_site / "uavtools_test_dependencies.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
                              "--no-index", "--quiet", str(wheel)], capture_output=True, text=True, timeout=600)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    work = base / "empty"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("UAVTOOLS_ROOT", "PYTHONPATH", "VIRTUAL_ENV")}
    env["UAVTOOLS_CACHE"] = str(base / "cache")
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    return python, work, env


def _run(installed, *argv, timeout=600):
    python, work, env = installed
    program = Path(python).parent / "uavtools"
    run = subprocess.run([str(program), *argv], cwd=work, env=env, capture_output=True, text=True, timeout=timeout)
    assert run.returncode == 0, (argv, run.stderr[-3000:])
    assert sorted(p.name for p in work.iterdir()) == [], "wrote into the working folder"
    return run.stdout


def test_the_installed_package_is_the_wheel_and_reads_its_own_aircraft(installed):
    python, work, env = installed
    code = ("import json, uavtools, uavtools.layout as l; print(json.dumps([uavtools.__file__, "
            "str(l.default_root()), str(l.default_checkcases()), l.source_tree()]))")
    run = subprocess.run([str(python), "-c", code], cwd=work, env=env, capture_output=True, text=True, check=True)
    package, root, checkcases, tree = json.loads(run.stdout)
    venv = Path(python).parent.parent
    assert Path(package).is_relative_to(venv) and tree is None
    assert Path(root) == Path(package).parent / "aircraft_xml"
    assert Path(checkcases) == Path(package).parent / "stored_checkcases"
    # the shipped tree is the committed one, byte for byte
    shipped = sorted(p.relative_to(root).as_posix() for p in Path(root).rglob("*") if p.is_file())
    committed = sorted(p.relative_to(PROJECT / "aircraft_xml").as_posix()
                       for p in (PROJECT / "aircraft_xml").rglob("*") if p.is_file())
    assert shipped == committed
    assert all((Path(root) / f).read_bytes() == (PROJECT / "aircraft_xml" / f).read_bytes() for f in shipped)


def test_the_installed_ultrastick_trims_as_the_source_tree_does(installed):
    data = json.loads(_run(installed, "trim", "UltraStick25e", "--V_s", "17", "--json"))
    here = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    assert data["converged"] and data["aircraft"] == "UltraStick25e"
    for name in ("alpha", "theta", "engine_speed"):
        assert data["state"][name] == pytest.approx(here.state[name], rel=1e-9, abs=1e-12), name
    assert data["inputs"]["throttle"] == pytest.approx(here.inputs["throttle"], rel=1e-9)


def test_the_installed_beaver_trims(installed):
    data = json.loads(_run(installed, "trim", "Beaver", "--V_s", "45", "--h", "2000", "--json"))
    assert data["converged"] and data["state"]["V_s"] == pytest.approx(45.0, abs=1e-9)
    assert data["state"]["h"] == pytest.approx(2000.0, abs=1e-6)


def test_the_installed_faser_linearizes(installed):
    data = json.loads(_run(installed, "linearize", "FASER", "--V_s", "23", "--json"))
    names = {m["name"] for m in data["modes"]}
    assert {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral"} <= names


def test_the_installed_package_runs_sil_simulate_checkcases_and_a_campaign(installed, tmp_path):
    text = _run(installed, "sil", "UltraStick25e", "--time", "5")
    assert "tracking" in text or "rms" in text, text[:500]
    run = json.loads(_run(installed, "simulate", "FASER", "--time", "2", "--json"))
    assert run["status"] == "completed" and run["frames"] == 100
    doublet = json.loads(_run(installed, "doublet", "Aerosonde", "--json"))
    assert 0.0 < doublet["errors"]["longitudinal"]["theta"] < 0.1
    report = json.loads(_run(installed, "checkcases", "--json"))
    assert report["ok"], report
    spec = tmp_path / "spec.toml"
    spec.write_text('[campaign]\nname = "installed"\nseed = 1\n\n[case]\nkind = "linearize"\n\n'
                    '[dispersions]\naircraft = { grid = ["UltraStick25e", "FASER"] }\n'
                    '"target.V_s" = { grid = [18.0, 22.0] }\n')
    summary = json.loads(_run(installed, "campaign", str(spec), "--out", str(tmp_path / "campaign"),
                              "--workers", "2", "--no-plots", "--json"))
    assert summary["recorded"] == 4 and summary["summary"]["status"] == {"ok": 4}, summary


def test_build_from_an_installed_package_writes_the_working_folder_not_the_package(installed, tmp_path):
    python, work, env = installed
    folder = tmp_path / "here"
    folder.mkdir()
    run = subprocess.run([str(Path(python).parent / "uavtools"), "build", "--json"], cwd=folder, env=env,
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert Path(json.loads(run.stdout)["root"]).resolve() == (folder / "aircraft_xml").resolve()
    assert (folder / "aircraft_xml" / "aircraft" / "FASER" / "FASER.xml").read_bytes() == \
        (PROJECT / "aircraft_xml" / "aircraft" / "FASER" / "FASER.xml").read_bytes()
