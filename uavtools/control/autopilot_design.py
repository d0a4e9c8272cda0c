"""Autopilot gains by successive loop closure on an aircraft's linear models, with python-control.

The aircraft is trimmed straight and level at its design point (``describe/data/autopilot/design.toml``) and
linearized (:func:`uavtools.linearize`). The design plant is that model seen from its role inputs
(``pitch``, ``thrust``, ``roll``, ``yaw``: the aircraft's registry), each behind the controller's
delay (a first-order Pade approximation of the sensor delay plus half a sample for the zero-order
hold) and its servo's first-order lag, with the outputs the loops measure: ``q theta h V_s p phi r
psi``, the vertical speed ``hdot = V gamma`` and the cross-track distance ``y``, whose rate is ``V
(psi + beta)`` (the course's deviation from the track, wings level).

Every loop commands ``u = C(s) (ref - y)`` into its target (a role input, or the reference of the
loop around which it sits), with ``C = k`` (proportional), ``k (1 + w_i/s)`` (PI, ``w_i`` a fifth of
the crossover by default), ``k s/(s + a)`` (the yaw damper's washout) or ``k a/(s + a)`` (the
altitude and glide-slope laws, whose vertical-speed command passes a first-order filter of
``command_lag_s``: a capture or a select turns into a smooth command, not a jerk of the elevator). The loops close one at a
time, innermost first (:data:`LOOPS`): with the loops inside it closed, the loop's own open-loop
response ``G(jw)`` from its command to its measurement sets

    |k| = 1 / |C_1(j w_c) G(j w_c)|      (the crossover at w_c),

and the sign of ``k`` is the one whose closed loop is stable with the larger phase margin. The
crossovers separate by at least three from loop to loop (Beard & McLain 2012, Small Unmanned
Aircraft, sec. 6.1: bandwidth separation). The gains are stored in
``describe/data/autopilot/gains.toml``; ``python -m uavtools.control.autopilot_design --write``
reproduces them, and a test checks that it does.

:func:`closed_loop` builds the linear closed loop of any set of designed loops (the prediction
the nonlinear runs are tested against).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Mapping, Optional, Sequence

import control
import numpy as np

from ..describe.autopilot import GAINS_FILE, SPEC_FILE, DesignSpec, design_spec, stored_gains
from ..errors import InputError

__all__ = ["Loop", "LOOPS", "DesignSpec", "LoopDesign", "AutopilotDesign", "design_spec", "design_plant",
           "design_autopilot", "closed_loop", "sampled_plant", "stored_gains", "MODE_LOOPS", "SPEC_FILE", "GAINS_FILE"]



@dataclass(frozen=True)
class Loop:
    """One loop: what it drives (a role input or ``<loop>_ref``), what it measures, its shape."""

    name: str
    drives: str
    measures: str
    shape: str          # "P", "PI", "washout" or "lag" (k a/(s + a): the vertical-speed command's filter)


#: the loops in the order they close (each with the ones before it closed, where they share a chain)
LOOPS = (
    Loop("pitch_rate", "pitch", "q", "P"),
    Loop("pitch", "pitch", "theta", "PI"),
    Loop("vertical_speed", "pitch_ref", "hdot", "PI"),
    Loop("altitude", "vertical_speed_ref", "h", "lag"),
    Loop("airspeed", "thrust", "V_s", "PI"),
    Loop("glide_slope", "vertical_speed_ref", "h", "lag"),
    Loop("roll_rate", "roll", "p", "P"),
    Loop("roll", "roll", "phi", "PI"),
    Loop("yaw_damper", "yaw", "r", "washout"),
    Loop("sideslip", "yaw", "beta", "PI"),
    Loop("heading", "roll_ref", "psi", "P"),
    Loop("track", "heading_ref", "y", "PI"),
)
LOOP_BY_NAME = {loop.name: loop for loop in LOOPS}
#: the loops closed while each is designed (the inner loops of its chain and, for the airspeed,
#: the altitude hold that makes thrust change the speed)
INSIDE = {
    "pitch_rate": (), "pitch": ("pitch_rate",), "vertical_speed": ("pitch_rate", "pitch"),
    "altitude": ("pitch_rate", "pitch", "vertical_speed"),
    "airspeed": ("pitch_rate", "pitch", "vertical_speed", "altitude"),
    "glide_slope": ("pitch_rate", "pitch", "vertical_speed", "airspeed"),
    "roll_rate": (), "roll": ("roll_rate",), "yaw_damper": ("roll_rate", "roll"),
    "sideslip": ("roll_rate", "roll", "yaw_damper"),
    "heading": ("roll_rate", "roll", "yaw_damper", "sideslip"),
    "track": ("roll_rate", "roll", "yaw_damper", "sideslip", "heading"),
}
ROLES = ("pitch", "thrust", "roll", "yaw")


# -------------------------------------------------------------------------------------------------
def _input_dynamics(role: str, delay_s: float, servo_rad_s: Optional[float]) -> control.StateSpace:
    """The path from a command to the plant's input: the delay (Pade 1) and the servo lag."""
    num, den = control.pade(delay_s, 1) if delay_s > 0 else ([1.0], [1.0])
    path = control.tf(num, den)
    if servo_rad_s is not None and math.isfinite(servo_rad_s):
        path = path * control.tf([servo_rad_s], [1.0, servo_rad_s])
    return control.ss(path, inputs=role, outputs=f"{role}_in", name=f"{role}_path")


