"""The simulation log: named, unit-labelled signals over time; CSV and NPZ output (atomic)."""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Union

import numpy as np

from ..equality import fields_equal
from ..errors import InputError
from ..files import write_atomic

__all__ = ["SimulationLog", "UnknownSignalError"]


class UnknownSignalError(InputError, KeyError):
    """A log has no signal of that name (the message lists the ones it has)."""

    def __str__(self) -> str:
        return self.args[0]


@dataclass(eq=False)
class SimulationLog:
    """Signals of one run, every array one value per frame.

    Two logs are equal when they hold the same signals value for value (NaN equal to NaN), with the
    same units, descriptions, status, message and metadata.

    Attributes
    ----------
    time : numpy.ndarray
        Frame times, s.
    signals : dict of str to numpy.ndarray
    units : dict of str to str
    descriptions : dict of str to str
    status : str
        ``"completed"`` or ``"diverged"``.
    message : str
        Why a run stopped early.
    metadata : dict
        Aircraft, seed, rates, environment settings.

    Examples
    --------
    >>> import uavtools as ut
    >>> log = ut.simulate("UltraStick25e", duration=1.0)
    >>> log.names[:5]
    ['time', 'phi', 'theta', 'psi', 'p']
    >>> print(f"{len(log)} frames, last at {log['time'][-1]:.2f} s, V_s in {log.units['V_s']}")
    50 frames, last at 0.98 s, V_s in m/s
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     log.save_csv(pathlib.Path(folder) / "run.csv")
    ...     print((pathlib.Path(folder) / "run.csv").read_text().splitlines()[0][:40])
    time [s],phi [rad],theta [rad],psi [rad]
    >>> log["nosuch"]
    Traceback (most recent call last):
        ...
    uavtools.simulation.log.UnknownSignalError: log has no signal 'nosuch'; signals: phi, theta, psi, ...
    """

    time: np.ndarray
    signals: dict
    units: dict
    descriptions: dict
    status: str = "completed"
    message: str = ""
    metadata: dict = field(default_factory=dict)

    def __eq__(self, other) -> bool:
        if not isinstance(other, SimulationLog):
            return NotImplemented
        return fields_equal(self, other, ("time", "signals", "units", "descriptions", "status",
                                          "message", "metadata"))

    __hash__ = None

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        try:
            return self.signals[name]
        except KeyError:
            raise UnknownSignalError(f"log has no signal {name!r}; signals: "
                                     f"{', '.join(self.signals)}") from None

    @property
    def names(self) -> list[str]:
        return ["time"] + list(self.signals)

    def __len__(self) -> int:
        return len(self.time)

    def to_structured(self) -> np.ndarray:
        """The log as a numpy structured array (one field per signal)."""
        names = self.names
        out = np.empty(len(self), dtype=[(n, float) for n in names])
        for n in names:
            out[n] = self[n]
        return out

    def save_csv(self, path: Union[str, Path]) -> None:
        """Write the log as CSV (header ``name [unit]``), atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        names = self.names
        header = ",".join(f"{n} [{self.units.get(n, 's' if n == 'time' else '')}]" for n in names)
        data = np.column_stack([self[n] for n in names]) if len(self) else np.zeros((0, len(names)))
        buffer = io.StringIO()
        np.savetxt(buffer, data, delimiter=",", header=header, comments="", fmt="%.10g")
        write_atomic(path, buffer.getvalue().encode())

    def save_npz(self, path: Union[str, Path]) -> None:
        """Write every signal as an array plus ``_units``, ``_descriptions``, ``_meta`` (JSON), atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        buffer = io.BytesIO()
        meta = {"status": self.status, "message": self.message, **self.metadata}
        np.savez_compressed(buffer, time=self.time, **self.signals,
                            _units=json.dumps(self.units), _descriptions=json.dumps(self.descriptions),
                            _meta=json.dumps(meta, default=str))
        write_atomic(path, buffer.getvalue())
