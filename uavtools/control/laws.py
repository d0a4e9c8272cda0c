"""The UMN flight-control laws in Python: baseline attitude, heading/altitude/airspeed, LQR attitude.

Each follows the controller protocol (:mod:`uavtools.simulation.controller`): commands are
perturbations of the trim, references are perturbations of the trim (``phi_cmd``, ``theta_cmd``,
``psi_cmd``, ``h_cmd``, ``ias_cmd``), sensors are the UMN SIL values. The same laws are written in C
(``control/flightcode/*.c``); :class:`uavtools.control.clib.FlightCode` runs those, and the two agree
to the last bit.

* :class:`Baseline` (UMN ``baseline_control``): pitch ``de = kp e + ki I - kd q`` with ``e =
  theta_cmd - (theta - theta_trim)``, roll ``da = kp e + ki I - kd p`` (``l_aileron = -da``,
  ``r_aileron = +da``), rudder from the washout ``k_YD s/(s + a_YD)`` of ``r``; outputs limited to
  +-25 deg about trim with the conditional anti-windup; throttle and flaps held at trim. UMN's C
  flight code took theta_trim as a fixed 5 deg; here it is the trim's pitch, so that a zero
  reference holds the trim.
* :class:`Heading` (UMN ``heading_gains``): ``phi_cmd = kp_HT wrap(psi_trim + psi_cmd - psi)``
  limited to +-45 deg; ``theta_cmd`` = PI of the altitude error (filtered altitude), limited to
  +-20 deg; throttle = PI of the airspeed error (filtered airspeed), within the throttle's range;
  the filters ``2/(s + 2)``; the attitude loops of :class:`Baseline` inside.
* :class:`Lqr` (UMN ``lqr_gains``): ``de = K_pitch [theta_cmd - dtheta, q, int(dtheta -
  theta_cmd)]``, ``[da, dr] = K_roll [phi_cmd - dphi, p, r, int(dphi - phi_cmd)]``. The gains'
  state vector is not recorded with them; this sign convention is the only one of the four (error
  and integral each of either sign) for which the closed loop of the linearized Ultra Stick is
  stable, and it matches the baseline gains' signs (``K_pitch[0] = -0.24`` against ``kp_PT = -0.9``,
  ``K_pitch[1] = +0.079`` against ``-kp_PD = +0.08``).
"""

from __future__ import annotations

from typing import Mapping, Optional, Sequence

from ..errors import InputError
from .blocks import LowPass, PILoop, Washout, clip, wrap_angle
from .gains import default_gains

__all__ = ["Baseline", "Heading", "Lqr", "LAWS"]


def _need(config, names: Sequence[str], law: str) -> None:
    missing = [n for n in names if n not in config.input_names]
    if missing:
        raise InputError(f"{config.aircraft} has no input {', '.join(missing)}; the "
                         f"UMN {law} law commands {', '.join(names)}", field=f"controller {law}")


class _Law:
    """Common set-up: the gains (given, or the aircraft's from ``gains.toml``) and the trim."""

    law = ""
    commands: tuple = ()

    def __init__(self, gains: Optional[Mapping[str, object]] = None):
        self.gains = dict(gains) if gains is not None else None
        self.name = self.law

    def _setup(self, config) -> dict:
        _need(config, self.commands, self.law)
        self.config = config
        self.dt = config.frame_period_s
        self.trim = config.trim_sensors
        return self.gains if self.gains is not None else default_gains(self.law, config.aircraft)


class Baseline(_Law):
    """The UMN baseline attitude controller (see the module notes).

    Parameters
    ----------
    gains : mapping, optional
        ``kp_PT ki_PT kp_PD kp_RT ki_RT kp_RD k_YD a_YD surface_limit``; default the aircraft's.

    Examples
    --------
    >>> from uavtools.control import Baseline
    >>> from uavtools.control.sil import run_sil
    >>> law = Baseline()
    >>> law.law, law.commands
    ('baseline', ('elevator', 'rudder', 'l_aileron', 'r_aileron'))
    >>> result = run_sil("UltraStick25e", law, references={"phi_cmd": 0.1}, duration=4.0)
    >>> print(f"{result.log.status}: bank {result.log['phi'][-1] - result.trim.state['phi']:.3f} rad")
    completed: bank 0.104 rad
    """

    law = "baseline"
    commands = ("elevator", "rudder", "l_aileron", "r_aileron")

    def reset(self, config) -> None:
        g = self._setup(config)
        self._attitude(g, config)

    def _attitude(self, g, config) -> None:
        limit, dt = g["surface_limit"], self.dt
        self.pitch = PILoop(g["kp_PT"], g["ki_PT"], g["kp_PD"], -limit, limit, dt)
        self.roll = PILoop(g["kp_RT"], g["ki_RT"], g["kp_RD"], -limit, limit, dt)
        self.yaw = Washout(g["k_YD"], g["a_YD"], dt, self.trim["r"])
        self.rudder_limit = limit

    def attitude(self, sensors, phi_cmd: float, theta_cmd: float) -> dict:
        """The inner loops: surface perturbations for attitude commands (perturbations of trim)."""
        e_theta = theta_cmd - (sensors["theta"] - self.trim["theta"])
        de = self.pitch.update(e_theta, sensors["q"])
        e_phi = phi_cmd - (sensors["phi"] - self.trim["phi"])
        da = self.roll.update(e_phi, sensors["p"])
        dr = clip(self.yaw.update(sensors["r"]), -self.rudder_limit, self.rudder_limit)
        return {"elevator": de, "rudder": dr, "l_aileron": -da, "r_aileron": da}

    def step(self, t, sensors, references) -> dict:
        return self.attitude(sensors, references["phi_cmd"], references["theta_cmd"])


