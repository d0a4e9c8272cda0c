"""The files the README names exist in the repository, the example inputs are the ones the parser
tests check, and the README's commands that read them run as printed."""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys

import pytest

from uavtools.describe.derivatives import read_derivative_table

from conftest import PROJECT

README = PROJECT / "README.md"
EXAMPLES = PROJECT / "examples"
#: the repository's own folders: a path the README names under one of them must exist
REPOSITORY_FOLDERS = ("examples", "campaigns", "scripts", "checkcases", "benchmarks", "tests", "uavtools",
                      "aircraft_xml")
_PATH = re.compile(r"(?<![\w/.~-])((?:\.\./)?(?:" + "|".join(REPOSITORY_FOLDERS) + r")/[\w./*<>-]*)")


def _sh_blocks(text: str) -> list[str]:
    return re.findall(r"```sh\n(.*?)```", text, flags=re.S)


def _named_paths(text: str) -> set[str]:
    paths = set()
    for match in _PATH.finditer(text):
        path = match.group(1).rstrip(".,")
        if any(c in path for c in "*<>") or "NAME" in path or path.endswith("/"):
            continue                       # a pattern or a placeholder, not a file
        paths.add(path)
    return paths


def test_every_repository_file_the_readme_names_exists():
    paths = _named_paths(README.read_text()) | _named_paths((EXAMPLES / "README.md").read_text())
    assert {"examples/rauf.csv", "benchmarks/trim_benchmark.py"} <= paths       # the scan finds them
    # "../scripts/..." is how the JSBSim program, run with --root aircraft_xml, names scripts/
    missing = sorted(p for p in paths if not (PROJECT / p.removeprefix("../")).exists())
    assert missing == []


def test_the_datcom_example_is_the_file_the_parser_tests_read():
    from test_aerosonde import datcom_text
    assert (EXAMPLES / "for006.dat").read_text() == datcom_text()


def test_the_rauf_example_holds_table_one():
    from test_aerosonde import RAUF
    table = read_derivative_table(EXAMPLES / "rauf.csv")
    assert {name: d.value for name, d in table.items()} == pytest.approx(RAUF, rel=1e-15, abs=0.0)
    assert all(d.source == "Rauf et al. 2011 Table I" for d in table.values())


def test_the_lateral_example_adds_the_controls_datcom_lacks():
    table = read_derivative_table(EXAMPLES / "lateral.csv")
    assert set(table) == {"Clda", "Cndr", "CYdr"}


def _readme_commands_using_examples() -> list[str]:
    for block in _sh_blocks(README.read_text()):
        if "examples/" in block:
            return [line.strip() for line in block.splitlines() if line.strip() and not line.startswith("#")]
    raise AssertionError("no README command block reads examples/")


def test_the_readme_commands_that_read_the_examples_run_as_printed(tmp_path):
    """From a folder holding the project's examples/ (as the project folder does), each command
    exits 0; what the first one builds, the second one linearizes."""
    (tmp_path / "examples").symlink_to(EXAMPLES, target_is_directory=True)
    commands = _readme_commands_using_examples()
    assert len(commands) >= 3 and all(c.startswith("uavtools ") for c in commands)
    env = {k: v for k, v in os.environ.items() if k != "UAVTOOLS_ROOT"}
    for command in commands:
        argv = [sys.executable, "-m", "uavtools"] + shlex.split(command)[1:]
        run = subprocess.run(argv, cwd=tmp_path, capture_output=True, text=True, env=env, timeout=600)
        assert run.returncode == 0, (command, run.stderr[-2000:])
    assert (tmp_path / "AerosondeRauf.toml").is_file() and (tmp_path / "AerosondeDatcom.toml").is_file()
    assert (tmp_path / "myroot" / "aircraft" / "AerosondeDatcom" / "AerosondeDatcom.xml").is_file()
