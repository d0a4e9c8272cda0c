"""Check generated aircraft: safe, well-formed files, JSBSim loads them without a warning, mass
properties, schema validity.

Each aircraft folder is scanned first, with uavtools' safe parser (:func:`uavtools.xmlio.parse_xml`):
a symbolic link, a file that is not well-formed XML, an undefined entity or a DTD (which could
declare an entity bomb or an external entity JSBSim's parser would act on) is a problem, and an
aircraft with such a file is not handed to JSBSim. The others are loaded; whatever JSBSim refuses or
warns about is a problem too. Every problem is reported; none stops the check of the next aircraft.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Optional, Sequence, Union

from lxml import etree

from .errors import UavtoolsError
from .fdm.errors import LoadError
from .fdm.mass import mass_properties
from .fdm.session import open_fdm, resolve_root
from .xmlio import SchemaSet, parse_xml, schema_dir_from_env

__all__ = ["CheckResult", "check_aircraft", "scan_folder"]

#: largest file the scan parses, bytes
MAX_XML_BYTES = 64 * 2 ** 20


@dataclass
class CheckResult:
    """What the checks found for one aircraft (SI units; mass properties None if not loaded)."""

    aircraft: str
    mass_kg: Optional[float]
    cg_structural_m: Optional[list]
    inertia_kgm2: Optional[list]
    problems: list = field(default_factory=list)
    schema: str = "not checked"

    @property
    def ok(self) -> bool:
        return not self.problems

    def as_dict(self) -> dict:
        d = asdict(self)
        d["ok"] = self.ok
        return d


def scan_folder(folder: Path) -> tuple[list[str], list[Path]]:
    """Problems of the files of an aircraft folder, and its XML files that parse safely.

    Parameters
    ----------
    folder : pathlib.Path
        ``<root>/aircraft/<name>``.

    Returns
    -------
    problems : list of str
        One line per problem (a link, a file that is not a regular file, XML that is not
        well-formed, a DTD or entity declaration).
    parsed : list of pathlib.Path
        The XML files without a problem (for the schema check).
    """
    problems, parsed = [], []
    for dirpath, dirnames, filenames in os.walk(folder, followlinks=False):
        for name in sorted(dirnames):
            path = Path(dirpath) / name
            if path.is_symlink():
                problems.append(f"{path}: is a symbolic link (to {os.readlink(path)}); an aircraft "
                                "folder must hold its own files")
        dirnames[:] = sorted(d for d in dirnames if not (Path(dirpath) / d).is_symlink())
        for name in sorted(filenames):
            path = Path(dirpath) / name
            if path.is_symlink():
                problems.append(f"{path}: is a symbolic link (to {os.readlink(path)}); an aircraft "
                                "folder must hold its own files")
                continue
            if not path.is_file():
                problems.append(f"{path}: is not a regular file")
                continue
            if not name.endswith(".xml"):
                continue
            if path.stat().st_size > MAX_XML_BYTES:
                problems.append(f"{path}: {path.stat().st_size} bytes; larger than {MAX_XML_BYTES}")
                continue
            try:
                doc = parse_xml(path)
            except etree.XMLSyntaxError as exc:
                problems.append(f"{path}:{exc.lineno}: not well-formed XML: {exc.msg}")
                continue
            if doc.docinfo.internalDTD is not None or doc.docinfo.doctype:
                problems.append(f"{path}: has a document type declaration (<!DOCTYPE>); JSBSim files "
                                "need none, and its entities would be expanded by JSBSim's parser")
                continue
            parsed.append(path)
    return problems, parsed


def check_aircraft(names: Optional[Sequence[str]] = None, root: Union[str, Path, None] = None,
                   schema_dir: Union[str, Path, None] = None,
                   planet: str = "flat") -> list[CheckResult]:
    """Scan, load and validate each aircraft.

    Parameters
    ----------
    names : sequence of str, optional
        Aircraft to check; default every aircraft folder under ``root``.
    root : str or pathlib.Path, optional
        JSBSim root (default: the built-in aircraft, :func:`uavtools.layout.default_root`).
    schema_dir : str or pathlib.Path, optional
        Folder of the JSBSim XSDs; default ``$JSBSIM_SCHEMA_DIR``; without one the schema check is
        skipped (and says so).
    planet : {"flat", "wgs84", "fdc"}
        Planet to load before the aircraft.

    Returns
    -------
    list of CheckResult
        One per aircraft, with every problem found.

    Raises
    ------
    LoadError
        If the root has no ``aircraft/`` folder, or a named aircraft has no folder there.
    """
    root_path = resolve_root(root)
    aircraft_dir = root_path / "aircraft"
    if not aircraft_dir.is_dir():
        raise LoadError(f"root: {root_path} has no aircraft/ folder (give a JSBSim root)")
    if not names:
        names = sorted(p.name for p in aircraft_dir.iterdir() if p.is_dir() or p.is_symlink())
    schema_dir = Path(schema_dir) if schema_dir else schema_dir_from_env()
    schemas = SchemaSet(schema_dir) if schema_dir else None
    results = []
    for name in names:
        folder = aircraft_dir / name
        if not isinstance(name, str) or "/" in name or name.startswith(".") or not (
                folder.is_dir() or folder.is_symlink()):
            known = sorted(p.name for p in aircraft_dir.iterdir() if p.is_dir())
            raise LoadError(f"aircraft: {name!r} is not in {aircraft_dir}; available: "
                            f"{', '.join(known) or '(none)'}")
        result = CheckResult(name, None, None, None)
        results.append(result)
        if folder.is_symlink():
            result.problems.append(f"{folder}: is a symbolic link (to {os.readlink(folder)}); an "
                                   "aircraft folder must hold its own files")
            continue
        problems, parsed = scan_folder(folder)
        result.problems.extend(problems)
        if problems:
            result.problems.append(f"{name}: not loaded in JSBSim because of the problems above")
        else:
            try:
                session = open_fdm(name, root=root_path, planet=planet)
                m = mass_properties(session)
            except UavtoolsError as exc:
                result.problems.append(str(exc))
            else:
                result.mass_kg, result.cg_structural_m = m["mass_kg"], m["cg_structural_m"]
                result.inertia_kgm2 = m["inertia_kgm2"]
                result.problems.extend(session.log.problems())
        if schemas is not None:
            errors = []
            for path in parsed:
                errors.extend(schemas.errors(path))
            result.problems.extend(errors)
            result.schema = (f"{len(parsed)} files valid" if not errors
                             else f"{len(errors)} schema errors in {len(parsed)} files")
    return results
