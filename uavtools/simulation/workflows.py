"""The two UMN example workflows: a doublet compared with the linear models (example1) and a trim and
linearization sweep over airspeed (example2)."""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Sequence, Union

import numpy as np

from ..actuators import ServoBank
from ..errors import InputError
from ..fdm.plant import plant_for
from ..plotting import pyplot, save_png
from ..trimming import TrimError, trim
from ..trimming.result import GUESS_KEYS
from ..trimming.target import MAX_AIRSPEED_MPS
from ..validate import real_number
from .runner import DEFAULT_JSBSIM_RATE_HZ, simulate
from .signals import Doublet

__all__ = ["doublet_response", "DoubletResponse", "airspeed_sweep", "SweepResult",
           "LONGITUDINAL_OUTPUTS", "LATERAL_OUTPUTS"]

LONGITUDINAL_OUTPUTS = ("V_s", "alpha", "q", "theta", "h")
LATERAL_OUTPUTS = ("beta", "p", "r", "phi", "psi")
#: step of the linear responses (the servo output is resampled there, then held)
_LINEAR_STEP_S = 5e-4
#: most airspeeds in one sweep (each is a trim and a linearization)
MAX_SWEEP_POINTS = 1000
#: longest doublet run, s (a day)
MAX_RUN_TIME_S = 86400.0
#: the decoupled model of an input, by its role
#: state set -> input role -> the decoupled model a doublet on it is compared with
_UMN_DECOUPLED = {"pitch": "longitudinal", "thrust": "longitudinal", "roll": "lateral", "yaw": "lateral"}
_DECOUPLED = {"umn": _UMN_DECOUPLED, "aerosim": _UMN_DECOUPLED,
              "fdc": {"pitch": "symmetric", "thrust": "symmetric", "roll": "asymmetric", "yaw": "asymmetric"}}
#: the decoupled models of the state sets (their modes are the sweep's)
DECOUPLED_MODELS = ("longitudinal", "lateral", "symmetric", "asymmetric")


@dataclass
class DoubletResponse:
    """Nonlinear and linear responses to one doublet.

    Attributes
    ----------
    trim : TrimResult
    models : LinearModels
    log : SimulationLog
        The nonlinear run.
    time : numpy.ndarray
    responses : dict
        ``{"nonlinear"|"full"|<decoupled model>: {output: perturbation array}}``; the nonlinear
        perturbation is the response minus the trim's own steady motion (constant outputs, and the
        heading and height moving at the trim's psidot and climb rate).
    errors : dict
        ``{model: {output: max |linear - nonlinear| / max |nonlinear|}}``.
    """

    trim: object
    models: object
    log: object
    time: np.ndarray
    surface: str
    outputs: tuple
    responses: dict
    errors: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"aircraft": self.trim.aircraft, "surface": self.surface, "outputs": list(self.outputs),
                "trim": self.trim.to_dict(), "errors": self.errors,
                "time": self.time.tolist(),
                "responses": {m: {o: v.tolist() for o, v in r.items()} for m, r in self.responses.items()}}

    def write_plots(self, folder: Union[str, Path]) -> list[Path]:
        """One PNG per output: the nonlinear response and each linear one.

        Parameters
        ----------
        folder : str or pathlib.Path
            Output folder (created).

        Returns
        -------
        list of pathlib.Path
        """
        plt = pyplot()
        folder = Path(folder)
        fig, axes = plt.subplots(len(self.outputs), 1, figsize=(8, 2.2 * len(self.outputs)), sharex=True)
        for ax, output in zip(np.atleast_1d(axes), self.outputs):
            for model, style in zip(self.responses, ("k-", "C0--", "C1:")):
                ax.plot(self.time, self.responses[model][output], style, label=model)
            ax.set_ylabel(f"d{output} [{self.models.units.get(output, '')}]")
            ax.grid(True, lw=0.3)
        np.atleast_1d(axes)[0].legend(fontsize=8)
        np.atleast_1d(axes)[0].set_title(f"{self.trim.aircraft}: {self.surface} doublet at "
                                         f"V_s {self.trim.state['V_s']:.4g} m/s")
        np.atleast_1d(axes)[-1].set_xlabel("time [s]")
        fig.tight_layout()
        return [save_png(fig, folder / f"doublet_{self.surface}.png")]