def _servo_rad_s(plant, input_name: str) -> Optional[float]:
    interface = plant.interface
    if interface is None:
        return None
    spec = next(s for s in plant.registry if s.name == input_name)
    surface = next(iter(spec.drives))
    actuator = interface.actuators.get(surface)
    bandwidth = getattr(actuator, "bandwidth_hz", None)
    if bandwidth is None or not math.isfinite(bandwidth) or bandwidth <= 0:
        return None
    return 2.0 * math.pi * bandwidth


def design_plant(models, plant, delay_s: float) -> control.InterconnectedSystem:
    """The design plant (see the module notes): role inputs ``pitch thrust roll yaw`` (those the
    aircraft has) to ``q theta h V_s hdot p phi r psi y``."""
    full = models.full
    roles = {r: models.roles[r] for r in ROLES if r in models.roles and models.roles[r] in full.input_labels}
    outputs = list(full.output_labels)
    V0 = float(models.trim.state["V_s"])
    rows = {name: (np.asarray(full.C)[outputs.index(name)], np.asarray(full.D)[outputs.index(name)])
            for name in ("q", "theta", "h", "V_s", "p", "phi", "r", "psi", "gamma", "beta")}
    columns = [list(full.input_labels).index(roles[r]) for r in roles]
    C = np.vstack([rows[n][0] for n in ("q", "theta", "h", "V_s", "p", "phi", "r", "psi", "beta")]
                  + [V0 * rows["gamma"][0], V0 * (rows["psi"][0] + rows["beta"][0])])
    # these outputs are functions of the state alone: their finite-difference D (1e-9 and less)
    # is noise, and would make every loop an algebraic one
    D = np.zeros((C.shape[0], len(columns)))
    aircraft = control.ss(full.A, np.asarray(full.B)[:, columns], C, D, inputs=[f"{r}_in" for r in roles],
                          outputs=["q", "theta", "h", "V_s", "p", "phi", "r", "psi", "beta", "hdot", "ydot"],
                          name="aircraft")
    track = control.ss(control.tf([1.0], [1.0, 0.0]), inputs="ydot", outputs="y", name="cross_track")
    paths = [_input_dynamics(r, delay_s, _servo_rad_s(plant, roles[r])) for r in roles]
    outputs = ["q", "theta", "h", "V_s", "p", "phi", "r", "psi", "beta", "hdot", "y"]
    return control.interconnect([aircraft, track, *paths], inplist=list(roles), inputs=list(roles),
                                outlist=outputs, outputs=outputs, name="design_plant")


