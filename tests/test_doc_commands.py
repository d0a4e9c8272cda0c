"""Every command the README and the docs show runs as printed, and every output they show is real.

The blocks are taken from ``README.md``, ``examples/README.md`` and ``docs/**/*.md`` by their fence:

* ```` ```sh ````: a shell script, run by bash with ``set -e -o pipefail`` from the project folder,
  must exit 0;
* ```` ```console ````: ``$ command`` lines (``\\`` continues a line), each followed by the output it
  prints; a shown line must equal the real one (runs of blanks count as one blank) and ``...``
  stands for any text (alone on a line: any lines), so a block shows only what does not depend on
  the machine (not a wall time);
* ```` ```python ````: run by this Python; when the next block is a ```` ```text ```` block and only
  the word "prints" stands between them, that block is its output, compared as above.

A block needs an outside program only where an HTML comment right above its fence says so,
``<!-- requires: fgfs -->``; it is skipped, with that reason, where the program is not installed
(a FlightGear block also carries the ``flightgear`` mark of the FlightGear tests).

The blocks of a page run, in order, in a folder of the page's own that holds links to the
project's top-level entries, so that what a command writes (``out/``, ``results/``) does not land
in the repository nor meet another page's files. Two commands are
not run here: the README's test command (this is it) and the docs build; `.ci/run` runs both, and
a test checks that it runs them as printed. The install in front of the quick-start commands
(``python3 -m venv .venv && . .venv/bin/activate && pip install -e ...``) is the one this test
environment was made by; ``tests/test_install.py`` installs a wheel into a fresh environment.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from conftest import PROJECT

DOCS = PROJECT / "docs"
#: generated or built folders of docs/, not sources
NOT_SOURCES = ("_build", "auto_examples", "generated")
INSTALL = re.compile(r"^python3 -m venv \.venv && \. \.venv/bin/activate && pip install -e (\S+) && (.*)$")
#: commands .ci/run runs itself, as printed here
TEST_COMMAND = "python -m pytest -q"
DOCS_BUILD = "python -m sphinx -W -b html docs docs/_build/html"
#: the longest a block may take
TIMEOUT_S = 900


@dataclass(frozen=True)
class Block:
    path: Path
    line: int
    language: str
    text: str
    requires: tuple[str, ...]
    output: str | None = None        # the output shown for a python block

    @property
    def id(self) -> str:
        return f"{self.path.relative_to(PROJECT)}:{self.line}"


_FENCE = re.compile(r"^```(\w*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)
_REQUIRES = re.compile(r"<!--\s*requires:\s*([\w ,.-]+?)\s*-->\s*$")


def doc_sources() -> list[Path]:
    sources = [PROJECT / "README.md", PROJECT / "examples" / "README.md"]
    sources += sorted(p for p in DOCS.rglob("*.md") if not set(p.relative_to(DOCS).parts) & set(NOT_SOURCES))
    return sources


def blocks_of(path: Path) -> list[Block]:
    text = path.read_text()
    found = []
    fences = list(_FENCE.finditer(text))
    for i, match in enumerate(fences):
        language = match.group(1)
        if language not in ("sh", "console", "python"):
            continue
        before = text[:match.start()].rstrip("\n").rsplit("\n", 1)[-1]
        requires = _REQUIRES.search(before)
        output = None
        if language == "python" and i + 1 < len(fences) and fences[i + 1].group(1) == "text":
            between = text[match.end():fences[i + 1].start()].strip()
            if between == "prints":
                output = fences[i + 1].group(2)
        found.append(Block(path, text.count("\n", 0, match.start()) + 1, language, match.group(2),
                           tuple(r.strip() for r in requires.group(1).split(",")) if requires else (),
                           output))
    return found


def all_blocks() -> list[Block]:
    return [block for path in doc_sources() for block in blocks_of(path)]


def _normal(line: str) -> str:
    return re.sub(r"[ \t]+", " ", line.rstrip())


def output_pattern(shown: str) -> re.Pattern:
    """The regular expression a real output must match to be the output ``shown``."""
    parts = []
    for line in shown.rstrip("\n").split("\n"):
        if line.strip() == "...":
            parts.append(r"(?:[^\n]*\n)*?")
            continue
        pieces = [re.escape(p) for p in _normal(line).split("...")]
        parts.append("[^\n]*?".join(pieces) + r"[ \t]*\n")
    return re.compile(r"\A" + "".join(parts) + r"\Z")


def matches(shown: str, real: str) -> bool:
    real = "\n".join(_normal(line) for line in real.rstrip("\n").split("\n")) + "\n"
    return output_pattern(shown).match(real) is not None


def console_commands(text: str) -> list[tuple[str, str]]:
    """(command, the output shown after it) of a console block."""
    commands: list[tuple[str, list[str]]] = []
    continued = False
    for line in text.rstrip("\n").split("\n"):
        if continued:
            commands[-1] = (commands[-1][0] + "\n" + line, commands[-1][1])
        elif line.startswith("$ "):
            commands.append((line[2:], []))
        elif commands:
            commands[-1][1].append(line)
        else:
            raise AssertionError(f"console block: output before any '$ ' command: {line!r}")
        continued = (continued or line.startswith("$ ")) and line.endswith("\\")      # a command goes on
    return [(command, "\n".join(shown)) for command, shown in commands]


@pytest.fixture(scope="module")
def workdirs(tmp_path_factory):
    """A folder per page that looks like the project folder (links to its top-level entries): the
    blocks of one page run in it in order, as a reader runs them, apart from the other pages'."""
    folders: dict[Path, Path] = {}

    def folder_for(page: Path) -> Path:
        if page not in folders:
            folder = tmp_path_factory.mktemp("doc_commands") / "project"
            folder.mkdir()
            for name in _tracked_top_level():
                (folder / name).symlink_to(PROJECT / name)
            folders[page] = folder
        return folders[page]

    return folder_for


