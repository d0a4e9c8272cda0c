"""The examples in the docstrings run as doctests, and the main public names keep theirs.

Every module of the package is collected (``pkgutil.walk_packages``, without ``__main__``); each one
with examples is one test, failing with doctest's report. The examples are short and deterministic
(values printed rounded), write only into temporary folders, and all of them together take well
under a minute.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import uavtools

OPTIONFLAGS = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS

#: the top-level names of ``uavtools.__all__`` that are functions or classes, exceptions left out:
#: each must show an example in its own docstring
MAIN_NAMES = ["AircraftDescription", "Plant", "PlantSpec", "open_plant", "build", "builtin_descriptions",
              "load_builtin", "load_description", "trim", "TrimResult", "straight_and_level", "climb",
              "level_turn", "climbing_turn", "sideslip", "pull_up", "steady_roll", "skidding_turn", "linearize",
              "LinearModels", "simulate", "SimulationLog", "RunSettings", "Environment", "derivatives"]


def _module_names() -> list[str]:
    names = [uavtools.__name__]
    for info in pkgutil.walk_packages(uavtools.__path__, prefix=f"{uavtools.__name__}."):
        if info.name.rsplit(".", 1)[-1] != "__main__":
            names.append(info.name)
    return sorted(names)


def _doctests(module_name: str) -> list[doctest.DocTest]:
    module = importlib.import_module(module_name)
    tests = doctest.DocTestFinder().find(module, module_name)
    return sorted((t for t in tests if t.examples), key=lambda t: t.name)


MODULES_WITH_EXAMPLES = [name for name in _module_names() if _doctests(name)]


@pytest.mark.parametrize("module_name", MODULES_WITH_EXAMPLES)
def test_docstring_examples_run(module_name):
    runner = doctest.DocTestRunner(optionflags=OPTIONFLAGS)
    report: list[str] = []
    for test in _doctests(module_name):
        runner.run(test, out=report.append)
    results = runner.summarize(verbose=False)
    assert results.attempted > 0
    if results.failed:
        pytest.fail(f"{results.failed} of {results.attempted} examples of {module_name} failed:\n"
                    + "".join(report), pytrace=False)


def test_the_main_names_list_is_the_public_functions_and_classes():
    public = [name for name in uavtools.__all__
              if (inspect.isfunction(obj := getattr(uavtools, name))
                  or (inspect.isclass(obj) and not issubclass(obj, BaseException)))]
    assert sorted(public) == sorted(MAIN_NAMES)


@pytest.mark.parametrize("name", MAIN_NAMES)
def test_every_main_public_name_has_an_example(name):
    doc = inspect.getdoc(getattr(uavtools, name)) or ""
    assert "Examples\n--------" in doc, f"uavtools.{name}: no numpydoc Examples section"
    assert doctest.DocTestParser().get_examples(doc), f"uavtools.{name}: its Examples section has no >>> example"
