"""Run a C controller library (the ABI of ``flightcode/uavtools_controller.h``) as a uavtools
controller, through ctypes.

``FlightCode("baseline")`` builds and loads uavtools' own C baseline law (:mod:`.cbuild`);
``FlightCode(path="libmine.so", gains={...})`` loads any library that implements the ABI. The
configuration (names, trim, ranges, gains) is handed over once in ``reset``; each ``step`` passes
three arrays of doubles and reads one back.
"""

from __future__ import annotations

import ctypes
import math
import operator
from pathlib import Path
from typing import Mapping, Optional, Union

from ..errors import InputError, UavtoolsError
from ..simulation.controller import ControllerError
from .cbuild import LAWS_C, flightcode_library
from .gains import default_gains, flatten_gains

__all__ = ["FlightCode"]

ABI_VERSION = 1
_ERROR_SIZE = 512


class _Config(ctypes.Structure):
    _fields_ = [("abi_version", ctypes.c_int), ("dt_s", ctypes.c_double),
                ("n_sensors", ctypes.c_int), ("sensor_names", ctypes.POINTER(ctypes.c_char_p)),
                ("trim_sensors", ctypes.POINTER(ctypes.c_double)),
                ("n_references", ctypes.c_int), ("reference_names", ctypes.POINTER(ctypes.c_char_p)),
                ("n_commands", ctypes.c_int), ("command_names", ctypes.POINTER(ctypes.c_char_p)),
                ("trim_commands", ctypes.POINTER(ctypes.c_double)),
                ("command_min", ctypes.POINTER(ctypes.c_double)),
                ("command_max", ctypes.POINTER(ctypes.c_double)),
                ("n_parameters", ctypes.c_int), ("parameter_names", ctypes.POINTER(ctypes.c_char_p)),
                ("parameters", ctypes.POINTER(ctypes.c_double))]


def _names(names) -> ctypes.Array:
    return (ctypes.c_char_p * len(names))(*[n.encode("ascii") for n in names])


def _doubles(values) -> ctypes.Array:
    return (ctypes.c_double * len(values))(*[float(v) for v in values])