class Heading(Baseline):
    """The UMN heading, altitude and airspeed loops around the baseline attitude loops.

    Parameters
    ----------
    gains : mapping, optional
        The baseline gains plus ``kp_VT ki_VT kp_AT ki_AT kp_HT phi_limit theta_limit
        filter_pole``; default the aircraft's.

    Examples
    --------
    >>> from uavtools.control import Heading
    >>> from uavtools.control.sil import run_sil
    >>> result = run_sil("UltraStick25e", Heading(), references={"h_cmd": 5.0}, duration=4.0)
    >>> result.log.status, result.controller
    ('completed', 'heading')
    """

    law = "heading"
    commands = ("throttle", "elevator", "rudder", "l_aileron", "r_aileron")

    def reset(self, config) -> None:
        g = self._setup(config)
        self._attitude(g, config)
        dt, trim = self.dt, self.trim
        low, high = config.input_ranges["throttle"]
        throttle = config.trim_inputs["throttle"]
        self.speed = PILoop(g["kp_VT"], g["ki_VT"], 0.0, low - throttle, high - throttle, dt)
        self.height = PILoop(g["kp_AT"], g["ki_AT"], 0.0, -g["theta_limit"], g["theta_limit"], dt)
        self.kp_heading, self.phi_limit = g["kp_HT"], g["phi_limit"]
        self.h_filter = LowPass(g["filter_pole"], dt, trim["h"])
        self.V_filter = LowPass(g["filter_pole"], dt, trim["ias"])

    def step(self, t, sensors, references) -> dict:
        trim = self.trim
        h = self.h_filter.update(sensors["h"])
        V = self.V_filter.update(sensors["ias"])
        e_psi = wrap_angle(trim["psi"] + references["psi_cmd"] - sensors["psi"])
        phi_cmd = clip(self.kp_heading * e_psi, -self.phi_limit, self.phi_limit)
        theta_cmd = self.height.update(trim["h"] + references["h_cmd"] - h)
        throttle = self.speed.update(trim["ias"] + references["ias_cmd"] - V)
        commands = self.attitude(sensors, phi_cmd, theta_cmd)
        commands["throttle"] = throttle
        return commands


class Lqr(_Law):
    """The UMN LQR attitude controller (see the module notes for its state vector).

    Parameters
    ----------
    gains : mapping, optional
        ``K_pitch`` (3), ``K_roll_aileron`` (4), ``K_roll_rudder`` (4), ``surface_limit``.

    Examples
    --------
    >>> from uavtools.control import Lqr, gains_for
    >>> gains = gains_for("lqr", "UltraStick25e")
    >>> Lqr(gains).law, len(gains["K_pitch"]), len(gains["K_roll_aileron"])
    ('lqr', 3, 4)
    """

    law = "lqr"
    commands = ("elevator", "rudder", "l_aileron", "r_aileron")

    def reset(self, config) -> None:
        g = self._setup(config)
        self.K_pitch, self.K_a, self.K_r = g["K_pitch"], g["K_roll_aileron"], g["K_roll_rudder"]
        self.limit = g["surface_limit"]
        self.I_theta = self.I_phi = 0.0

    def step(self, t, sensors, references) -> dict:
        trim, limit, dt = self.trim, self.limit, self.dt
        e_theta = references["theta_cmd"] - (sensors["theta"] - trim["theta"])
        K = self.K_pitch
        u = K[0] * e_theta + K[1] * sensors["q"] + K[2] * self.I_theta
        if not ((u > limit and K[2] * -e_theta > 0.0) or (u < -limit and K[2] * -e_theta < 0.0)):
            self.I_theta = self.I_theta - dt * e_theta
        de = clip(u, -limit, limit)
        e_phi = references["phi_cmd"] - (sensors["phi"] - trim["phi"])
        p, r = sensors["p"], sensors["r"]
        Ka, Kr = self.K_a, self.K_r
        ua = Ka[0] * e_phi + Ka[1] * p + Ka[2] * r + Ka[3] * self.I_phi
        ur = Kr[0] * e_phi + Kr[1] * p + Kr[2] * r + Kr[3] * self.I_phi
        if not ((ua > limit and Ka[3] * -e_phi > 0.0) or (ua < -limit and Ka[3] * -e_phi < 0.0)):
            self.I_phi = self.I_phi - dt * e_phi
        da, dr = clip(ua, -limit, limit), clip(ur, -limit, limit)
        return {"elevator": de, "rudder": dr, "l_aileron": -da, "r_aileron": da}


#: name -> Python law
LAWS = {"baseline": Baseline, "heading": Heading, "lqr": Lqr}
