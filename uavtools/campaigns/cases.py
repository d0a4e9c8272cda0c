"""Running the cases of a campaign: one chunk at a time, on plants opened once for the chunk.

Chunks are for speed only: a chunk's cases (``campaign.chunk_size`` consecutive cases) share the
plants the chunk opens. What a case records does not depend on the cases before it on that plant
(every trim, linearization and run starts from :meth:`uavtools.fdm.plant.Plant.reset`, which
clears JSBSim's history), so the records are the same bits whatever the chunk size, the number of
workers or the order, and a resumed chunk runs only its missing cases.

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

from ..errors import InputError, UavtoolsError
from .flight import case_environment, stage_values
from .kinds import CaseRun, case_kind
from .spec import CampaignSpec, Case

__all__ = ["run_chunk", "dispersed_description", "case_environment", "check_case"]

#: the trim values every record keeps
TRIM_STATE = ("V_s", "alpha", "beta", "gamma", "phi", "theta", "h", "engine_speed")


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
            raise InputError(f"{description.name} has no aerodynamic coefficient "
                             f"{coefficient!r}; it has {', '.join(coefficients)}", field=f"dispersions.{name}")
        terms = coefficients[coefficient]
        if regressor and not any(t.regressor_text == regressor for t in terms):
            raise InputError(f"{coefficient} of {description.name} has no term with "
                             f"regressor {regressor!r}; its regressors: "
                             + ", ".join(repr(t.regressor_text) for t in terms), field=f"dispersions.{name}")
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


class _Plants:
    """The plants of one chunk: the aircraft as built, or generated from a dispersed description."""

    def __init__(self, spec: CampaignSpec):
        self.spec = spec
        self.plants: dict = {}
        self.folders: dict[int, Path] = {}      # id(plant) -> its generated JSBSim root

    def get(self, case: Case):
        from ..fdm import open_plant
        aircraft = case.parameters.get("aircraft", self.spec.aircraft)
        airframe = stage_values(case, "airframe")
        key = (aircraft, tuple(sorted(airframe.items())))
        if key in self.plants:
            return self.plants[key]
        if not airframe:
            plant = open_plant(aircraft, self.spec.root, self.spec.planet,
                               terrain_elevation_m=self.spec.terrain_elevation_m)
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
            raise InputError(f"airframe parameters ({', '.join(airframe)}) need a built-in "
                             f"aircraft described by uavtools (one of {', '.join(builtin_names())}), "
                             f"not {aircraft!r} in {self.spec.root or 'the project root'}", field="dispersions")
        description = dispersed_description(load_builtin(aircraft), airframe)
        folder = Path(tempfile.mkdtemp(prefix="uavtools-airframe-"))
        try:
            for relative, content in generate_tree([description]).items():
                path = folder / relative
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(content)
            plant = open_plant(aircraft, folder, self.spec.planet,
                               terrain_elevation_m=self.spec.terrain_elevation_m)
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
    out = {k: float(result.state[k]) for k in TRIM_STATE if k in result.state}
    out.update({f"input.{k}": float(v) for k, v in result.inputs.items()})
    out["max_residual"] = float(result.max_residual)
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
    airframe = stage_values(case, "airframe")
    if airframe:
        from ..describe import builtin_names, load_builtin
        aircraft = case.parameters.get("aircraft", spec.aircraft)
        if spec.root is None and aircraft in builtin_names():
            dispersed_description(load_builtin(aircraft), airframe)


def run_case(spec: CampaignSpec, case: Case, plants: _Plants, folder: Optional[Path] = None) -> dict:
    """Run one case and return its record (a failure is recorded with its reason, never raised).

    The case is trimmed (every kind starts from a trim), then its kind
    (:func:`uavtools.campaigns.kinds.case_kind`) runs it.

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
        ``case_id index chunk status reason parameters trim modes metrics log_path units
        wall_time_s``; ``status`` is ``ok``, ``no_trim``, ``diverged``, ``failed`` (uavtools refused
        an input of the case) or ``error`` (anything else, with its traceback's last line);
        ``units`` gives the unit of every ``trim.input.<name>`` column (the aircraft's inputs).
    """
    from ..trimming import TrimError, trim
    started = time.perf_counter()
    record: dict[str, Any] = {"case_id": case.case_id, "index": case.index, "chunk": case.chunk,
                              "status": "ok", "reason": "", "parameters": dict(case.parameters),
                              "trim": {}, "modes": {}, "metrics": {}, "log_path": None, "units": {}}
    try:
        kind = case_kind(spec.kind)
        plant = plants.get(case)
        record["units"] = {f"trim.input.{name}": c.unit for name, c in plant.inputs.items()}
        target = {**spec.case.get("target", {}),
                  **{k.partition(".")[2]: v for k, v in stage_values(case, "target").items()}}
        result = trim(plant, target)
        record["trim"] = _trim_record(result)
        outcome = kind.run(CaseRun(spec, case, plant, result, folder))
        record.update(status=outcome.status, reason=outcome.reason, modes=dict(outcome.modes),
                      metrics=dict(outcome.metrics), log_path=outcome.log_path)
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
    """Run the cases of one chunk that are not recorded yet, on plants opened once for the chunk.

    A case's record does not depend on what ran before it on the same plant (every trim,
    linearization and run starts from :meth:`uavtools.fdm.plant.Plant.reset`), so a resumed
    chunk runs only its missing cases and gives the records an uninterrupted run gives.

    Parameters
    ----------
    spec : CampaignSpec
    cases : sequence of Case
        The chunk's cases.
    folder : str, optional
        The campaign's results folder: each case's record is written there atomically as it
        finishes (where the folder is reachable from this process).
    recorded : sequence of str
        Ids of cases already recorded (skipped).

    Returns
    -------
    list of dict
        The records of the cases not in ``recorded``, in the order of ``cases``.
    """
    from .store import write_record
    done = set(recorded)
    todo = [c for c in cases if c.case_id not in done]
    if not todo:
        return []
    path = Path(folder) if folder is not None else None
    writable = path is not None and path.is_dir() and os.access(path, os.W_OK)
    plants = _Plants(spec)
    records = []
    try:
        for case in todo:
            record = run_case(spec, case, plants, path if writable else None)
            if writable:
                write_record(path, record)
            records.append(record)
    finally:
        plants.close()
    return records