def _shape(loop: Loop, w_i: float, a: float, dt: Optional[float] = None) -> control.TransferFunction:
    """The loop's ``C(s)/k``; with ``dt``, its discrete form as :mod:`.blocks` computes it
    (the PI's forward-Euler integral ``1 + w_i dt/(z - 1)``, the washout's zero-order hold
    ``(z - 1)/(z - e^(-a dt))``)."""
    if dt is not None:
        if loop.shape == "PI":
            return control.tf([1.0, w_i * dt - 1.0], [1.0, -1.0], dt)
        if loop.shape == "washout":
            return control.tf([1.0, -1.0], [1.0, -math.exp(-a * dt)], dt)
        if loop.shape == "lag":
            return control.tf([1.0 - math.exp(-a * dt)], [1.0, -math.exp(-a * dt)], dt)
        return control.tf([1.0], [1.0], dt)
    if loop.shape == "PI":
        return control.tf([1.0, w_i], [1.0, 0.0])
    if loop.shape == "washout":
        return control.tf([1.0, 0.0], [1.0, a])
    if loop.shape == "lag":
        return control.tf([a], [1.0, a])
    return control.tf([1.0], [1.0])


def sampled_plant(models, plant, dt_s: float, sensor_delay_samples: int) -> control.InterconnectedSystem:
    """The design plant as the SIL runner samples it: the aircraft and its servos by zero-order
    hold at the controller's period ``dt_s``, every measurement ``sensor_delay_samples`` samples
    late (the runner's delay line), no Pade approximation; outputs the measured (late) signals
    and the aircraft's own ``<name>_now``. :func:`closed_loop` around it, with the gains,
    predicts the nonlinear closed loop sample by sample."""
    continuous = design_plant(models, plant, 0.0)
    sampled = control.c2d(control.ss(continuous), dt_s, method="zoh")
    sampled = control.ss(sampled, inputs=list(continuous.input_labels),
                         outputs=[f"{n}_now" for n in continuous.output_labels], name="sampled")
    delays = [control.ss(control.tf([1.0], [1.0] + [0.0] * sensor_delay_samples, dt_s),
                         inputs=f"{n}_now", outputs=n, name=f"{n}_delay") for n in continuous.output_labels]
    # what the loops measure (late), then the aircraft's own outputs now (``theta_now``: the
    # prediction of the log's rows)
    outputs = list(continuous.output_labels) + [f"{n}_now" for n in continuous.output_labels]
    return control.interconnect([sampled, *delays], inplist=list(continuous.input_labels),
                                inputs=list(continuous.input_labels), outlist=outputs, outputs=outputs,
                                name="sampled_plant")


def closed_loop(plant_model, gains: Mapping[str, Mapping[str, float]], loops: Sequence[str],
                open_loop: Optional[str] = None) -> control.InterconnectedSystem:
    """The linear closed loop of ``loops`` (names of :data:`LOOPS`) around the design plant.

    Inputs are ``<target>_cmd`` for every role input and every loop reference (``pitch_ref_cmd``:
    a step of the pitch loop's reference); outputs are the plant's outputs and every loop's
    command ``<loop>_u``. With ``open_loop``, that loop's controller is left out and its command
    ``<loop>_u`` is an input: the response from it to the loop's measurement is the loop's
    open-loop plant.
    """
    blocks, inputs = [plant_model], []
    targets = list(ROLES) + [f"{name}_ref" for name in loops]
    present = set(plant_model.input_labels)
    driving = {t: [] for t in targets}
    for name in loops:
        loop = LOOP_BY_NAME[name]
        driving[loop.drives].append(f"{name}_u")
        if name == open_loop:
            inputs.append(f"{name}_u")
            continue
        g = gains[name]
        blocks.append(control.summing_junction([f"{name}_ref", f"-{loop.measures}"], f"{name}_e",
                                               name=f"{name}_error"))
        dt = None if control.isctime(plant_model) else plant_model.dt
        blocks.append(control.ss(g["k"] * _shape(loop, g.get("w_i", 0.0), g.get("a", 0.0), dt),
                                 inputs=f"{name}_e", outputs=f"{name}_u", name=f"{name}_law"))
    for target in targets:
        if target in ROLES and target not in present:
            continue
        blocks.append(control.summing_junction([f"{target}_cmd", *driving[target]], target,
                                               name=f"{target}_sum"))
        inputs.append(f"{target}_cmd")
    outputs = list(plant_model.output_labels) + [f"{n}_u" for n in loops if n != open_loop]
    return control.interconnect(blocks, inplist=inputs, inputs=inputs, outlist=outputs, outputs=outputs,
                                check_unused=False)