def doublet_response(aircraft: str = "UltraStick25e", target: Optional[Mapping] = None, *,
                     surface: str = "elevator", amplitude: float = math.radians(2.0),
                     start: float = 1.0, doublet_duration: float = 1.0, run_time: float = 10.0,
                     jsbsim_rate: float = DEFAULT_JSBSIM_RATE_HZ, actuators: bool = True,
                     root=None, planet: str = "flat") -> DoubletResponse:
    """UMN example1: trim, linearize, fly a doublet, compare with the full and decoupled models.

    Parameters
    ----------
    aircraft : str
        Aircraft name.
    target : mapping, optional
        Trim target (default straight and level at the initial speed).
    surface : str
        The input that gets the doublet: one with a role (UMN: ``elevator``, ``throttle``,
        ``aileron``, ``rudder``).
    amplitude : float
        Doublet amplitude, rad (throttle: 0..1 units).
    start : float
        Doublet start, s.
    doublet_duration : float
        The doublet's total length (both halves), s: the whole doublet within the run.
    run_time : float
        Simulated time of the whole run, s (at most a day); ``simulate``'s ``duration``.
    jsbsim_rate : float
        JSBSim steps per second.
    actuators : bool
        Pass the doublet through the servos (the linear models then get the servo output).
    root : str or pathlib.Path, optional
        JSBSim root.
    planet : {"flat", "wgs84", "fdc"}

    Returns
    -------
    DoubletResponse
    """
    import control

    from ..linearization import linearize
    plant = plant_for(aircraft, root, planet)
    roles = {spec.name: spec.role for spec in plant.registry if spec.role in _DECOUPLED["umn"]}
    if surface not in roles:
        raise InputError(f"{surface!r} is not an input of {plant.aircraft} with a role; "
                         f"choose one of {', '.join(roles) or '(none)'}", field="surface")
    run_time = real_number("run_time", run_time, low=0.0, low_open=True, high=MAX_RUN_TIME_S, unit="s")
    start = real_number("start", start, low=0.0, high=run_time, high_open=True, unit="s")
    doublet_duration = real_number("doublet_duration", doublet_duration, low=0.0, low_open=True,
                                   high=run_time - start, unit="s")
    spec = plant.inputs[surface].spec
    amplitude = real_number("amplitude", amplitude, low=-(spec.maximum - spec.minimum),
                            high=spec.maximum - spec.minimum, unit=spec.unit)
    if amplitude == 0.0:
        raise InputError("must not be 0 (a zero doublet excites nothing to compare)", field="amplitude")
    result = trim(plant, dict(target or {}))
    trimmed = result.inputs[surface]
    if not (spec.minimum <= trimmed - abs(amplitude) and trimmed + abs(amplitude) <= spec.maximum):
        unit = "" if spec.unit == "1" else f" {spec.unit}"
        raise InputError(f"the doublet {trimmed:.4g} +- {abs(amplitude):g}{unit} leaves the "
                         f"range of {surface} ({spec.minimum:g}..{spec.maximum:g}{unit}); the linear "
                         "models cannot follow a saturated input, give a smaller amplitude", field="amplitude")
    models = linearize(result)
    signal = Doublet(surface, start, doublet_duration, amplitude)
    servos = ServoBank.from_description(plant.interface) if (actuators and plant.interface) else None
    log = simulate(trim=result, inputs=signal, duration=run_time, jsbsim_rate=jsbsim_rate,
                   sensors=None, actuators=servos)
    times = log.time
    decoupled = _DECOUPLED[models.state_set][roles[surface]]
    outputs = LONGITUDINAL_OUTPUTS if roles[surface] in ("pitch", "thrust") else LATERAL_OUTPUTS
    steady = trim_motion(result, times)
    responses = {"nonlinear": {o: log[o] - steady[o] for o in outputs}}
    if "psi" in responses["nonlinear"]:        # a heading near 0 wraps at 2 pi in the log
        responses["nonlinear"]["psi"] = np.remainder(responses["nonlinear"]["psi"] + math.pi,
                                                     2 * math.pi) - math.pi
    # the linear models get the same servo output, as a continuous signal: the servos run on the
    # frame-held command at a fine step (_LINEAR_STEP_S), the models are discretised exactly there
    frame_rate = log.metadata["frame_rate_hz"]
    fine_steps = max(1, int(round(1.0 / (frame_rate * _LINEAR_STEP_S))))
    dt = 1.0 / (frame_rate * fine_steps)
    fine = np.arange(len(times) * fine_steps) * dt
    command = signal.values(times)[surface]
    deflection = _through_servos(servos, plant.registry, surface, result.inputs, command, fine_steps, dt)
    if roles[surface] == "thrust" and plant.engine.has_speed_state:
        # the throttle reaches the propeller speed (integrated inside FGPropeller) one JSBSim step
        # after it is written (measured: the linear match improves from 7.8 % to 2.3 % of the peak)
        delay = int(round(fine_steps * frame_rate / jsbsim_rate))
        deflection = np.concatenate([np.zeros(delay), deflection[:len(deflection) - delay]])
    for name in ("full", decoupled):
        model = models.models[name]
        u = np.zeros((model.ninputs, len(fine)))
        u[list(model.input_labels).index(surface)] = deflection
        response = control.forced_response(control.c2d(model, dt, "zoh"), T=fine, U=u)
        labels = list(model.output_labels)
        responses[name] = {o: np.asarray(response.outputs)[labels.index(o)][::fine_steps]
                           for o in outputs if o in labels}
    errors = {}
    for name in ("full", decoupled):
        errors[name] = {}
        for o in responses[name]:       # a decoupled model may lack an output (FDC: h, psi)
            reference = responses["nonlinear"][o]
            peak = float(np.max(np.abs(reference))) or 1.0
            errors[name][o] = float(np.max(np.abs(responses[name][o] - reference)) / peak)
    return DoubletResponse(result, models, log, times, surface, outputs, responses, errors)


