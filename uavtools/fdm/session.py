"""Open a JSBSim FDM on a uavtools (or any) JSBSim root, with the planet choice and quiet logging.

This is the thin adapter between the SI numeric core and JSBSim: property names come from
:mod:`uavtools.fdm.properties`, conversions from :mod:`uavtools.fdm.units`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Union

import jsbsim

from ..generate.build import default_root
from ..generate.planet import planet_path

__all__ = ["MessageLog", "LoadError", "Session", "open_fdm", "resolve_root", "DEFAULT_DT_S", "DEFAULT_INTEGRATORS",
           "LEVEL_NAMES"]

#: JSBSim integration step uavtools uses by default: 100 Hz, two steps per 50 Hz UMN frame (the UMN
#: sample time 0.02 s is a whole number of steps, unlike JSBSim's default 1/120 s), with
#: second-order Adams-Bashforth for all four integrators (DEFAULT_INTEGRATORS). Measured on a
#: doublet against a 4 kHz solution: within 2.2 % of the response at 100 Hz (0.4 % at 200 Hz), where
#: JSBSim's default integrators (explicit Euler for the rates) are 8.9 % off at 100 Hz and 4 % at
#: 200 Hz. AB2 is stable for |lambda| dt < 1; the fastest Ultra Stick mode (roll, 16/s) has 0.16.
DEFAULT_DT_S = 1.0 / 100.0
#: JSBSim integrator selectors: rate rotational, rate translational, position rotational, position
#: translational; 3 = Adams-Bashforth 2
DEFAULT_INTEGRATORS = {"simulation/integrator/rate/rotational": 3,
                       "simulation/integrator/rate/translational": 3,
                       "simulation/integrator/position/rotational": 3,
                       "simulation/integrator/position/translational": 3}
LEVEL_NAMES = {0: "BULK", 1: "DEBUG", 2: "INFO", 3: "WARN", 4: "ERROR", 5: "FATAL", 6: "STDOUT"}


class LoadError(RuntimeError):
    """JSBSim could not load an aircraft; the message carries JSBSim's own explanation."""


class MessageLog(jsbsim.FGLogger):
    """Collects JSBSim's log records as (level name, text) pairs instead of printing them."""

    def __init__(self):
        super().__init__()
        self.records: list[tuple[str, str]] = []
        self._level = 0
        self._parts: list[str] = []

    def set_level(self, level) -> None:
        self._level = int(level)
        self._parts = []

    def file_location(self, filename: str, line: int) -> None:
        self._parts.append(f"{filename}:{line}: ")

    def message(self, message: str) -> None:
        self._parts.append(message)

    def format(self, format) -> None:
        pass

    def flush(self) -> None:
        text = "".join(self._parts).strip()
        if text:
            self.records.append((LEVEL_NAMES.get(self._level, str(self._level)), text))
        self._parts = []

    def problems(self) -> list[str]:
        """Warnings and errors, plus any message that says something was ignored or failed."""
        bad = ("ignored", "failed", "unknown", "not found", "error", "warning")
        return [f"{level}: {text}" for level, text in self.records
                if level in ("WARN", "ERROR", "FATAL") or any(b in text.lower() for b in bad)]


def resolve_root(root: Union[str, Path, None]) -> Path:
    """``None`` -> the project's ``aircraft_xml/``; ``"jsbsim"`` -> the data inside the jsbsim wheel."""
    if root is None:
        return default_root()
    if str(root) == "jsbsim":
        return Path(jsbsim.get_default_root_dir())
    path = Path(root)
    if not path.is_dir():
        raise LoadError(f"root: {path} is not a folder (give a JSBSim root holding aircraft/, "
                        "or 'jsbsim' for the data shipped in the jsbsim wheel)")
    return path


@dataclass
class Session:
    """A loaded aircraft: the FGFDMExec, the messages JSBSim gave, and how it was opened."""

    fdm: jsbsim.FGFDMExec
    log: MessageLog
    aircraft: str
    root: Path
    planet: str
    #: the aircraft's ``script_start`` initial condition once read (see uavtools.trimming.result)
    initial: Optional[dict] = None


def open_fdm(aircraft: str, root: Union[str, Path, None] = None, planet: str = "flat",
             dt_s: float = DEFAULT_DT_S, log: Optional[MessageLog] = None) -> Session:
    """Load ``aircraft`` into a new FGFDMExec.

    Parameters
    ----------
    aircraft : str
        Aircraft name (``<root>/aircraft/<name>/<name>.xml``).
    root : str or pathlib.Path, optional
        JSBSim root; default the project's ``aircraft_xml/``; ``"jsbsim"`` for the wheel's data.
    planet : {"flat", "wgs84"}
        ``"flat"`` loads the non-rotating sphere (the UMN flat Earth, see
        :mod:`uavtools.generate.planet`); ``"wgs84"`` keeps
        JSBSim's rotating Earth.
    dt_s : float
        Integration step, s (the integrators are set to ``DEFAULT_INTEGRATORS``).
    log : MessageLog, optional
        Receives JSBSim's messages (a fresh one is made otherwise).

    Returns
    -------
    Session
        The FDM (output disabled, step ``dt_s``) with its message log.

    Raises
    ------
    LoadError
        If the root, planet or aircraft cannot be loaded.
    """
    root_path = resolve_root(root)
    log = log if log is not None else MessageLog()
    jsbsim.set_logger(log)
    fdm = jsbsim.FGFDMExec(str(root_path))
    fdm.set_debug_level(0)
    if planet != "wgs84":
        try:
            path = planet_path(root_path, planet)
        except ValueError as exc:
            raise LoadError(str(exc)) from None
        if path is None or not path.is_file():
            path = planet_path(default_root(), planet)
        if not fdm.load_planet(str(path), False):
            raise LoadError(f"planet: JSBSim could not load {path}")
    if not (root_path / "aircraft" / aircraft / f"{aircraft}.xml").is_file():
        known = sorted(p.name for p in (root_path / "aircraft").glob("*") if p.is_dir())
        raise LoadError(f"aircraft: {aircraft!r} is not in {root_path / 'aircraft'}; "
                        f"available: {', '.join(known) or '(none)'}")
    if not fdm.load_model(aircraft):
        details = "; ".join(log.problems()) or "no message from JSBSim"
        raise LoadError(f"aircraft: JSBSim could not load {aircraft!r}: {details}")
    fdm.disable_output()
    fdm.set_dt(dt_s)
    for name, value in DEFAULT_INTEGRATORS.items():
        fdm[name] = value
    return Session(fdm, log, aircraft, root_path, planet)
