"""Check generated aircraft: JSBSim loads them without a warning, mass properties, schema validity."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Optional, Sequence, Union

from .fdm.mass import mass_properties
from .fdm.session import open_fdm, resolve_root
from .xmlio import SchemaSet, schema_dir_from_env

__all__ = ["CheckResult", "check_aircraft"]


@dataclass
class CheckResult:
    """What JSBSim reports for one aircraft (SI units)."""

    aircraft: str
    mass_kg: float
    cg_structural_m: list
    inertia_kgm2: list
    problems: list = field(default_factory=list)
    schema: str = "not checked"

    @property
    def ok(self) -> bool:
        return not self.problems

    def as_dict(self) -> dict:
        d = asdict(self)
        d["ok"] = self.ok
        return d


def check_aircraft(names: Optional[Sequence[str]] = None, root: Union[str, Path, None] = None,
                   schema_dir: Union[str, Path, None] = None,
                   planet: str = "flat") -> list[CheckResult]:
    """Load each aircraft in JSBSim and validate its files.

    Parameters
    ----------
    names : sequence of str, optional
        Aircraft to check; default every aircraft folder under ``root``.
    root : str or pathlib.Path, optional
        JSBSim root (default the project's ``aircraft_xml/``).
    schema_dir : str or pathlib.Path, optional
        Folder of the JSBSim XSDs; default ``$JSBSIM_SCHEMA_DIR``; without one the schema check is
        skipped (and says so).
    planet : {"flat", "wgs84"}
        Planet to load before the aircraft.
    """
    root_path = resolve_root(root)
    if not names:
        names = sorted(p.name for p in (root_path / "aircraft").iterdir() if p.is_dir())
    schema_dir = Path(schema_dir) if schema_dir else schema_dir_from_env()
    schemas = SchemaSet(schema_dir) if schema_dir else None
    results = []
    for name in names:
        session = open_fdm(name, root=root_path, planet=planet)
        m = mass_properties(session)
        result = CheckResult(name, m["mass_kg"], m["cg_structural_m"], m["inertia_kgm2"],
                             session.log.problems())
        if schemas is not None:
            errors = []
            files = sorted((root_path / "aircraft" / name).rglob("*.xml"))
            for path in files:
                errors.extend(schemas.errors(path))
            result.problems.extend(errors)
            result.schema = (f"{len(files)} files valid" if not errors
                             else f"{len(errors)} schema errors")
        results.append(result)
    return results
