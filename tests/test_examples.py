"""The files the README and the docs name exist in the repository, and the example inputs are the
ones the parser tests check (``tests/test_doc_commands.py`` runs the commands that read them)."""

from __future__ import annotations

import re

import pytest

from uavtools.describe.derivatives import read_derivative_table

from conftest import PROJECT

README = PROJECT / "README.md"
EXAMPLES = PROJECT / "examples"
#: the repository's own folders: a path the README names under one of them must exist
REPOSITORY_FOLDERS = ("examples", "campaigns", "scripts", "checkcases", "benchmarks", "tests", "uavtools",
                      "aircraft_xml", "docs")
#: named under those folders, but not files of the repository: what the docs build writes, and the
#: JSBSim properties of the generated systems (``uavtools/log/V_s_mps``, a column of a script's CSV)
NOT_REPOSITORY_FILES = ("docs/_build", "uavtools/log/")
_PATH = re.compile(r"(?<![\w/.~-])((?:\.\./)?(?:" + "|".join(REPOSITORY_FOLDERS) + r")/[\w./*<>-]*)")


def _named_paths(text: str) -> set[str]:
    paths = set()
    for match in _PATH.finditer(text):
        path = match.group(1).rstrip(".,")
        if any(c in path for c in "*<>") or "NAME" in path or path.endswith("/"):
            continue                       # a pattern or a placeholder, not a file
        if path.startswith(NOT_REPOSITORY_FILES):
            continue
        paths.add(path)
    return paths


def test_every_repository_file_the_docs_name_exists():
    from test_doc_commands import doc_sources
    paths = set().union(*(_named_paths(path.read_text()) for path in doc_sources()))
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
