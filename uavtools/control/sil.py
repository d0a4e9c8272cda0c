"""Software in the loop: a flight-control law (Python or C) flying the aircraft from a trim, with
references, environment, sensors and servos; the log, tracking metrics and plots (UMN
``SIL_Sim`` and its ``plot_and_save``).

Controllers are named as on the command line: ``baseline``, ``heading``, ``lqr`` (Python),
``baseline-c``, ``heading-c``, ``lqr-c`` (the C flight code, built on first use), the name of a
controller a package registers under the entry-point group ``uavtools.controllers`` (a class with
``reset`` and ``step``, made without arguments), and, only with ``allow_code`` (the command line's
``--allow-code``), a path to a shared library implementing the C ABI
(``flightcode/uavtools_controller.h``) or ``package.module:Class``. A name that loads code is data
nobody should have to trust: a campaign specification or a default never runs one without that
consent, and ``module:Class`` must name a controller class (checked before it is made), so that
``os:abort`` or ``sys:exit`` is refused, never called.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Union

import numpy as np

from ..errors import InputError
from ..fdm.plant import plant_for
from ..plotting import pyplot, save_png
from ..simulation.controller import SIL_REFERENCES
from ..simulation.runner import simulate
from ..simulation.settings import RunSettings, merged_settings
from ..simulation.signals import Signal, sample
from ..trimming import trim
from .cbuild import LAWS_C
from .clib import FlightCode
from .laws import LAWS
from .metrics import LOOPS, tracking_metrics
from .references import umn_phi_steps

__all__ = ["controller_from", "run_sil", "SilResult", "CONTROLLER_NAMES", "CONTROLLER_ENTRY_POINTS",
           "registered_controllers", "loads_code", "controller_form", "CONTROLLER_FORMS", "SIL_SETTINGS"]

#: the controllers named on the command line: the UMN laws, in Python and in C, and the autopilot
#: (:mod:`uavtools.control.autopilot`: heading and altitude hold at the trim, the airspeed held)
CONTROLLER_NAMES = tuple(LAWS) + tuple(f"{law}-c" for law in LAWS_C) + ("autopilot",)
#: the entry-point group under which a package registers controllers: ``name = "pkg.module:Class"``
CONTROLLER_ENTRY_POINTS = "uavtools.controllers"


def registered_controllers() -> dict:
    """The controllers packages register (:data:`CONTROLLER_ENTRY_POINTS`): name -> entry point."""
    from importlib.metadata import entry_points
    return {ep.name: ep for ep in entry_points(group=CONTROLLER_ENTRY_POINTS)}


#: what a controller name can be (:func:`controller_form`)
CONTROLLER_FORMS = ("law", "c-law", "registered", "library", "module", "unknown")


def controller_form(spec) -> str:
    """What the controller name ``spec`` names: a Python ``law``, a ``c-law`` (the C flight code), a
    ``registered`` controller, a ``library`` path or a ``module`` (``package.module:Class``), both of
    which load code of their own, or ``unknown``."""
    if not isinstance(spec, str):
        return "unknown"
    if spec in LAWS or spec == "autopilot":
        return "law"
    if spec.endswith("-c") and spec[:-2] in LAWS_C:
        return "c-law"
    if spec in registered_controllers():
        return "registered"
    if spec.endswith((".so", ".dylib", ".dll")) or "/" in spec:
        return "library"
    module, sep, attribute = spec.partition(":")
    return "module" if sep and module and attribute else "unknown"


def loads_code(spec) -> bool:
    """Whether the controller name ``spec`` loads code of its own (a library path or
    ``module:Class``) rather than naming a built-in or registered controller."""
    return controller_form(spec) in ("library", "module")


def _controller_class(obj, spec: str):
    """``obj`` made without arguments, once it is known to be a controller class."""
    if not isinstance(obj, type):
        raise InputError(f"{spec!r} is not a controller class (a class with reset(config) and "
                         f"step(t, sensors, references)); it is a {type(obj).__name__} and is not called",
                         field="controller")
    missing = [m for m in ("reset", "step") if not callable(getattr(obj, m, None))]
    if missing:
        raise InputError(f"{spec!r} is a class without {' and '.join(missing)}(): not a "
                         "controller (reset(config), step(t, sensors, references)); it is not made", field="controller")
    return controller_from(obj())


def controller_from(spec, gains: Optional[Mapping[str, object]] = None, *, allow_code: bool = False):
    """The controller named by ``spec`` (see the module notes); an object with ``reset`` and
    ``step`` is returned as it is.

    Parameters
    ----------
    spec : str or controller object
        ``baseline``, ``heading``, ``lqr``, ``baseline-c``, ``heading-c``, ``lqr-c``, a registered
        controller's name, and with ``allow_code`` a library path or ``package.module:Class``.
    gains : mapping, optional
        The gains of a uavtools law or the parameters of a library (default the aircraft's).
    allow_code : bool
        Load a library or import a module named by ``spec`` (the user's explicit consent).

    Returns
    -------
    controller

    Raises
    ------
    InputError
        For a name that is none of the forms, code without ``allow_code``, or a ``module:Class``
        that is not a controller class.

    Examples
    --------
    >>> from uavtools.control.sil import controller_from
    >>> type(controller_from("baseline")).__name__
    'Baseline'
    >>> controller_from("mylib.so")
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: controller: 'mylib.so' loads code (a library); that needs --allow-code ...
    """
    if not isinstance(allow_code, bool):
        raise InputError(f"True or False, not {allow_code!r}", field="allow_code")
    if not isinstance(spec, str):
        if callable(getattr(spec, "reset", None)) and callable(getattr(spec, "step", None)):
            return spec
        raise InputError(f"needs reset(config) and step(t, sensors, references), not "
                         f"{type(spec).__name__}", field="controller")
    form = controller_form(spec)
    if form == "law" and spec == "autopilot":
        from .autopilot import Autopilot
        return Autopilot(gains=gains)
    if form == "law":
        return LAWS[spec](gains)
    if form == "c-law":
        return FlightCode(spec[:-2], gains=gains)
    if form == "registered":
        try:
            obj = registered_controllers()[spec].load()
        except Exception as exc:       # the registering package's own import error
            raise InputError(f"the registered controller {spec!r} cannot be loaded: {exc}",
                             field="controller") from None
        return _controller_class(obj, spec)
    if form == "unknown":
        raise InputError(f"{spec!r}: give one of "
                         f"{', '.join(CONTROLLER_NAMES + tuple(registered_controllers()))}, "
                         "a controller library (.so) or package.module:Class", field="controller")
    library = form == "library"
    if not allow_code:
        raise InputError(f"{spec!r} loads code ({'a library' if library else 'a Python module'}); "
                         "that needs --allow-code on the command line (allow_code=True); a campaign "
                         f"specification can name only {', '.join(CONTROLLER_NAMES)} or a controller "
                         f"registered under the entry points {CONTROLLER_ENTRY_POINTS!r}", field="controller")
    if library:
        path = Path(spec)
        if not path.is_file():
            raise InputError(f"{spec!r} is not a file (a controller library implementing "
                             "uavtools_controller.h)", field="controller")
        return FlightCode(path=path.resolve(), gains=gains)
    module, _, attribute = spec.partition(":")
    try:
        obj = getattr(importlib.import_module(module), attribute)
    except (ImportError, AttributeError) as exc:
        raise InputError(f"cannot import {spec!r}: {exc}", field="controller") from None
    return _controller_class(obj, spec)


def _is_autopilot(law) -> bool:
    from .autopilot import Autopilot
    return isinstance(law, Autopilot)


def autopilot_steps() -> Signal:
    """The autopilot's default references: a 10 deg heading step and a 10 m height step at 5 s."""
    from .references import combine, parse_reference
    return combine([parse_reference("psi=step:10deg@5"), parse_reference("h=step:10@5")])


@dataclass
class SilResult:
    """A SIL run: the trim, the log, the references of every frame, the tracking metrics."""

    trim: object
    log: object
    controller: str
    references: dict
    metrics: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The JSON object of ``uavtools sil --json`` (SI units, radians)."""
        return {"aircraft": self.trim.aircraft, "controller": self.controller,
                "status": self.log.status, "message": self.log.message, "frames": len(self.log),
                "duration_s": float(len(self.log) / self.log.metadata["frame_rate_hz"]),
                "trim": {"state": dict(self.trim.state), "inputs": dict(self.trim.inputs)},
                "references": [n for n, v in self.references.items() if np.any(v != 0.0)],
                "metrics": self.metrics}

    def write_plots(self, folder: Union[str, Path]) -> list[Path]:
        """``sil_tracking.png`` (references against responses) and ``sil_surfaces.png``
        (surface positions and throttle) in ``folder``."""
        plt = pyplot()
        folder = Path(folder)
        log, state = self.log, self.trim.state
        t = log.time
        fig, axes = plt.subplots(len(LOOPS), 1, figsize=(8, 10), sharex=True)
        for ax, (loop, (ref_name, signal)) in zip(axes, LOOPS.items()):
            scale, unit = (180 / math.pi, "deg") if loop in ("phi", "theta", "psi") else (1.0, "m" if loop == "h" else "m/s")
            ax.plot(t, log[signal] * scale, label=signal)
            ax.plot(t, (state[signal] + self.references[ref_name][:len(t)]) * scale, "--", label=ref_name)
            ax.set_ylabel(f"{loop} [{unit}]")
            ax.grid(True)
            ax.legend(loc="upper right", fontsize=7)
        axes[-1].set_xlabel("time [s]")
        fig.suptitle(f"{self.trim.aircraft}, {self.controller}: references and responses")
        written = [save_png(fig, folder / "sil_tracking.png")]
        # position and servo target, both with the trim
        from .sil_plots import surface_series
        surfaces = surface_series(log, self.trim.registry)
        fig, axes = plt.subplots(len(surfaces), 1, figsize=(8, 2 + 1.4 * len(surfaces)), sharex=True,
                                 squeeze=False)
        for ax, (name, series) in zip(axes[:, 0], surfaces.items()):
            ax.plot(t, series.position * series.display_scale, label="position")
            if series.command is not None:
                ax.plot(t, series.command * series.display_scale, "--", label="command")
            ax.set_ylabel(f"{name} [{series.display_unit}]")
            ax.grid(True)
            ax.legend(loc="upper right", fontsize=7)
        axes[-1, 0].set_xlabel("time [s]")
        fig.suptitle(f"{self.trim.aircraft}, {self.controller}: surfaces and throttle")
        written.append(save_png(fig, folder / "sil_surfaces.png"))
        return written


#: run_sil's own defaults: a 60 s run (the UMN phi steps take 13 s), the rest as simulate's
SIL_SETTINGS = RunSettings(duration=60.0)
#: what run_sil takes besides the run settings (RunSettings fields)
SIL_PARAMETERS = ("aircraft", "controller", "target", "references", "gains", "root", "planet", "allow_code",
                  "settings")


def run_sil(aircraft="UltraStick25e", controller="baseline", *, target: Optional[Mapping] = None,
            references: Union[Signal, Mapping[str, float], None] = None, gains=None, root=None,
            planet: str = "flat", allow_code: bool = False, settings: Optional[RunSettings] = None,
            **options) -> SilResult:
    """Trim, then fly with a controller in the loop and measure its tracking.

    Parameters
    ----------
    aircraft : str or Plant
        The aircraft.
    controller : str or controller object
        See :func:`controller_from`.
    target : mapping, optional
        Trim target (default straight and level at the initial speed).
    references : Signal or mapping, optional
        Reference commands (default: UMN ``control_input.mdl``'s phi steps).
    gains : mapping, optional
        The controller's gains (default the aircraft's).
    root : str or pathlib.Path, optional
        JSBSim root when ``aircraft`` is a name.
    planet : {"flat", "wgs84", "fdc"}
        The planet, when ``aircraft`` is a name.
    allow_code : bool
        Let ``controller`` name a library or a Python module (:func:`controller_from`).
    settings : RunSettings, optional
        How the run flies (default :data:`SIL_SETTINGS`: 60 s at 50 Hz, the aircraft's sensors and
        servos, the UMN sensor delay of 2 samples).
    **options : RunSettings fields
        Fields of :class:`~uavtools.simulation.settings.RunSettings` (``duration``, ``env``,
        ``seed``, ``controller_rate``, ``sensor_delay_frames``, ``frame_rate``, ...), each
        replacing that field of ``settings``.

    Returns
    -------
    SilResult

    Examples
    --------
    >>> from uavtools.control.sil import run_sil
    >>> result = run_sil("UltraStick25e", "baseline", duration=5.0)
    >>> result.log.status, len(result.log), result.controller
    ('completed', 250, 'baseline')
    >>> sorted(result.metrics["phi"])
    ['max_error', 'rms_error', 'step']
    >>> print(f"phi tracking rms {result.metrics['phi']['rms_error']:.4f} rad")
    phi tracking rms 0.0154 rad
    """
    settings = merged_settings(settings, options, default=SIL_SETTINGS, caller="run_sil",
                               parameters=SIL_PARAMETERS)
    law = controller_from(controller, gains, allow_code=allow_code)
    name = controller if isinstance(controller, str) else (getattr(law, "name", None) or type(law).__name__)
    plant = plant_for(aircraft, root, planet)
    result = trim(plant, dict(target or {}))
    if references is None:
        # the UMN phi steps for the UMN laws; the autopilot in heading mode ignores phi: a heading
        # and a height step for it (its heading, altitude and airspeed selects)
        references = umn_phi_steps() if not _is_autopilot(law) else autopilot_steps()
    log = simulate(trim=result, plant=plant, controller=law, references=references, settings=settings)
    if isinstance(references, Signal):
        table = sample(references, log.time, SIL_REFERENCES)
        values = {n: table[:, i] for i, n in enumerate(SIL_REFERENCES)}
    else:
        values = {n: np.full(len(log), float(references.get(n, 0.0))) for n in SIL_REFERENCES}
    return SilResult(result, log, name, values, tracking_metrics(log, values, result.state))
