"""Case kind ``linearize``: the trim, then the linear models there and the modes of the decoupled
longitudinal and lateral models (``modes``: ``<model>.<mode>.<wn|zeta|real|imag>``)."""

from __future__ import annotations

from typing import Any, Mapping

from . import CaseKind, CaseOutcome, CaseRun

#: (column pattern, SI unit) of the modes: eigenvalue real part 1/s, imaginary part and natural
#: frequency rad/s, damping ratio 1
MODE_UNITS = (("mode.*.real", "1/s"), ("mode.*.imag", "rad/s"), ("mode.*.wn", "rad/s"),
              ("mode.*.zeta", "1"))


def modes_record(models) -> dict:
    """The record's ``modes`` of :class:`~uavtools.linearization.LinearModels`: every mode of the
    decoupled models but the altitude and heading integrators; a second mode of the same name is
    ``<name>2``."""
    from ...simulation.workflows import DECOUPLED_MODELS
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


def _load(raw: Mapping[str, Any]) -> dict:
    return {}


def _run(run: CaseRun) -> CaseOutcome:
    from ...linearization import linearize
    return CaseOutcome(modes=modes_record(linearize(run.trim, plant=run.plant)))


KIND = CaseKind(name="linearize", description="the trim, the linear models there and their modes",
                load=_load, run=_run, units=MODE_UNITS, order=1)
