"""Reference commands for a controller in the loop: perturbations of the trim on the UMN reference
names (:data:`~uavtools.simulation.controller.SIL_REFERENCES`), built from the input signals of
:mod:`uavtools.simulation.signals`.

* :func:`umn_phi_steps`: UMN ``control_input.mdl``: phi_cmd +5 deg at 1 s, -10 deg at 5 s,
  +5 deg at 9 s (+5 deg on [1, 5) s, -5 deg on [5, 9) s, 0 after);
* :func:`doublet_phi_theta`: the flight-code ``doublet_phi_theta.c`` pattern: a 25 deg phi doublet
  from 3 s lasting 6 s, then an 8 deg theta doublet from 14 s lasting 6 s;
* :func:`parse_reference`: the command-line form, ``NAME=step:AMPLITUDE@START`` or
  ``NAME=doublet:AMPLITUDE@START:DURATION`` (``NAME`` with or without ``_cmd``; amplitudes with a unit
  of the reference, e.g. ``phi=step:10deg@1``, ``h=step:10m@2``, ``ias=step:2m/s@5``), or a preset
  name (``umn-phi-steps``, ``doublet-phi-theta``).
"""

from __future__ import annotations

import math
from typing import Optional

from ..errors import InputError
from ..quantities import parse_quantity
from ..simulation.controller import SIL_REFERENCES
from ..simulation.signals import Doublet, Signal, Step, Sum

__all__ = ["umn_phi_steps", "doublet_phi_theta", "parse_reference", "PRESETS", "REFERENCE_UNITS"]

_DEG = math.pi / 180.0
#: SI unit of each reference command
REFERENCE_UNITS = {"phi_cmd": "rad", "theta_cmd": "rad", "psi_cmd": "rad", "p_cmd": "rad/s",
                   "q_cmd": "rad/s", "r_cmd": "rad/s", "ias_cmd": "m/s", "h_cmd": "m",
                   "gndtrk_cmd": "rad", "aoa_cmd": "rad", "aos_cmd": "rad", "gamma_cmd": "rad"}


def umn_phi_steps() -> Signal:
    """UMN ``control_input.mdl``: the sum of phi steps +5 deg at 1 s, -10 deg at 5 s, +5 deg at 9 s."""
    return Sum((Step("phi_cmd", 1.0, 5 * _DEG), Step("phi_cmd", 5.0, -10 * _DEG),
                Step("phi_cmd", 9.0, 5 * _DEG)))


def doublet_phi_theta() -> Signal:
    """UMN flight code ``doublet_phi_theta.c``: phi doublet 25 deg at 3 s for 6 s, theta doublet
    8 deg at 14 s for 6 s."""
    return Sum((Doublet("phi_cmd", 3.0, 6.0, 25 * _DEG), Doublet("theta_cmd", 14.0, 6.0, 8 * _DEG)))


#: preset name -> its reference signal
PRESETS = {"umn-phi-steps": umn_phi_steps, "doublet-phi-theta": doublet_phi_theta}


def parse_reference(text: str) -> Signal:
    """A reference signal from its command-line form (see the module notes).

    Parameters
    ----------
    text : str
        ``NAME=step:AMPLITUDE@START``, ``NAME=doublet:AMPLITUDE@START:DURATION`` or a preset name.

    Returns
    -------
    Signal

    Raises
    ------
    InputError
        Naming the part that is wrong and the accepted forms.
    """
    text = text.strip()
    if text in PRESETS:
        return PRESETS[text]()
    forms = (f"give NAME=step:AMPLITUDE@START, NAME=doublet:AMPLITUDE@START:DURATION or a preset "
             f"({', '.join(PRESETS)}); NAME one of {', '.join(n[:-4] for n in SIL_REFERENCES)}")
    name, sep, rest = text.partition("=")
    kind, sep2, spec = rest.partition(":")
    if not (sep and sep2):
        raise InputError(f"{text!r}: {forms}", field="--reference")
    name = name.strip()
    name = name if name.endswith("_cmd") else f"{name}_cmd"
    if name not in SIL_REFERENCES:
        raise InputError(f"{text!r}: no reference {name!r}; {forms}", field="--reference")
    amplitude_text, at, timing = spec.partition("@")
    if not at:
        raise InputError(f"{text!r}: missing @START; {forms}", field="--reference")
    amplitude = parse_quantity(amplitude_text, REFERENCE_UNITS[name], f"--reference {name}")
    times = timing.split(":")
    start = parse_quantity(times[0], "s", f"--reference {name} start")
    if kind == "step" and len(times) == 1:
        return Step(name, start, amplitude)
    if kind == "doublet" and len(times) == 2:
        return Doublet(name, start, parse_quantity(times[1], "s", f"--reference {name} duration"),
                       amplitude)
    raise InputError(f"{text!r}: {forms}", field="--reference")


def combine(signals) -> Optional[Signal]:
    """The sum of several reference signals (None for none)."""
    signals = list(signals)
    if not signals:
        return None
    return signals[0] if len(signals) == 1 else Sum(tuple(signals))