@dataclass(frozen=True)
class LoopDesign:
    """One designed loop: its gain ``k``, integral ``w_i`` or washout ``a`` (rad/s), crossover and
    phase margin."""

    loop: str
    k: float
    w_i: float
    a: float
    crossover_rad_s: float
    phase_margin_deg: float

    def gains(self) -> dict:
        out = {"k": self.k}
        if LOOP_BY_NAME[self.loop].shape == "PI":
            out["w_i"] = self.w_i
        if LOOP_BY_NAME[self.loop].shape in ("washout", "lag"):
            out["a"] = self.a
        return out


@dataclass
class AutopilotDesign:
    """The designed loops of an aircraft, with its design plant and trim."""

    spec: DesignSpec
    loops: dict
    plant_model: object = field(repr=False)
    trim: object = field(repr=False)
    models: object = field(default=None, repr=False)
    plant: object = field(default=None, repr=False)

    def sampled(self, dt_s: float = 0.02, sensor_delay_samples: int = 2):
        """:func:`sampled_plant` of this design's aircraft."""
        return sampled_plant(self.models, self.plant, dt_s, sensor_delay_samples)

    def gains(self) -> dict:
        return {name: d.gains() for name, d in self.loops.items()}

    def to_dict(self) -> dict:
        return {"aircraft": self.spec.aircraft, "airspeed_mps": self.spec.airspeed_mps,
                "height_m": self.spec.height_m,
                "loops": {n: {**d.gains(), "crossover_rad_s": d.crossover_rad_s,
                              "phase_margin_rad": math.radians(d.phase_margin_deg)} for n, d in self.loops.items()}}


#: a closed loop whose slowest pole grows slower than this counts as stable (the aircraft's neutral
#: position and heading states, and the Beaver's slowly divergent height mode, 2.4e-4 rad/s, that
#: the longitudinal inner loops leave alone)
NEUTRAL_RAD_S = 1e-3


#: the loops each autopilot mode closes (:mod:`uavtools.control.autopilot`), checked stable together
MODE_LOOPS = {
    "pitch": ("pitch_rate", "pitch"),
    "vertical_speed": ("pitch_rate", "pitch", "vertical_speed"),
    "altitude": ("pitch_rate", "pitch", "vertical_speed", "altitude"),
    "airspeed": ("pitch_rate", "pitch", "vertical_speed", "altitude", "airspeed"),
    "glide_slope": ("pitch_rate", "pitch", "vertical_speed", "glide_slope", "airspeed"),
    "roll": ("roll_rate", "roll", "yaw_damper", "sideslip"),
    "heading": ("roll_rate", "roll", "yaw_damper", "sideslip", "heading"),
    "track": ("roll_rate", "roll", "yaw_damper", "sideslip", "heading", "track"),
}


def _growth_rad_s(system) -> float:
    """The fastest growth rate of a linear system's modes, rad/s (negative when all decay)."""
    return float(np.max(np.real(np.linalg.eigvals(np.asarray(system.A)))))


def _stable(system, neutral_rad_s: float = NEUTRAL_RAD_S) -> bool:
    return _growth_rad_s(system) < neutral_rad_s