def trim_motion(result, times) -> dict:
    """The trim's own steady motion at ``times``: every output constant at its trim value, except
    the heading and the height, which move at the trim's psidot and climb rate (a steady turn or
    climb). Perturbations are taken from this, as the linear models describe them."""
    t = np.asarray(times, dtype=float)
    s, o, d = result.state, result.outputs, result.derivatives
    steady = {name: np.full(len(t), value) for name, value in o.items()}
    steady["psi"] = s["psi"] + d["psidot"] * t
    steady["h"] = s["h"] - d["Zedot"] * t
    return steady


def _through_servos(servos, registry, name, trim_inputs, command, steps, dt) -> np.ndarray:
    """The perturbation of input ``name`` the servos deliver at every JSBSim step (one command
    per frame, held): the mean over the surfaces it drives of (position - trim) / gain."""
    held = np.repeat(command, steps)
    drives = {s: g for s, g in registry[name].drives.items() if s in registry.surfaces}
    if servos is None or not drives:
        return held
    trims = registry.surface_commands({n: trim_inputs.get(n, 0.0) for n in registry.names})
    surfaces = list(drives)
    bank = ServoBank({n: servos.servos[n] for n in surfaces})
    bank.start({n: trims[n] for n in surfaces})
    out = np.empty(len(held))
    positions = dict(bank.positions)
    for k, value in enumerate(held):
        out[k] = sum((positions[n] - trims[n]) / drives[n] for n in surfaces) / len(surfaces)
        positions = dict(bank.advance({n: trims[n] + drives[n] * value for n in surfaces}, dt))
    return out


@dataclass
class SweepResult:
    """Trim values and mode parameters against airspeed.

    Attributes
    ----------
    speeds : list of float
    rows : list of dict
        Per speed: ``V_s``, ``ok``, trim values (alpha, theta, engine_speed and every input of the
        aircraft) and ``modes`` {name: {"wn", "zeta"}} from the longitudinal and lateral models, or
        ``error``.
    roles : dict
        Role -> input name (the thrust, pitch, roll and yaw inputs the plots show).
    wall_time_s : float
        Time the sweep took.
    evaluations : int
        JSBSim derivative evaluations, trims and linearizations together.
    """

    aircraft: str
    speeds: list
    rows: list
    roles: dict = field(default_factory=dict)
    wall_time_s: float = 0.0
    evaluations: int = 0

    @property
    def points_per_second(self) -> float:
        """Trim + linearization points per second of wall time."""
        return len(self.rows) / self.wall_time_s if self.wall_time_s > 0 else math.inf

    def to_dict(self) -> dict:
        return {"aircraft": self.aircraft, "rows": self.rows, "wall_time_s": self.wall_time_s,
                "points_per_second": self.points_per_second, "evaluations": self.evaluations}

    def write_plots(self, folder: Union[str, Path]) -> list[Path]:
        """``sweep_trim.png`` and ``sweep_modes.png``.

        Parameters
        ----------
        folder : str or pathlib.Path
            Output folder (created).

        Returns
        -------
        list of pathlib.Path
        """
        plt = pyplot()
        folder = Path(folder)
        ok = [r for r in self.rows if r["ok"]]
        V = [r["V_s"] for r in ok]
        written = []
        fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
        keys = ["alpha", "theta"] + [self.roles[r] for r in ("thrust", "pitch", "roll", "yaw")
                                     if r in self.roles]
        thrust = self.roles.get("thrust")
        for ax, key in zip(axes.flat, keys):
            scale = 1.0 if key == thrust else 180 / math.pi
            ax.plot(V, [r[key] * scale for r in ok], "o-")
            ax.set_ylabel(key + (" [1]" if key == thrust else " [deg]"))
            ax.grid(True, lw=0.3)
        for ax in axes[-1]:
            ax.set_xlabel("V_s [m/s]")
        fig.suptitle(f"{self.aircraft}: trim against airspeed")
        fig.tight_layout()
        written.append(save_png(fig, folder / "sweep_trim.png"))
        names = sorted({n for r in ok for n in r["modes"]})
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        for name in names:
            pts = [(r["V_s"], r["modes"][name]) for r in ok if name in r["modes"]]
            a1.plot([p[0] for p in pts], [p[1]["wn"] for p in pts], "o-", label=name)
            a2.plot([p[0] for p in pts], [p[1]["zeta"] for p in pts], "o-", label=name)
        a1.set_ylabel("natural frequency [rad/s]")
        a1.set_yscale("log")
        a2.set_ylabel("damping ratio")
        a2.set_xlabel("V_s [m/s]")
        for ax in (a1, a2):
            ax.grid(True, lw=0.3)
        a1.legend(fontsize=8)
        fig.suptitle(f"{self.aircraft}: modes against airspeed")
        fig.tight_layout()
        written.append(save_png(fig, folder / "sweep_modes.png"))
        return written