def _tracked_top_level() -> list[str]:
    """The project's top-level entries that git tracks (so that what a reader's own earlier runs left
    in the project, ``out/`` or ``results/``, cannot stand in for what a block should write); every
    entry but the hidden ones where git is not there."""
    try:
        listed = subprocess.run(["git", "ls-files"], cwd=PROJECT, capture_output=True, text=True, check=True,
                                timeout=60).stdout.split()
    except (OSError, subprocess.SubprocessError):
        return sorted(e.name for e in PROJECT.iterdir() if not e.name.startswith("."))
    return sorted({path.split("/", 1)[0] for path in listed} - {".ci", ".gitignore"})


def _environment() -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["MPLBACKEND"] = "Agg"
    env.pop("PYTHONPATH", None)
    return env


def _run(args: list[str], cwd: Path, stdin: str | None = None) -> subprocess.CompletedProcess:
    """Run in a process group of its own; when it ends, stop what it left running in the background
    (a block may start a server with ``&``). The output goes to a file, not a pipe, so that a
    background process holding it open does not keep the run waiting."""
    with tempfile.TemporaryFile("w+") as output:
        process = subprocess.Popen(args, cwd=cwd, env=_environment(), stdin=subprocess.PIPE if stdin else None,
                                   stdout=output, stderr=subprocess.STDOUT, text=True, start_new_session=True)
        try:
            if stdin:
                process.stdin.write(stdin)
                process.stdin.close()
            process.wait(timeout=TIMEOUT_S)
        finally:
            try:
                os.killpg(process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            process.wait()
        output.seek(0)
        return subprocess.CompletedProcess(args, process.returncode, output.read(), None)


def _shell_line(line: str) -> str | None:
    """The command to run for a line of a sh block (None: CI runs it itself, as printed)."""
    install = INSTALL.match(line)
    if install:
        line = install.group(2)
    if line.strip() in (TEST_COMMAND, DOCS_BUILD):
        return None
    docs_install = re.match(r"^pip install -e \"\.\[docs\]\" && (.*)$", line)
    if docs_install and docs_install.group(1).strip() == DOCS_BUILD:
        return None
    return line


def _check_requirements(block: Block) -> None:
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"       # Debian installs fgfs there
    missing = [name for name in block.requires if shutil.which(name, path=path) is None]
    if missing:
        pytest.skip(f"{block.id} needs {', '.join(missing)}, not installed here")


#: the fences a page may use: run (sh, console, python) or shown (text, toml, ...); MyST directives
#: (``{toctree}``) read as ''
KNOWN_FENCES = {"sh", "console", "python", "text", "toml", "json", "xml", "c", ""}


def test_every_fence_is_one_the_test_knows():
    """A block in another language (``bash``, ``pycon``) would silently not run."""
    unknown = [f"{path.relative_to(PROJECT)}:{path.read_text().count(chr(10), 0, m.start()) + 1} {m.group(1)}"
               for path in doc_sources() for m in _FENCE.finditer(path.read_text()) if m.group(1) not in KNOWN_FENCES]
    assert not unknown


def test_the_docs_have_blocks_to_run():
    blocks = all_blocks()
    assert {b.path.name for b in blocks} >= {"README.md", "getting-started.md"}
    assert sum(b.language == "console" for b in blocks) >= 3
    assert any(b.output for b in blocks)          # a python block with its output


def test_ci_runs_the_readme_test_command_and_builds_the_docs():
    ci = (PROJECT / ".ci" / "run").read_text()
    readme = (PROJECT / "README.md").read_text()
    assert f'pip install -e ".[test]" && {TEST_COMMAND}' in readme
    assert re.search(rf"^{re.escape(TEST_COMMAND)}$", ci, re.M)
    assert re.search(rf"^{re.escape(DOCS_BUILD)}$", ci, re.M)


@pytest.mark.parametrize("shown, real, expected", [
    ("a 1\n...\nb ... 3\n", "a   1\nx\ny\nb 2 3  \n", True),
    ("a 1\nb 3\n", "a 1\nx\nb 3\n", False),          # a line left out without '...'
    ("a 1\n", "a 2\n", False),
    ("a ...\n", "a 1\nmore\n", False),                 # '...' in a line does not span lines
])
def test_output_comparison(shown, real, expected):
    assert matches(shown, real) is expected


def _params() -> list:
    """One case per block; a block that needs FlightGear carries the ``flightgear`` mark."""
    return [pytest.param(block, id=block.id, marks=[pytest.mark.flightgear] if "fgfs" in block.requires else [])
            for block in all_blocks()]


@pytest.mark.parametrize("block", _params())
def test_block_runs_as_printed(block: Block, workdirs):
    _check_requirements(block)
    workdir = workdirs(block.path)
    if block.language == "sh":
        lines = []
        for line in block.text.replace("\\\n", " ").split("\n"):
            command = _shell_line(line)
            if command is not None:
                lines.append(command)
        script = "set -e -o pipefail\n" + "\n".join(lines) + "\n"
        result = _run(["bash", "-c", script], workdir)
        assert result.returncode == 0, f"{block.id}: exit {result.returncode}\n{result.stdout[-3000:]}"
    elif block.language == "console":
        for command, shown in console_commands(block.text):
            result = _run(["bash", "-c", command], workdir)
            assert result.returncode == 0, f"{block.id}: {command}: exit {result.returncode}\n{result.stdout[-3000:]}"
            assert matches(shown, result.stdout), (
                f"{block.id}: the output of {command!r} is not the one shown.\nshown:\n{shown}\nreal:\n{result.stdout}")
    else:
        result = _run([sys.executable, "-"], workdir, stdin=block.text)
        assert result.returncode == 0, f"{block.id}: exit {result.returncode}\n{result.stdout[-3000:]}"
        if block.output is not None:
            assert matches(block.output, result.stdout), (
                f"{block.id}: the output is not the one shown.\nshown:\n{block.output}\nreal:\n{result.stdout}")
