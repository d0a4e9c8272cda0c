"""Mode tables: eigenvalue parameters (UMN ``eigpara``) and mode names from eigenvector content.

For an eigenvalue ``lambda = a + j b``: damped frequency ``|b|``, period ``2 pi / |b|``, natural
frequency ``wn = |lambda|``, damping ``zeta = -a / wn``; a real mode also has the time constant
``-1 / a`` (negative: the time to grow by e).

Names come from which states take part in each mode, never from the order of frequencies: the
participation factor of state k in mode i, ``|w_ik v_ki|`` normalised over k (``v`` the right and
``w`` the left eigenvectors), which does not depend on the states' units. Then:

* engine speed dominant -> ``motor``; height, heading or a horizontal position with more than 60 %
  of the participation (or with no dynamic group above 25 %) -> ``altitude``, ``heading``,
  ``north position``, ``east position`` (degenerate zero modes take distinct ones);
* longitudinal states (u w q theta) dominant: speed and pitch attitude (u, theta) over angle of
  attack and pitch rate (w, q) -> ``phugoid``, else ``short period``;
* lateral states (v p r phi) dominant: roll rate ahead of the others -> ``roll subsidence``;
  sideslip and yaw rate (v, r) over bank and roll rate -> ``Dutch roll``; else ``spiral``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Optional, Sequence

import numpy as np

__all__ = ["Mode", "eigpara", "identify_modes", "format_modes", "participation_factors"]

_LONGITUDINAL = ("u", "w", "q", "theta")
_LATERAL = ("v", "p", "r", "phi")
_SOLO = {"engine_speed": "motor", "Ze": "altitude", "psi": "heading", "Xe": "north position",
         "Ye": "east position"}
_KINEMATIC = ("Ze", "psi", "Xe", "Ye")
_ZERO_FREQUENCY = 1e-6
#: a kinematic state names a mode when its share exceeds this, or when no dynamic group reaches
#: _DYNAMIC_MINIMUM (slow aerodynamic modes couple with the height, e.g. the full model's spiral)
_KINEMATIC_ALONE = 0.6
_DYNAMIC_MINIMUM = 0.25


@dataclass(frozen=True)
class Mode:
    """One mode (a real eigenvalue, or one of a complex pair with imag > 0).

    Attributes
    ----------
    model : str
        The model it belongs to (``full``, ``longitudinal``, ...).
    name : str
    real, imag : float
        Eigenvalue, 1/s.
    wn : float
        Natural frequency, rad/s.
    zeta : float
        Damping ratio.
    wd : float
        Damped frequency, rad/s (0 for a real mode).
    period : float or None
        2 pi / wd, s (None for a real mode).
    time_constant : float or None
        -1 / real for a real mode, s (None for an oscillatory one or a zero eigenvalue).
    """

    model: str
    name: str
    real: float
    imag: float
    wn: float
    zeta: float
    wd: float
    period: Optional[float]
    time_constant: Optional[float]

    def as_dict(self) -> dict:
        return asdict(self)


def eigpara(eigenvalue: complex) -> tuple[float, Optional[float], float, float]:
    """UMN ``eigpara``: (damped frequency, period, natural frequency, damping ratio).

    Parameters
    ----------
    eigenvalue : complex
        An eigenvalue, 1/s (a real number is a real mode).

    Returns
    -------
    wd : float
        Damped frequency ``|imag|``, rad/s.
    period : float or None
        ``2 pi / wd``, s (None for a real mode).
    wn : float
        Natural frequency ``|eigenvalue|``, rad/s.
    zeta : float
        Damping ratio ``-real / wn`` (NaN for a zero eigenvalue).

    Examples
    --------
    >>> from uavtools.linearization import eigpara
    >>> wd, period, wn, zeta = eigpara(complex(-1.0, 2.0))
    >>> round(wd, 3), round(period, 3), round(wn, 4), round(zeta, 4)
    (2.0, 3.142, 2.2361, 0.4472)
    >>> eigpara(-0.5)
    (0.0, None, 0.5, 1.0)
    """
    a, b = float(np.real(eigenvalue)), float(np.imag(eigenvalue))
    wd = abs(b)
    wn = math.hypot(a, b)
    zeta = -a / wn if wn > 0 else float("nan")
    return wd, (2 * math.pi / wd if wd > 0 else None), wn, zeta


def identify_modes(A: np.ndarray, state_names: Sequence[str], model: str = "full",
                   imag_tolerance: float = 1e-9) -> list[Mode]:
    """Eigenvalues of ``A`` with their parameters and names (see the module notes).

    Parameters
    ----------
    A : numpy.ndarray
        State matrix.
    state_names : sequence of str
        Its states (UMN names).
    model : str
        Name of the model, carried into each :class:`Mode`.
    imag_tolerance : float
        Imaginary parts below this times ``|λ|`` (plus 1e-6 rad/s, a period of 72 days: round-off
        in a cluster of zero eigenvalues) count as real.

    Returns
    -------
    list of Mode
        Sorted by natural frequency.

    Examples
    --------
    >>> import numpy as np
    >>> from uavtools.linearization import identify_modes
    >>> A = np.array([[-0.02, 0.1, 0.0, -9.81], [-0.2, -2.0, 17.0, 0.0],
    ...               [0.0, -3.0, -4.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    >>> for mode in identify_modes(A, ["u", "w", "q", "theta"], model="longitudinal"):
    ...     print(f"{mode.name:<13} wn {mode.wn:.3f} rad/s  zeta {mode.zeta:.3f}")
    phugoid       wn 0.316 rad/s  zeta 0.018
    short period  wn 7.679 rad/s  zeta 0.391
    """
    names = list(state_names)
    eigenvalues, vectors = np.linalg.eig(np.asarray(A, dtype=float))
    participation = _participation(vectors)
    modes = []
    taken: set = set()
    for lam, share in zip(eigenvalues, participation):
        oscillatory = abs(lam.imag) > imag_tolerance * abs(lam) + _ZERO_FREQUENCY
        if oscillatory and lam.imag < 0:
            continue                                     # keep one of each conjugate pair
        name = _name(dict(zip(names, share)), taken)
        wd, period, wn, zeta = eigpara(lam if oscillatory else complex(lam.real, 0.0))
        time_constant = (-1.0 / lam.real) if (not oscillatory and lam.real != 0.0) else None
        modes.append(Mode(model, name, float(lam.real), float(lam.imag) if oscillatory else 0.0,
                          wn, zeta, wd, period, time_constant))
    modes.sort(key=lambda m: (m.wn, m.name))
    return modes


def participation_factors(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``A`` and the participation factors, row i = mode i, column k = state k."""
    eigenvalues, vectors = np.linalg.eig(np.asarray(A, dtype=float))
    return eigenvalues, _participation(vectors)


def _participation(vectors: np.ndarray) -> np.ndarray:
    try:
        left = np.linalg.inv(vectors)                   # rows: left eigenvectors
    except np.linalg.LinAlgError:
        left = np.linalg.pinv(vectors)
    share = np.abs(left * vectors.T)
    return share / np.maximum(share.sum(axis=1, keepdims=True), 1e-300)


#: FDC and AeroSim state names -> the UMN states they stand in for when a mode is named
_SYNONYMS = {"V": "u", "alpha": "w", "beta": "v", "H": "Ze", "xe": "Xe", "ye": "Ye", "h": "Ze",
             "Omega": "engine_speed"}


def _name(share: dict, taken: set) -> str:
    share = {_SYNONYMS.get(k, k): v for k, v in share.items()}
    dynamic = {"longitudinal": sum(share.get(n, 0.0) for n in _LONGITUDINAL),
               "lateral": sum(share.get(n, 0.0) for n in _LATERAL),
               "engine_speed": share.get("engine_speed", 0.0)}
    kinematic = {state: share.get(state, 0.0) for state in _KINEMATIC}
    best_kinematic = max(kinematic.values())
    winner = max(dynamic, key=dynamic.get)
    if best_kinematic > _KINEMATIC_ALONE or dynamic[winner] < _DYNAMIC_MINIMUM:
        # a zero-eigenvalue mode of position or heading; degenerate ones share these states, so
        # each takes the largest one not named yet
        for state in sorted(kinematic, key=kinematic.get, reverse=True):
            if _SOLO[state] not in taken or state == min(kinematic, key=kinematic.get):
                taken.add(_SOLO[state])
                return _SOLO[state]
    if winner == "engine_speed":
        return "motor"
    if winner == "longitudinal":
        slow = share.get("u", 0.0) + share.get("theta", 0.0)
        return "phugoid" if slow > share.get("w", 0.0) + share.get("q", 0.0) else "short period"
    p, r, v, phi = (share.get(n, 0.0) for n in ("p", "r", "v", "phi"))
    if p > max(r, v, phi):
        return "roll subsidence"
    return "Dutch roll" if v + r > p + phi else "spiral"


def format_modes(modes: Sequence[Mode]) -> str:
    """A table like MATLAB's ``damp``, with the mode names, period and time constant.

    Parameters
    ----------
    modes : sequence of Mode
        The modes (:func:`identify_modes`, :meth:`LinearModels.modes
        <uavtools.linearization.models.LinearModels.modes>`).

    Returns
    -------
    str
        A header line and one line per mode.

    Examples
    --------
    >>> import numpy as np
    >>> from uavtools.linearization import format_modes, identify_modes
    >>> A = np.array([[-0.02, 0.1, 0.0, -9.81], [-0.2, -2.0, 17.0, 0.0],
    ...               [0.0, -3.0, -4.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    >>> print(format_modes(identify_modes(A, ["u", "w", "q", "theta"], model="longitudinal")))
    model         mode                               eigenvalue    damping   wn rad/s   period s        T s
    longitudinal  phugoid              -5.5981e-03 +3.1588e-01j     0.0177     0.3159      19.89          -
    longitudinal  short period         -3.0044e+00 +7.0673e+00j     0.3912     7.6794     0.8891          -
    """
    lines = [f"{'model':<14}{'mode':<17}{'eigenvalue':>28}{'damping':>11}{'wn rad/s':>11}"
             f"{'period s':>11}{'T s':>11}"]
    for m in modes:
        eig = f"{m.real:+.4e}" + (f" {m.imag:+.4e}j" if m.imag else "")
        period = f"{m.period:.4g}" if m.period else "-"
        tau = f"{m.time_constant:.4g}" if m.time_constant is not None else "-"
        lines.append(f"{m.model:<14}{m.name:<17}{eig:>28}{m.zeta:>11.4f}{m.wn:>11.4f}"
                     f"{period:>11}{tau:>11}")
    return "\n".join(lines)