def airspeed_sweep(aircraft: str = "UltraStick25e", speeds: Sequence[float] = (), *,
                   target: Optional[Mapping] = None, root=None, planet: str = "flat",
                   progress: Optional[bool] = None) -> SweepResult:
    """UMN example2: trim and linearize at every airspeed.

    Parameters
    ----------
    aircraft : str
        Aircraft name.
    speeds : sequence of float
        Airspeeds, m/s.
    target : mapping, optional
        Other target fields (gamma, psidot, ...), the same at every speed.
    root : str or pathlib.Path, optional
        JSBSim root.
    planet : {"flat", "wgs84", "fdc"}
    progress : bool, optional
        Show a progress bar on stderr (default: when stderr is a terminal).

    Returns
    -------
    SweepResult
    """
    from ..linearization import linearize
    if isinstance(speeds, (str, bytes)) or not hasattr(speeds, "__len__"):
        raise InputError(f"must be a sequence of airspeeds in m/s, not {type(speeds).__name__}", field="speeds")
    if not 0 < len(speeds) <= MAX_SWEEP_POINTS:
        raise InputError(f"give 1..{MAX_SWEEP_POINTS} airspeeds, not {len(speeds)}", field="speeds")
    speeds = [real_number(f"speeds[{i}]", v, low=0.0, low_open=True, high=MAX_AIRSPEED_MPS, unit="m/s")
              for i, v in enumerate(speeds)]
    plant = plant_for(aircraft, root, planet)
    show = sys.stderr.isatty() if progress is None else progress
    rows = []
    started, evaluations_before = time.perf_counter(), plant.evaluations
    previous = before = None
    for i, V in enumerate(speeds):
        row = {"V_s": V, "ok": False}
        try:
            result = trim(plant, {**dict(target or {}), "V_s": V},
                          initial=_continued(previous, before, V))
            previous, before = result, previous
            models = linearize(result)
            row.update(ok=True, alpha=result.state["alpha"], theta=result.state["theta"],
                       engine_speed=result.state["engine_speed"], **dict(result.inputs))
            row["modes"] = {m.name: {"wn": m.wn, "zeta": m.zeta, "real": m.real, "imag": m.imag}
                            for m in models.modes() if m.model in DECOUPLED_MODELS
                            and m.name not in ("altitude", "heading")}
        except TrimError as exc:
            row["error"] = str(exc)
            before = None                        # the next point starts from the last trim
        rows.append(row)
        if show:
            done = int(30 * (i + 1) / len(speeds))
            sys.stderr.write(f"\r[{'#' * done}{'.' * (30 - done)}] {i + 1}/{len(speeds)} V_s {V:g} m/s")
            sys.stderr.flush()
    if show:
        sys.stderr.write("\n")
    roles = {spec.role: spec.name for spec in plant.registry if spec.role}
    return SweepResult(plant.aircraft, speeds, rows, roles, wall_time_s=time.perf_counter() - started,
                       evaluations=plant.evaluations - evaluations_before)


def _continued(previous, before, V: float):
    """The start of the trim at airspeed ``V`` from its neighbours (continuation): the last
    trim's state and inputs extrapolated linearly in airspeed through the one before it, with
    the last trim's Jacobian (None: a cold start)."""
    if previous is None or before is None or previous.state["V_s"] == before.state["V_s"]:
        return previous
    slope = (V - previous.state["V_s"]) / (previous.state["V_s"] - before.state["V_s"])
    state = dict(previous.state)
    for key in GUESS_KEYS:
        state[key] = previous.state[key] + slope * (previous.state[key] - before.state[key])
    inputs = {k: v + slope * (v - before.inputs[k]) for k, v in previous.inputs.items()}
    return dataclasses.replace(previous, state=state, inputs=inputs)