def design_autopilot(aircraft: str = "Beaver", *, plant=None, delay_s: Optional[float] = None,
                     frame_rate_hz: float = 50.0, sensor_delay_frames: int = 2) -> AutopilotDesign:
    """Design the autopilot loops of ``aircraft`` (see the module notes).

    Parameters
    ----------
    aircraft : str
        An aircraft with a design specification.
    plant : Plant, optional
        The plant to trim (default ``open_plant(aircraft)``).
    delay_s : float, optional
        The delay in the loops, s (default ``(sensor_delay_frames + 0.5) / frame_rate_hz``).
    frame_rate_hz, sensor_delay_frames
        The controller's rate and sensor delay (the SIL defaults: 50 Hz, 2 samples).

    Returns
    -------
    AutopilotDesign
    """
    from ..fdm import open_plant
    from ..linearization import linearize
    from ..trimming import trim
    spec = design_spec(aircraft)
    plant = plant or open_plant(aircraft)
    point = trim(plant, {"V_s": spec.airspeed_mps, "h": spec.height_m})
    models = linearize(point)
    delay = (sensor_delay_frames + 0.5) / frame_rate_hz if delay_s is None else delay_s
    model = design_plant(models, plant, delay)
    designed, gains = {}, {}
    for loop in LOOPS:
        if loop.drives in ROLES and loop.drives not in model.input_labels:
            continue
        w_c = spec.crossover_rad_s[loop.name]
        w_i = spec.integral_ratio * w_c
        a = 1.0 / spec.command_lag_s if loop.shape == "lag" else spec.washout_rad_s
        inside = INSIDE[loop.name]
        open_system = closed_loop(model, gains, (*inside, loop.name), open_loop=loop.name)
        G = open_system[[list(open_system.output_labels).index(loop.measures)],
                        [list(open_system.input_labels).index(f"{loop.name}_u")]]
        shape = _shape(loop, w_i, a)
        response = complex(np.squeeze(shape(1j * w_c) * G(1j * w_c)))
        candidates = []
        for sign in (1.0, -1.0):
            g = {"k": sign / abs(response), "w_i": w_i, "a": a}
            # the phase margin at the design crossover (the phugoid's resonance can cross 0 dB
            # again at low frequency, where a stable closed loop does not care)
            pm = math.remainder(math.degrees(np.angle(sign * response)) + 180.0, 360.0)
            # a mode growing slower than a hundredth of the crossover is the outer loops' business
            # (the Ultra Stick's spiral under roll-rate feedback); MODE_LOOPS are checked below
            stable = _stable(closed_loop(model, {**gains, loop.name: g}, (*inside, loop.name)),
                             max(NEUTRAL_RAD_S, 0.01 * w_c))
            candidates.append((stable, pm, g))
        stable, pm, g = max(candidates, key=lambda c: (c[0], c[1]))
        if not stable:
            raise InputError(f"no stable {loop.name} loop at a crossover of {w_c} rad/s for {aircraft}: "
                             f"change crossover_rad_s.{loop.name} in {SPEC_FILE}", field=f"autopilot {loop.name}")
        gains[loop.name] = g
        designed[loop.name] = LoopDesign(loop.name, g["k"], w_i, a, w_c, float(pm))
    for mode, loops in MODE_LOOPS.items():
        if all(name in gains for name in loops):
            growth = _growth_rad_s(closed_loop(model, gains, loops))
            if growth >= NEUTRAL_RAD_S:
                raise InputError(f"the {mode} mode's closed loop ({', '.join(loops)}) of {aircraft} has a "
                                 f"mode growing at {growth:.3g} rad/s: change crossover_rad_s in {SPEC_FILE}",
                                 field=f"autopilot {mode}")
    return AutopilotDesign(spec, designed, model, point, models, plant)


def gains_toml(designs: Sequence[AutopilotDesign]) -> str:
    """The text of ``describe/data/autopilot/gains.toml`` for the designs."""
    lines = ["# Autopilot gains, written by `python -m uavtools.control.autopilot_design --write` from",
             f"# {SPEC_FILE} (crossovers, limits) on each aircraft's linear model. Do not edit by hand.", ""]
    for design in designs:
        lines.append(f"[{design.spec.aircraft}]")
        for name, d in design.loops.items():
            values = ", ".join(f"{k} = {v!r}" for k, v in d.gains().items())
            lines.append(f"{name} = {{ {values} }}  # crossover {d.crossover_rad_s:g} rad/s, "
                         f"phase margin {d.phase_margin_deg:.1f} deg")
        lines.append("")
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m uavtools.control.autopilot_design",
                                     description="Design the autopilot gains and print them (or write them).")
    parser.add_argument("aircraft", nargs="*", default=["Beaver", "UltraStick25e"])
    parser.add_argument("--write", action="store_true", help=f"rewrite uavtools/describe/data/{GAINS_FILE}")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    designs = [design_autopilot(a) for a in args.aircraft]
    if args.json:
        print(json.dumps({d.spec.aircraft: d.to_dict() for d in designs}, indent=2))
    else:
        print(gains_toml(designs))
    if args.write:
        from ..files import write_text_atomic
        path = Path(str(resources.files("uavtools.describe.data").joinpath(GAINS_FILE)))
        write_text_atomic(path, gains_toml(designs))
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
