"""The linear models of one trim: full, longitudinal, short period, lateral-directional (UMN), or
full, symmetric and asymmetric (FDC).

The full model is in the aircraft's state set (:mod:`uavtools.state_sets`: ``umn`` or ``fdc``). The
reduced models are cut out of it by plain truncation, as UMN ``linearize_UAV`` does (``modred``
'Truncate': the other states are dropped, not residualised). UMN state set:

=================  ==================================  ==================  ==========================
model              states                              inputs (roles)      outputs
=================  ==================================  ==================  ==========================
``longitudinal``   u w q theta Ze engine_speed         pitch thrust        V_s alpha q theta h ax az
``short_period``   q w                                 pitch               alpha q az
``lateral``        v p r phi psi                       roll yaw            beta p r phi psi
=================  ==================================  ==================  ==========================

AeroSim state set (the models AeroSim's trim and linearization script prints; ``h = -Ze``,
``Omega`` the engine speed):

=================  ==================================  ==================  ==========================
``longitudinal``   u w q theta h Omega                 pitch thrust        V_s alpha q theta h ax az
``lateral``        v p r phi psi                       roll yaw            beta p r phi psi
=================  ==================================  ==================  ==========================

FDC state set (the FDC toolbox's sub-models of its ``LINMOD`` result):

=================  ==================================  ==================  ==========================
``symmetric``      V alpha q theta                     pitch thrust        V_s alpha q theta
``asymmetric``     beta p r phi                        roll yaw            beta p r phi
=================  ==================================  ==================  ==========================

The inputs are the aircraft's inputs of those roles (its registry; UMN: elevator, throttle, aileron,
rudder; FDC: deltae, pz, deltaa, deltar), those it has; a model exists if the aircraft has the input
of its first role. (``engine_speed`` only where the aircraft has one as a state.)
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Union

import control
import numpy as np

from .. import strict_json
from ..equality import fields_equal
from ..files import write_atomic, write_text_atomic
from ..state import UNITS
from ..state_sets import AEROSIM_UNITS, FDC_UNITS
from .modes import Mode, format_modes, identify_modes

__all__ = ["LinearModels", "REDUCED_MODELS", "TRANSFER_FUNCTIONS", "MAT_NAMES"]

#: state set -> reduced model -> (states, input roles, outputs)
MODEL_SETS = {
    "umn": {
        "longitudinal": (("u", "w", "q", "theta", "Ze", "engine_speed"), ("pitch", "thrust"),
                         ("V_s", "alpha", "q", "theta", "h", "ax", "az")),
        "short_period": (("q", "w"), ("pitch",), ("alpha", "q", "az")),
        "lateral": (("v", "p", "r", "phi", "psi"), ("roll", "yaw"), ("beta", "p", "r", "phi", "psi")),
    },
    "aerosim": {
        "longitudinal": (("u", "w", "q", "theta", "h", "Omega"), ("pitch", "thrust"),
                         ("V_s", "alpha", "q", "theta", "h", "ax", "az")),
        "lateral": (("v", "p", "r", "phi", "psi"), ("roll", "yaw"), ("beta", "p", "r", "phi", "psi")),
    },
    "fdc": {
        "symmetric": (("V", "alpha", "q", "theta"), ("pitch", "thrust"), ("V_s", "alpha", "q", "theta")),
        "asymmetric": (("beta", "p", "r", "phi"), ("roll", "yaw"), ("beta", "p", "r", "phi")),
    },
}
REDUCED_MODELS = MODEL_SETS["umn"]
#: transfer functions users ask for first: (model, output, input role); keyed "output/input name"
TRANSFER_FUNCTIONS = (
    ("longitudinal", "theta", "pitch"), ("longitudinal", "q", "pitch"),
    ("longitudinal", "alpha", "pitch"), ("longitudinal", "h", "pitch"), ("longitudinal", "az", "pitch"),
    ("longitudinal", "V_s", "thrust"), ("lateral", "phi", "roll"), ("lateral", "p", "roll"),
    ("lateral", "beta", "roll"), ("lateral", "beta", "yaw"), ("lateral", "r", "yaw"),
    ("lateral", "psi", "yaw"),
    ("symmetric", "theta", "pitch"), ("symmetric", "q", "pitch"), ("symmetric", "alpha", "pitch"),
    ("symmetric", "V_s", "thrust"), ("asymmetric", "phi", "roll"), ("asymmetric", "p", "roll"),
    ("asymmetric", "beta", "yaw"), ("asymmetric", "r", "yaw"),
)
#: names of the models in the MATLAB workspace (UMN's, and the FDC sub-models')
MAT_NAMES = {"full": "linmodel", "longitudinal": "longmod", "short_period": "spmod", "lateral": "latmod",
             "symmetric": "symmod", "asymmetric": "asymmod"}


@dataclass(eq=False)
class LinearModels:
    """Linear models about a trim, as python-control ``StateSpace`` objects with named signals.

    Two are equal when their trims are equal and every model has the same matrices and signal
    names, with the same step, units and roles (the wall time does not take part).

    Attributes
    ----------
    trim : TrimResult
        The operating point.
    full, longitudinal, short_period, lateral, symmetric, asymmetric : control.StateSpace
        The models of the state set (None where absent: the other set's, or a model whose inputs
        the aircraft lacks).
    state_set : str
        ``umn`` or ``fdc``.
    units : dict
        Unit of every state, input and output name.
    roles : dict
        Role -> input name of the aircraft (its registry), for the reduced models and transfer
        functions.
    relative_step : float
        The finite-difference step used.
    wall_time_s : float
        Time the linearization took (without the trim).

    Examples
    --------
    >>> import uavtools as ut
    >>> models = ut.linearize(ut.trim("UltraStick25e", ut.straight_and_level(17.0)))
    >>> for mode in models.modes():
    ...     if mode.model == "longitudinal" and mode.name in ("phugoid", "short period"):
    ...         print(f"{mode.name:<13} wn {mode.wn:6.3f} rad/s  zeta {mode.zeta:5.3f}")
    phugoid       wn  0.660 rad/s  zeta 0.241
    short period  wn 15.411 rad/s  zeta 0.759
    >>> transfer = models.transfer_functions()
    >>> sorted(transfer)[:4]
    ['V_s/throttle', 'alpha/elevator', 'az/elevator', 'beta/aileron']
    >>> sorted(round(float(abs(p)), 2) for p in transfer["q/elevator"].poles())
    [0.0, 0.66, 0.66, 6.16, 15.41, 15.41]
    """

    trim: object
    by_name: dict
    units: dict
    relative_step: float
    wall_time_s: float = 0.0
    roles: dict = field(default_factory=dict)
    state_set: str = "umn"
    _modes: Optional[list] = field(default=None, repr=False)

    def __eq__(self, other) -> bool:
        if not isinstance(other, LinearModels):
            return NotImplemented
        return fields_equal(self, other, ("trim", "by_name", "units", "relative_step", "roles",
                                          "state_set"))

    __hash__ = None

    # ---------------------------------------------------------------------------------------------
    def __getstate__(self):
        # python-control's StateSpace does not pickle (it holds a local lambda): send the matrices
        # and the signal names, and rebuild the models on the other side
        state = dict(self.__dict__)
        state["by_name"] = {name: {
            "A": np.asarray(model.A), "B": np.asarray(model.B), "C": np.asarray(model.C),
            "D": np.asarray(model.D), "states": _names(model, "state"),
            "inputs": _names(model, "input"), "outputs": _names(model, "output")}
            for name, model in self.by_name.items()}
        return state

    def __setstate__(self, state):
        state["by_name"] = {name: control.ss(m["A"], m["B"], m["C"], m["D"], states=m["states"],
                                             inputs=m["inputs"], outputs=m["outputs"], name=name)
                            for name, m in state["by_name"].items()}
        self.__dict__.update(state)

    @classmethod
    def from_full(cls, trim, A, B, C, D, state_names, input_names, output_names, *,
                  relative_step: float, wall_time_s: float = 0.0,
                  input_units: Optional[Mapping[str, str]] = None, registry=None,
                  state_set: str = "umn") -> "LinearModels":
        full = control.ss(A, B, C, D, states=list(state_names), inputs=list(input_names),
                          outputs=list(output_names), name="full")
        roles = {spec.role: spec.name for spec in (registry or ()) if spec.role}
        by_name = {"full": full}
        for name, (states, model_roles, outputs) in MODEL_SETS[state_set].items():
            chosen = [roles[r] for r in model_roles if r in roles and roles[r] in input_names]
            present = model_roles[0] in roles and roles[model_roles[0]] in input_names
            model = _truncate(full, name, states, chosen, outputs) if present else None
            if model is not None:
                by_name[name] = model
        units = {n: UNITS.get(n, FDC_UNITS.get(n, AEROSIM_UNITS.get(n, "")))
                 for n in list(state_names) + list(output_names)}
        units.update({n: (input_units or {}).get(n, UNITS.get(n, "")) for n in input_names})
        return cls(trim, by_name, units, relative_step, wall_time_s, roles, state_set)

    @property
    def models(self) -> dict:
        """The models that exist, by name (``full`` and the reduced models of the state set)."""
        return dict(self.by_name)

    full = property(lambda self: self.by_name["full"], doc="The full model.")
    longitudinal = property(lambda self: self.by_name.get("longitudinal"))
    short_period = property(lambda self: self.by_name.get("short_period"))
    lateral = property(lambda self: self.by_name.get("lateral"))
    symmetric = property(lambda self: self.by_name.get("symmetric"))
    asymmetric = property(lambda self: self.by_name.get("asymmetric"))

    def modes(self) -> list[Mode]:
        """The mode table of every model (see :mod:`uavtools.linearization.modes`)."""
        if self._modes is None:
            table = []
            for name, model in self.models.items():
                table += identify_modes(model.A, _names(model, "state"), model=name)
            self._modes = table
        return list(self._modes)

    def transfer_functions(self) -> dict[str, control.TransferFunction]:
        """The usual SISO transfer functions from the reduced models, keyed ``"output/input"``."""
        out = {}
        for model_name, output, role in TRANSFER_FUNCTIONS:
            model = self.models.get(model_name)
            input_ = self.roles.get(role)
            if model is None or input_ not in _names(model, "input"):
                continue
            key = f"{output}/{input_}"
            siso = model[_names(model, "output").index(output), _names(model, "input").index(input_)]
            tf = control.ss2tf(siso)
            tf.name = key
            out[key] = tf
        return out

    # ---------------------------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """The JSON object of ``uavtools linearize --json``."""
        models = {}
        for name, model in self.models.items():
            models[name] = {"states": _names(model, "state"), "inputs": _names(model, "input"),
                            "outputs": _names(model, "output"), "A": np.asarray(model.A).tolist(),
                            "B": np.asarray(model.B).tolist(), "C": np.asarray(model.C).tolist(),
                            "D": np.asarray(model.D).tolist()}
        return {"trim": self.trim.to_dict(), "models": models,
                "modes": [_finite(m.as_dict()) for m in self.modes()], "units": dict(self.units),
                "relative_step": self.relative_step, "wall_time_s": self.wall_time_s}

    def to_json(self, **kwargs) -> str:
        return strict_json.dumps(self.to_dict(), **kwargs)

    def save_json(self, path: Union[str, Path]) -> None:
        """Write :meth:`to_json` to a file atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        write_text_atomic(path, self.to_json(indent=1) + "\n")

    def save_mat(self, path: Union[str, Path]) -> None:
        """Write ``linmodel``, ``longmod``, ``spmod``, ``latmod`` (and ``TrimCondition``) to a .mat file.

        Each model is a struct with ``A B C D`` and the cell arrays ``StateName``, ``InputName``,
        ``OutputName`` (the MATLAB ``ss`` property names UMN scripts use) plus ``StateUnit``,
        ``InputUnit``, ``OutputUnit``. Written atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            File to write.
        """
        from scipy.io import savemat
        content = {"TrimCondition": self.trim.to_trim_condition()}
        for name, model in self.models.items():
            entry = {"A": np.asarray(model.A), "B": np.asarray(model.B), "C": np.asarray(model.C),
                     "D": np.asarray(model.D)}
            for kind, key in (("state", "State"), ("input", "Input"), ("output", "Output")):
                names = _names(model, kind)
                entry[f"{key}Name"] = np.array(names, dtype=object).reshape(-1, 1)
                entry[f"{key}Unit"] = np.array([self.units.get(n, "") for n in names],
                                               dtype=object).reshape(-1, 1)
            content[MAT_NAMES[name]] = entry
        buffer = io.BytesIO()
        savemat(buffer, content, oned_as="column")
        write_atomic(path, buffer.getvalue())

    def format(self) -> str:
        """Readable summary: the models' sizes and the mode table."""
        lines = [f"linear models of {self.trim.aircraft} at V_s {self.trim.state['V_s']:.4g} m/s, "
                 f"gamma {math.degrees(self.trim.state['gamma']):.3g} deg "
                 f"(relative step {self.relative_step:g}, {self.wall_time_s * 1e3:.1f} ms)"]
        for name, model in self.models.items():
            lines.append(f"  {name:<13} states {', '.join(_names(model, 'state'))}; inputs "
                         f"{', '.join(_names(model, 'input'))}")
        lines += ["", format_modes(self.modes())]
        return "\n".join(lines)


def _names(model: control.StateSpace, kind: str) -> list[str]:
    return list(getattr(model, f"{kind}_labels"))


def _truncate(full: control.StateSpace, name: str, states, inputs, outputs) -> Optional[control.StateSpace]:
    all_states, all_inputs, all_outputs = (_names(full, k) for k in ("state", "input", "output"))
    states = [s for s in states if s in all_states]
    if not all(i in all_inputs for i in inputs):
        return None
    si = [all_states.index(s) for s in states]
    ii = [all_inputs.index(i) for i in inputs]
    oi = [all_outputs.index(o) for o in outputs]
    A, B, C, D = (np.asarray(m) for m in (full.A, full.B, full.C, full.D))
    return control.ss(A[np.ix_(si, si)], B[np.ix_(si, ii)], C[np.ix_(oi, si)], D[np.ix_(oi, ii)],
                      states=states, inputs=list(inputs), outputs=list(outputs), name=name)


def _finite(d: dict) -> dict:
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}
