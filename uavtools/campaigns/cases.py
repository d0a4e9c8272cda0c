"""Running the cases of a campaign: one chunk at a time, on a plant opened for the chunk.

Why chunks: JSBSim's initial-condition object keeps roundoff of the states it was given before
(its wind and terrain are derived from the last velocities and heights written, some 1e-13 of
them), so a trim on a plant that has flown other cases differs from one on a fresh plant in the
last digits (about 1e-12). To give the same bits whatever the number of workers, the cases of a
chunk (``campaign.chunk_size`` consecutive cases) always run in order on a freshly opened plant:
the plant is opened once per chunk and reused across its cases, and the result of every case
depends only on the specification.

A case with airframe dispersions flies an aircraft generated from the dispersed description
(built into a temporary JSBSim root); its plant is opened for it.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import tempfile
import time
import traceback
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from ..errors import InputError, UavtoolsError
from .parameters import parameter
from .spec import CampaignSpec, Case

__all__ = ["run_chunk", "dispersed_description", "case_environment", "check_case"]

#: the trim values every record keeps
_TRIM_STATE = ("V_s", "alpha", "beta", "gamma", "phi", "theta", "h", "engine_speed")
#: the flight signals whose extremes every flying case records
_PEAKS = ("alpha", "beta", "phi", "theta", "p", "q", "r", "V_s", "h")


def _stage_values(case: Case, stage: str) -> dict:
    return {k: v for k, v in case.parameters.items() if parameter(k).stage == stage}


def _scaled(scalar, factor: float, what: str):
    return dataclasses.replace(scalar, value=scalar.value * factor,
                               source=f"{scalar.source}; x {factor:.12g} ({what}, campaign dispersion)")


def dispersed_description(description, values: Mapping[str, float]):
    """The aircraft description with the airframe dispersions ``values`` applied.

    Parameters
    ----------
    description : AircraftDescription
    values : mapping
        ``mass_scale cg_shift_x_m cg_shift_y_m cg_shift_z_m inertia_scale inertia_scale.<I>
        aero_scale.<coefficient>[.<regressor>]`` -> value.

    Returns
    -------
    AircraftDescription

    Raises
    ------
    InputError
        For an aerodynamic coefficient or term the aircraft does not have.
    """
    mp = description.mass_properties
    changes: dict[str, Any] = {}
    if "mass_scale" in values:
        changes["mass"] = _scaled(mp.mass, values["mass_scale"], "mass_scale")
    shift = [values.get(f"cg_shift_{a}_m", 0.0) for a in "xyz"]
    if any(shift):
        changes["cg"] = dataclasses.replace(
            mp.cg, body_m=tuple(c + d for c, d in zip(mp.cg.body_m, shift)),
            source=f"{mp.cg.source}; shifted {shift} m in body axes (campaign dispersion)")
    for element in ("Ixx", "Iyy", "Izz", "Ixz"):
        factor = values.get("inertia_scale", 1.0) * values.get(f"inertia_scale.{element}", 1.0)
        if factor != 1.0:
            changes[element] = _scaled(getattr(mp, element), factor, "inertia_scale")
    aero = description.aerodynamics
    coefficients = dict(aero.coefficients)
    for name, factor in values.items():
        if not name.startswith("aero_scale."):
            continue
        coefficient, _, regressor = name[len("aero_scale."):].partition(".")
        if coefficient not in coefficients:
            raise InputError(f"dispersions.{name}: {description.name} has no aerodynamic coefficient "
                             f"{coefficient!r}; it has {', '.join(coefficients)}")
        terms = coefficients[coefficient]
        if regressor and not any(t.regressor_text == regressor for t in terms):
            raise InputError(f"dispersions.{name}: {coefficient} of {description.name} has no term with "
                             f"regressor {regressor!r}; its regressors: "
                             + ", ".join(repr(t.regressor_text) for t in terms))
        coefficients[coefficient] = tuple(
            dataclasses.replace(t, value=t.value * factor,
                                source=f"{t.source}; x {factor:.12g} (campaign dispersion)")
            if not regressor or t.regressor_text == regressor else t for t in terms)
    if mp.fuel is not None and (any(shift) or any(k in changes for k in ("Ixx", "Iyy", "Izz", "Ixz"))):
        # the full aircraft moves and scales with the empty one (the fuel itself is not dispersed)
        fuel_changes: dict[str, Any] = {}
        if any(shift):
            fuel_changes["cg_full"] = dataclasses.replace(
                mp.fuel.cg_full, body_m=tuple(c + d for c, d in zip(mp.fuel.cg_full.body_m, shift)),
                source=f"{mp.fuel.cg_full.source}; shifted {shift} m in body axes (campaign dispersion)")
        for element in ("Ixx", "Iyy", "Izz", "Ixz"):
            if element in changes:
                factor = values.get("inertia_scale", 1.0) * values.get(f"inertia_scale.{element}", 1.0)
                fuel_changes[f"{element}_full"] = _scaled(getattr(mp.fuel, f"{element}_full"), factor,
                                                          "inertia_scale")
        changes["fuel"] = dataclasses.replace(mp.fuel, **fuel_changes)
    return dataclasses.replace(description, mass_properties=dataclasses.replace(mp, **changes),
                               aerodynamics=dataclasses.replace(aero, coefficients=coefficients))


def case_environment(base: Mapping[str, float], values: Mapping[str, float]):
    """The :class:`~uavtools.environment.Environment` of a case (base values, then dispersions).

    Parameters
    ----------
    base : mapping
        The base case's environment parameters (``case.environment``), SI.
    values : mapping
        The case's dispersed environment parameters, SI (they override ``base``).

    Returns
    -------
    Environment
        Wind where its speed is not 0, turbulence where its W20 is not 0, a gust where any of its
        amplitudes is not 0.
    """
    from ..environment import DiscreteGust, Environment, SteadyWind, Turbulence
    e = {**base, **values}
    wind = (SteadyWind(e.get("wind_speed_mps", 0.0), e.get("wind_from_rad", 0.0))
            if e.get("wind_speed_mps", 0.0) else None)
    turbulence = (Turbulence(e["turbulence_wind20_mps"], e.get("turbulence_direction_rad", 0.0))
                  if e.get("turbulence_wind20_mps", 0.0) else None)
    amplitude = tuple(e.get(f"gust_{a}_mps", 0.0) for a in "uvw")
    gust = (DiscreteGust(e.get("gust_start_s", 0.0), (e.get("gust_length_m", 1.0),) * 3, amplitude)
            if any(amplitude) else None)
    return Environment(wind=wind, gust=gust, turbulence=turbulence)


def _sensors(plant, values: Mapping[str, float]):
    from ..sensors import SensorSuite
    suite = SensorSuite.from_description(plant.interface) if plant.interface else SensorSuite()
    channels = dict(suite.channels)
    for name, value in values.items():
        family, _, channel = name.partition(".")
        if channel not in channels:
            raise InputError(f"dispersions.{name}: {plant.aircraft} has no sensor channel {channel!r}; "
                             f"its channels: {', '.join(channels)}")
        c = channels[channel]
        channels[channel] = (dataclasses.replace(c, bias=c.bias + value) if family == "sensor_bias"
                             else dataclasses.replace(c, scale_factor=c.scale_factor * value))
    return SensorSuite(channels, suite.noise_on)


def _servos(plant, values: Mapping[str, float]):
    from ..actuators import Servo, ServoBank
    bank = ServoBank.from_description(plant.interface)
    servos = {}
    for name, servo in bank.servos.items():
        factor = values.get("servo_bandwidth_scale", 1.0) * values.get(f"servo_bandwidth_scale.{name}", 1.0)
        servos[name] = Servo(name, servo.bandwidth_hz * factor, servo.rate_limit_rad_s,
                             servo.position_min_rad, servo.position_max_rad)
    unknown = [k for k in values if k.startswith("servo_bandwidth_scale.")
               and k.partition(".")[2] not in bank.servos]
    if unknown:
        raise InputError(f"dispersions.{unknown[0]}: {plant.aircraft} has no servo "
                         f"{unknown[0].partition('.')[2]!r}; its servos: {', '.join(bank.servos)}")
    return ServoBank(servos)


class _Plants:
    """The plants of one chunk: the aircraft as built, or generated from a dispersed description."""

    def __init__(self, spec: CampaignSpec):
        self.spec = spec
        self.plants: dict = {}
        self.folders: dict[int, Path] = {}      # id(plant) -> its generated JSBSim root

    def get(self, case: Case):
        from ..fdm import open_plant
        aircraft = case.parameters.get("aircraft", self.spec.aircraft)
        airframe = _stage_values(case, "airframe")
        key = (aircraft, tuple(sorted(airframe.items())))
        if key in self.plants:
            return self.plants[key]
        if not airframe:
            plant = open_plant(aircraft, self.spec.root, self.spec.planet)
        else:
            plant = self._dispersed(aircraft, airframe)
        if len(self.plants) >= 4:      # a grid of airframes: keep a few, not all
            evicted = self.plants.pop(next(iter(self.plants)))
            folder = self.folders.pop(id(evicted), None)
            if folder is not None:
                shutil.rmtree(folder, ignore_errors=True)
        self.plants[key] = plant
        return plant

    def _dispersed(self, aircraft: str, airframe: Mapping[str, float]):
        from ..describe import builtin_names, load_builtin
        from ..fdm import open_plant
        from ..generate.build import generate_tree
        if self.spec.root is not None or aircraft not in builtin_names():
            raise InputError(f"dispersions: airframe parameters ({', '.join(airframe)}) need a built-in "
                             f"aircraft described by uavtools (one of {', '.join(builtin_names())}), "
                             f"not {aircraft!r} in {self.spec.root or 'the project root'}")
        description = dispersed_description(load_builtin(aircraft), airframe)
        folder = Path(tempfile.mkdtemp(prefix="uavtools-airframe-"))
        try:
            for relative, content in generate_tree([description]).items():
                path = folder / relative
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(content)
            plant = open_plant(aircraft, folder, self.spec.planet)
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
        self.folders[id(plant)] = folder
        return plant

    def close(self) -> None:
        self.plants.clear()
        for folder in self.folders.values():
            shutil.rmtree(folder, ignore_errors=True)
        self.folders.clear()


def _trim_record(result) -> dict:
    out = {k: float(result.state[k]) for k in _TRIM_STATE if k in result.state}
    out.update({f"input.{k}": float(v) for k, v in result.inputs.items()})
    out["max_residual"] = float(result.max_residual)
    return out


def _modes(models) -> dict:
    from ..simulation.workflows import DECOUPLED_MODELS
    out: dict[str, float] = {}
    for m in models.modes():
        if m.model not in DECOUPLED_MODELS or m.name in ("altitude", "heading"):
            continue
        base = f"{m.model}.{m.name}"
        k, name = 2, base
        while f"{name}.real" in out:
            name, k = f"{base}{k}", k + 1
        out.update({f"{name}.real": m.real, f"{name}.imag": m.imag, f"{name}.wn": m.wn,
                    f"{name}.zeta": m.zeta})
    return out


def _flight_metrics(log) -> dict:
    out: dict[str, float] = {"frames": len(log)}
    for k in _PEAKS:
        x = np.asarray(log[k])
        if len(x):
            out[f"max_abs_{k}"] = float(np.max(np.abs(x)))
    if len(log):
        out["min_h"] = float(np.min(log["h"]))
        out["peak_alpha"] = float(np.max(log["alpha"]))
    return out


def check_case(spec: CampaignSpec, case: Case) -> None:
    """Check what can be checked of ``case`` without flying it (the airframe dispersions against
    the aircraft's description), so that a misnamed coefficient fails before the campaign starts.

    Parameters
    ----------
    spec : CampaignSpec
    case : Case

    Raises
    ------
    InputError
    """
    airframe = _stage_values(case, "airframe")
    if airframe:
        from ..describe import builtin_names, load_builtin
        aircraft = case.parameters.get("aircraft", spec.aircraft)
        if spec.root is None and aircraft in builtin_names():
            dispersed_description(load_builtin(aircraft), airframe)


def _fly(spec: CampaignSpec, case: Case, plant, result, folder: Optional[Path]) -> tuple[str, str, dict, Optional[str]]:
    from ..simulation import Doublet, simulate
    base = spec.case
    env = case_environment(base.get("environment", {}), _stage_values(case, "environment"))
    sensors = _sensors(plant, _stage_values(case, "sensors")) if base["sensors"] or spec.kind == "sil" else None
    servos = (_servos(plant, _stage_values(case, "servos"))
              if base["actuators"] and plant.registry.surfaces else None)
    seed = int(case.parameters["seed"])
    common = dict(trim=result, plant=plant, env=env, duration=base["duration_s"], seed=seed,
                  sensors=sensors, actuators=servos, frame_rate=base["frame_rate_hz"])
    metrics: dict[str, float] = {}
    if spec.kind == "sil":
        from ..control.metrics import tracking_metrics
        from ..control.references import umn_phi_steps
        from ..control.sil import controller_from
        from ..simulation.controller import SIL_REFERENCES
        from ..simulation.signals import sample
        references = umn_phi_steps()
        log = simulate(**common, controller=controller_from(base["controller"], allow_code=spec.allow_code),
                       references=references)
        table = sample(references, log.time, SIL_REFERENCES)
        values = {n: table[:, i] for i, n in enumerate(SIL_REFERENCES)}
        for loop, m in tracking_metrics(log, values, result.state).items():
            metrics[f"{loop}.rms_error"] = m["rms_error"]
            metrics[f"{loop}.max_error"] = m["max_error"]
            for key, value in (m["step"] or {}).items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    metrics[f"{loop}.{key}"] = value
    else:
        d = base.get("doublet")
        signal = None
        if d is not None:
            if d["input"] not in plant.inputs:
                raise InputError(f"case.doublet.input: {d['input']!r} is not an input of {plant.aircraft}; "
                                 f"its inputs: {', '.join(plant.input_names)}")
            signal = Doublet(d["input"], d["start_s"], d["duration_s"], d["amplitude"])
        log = simulate(**common, inputs=signal)
    metrics.update(_flight_metrics(log))
    log_path = None
    if base.get("keep_logs") and folder is not None:
        path = folder / "logs" / f"{case.case_id}.npz"
        path.parent.mkdir(parents=True, exist_ok=True)
        log.save_npz(path)
        log_path = str(path.relative_to(folder))
    status = "ok" if log.status == "completed" else "diverged"
    return status, "" if status == "ok" else log.message, metrics, log_path


def run_case(spec: CampaignSpec, case: Case, plants: _Plants, folder: Optional[Path] = None) -> dict:
    """Run one case and return its record (a failure is recorded with its reason, never raised).

    Parameters
    ----------
    spec : CampaignSpec
    case : Case
    plants : _Plants
        The chunk's plants (opened on first use).
    folder : pathlib.Path, optional
        The results folder (for the case's log, ``case.keep_logs``).

    Returns
    -------
    dict
        ``case_id index chunk status reason parameters trim modes metrics log_path wall_time_s``;
        ``status`` is ``ok``, ``no_trim``, ``diverged``, ``failed`` (uavtools refused an input of
        the case) or ``error`` (anything else, with its traceback's last line).
    """
    from ..linearization import linearize
    from ..trimming import TrimError, trim
    started = time.perf_counter()
    record: dict[str, Any] = {"case_id": case.case_id, "index": case.index, "chunk": case.chunk,
                              "status": "ok", "reason": "", "parameters": dict(case.parameters),
                              "trim": {}, "modes": {}, "metrics": {}, "log_path": None}
    try:
        plant = plants.get(case)
        target = {**spec.case.get("target", {}),
                  **{k.partition(".")[2]: v for k, v in _stage_values(case, "target").items()}}
        result = trim(plant, target)
        record["trim"] = _trim_record(result)
        if spec.kind == "linearize":
            record["modes"] = _modes(linearize(result, plant=plant))
        elif spec.kind in ("simulate", "sil"):
            status, reason, metrics, log_path = _fly(spec, case, plant, result, folder)
            record.update(status=status, reason=reason, metrics=metrics, log_path=log_path)
    except TrimError as exc:
        record.update(status="no_trim", reason=str(exc))
        record["trim"] = _trim_record(exc.best)
    except UavtoolsError as exc:
        record.update(status="failed", reason=str(exc))
    except Exception as exc:       # a bug or a controller's own error: recorded, the others go on
        last = traceback.format_exception_only(type(exc), exc)[-1].strip()
        record.update(status="error", reason=last)
    record["wall_time_s"] = time.perf_counter() - started
    return record


def run_chunk(spec: CampaignSpec, cases: Sequence[Case], folder: Optional[str] = None,
              recorded: Sequence[str] = ()) -> list[dict]:
    """Run the cases of one chunk in order on freshly opened plants.

    Parameters
    ----------
    spec : CampaignSpec
    cases : sequence of Case
        The chunk's cases, in index order (from its first; ``recorded`` ones are run again only when
        a later case needs the plant's history, and not written again).
    folder : str, optional
        The campaign's results folder: each case's record is written there atomically as it
        finishes (where the folder is reachable from this process).
    recorded : sequence of str
        Ids of cases already recorded.

    Returns
    -------
    list of dict
        The records of the cases not in ``recorded``.
    """
    from .store import write_record
    done = set(recorded)
    todo = [c for c in cases if c.case_id not in done]
    if not todo:
        return []
    last = max(c.index for c in todo)
    path = Path(folder) if folder is not None else None
    writable = path is not None and path.is_dir() and os.access(path, os.W_OK)
    plants = _Plants(spec)
    records = []
    try:
        for case in cases:
            if case.index > last:
                break
            record = run_case(spec, case, plants, path if writable else None)
            if case.case_id in done:
                continue
            if writable:
                write_record(path, record)
            records.append(record)
    finally:
        plants.close()
    return records

