"""What the flying case kinds (``simulate``, ``sil``) share: the ``[case]`` fields of a flight, the
environment, sensors and servos of a case from its dispersions, the flight metrics of a log and
the keeping of a case's log.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Mapping, Optional

import numpy as np

from ..errors import InputError
from ..state import UNITS
from .fields import boolean, positive, table
from .parameters import parameter

__all__ = ["stage_values", "load_flight_fields", "load_environment", "FLIGHT_FIELDS", "case_environment", "case_sensors",
           "case_servos", "flight_arguments", "flight_metrics", "flight_status", "FLIGHT_METRIC_UNITS",
           "keep_log", "PEAK_SIGNALS"]

#: the flight signals whose extremes every flying case records
PEAK_SIGNALS = ("alpha", "beta", "phi", "theta", "p", "q", "r", "V_s", "h")

#: the ``[case]`` fields every flying kind takes -> what each is
FLIGHT_FIELDS = {
    "duration_s": "the length of the run, s (default 20)",
    "frame_rate_hz": ("the frame rate, Hz (default 50, at most 1000; JSBSim steps at the smallest "
                      "whole multiple of it of at least 100 Hz)"),
    "keep_logs": "write every case's log to logs/<case id>.npz (default false)",
    "sensors": "fly the aircraft's sensor models (default true)",
    "actuators": "fly the aircraft's servos (default true)",
    "environment": "the environment parameters of every case (wind, gust, turbulence), SI",
}

#: (column pattern, SI unit) of :func:`flight_metrics` (first match wins)
FLIGHT_METRIC_UNITS = (("metric.frames", "1"), ("metric.min_h", "m"), ("metric.peak_alpha", "rad"),
                       *((f"metric.max_abs_{k}", UNITS[k]) for k in PEAK_SIGNALS))

_ENVIRONMENT_NAMES = ("wind_speed_mps wind_from_rad turbulence_wind20_mps turbulence_direction_rad "
                      "gust_u_mps gust_v_mps gust_w_mps gust_start_s gust_length_m")


def stage_values(case, stage: str) -> dict:
    """The dispersed parameters of ``case`` (a :class:`~uavtools.campaigns.spec.Case`) of one
    stage (:mod:`~uavtools.campaigns.parameters`)."""
    return {k: v for k, v in case.parameters.items() if parameter(k).stage == stage}


def load_flight_fields(raw: Mapping[str, Any]) -> dict:
    """The :data:`FLIGHT_FIELDS` of the ``[case]`` table ``raw``, checked (SI).

    Raises
    ------
    InputError
        Naming the field (``case.duration_s`` ...) and what it allows.
    """
    case: dict[str, Any] = {}
    case["duration_s"] = positive(raw.get("duration_s", 20.0), "case.duration_s", 3600.0, "s")
    case["frame_rate_hz"] = positive(raw.get("frame_rate_hz", 50.0), "case.frame_rate_hz", 1000.0, "Hz")
    if case["frame_rate_hz"] * case["duration_s"] < 1.0:
        raise InputError(f"{case['frame_rate_hz']:g} Hz gives no frame in the "
                         f"{case['duration_s']:g} s of case.duration_s", field="case.frame_rate_hz")
    case["keep_logs"] = boolean(raw.get("keep_logs", False), "case.keep_logs")
    for switch in ("sensors", "actuators"):
        case[switch] = boolean(raw.get(switch, True), f"case.{switch}")
    case["environment"] = load_environment(raw)
    return case


def load_environment(raw: Mapping[str, Any]) -> dict:
    """The ``environment`` table of the ``[case]`` table ``raw``, checked (SI): environment
    parameters only, each in its range."""
    environment = table(raw.get("environment", {}), "case.environment")
    for k, v in environment.items():
        p = parameter(k, f"case.environment.{k}")
        if p.stage != "environment":
            raise InputError(f"not an environment parameter; those are "
                             f"{_ENVIRONMENT_NAMES}", field=f"case.environment.{k}")
        environment[k] = p.check(v, f"case.environment.{k}")
    return environment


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


def case_sensors(plant, values: Mapping[str, float]):
    """The aircraft's :class:`~uavtools.sensors.SensorSuite` with the ``sensor_bias.<channel>``
    (added) and ``sensor_scale.<channel>`` (multiplied) dispersions ``values`` applied.

    Raises
    ------
    InputError
        For a channel the aircraft's sensors do not have.
    """
    from ..sensors import SensorSuite
    suite = SensorSuite.from_description(plant.interface) if plant.interface else SensorSuite()
    channels = dict(suite.channels)
    for name, value in values.items():
        family, _, channel = name.partition(".")
        if channel not in channels:
            raise InputError(f"{plant.aircraft} has no sensor channel {channel!r}; "
                             f"its channels: {', '.join(channels)}", field=f"dispersions.{name}")
        c = channels[channel]
        channels[channel] = (dataclasses.replace(c, bias=c.bias + value) if family == "sensor_bias"
                             else dataclasses.replace(c, scale_factor=c.scale_factor * value))
    return SensorSuite(channels, suite.noise_on)


def case_servos(plant, values: Mapping[str, float]):
    """The aircraft's :class:`~uavtools.actuators.ServoBank` with the ``servo_bandwidth_scale`` and
    ``servo_bandwidth_scale.<surface>`` dispersions ``values`` applied.

    Raises
    ------
    InputError
        For a surface the aircraft has no servo for.
    """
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
        raise InputError(f"{plant.aircraft} has no servo "
                         f"{unknown[0].partition('.')[2]!r}; its servos: {', '.join(bank.servos)}",
                         field=f"dispersions.{unknown[0]}")
    return ServoBank(servos)


def flight_arguments(run, sensors_always: bool = False) -> dict:
    """The keyword arguments of :func:`~uavtools.simulation.simulate` every flying kind passes:
    the trim, plant, environment, run length, seed, sensors, servos and frame rate of the case
    ``run`` (a :class:`~uavtools.campaigns.kinds.CaseRun`); sensors where ``case.sensors`` is on
    or ``sensors_always`` (a controller needs them)."""
    base, case, plant = run.spec.case, run.case, run.plant
    env = case_environment(base.get("environment", {}), stage_values(case, "environment"))
    sensors = case_sensors(plant, stage_values(case, "sensors")) if base["sensors"] or sensors_always else None
    servos = (case_servos(plant, stage_values(case, "servos"))
              if base["actuators"] and plant.registry.surfaces else None)
    return dict(trim=run.trim, plant=plant, env=env, duration=base["duration_s"],
                seed=int(case.parameters["seed"]), sensors=sensors, actuators=servos,
                frame_rate=base["frame_rate_hz"])


def flight_metrics(log) -> dict:
    """``frames``, ``max_abs_<signal>`` of :data:`PEAK_SIGNALS`, ``min_h`` and ``peak_alpha`` of a
    :class:`~uavtools.simulation.SimulationLog` (SI, units in :data:`FLIGHT_METRIC_UNITS`)."""
    out: dict[str, float] = {"frames": len(log)}
    for k in PEAK_SIGNALS:
        x = np.asarray(log[k])
        if len(x):
            out[f"max_abs_{k}"] = float(np.max(np.abs(x)))
    if len(log):
        out["min_h"] = float(np.min(log["h"]))
        out["peak_alpha"] = float(np.max(log["alpha"]))
    return out


def keep_log(run, log) -> Optional[str]:
    """Write ``log`` to ``logs/<case id>.npz`` in the results folder where ``case.keep_logs`` is on
    and the folder is reachable; its path relative to the folder, or None."""
    folder: Optional[Path] = run.folder
    if not run.spec.case.get("keep_logs") or folder is None:
        return None
    path = folder / "logs" / f"{run.case.case_id}.npz"
    path.parent.mkdir(parents=True, exist_ok=True)
    log.save_npz(path)
    return str(path.relative_to(folder))


def flight_status(log) -> tuple[str, str]:
    """(``ok`` or ``diverged``, the reason) of a flown log."""
    return ("ok", "") if log.status == "completed" else ("diverged", log.message)
