"""The trim result: state, inputs, residuals; JSON, MATLAB (UMN TrimCondition) and JSBSim IC output."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Union

import numpy as np

from .. import strict_json
from ..describe.input_registry import ControlRegistry
from ..equality import fields_equal
from ..errors import EXIT_NO_TRIM, UavtoolsError
from ..files import write_atomic, write_text_atomic
from ..state import DERIVATIVE_NAMES, UNITS

__all__ = ["TrimResult", "TrimError", "TrimTimeError", "LimitFinding"]

#: the state fields a trim can solve for (what a result hands the next trim as its guess)
GUESS_KEYS = ("phi", "theta", "p", "q", "r", "V_s", "alpha", "beta", "engine_speed")


def mat_field(name: str) -> str:
    """``name`` as a MATLAB struct field: every character that cannot be in one becomes ``_``
    (``throttle[1]`` -> ``throttle_1``)."""
    return re.sub(r"\W+", "_", name).strip("_") or "_"


@dataclass(eq=False)
class TrimResult:
    """A trimmed (or best-found) flight condition.

    Two results are equal when they hold the same flight condition, value for value: the same aircraft,
    planet and plant recipe, target, state, inputs, outputs, derivatives, residuals and solver
    counts. The wall time, the live plant and the solver's last Jacobian are bookkeeping and do
    not take part.

    Attributes
    ----------
    aircraft : str
    planet : str
    target : dict
        The target as used (explicit values plus the defaults that applied).
    freed : tuple of str
        Defaulted fields freed with ``None``.
    state : dict
        ``u v w p q r phi theta psi alpha beta V_s gamma h engine_speed Xe Ye Ze latitude
        longitude`` (SI, rad; engine_speed in rad/s).
    inputs : dict
        Every input of the aircraft as applied (rad; throttle 0..1).
    surfaces : dict
        Surface positions JSBSim reports for those inputs, rad.
    outputs : dict
        The 14 UMN outputs (``ax ay az`` specific force, m/s^2).
    derivatives : dict
        Every state derivative at the point.
    residuals : dict
        The steady-state equations the trim solved, equation -> residual (SI).
    converged : bool
    iterations : int
        Solver iterations (Jacobian evaluations).
    evaluations : int
        Derivative evaluations by JSBSim.
    wall_time_s : float
    x, u : numpy.ndarray
        State and input vectors in ``state_names`` / ``input_names`` order.
    registry : ControlRegistry
        The aircraft's inputs (what they drive, their roles).
    plant_spec : PlantSpec
        How to open the plant again (aircraft, root, planet, aero parameters): a result sent to
        another process carries it, not the live plant.
    plant : Plant or None
        The plant the trim ran on (reused by :func:`uavtools.linearize`; not pickled).

    Examples
    --------
    >>> import uavtools as ut
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> result.aircraft, result.planet, result.converged
    ('UltraStick25e', 'flat', True)
    >>> result.input_names[:3]
    ('throttle', 'elevator', 'rudder')
    >>> result.max_residual < 1e-8
    True
    >>> print(f"V_s {result.state['V_s']:.3f} {result.units()['V_s']}")
    V_s 17.000 m/s
    >>> import tempfile, pathlib, json
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     result.save_json(pathlib.Path(folder) / "trim.json")
    ...     saved = json.loads((pathlib.Path(folder) / "trim.json").read_text())
    >>> saved["converged"]
    True
    """

    aircraft: str
    planet: str
    target: dict
    freed: tuple
    state: dict
    inputs: dict
    surfaces: dict
    outputs: dict
    derivatives: dict
    residuals: dict
    converged: bool
    iterations: int
    evaluations: int
    wall_time_s: float
    x: np.ndarray = field(repr=False)
    u: np.ndarray = field(repr=False)
    state_names: tuple = field(repr=False, default=())
    input_names: tuple = field(repr=False, default=())
    input_units: dict = field(repr=False, default_factory=dict)
    registry: ControlRegistry = field(repr=False, compare=False, default=None)
    plant_spec: object = field(repr=False, compare=False, default=None)
    plant: object = field(repr=False, compare=False, default=None)
    #: (unknowns, equations, Jacobian of the residuals) the solver ended with: the start of a
    #: neighbouring trim's Newton iteration (:func:`uavtools.trim` with ``initial=`` this result)
    solver_jacobian: object = field(repr=False, compare=False, default=None)

    #: the fields that make two results the same flight condition (:meth:`__eq__`)
    COMPARED = ("aircraft", "planet", "plant_spec", "target", "freed", "state", "inputs", "surfaces",
                "outputs", "derivatives", "residuals", "converged", "iterations", "evaluations", "x",
                "u", "state_names", "input_names", "input_units")

    def __eq__(self, other) -> bool:
        if not isinstance(other, TrimResult):
            return NotImplemented
        return fields_equal(self, other, self.COMPARED)

    __hash__ = None

    def __getstate__(self):
        state = dict(self.__dict__)
        state["plant"] = None          # a live JSBSim FDM does not travel
        return state

    @classmethod
    def from_evaluation(cls, plant, problem, x, u, xdot, y, residuals, *, converged, iterations,
                        evaluations, wall_time_s) -> "TrimResult":
        names = dict(zip(plant.state_names, (float(a) for a in x)))
        outputs = dict(zip(plant.output_names, (float(a) for a in y)))
        lat, lon = plant.geodetic(names["Xe"], names["Ye"], -names["Ze"])
        state = {k: names[k] for k in ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")}
        state.update(alpha=outputs["alpha"], beta=outputs["beta"], V_s=outputs["V_s"],
                     gamma=outputs["gamma"], h=outputs["h"])
        state["engine_speed"] = names.get("engine_speed", plant.engine_speed_rad_s())
        state.update(Xe=names["Xe"], Ye=names["Ye"], Ze=names["Ze"], latitude=lat, longitude=lon)
        derivative_names = DERIVATIVE_NAMES[:len(plant.state_names)]
        surfaces = plant.surface_positions()
        return cls(aircraft=plant.aircraft, planet=plant.planet,
                   target=dict(problem.target), freed=tuple(problem.freed), state=state,
                   inputs=dict(zip(plant.input_names, (float(a) for a in u))), surfaces=surfaces,
                   outputs=outputs, derivatives=dict(zip(derivative_names, (float(a) for a in xdot))),
                   residuals=residuals, converged=converged, iterations=int(iterations),
                   evaluations=int(evaluations), wall_time_s=float(wall_time_s), x=np.array(x),
                   u=np.array(u), state_names=tuple(plant.state_names),
                   input_names=tuple(plant.input_names),
                   input_units={k: c.unit for k, c in plant.inputs.items()},
                   registry=plant.registry, plant_spec=plant.spec, plant=plant)

    def open_plant(self):
        """The plant the trim ran on, or (for a result from another process) one opened afresh
        from :attr:`plant_spec`."""
        if self.plant is None:
            self.plant = self.plant_spec.open()
        return self.plant

    # ---------------------------------------------------------------------------------------------
    @property
    def max_residual(self) -> float:
        """Largest absolute residual of the equations solved, SI."""
        return max((abs(v) for v in self.residuals.values()), default=0.0)

    def initial_guess(self) -> dict:
        """This point as an ``initial`` for another trim (also holds its psi and h)."""
        guess = {k: self.state[k] for k in GUESS_KEYS}
        guess.update(self.inputs)
        guess.update(psi=self.state["psi"], h=self.state["h"])
        return guess

    def to_dict(self) -> dict:
        """The JSON object of ``uavtools trim --json`` (SI units, radians, engine_speed in rad/s)."""
        return {"aircraft": self.aircraft, "planet": self.planet, "target": dict(self.target),
                "freed": list(self.freed), "state": dict(self.state), "inputs": dict(self.inputs),
                "surfaces": dict(self.surfaces), "outputs": dict(self.outputs),
                "derivatives": dict(self.derivatives), "residuals": dict(self.residuals),
                "converged": self.converged, "iterations": self.iterations,
                "evaluations": self.evaluations, "wall_time_s": self.wall_time_s,
                **self._configuration(), "units": self.units()}

    def _configuration(self) -> dict:
        """The plant's configuration the trim holds: the fuel on board (an aircraft with fuel)."""
        fuel = getattr(self.plant_spec, "fuel_kg", None)
        return {"fuel_kg": fuel} if fuel is not None else {}

    def units(self) -> dict:
        """Unit of every state and input field."""
        units = {k: UNITS[k] for k in self.state if k in UNITS}
        units.update(latitude="rad", longitude="rad")
        if self._configuration():
            units["fuel_kg"] = "kg"
        units.update({k: self.input_units.get(k, UNITS.get(k, "")) for k in self.inputs})
        return units

    def to_json(self, **kwargs) -> str:
        return strict_json.dumps(self.to_dict(), **kwargs)

    def save_json(self, path: Union[str, Path]) -> None:
        """Write :meth:`to_json` to a file atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        write_text_atomic(path, self.to_json(indent=2) + "\n")

    def to_trim_condition(self) -> dict:
        """The UMN ``TrimCondition`` struct (trim_UAV's return) as nested dicts.

        ``*Ini`` vectors as trim_UAV fills them, ``WindAxesIni = [V_s, alpha, beta]``, ``LLIni`` in
        degrees; ``Inputs`` as in 2011: every combined input spread onto its components with its
        gains (UMN: ``l_aileron - aileron``, ``r_aileron + aileron``, flaps ``+ flap``; a
        multi-engine aircraft's ganged throttle onto each engine's ``throttle[i]``) and then 0.
        Field names are MATLAB identifiers (:func:`mat_field`: ``throttle[1]`` is ``throttle_1``).
        """
        s = self.state
        i = self.registry.spread_combined(self.inputs) if self.registry else dict(self.inputs)
        o = self.outputs
        return {
            "AttitudeIni": np.array([s["phi"], s["theta"], s["psi"]]),
            "RatesIni": np.array([s["p"], s["q"], s["r"]]),
            "VelocitiesIni": np.array([s["u"], s["v"], s["w"]]),
            "InertialIni": np.array([s["Xe"], s["Ye"], s["Ze"]]),
            "EngineSpeedIni": float(s["engine_speed"]),
            "AccelsIni": np.array([o["ax"], o["ay"], o["az"]]),
            "WindAxesIni": np.array([s["V_s"], s["alpha"], s["beta"]]),
            "LLIni": np.array([math.degrees(s["latitude"]), math.degrees(s["longitude"])]),
            "Inputs": {mat_field(k): float(v) for k, v in i.items()},
            "target": {mat_field(k): float(v) for k, v in self.target.items()},
            "converged": float(self.converged),
            "residuals": {k: float(v) for k, v in self.residuals.items()},
        }

    def save_mat(self, path: Union[str, Path]) -> None:
        """Write ``TrimCondition`` (see :meth:`to_trim_condition`) to a MATLAB .mat file, atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        import io

        from scipy.io import savemat
        buffer = io.BytesIO()
        savemat(buffer, {"TrimCondition": self.to_trim_condition()}, oned_as="column")
        write_atomic(path, buffer.getvalue())

    def initial_condition_xml(self, name: str = "trim") -> bytes:
        """A JSBSim ``<initialize>`` file at this point (the inputs are listed in comments).

        Parameters
        ----------
        name : str
            The ``name`` attribute of ``<initialize>``.

        Returns
        -------
        bytes
        """
        from ..generate.initial_condition import initial_condition_xml
        s = self.state
        values = {key: s[key] for key in ("u", "v", "w", "latitude", "longitude", "phi", "theta",
                                          "psi", "p", "q", "r")}
        spec = self.plant_spec
        if spec is not None and spec.planet == "fdc":    # no ground: h is above sea level
            values["altitude_msl"] = s["h"]
        else:
            values["altitude"] = s["h"]
            if spec is not None and spec.terrain_elevation_m:
                values["elevation"] = spec.terrain_elevation_m
        comments = [
            f"uavtools trim of {self.aircraft}: V_s {s['V_s']:.6g} m/s, gamma {s['gamma']:.6g} rad, "
            f"h {s['h']:.6g} m; converged {self.converged}, max residual {self.max_residual:.2e}",
            "JSBSim initial conditions hold no controls and no propeller speed: set these at t = 0 "
            "in the script: " + ", ".join(f"{k} = {v!r}" for k, v in self.inputs.items())
            + f"; engine_speed = {s['engine_speed']!r} rad/s ({s['engine_speed'] * 30 / math.pi:.6g} "
              "rpm, reached by the motor within a fraction of a second)"]
        return initial_condition_xml(name, values, comments)

    def write_initial_condition(self, path: Union[str, Path], name: Optional[str] = None) -> None:
        """Write :meth:`initial_condition_xml` to a file atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write (JSBSim finds ``<aircraft>/<stem>.xml`` by the stem).
        name : str, optional
            ``<initialize name>``; default the file stem.
        """
        from ..validate import file_path
        path = file_path("path", path)
        write_atomic(path, self.initial_condition_xml(name or path.stem))


@dataclass(frozen=True)
class LimitFinding:
    """A converged trim at an input limit showing a target out of reach: with ``input`` held at
    ``limit`` and ``freed`` free, the most the aircraft reaches is ``reached`` (``sign`` +1: the
    largest value, -1: the smallest), and the target ``wanted`` lies beyond it."""

    input: str
    limit: float
    freed: str
    reached: float
    wanted: float
    sign: int
    #: False when the extreme lies inside the input range (``limit`` is then the setting where it
    #: is reached), e.g. the slowest trim at maximum lift, short of the elevator stop
    at_stop: bool = True

    def __str__(self) -> str:
        if self.freed == "gamma":
            what = "steepest climb" if self.sign > 0 else "steepest descent"
            return (f"with the {self.input} at {self.limit:g} the {what} is gamma "
                    f"{math.degrees(self.reached):.2f} deg (target {math.degrees(self.wanted):.2f} deg)")
        if not self.at_stop:
            return (f"the slowest trim is {self.reached:.2f} m/s, with the {self.input} at "
                    f"{self.limit:.4g} rad short of its stop: the maximum lift (stall), target "
                    f"{self.wanted:g} m/s")
        what = "fastest" if self.sign > 0 else "slowest"
        return (f"with the {self.input} at its {self.limit:g} stop the {what} trim is "
                f"{self.reached:.2f} m/s (target {self.wanted:g} m/s)")


class TrimError(UavtoolsError, RuntimeError):
    """No trim within the bounds. ``best`` is the best point found, ``active_bounds`` the limits it
    sits on as (field, "lower"|"upper", value) and ``residuals`` its residuals."""

    exit_code = EXIT_NO_TRIM

    def __init__(self, best: TrimResult, active_bounds, tolerance: float, beyond=(), limits=(),
                 out_of_time: Optional[float] = None):
        self.best = best
        #: the CPU time after which the trim gave up (its time limit), s; None if it did not
        self.out_of_time = out_of_time
        self.residuals = dict(best.residuals)
        self.active_bounds = list(active_bounds)
        #: inputs a trim without surface limits needs beyond their stops: (name, value, limit)
        self.beyond_limits = list(beyond)
        #: what the trims at the input limits show (e.g. the steepest climb at full throttle)
        self.limits = list(limits)
        self.tolerance = tolerance
        super().__init__(self._message())

    def _message(self) -> str:
        b, t = self.best, self.best.target
        condition = []
        if "V_s" in t:
            condition.append(f"{t['V_s']:g} m/s")
        for name in ("gamma", "psidot", "beta", "phi", "phidot", "thetadot", "alpha"):
            if t.get(name):
                condition.append(f"{name} {math.degrees(t[name]):g} deg" +
                                 ("/s" if name.endswith("dot") else ""))
        what = " at ".join([", ".join(condition[:1]), ", ".join(condition[1:])]) \
            if len(condition) > 1 else (condition[0] if condition else "this target")
        worst = max(b.residuals, key=lambda k: abs(b.residuals[k])) if b.residuals else None
        reasons = [f"{name} would have to reach {_with_unit(value, b.input_units.get(name, ''))}, past "
                   f"its {limit:.4g} {b.input_units.get(name, '')} stop"
                   for name, value, limit in self.beyond_limits]
        named = {name for name, _, _ in self.beyond_limits}
        roles = {spec.name: spec.role for spec in b.registry} if b.registry else {}
        reasons += [_reason(name, roles.get(name), side, value, what)
                    for name, side, value in self.active_bounds if name not in named]
        text = f"no trim of {b.aircraft} for {what}"
        if self.out_of_time is not None:
            text += (f" within the time limit (gave up after {self.out_of_time:.2g} s and {b.evaluations} "
                     "evaluations; --time-limit S or time_limit_s= gives it longer)")
        if reasons:
            text += ": " + "; ".join(reasons)
        if self.limits:
            text += ("; " if reasons else ": ") + "; ".join(str(f) for f in self.limits)
        if worst is not None:
            text += (f" (best point: {worst} residual {b.residuals[worst]:.3g} "
                     f"{UNITS.get(worst, '')}, tolerance {self.tolerance:g})")
        return text


#: why a bound is active: by the input's role, or the flight variable's name
_CAUSES = {
    ("thrust", "upper"): "{what} needs more thrust than available",
    ("thrust", "lower"): "{what} needs less thrust than the motor gives at idle (descend steeper)",
    ("pitch", "lower"): "the {name} cannot hold the pitch (below the speed it can trim, or "
                        "beyond its authority)",
    ("pitch", "upper"): "the {name} cannot hold the pitch (beyond its nose-down authority)",
    ("phi", "upper"): "the turn needs a bank beyond 90 deg",
    ("phi", "lower"): "the turn needs a bank beyond 90 deg",
    ("alpha", "upper"): "the angle of attack would exceed 90 deg",
    ("alpha", "lower"): "the angle of attack would exceed -90 deg",
    ("engine_speed", "lower"): "the propeller would have to stop",
}


def _with_unit(value: float, unit: str) -> str:
    return f"{value:.4g} rad ({math.degrees(value):.1f} deg)" if unit == "rad" else f"{value:.4g} {unit}"


def _reason(name: str, role, side: str, value: float, what: str) -> str:
    cause = _CAUSES.get((role or name, side))
    if cause is None:
        cause = f"{name} cannot go further {'up' if side == 'upper' else 'down'}"
    return f"{name} at {value:g} ({side} limit): " + cause.format(what=what, name=name)


class TrimTimeError(UavtoolsError, RuntimeError):
    """A trim that ran out of time before any point was evaluated (no best point to report)."""

    exit_code = EXIT_NO_TRIM

    def __init__(self, aircraft: str, elapsed_s: float):
        super().__init__(f"no trim of {aircraft}: no evaluation finished within the time limit "
                         f"(gave up after {elapsed_s:.2g} s)")