class FlightCode:
    """A C controller library in the loop.

    Parameters
    ----------
    law : str, optional
        One of uavtools' C laws (``baseline``, ``heading``, ``lqr``): built on first use.
    path : str or pathlib.Path, optional
        Instead, a shared library implementing the ABI.
    gains : mapping, optional
        Its parameters (default for a uavtools law: the aircraft's gains).
    """

    def __init__(self, law: Optional[str] = None, *, path: Union[str, Path, None] = None,
                 gains: Optional[Mapping[str, object]] = None):
        if (law is None) == (path is None):
            raise InputError("give a uavtools law or the path of a controller library", field="FlightCode")
        if law is not None and law not in LAWS_C:
            raise InputError(f"no C law {law!r}; C laws: {', '.join(LAWS_C)}", field="FlightCode")
        self.law, self.gains = law, gains
        self.path = Path(path) if path is not None else None
        self.name = f"{law}-c" if law else self.path.name
        self._lib = self._handle = None

    def _load(self):
        path = self.path if self.path is not None else flightcode_library(self.law)
        self._path = path
        try:
            lib = ctypes.CDLL(str(path))
        except OSError as exc:
            raise UavtoolsError(f"controller {self.name}: cannot load {path}: {exc}") from None
        try:
            lib.uavtools_controller_abi.restype = ctypes.c_int
            lib.uavtools_controller_create.restype = ctypes.c_void_p
            lib.uavtools_controller_create.argtypes = [ctypes.POINTER(_Config), ctypes.c_char_p, ctypes.c_int]
            lib.uavtools_controller_step.restype = ctypes.c_int
            lib.uavtools_controller_step.argtypes = [ctypes.c_void_p, ctypes.c_double,
                                                     ctypes.POINTER(ctypes.c_double),
                                                     ctypes.POINTER(ctypes.c_double),
                                                     ctypes.POINTER(ctypes.c_double)]
            lib.uavtools_controller_error.restype = ctypes.c_char_p
            lib.uavtools_controller_error.argtypes = [ctypes.c_void_p]
            lib.uavtools_controller_destroy.restype = None
            lib.uavtools_controller_destroy.argtypes = [ctypes.c_void_p]
        except AttributeError as exc:
            raise UavtoolsError(f"controller {self.name}: {path} does not implement the uavtools "
                                f"controller ABI ({exc})") from None
        if lib.uavtools_controller_abi() != ABI_VERSION:
            raise UavtoolsError(f"controller {self.name}: {path} implements ABI "
                                f"{lib.uavtools_controller_abi()}, uavtools speaks {ABI_VERSION}")
        return lib

    def reset(self, config) -> None:
        self.close()
        if self._lib is None:
            self._lib = self._load()
        gains = self.gains if self.gains is not None else (default_gains(self.law, config.aircraft)
                                                           if self.law else {})
        parameters = flatten_gains(gains)
        self.sensor_names = tuple(config.sensor_names)
        self.reference_names = tuple(config.reference_names)
        self.command_names = tuple(config.command_names)
        ranges = [config.input_ranges.get(n, (-math.inf, math.inf)) for n in self.command_names]
        # keep every array alive while the library reads it
        self._keep = [_names(self.sensor_names), _doubles([config.trim_sensors[n] for n in self.sensor_names]),
                      _names(self.reference_names), _names(self.command_names),
                      _doubles([config.trim_inputs.get(n, 0.0) for n in self.command_names]),
                      _doubles([r[0] for r in ranges]), _doubles([r[1] for r in ranges]),
                      _names(list(parameters)), _doubles(list(parameters.values()))]
        k = self._keep
        cfg = _Config(ABI_VERSION, config.frame_period_s, len(self.sensor_names), k[0], k[1],
                      len(self.reference_names), k[2], len(self.command_names), k[3], k[4], k[5], k[6],
                      len(parameters), k[7], k[8])
        error = ctypes.create_string_buffer(_ERROR_SIZE)
        handle = self._lib.uavtools_controller_create(ctypes.byref(cfg), error, _ERROR_SIZE)
        if not handle:
            raise InputError(f"{error.value.decode(errors='replace') or 'create failed'}",
                             field=f"controller {self.name}")
        self._handle = handle
        self._sensors = (ctypes.c_double * len(self.sensor_names))()
        self._references = (ctypes.c_double * len(self.reference_names))()
        self._commands = (ctypes.c_double * len(self.command_names))()
        self._get_sensors = operator.itemgetter(*self.sensor_names)
        self._get_references = operator.itemgetter(*self.reference_names)
        # the per-sample call without ctypes' argument conversion (half the cost): the arrays
        # are passed as they are, the handle and the time as ctypes objects
        fast = ctypes.CDLL(str(self._path))
        self._call = fast.uavtools_controller_step
        self._call.restype = ctypes.c_int
        self._handle_arg = ctypes.c_void_p(handle)

    def step(self, t: float, sensors: Mapping[str, float], references: Mapping[str, float]) -> dict:
        self._sensors[:] = self._get_sensors(sensors)
        self._references[:] = self._get_references(references)
        if self._call(self._handle_arg, ctypes.c_double(t), self._sensors, self._references, self._commands):
            message = self._lib.uavtools_controller_error(self._handle) or b"step failed"
            raise ControllerError(f"controller {self.name} at t = {t:.3f} s: {message.decode(errors='replace')}")
        return dict(zip(self.command_names, self._commands[:]))

    def step_vector(self, t: float, sensors, references) -> list:
        """:meth:`step` on vectors in the configuration's order (the runner's fast path)."""
        self._sensors[:] = sensors
        self._references[:] = references
        if self._call(self._handle_arg, ctypes.c_double(t), self._sensors, self._references, self._commands):
            message = self._lib.uavtools_controller_error(self._handle) or b"step failed"
            raise ControllerError(f"controller {self.name} at t = {t:.3f} s: {message.decode(errors='replace')}")
        return self._commands[:]

    def close(self) -> None:
        """Destroy the C controller object (also done when the object is collected)."""
        if self._handle and self._lib is not None:
            self._lib.uavtools_controller_destroy(self._handle)
        self._handle = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __getstate__(self):          # a library handle does not travel; the law and gains do
        return {"law": self.law, "gains": self.gains, "path": self.path, "name": self.name,
                "_lib": None, "_handle": None}
