"""An autopilot with the classic modes, as a controller of the SIL protocol
(:mod:`uavtools.simulation.controller`): attitude hold, altitude hold and select, heading hold and
select, VOR radial tracking and the ILS approach (localizer and glide slope, each armed, then
captured), with the airspeed held by the thrust.

The loops are those of :mod:`uavtools.control.autopilot_design`, with its gains (designed on the
aircraft's linear model; ``describe/data/autopilot/gains.toml``) and the limits of its design
specification. Every command is a perturbation of the trim into the aircraft's role inputs
(``pitch``, ``roll``, ``yaw``, ``thrust``), so that it flies any aircraft whose registry names them.

Longitudinal, outer to inner (``Δ`` a perturbation of the trim)::

    hdot_ref   = a/(s + a) k_h (h_ref - h)               altitude hold and select, within +-vs_max
               = a/(s + a) (-V_g tan(gamma_gs) - k_gs d)  glide slope captured (d: m above the path)
                                                          (changing at most vertical_acceleration_max)
    Δtheta_ref = PI_vs (hdot_ref - hdot)                  within +-pitch_max     (hdot = -v_down, GPS)
    Δpitch     = PI_theta (theta_ref - theta) - k_q q     within +-surface_max
    Δthrust    = PI_V (V_ref - V)                         within the input's range

Lateral::

    chi_ref    = course + PI_y (0 - y)                    localizer or VOR captured (y: m right of
                                                          the course line), within +-intercept_max
    phi_ref    = k_psi wrap(psi_ref - psi)                heading hold and select, or on the ground
                                                          track chi = atan2(v_east, v_north) when
                                                          tracking; within +-bank_max, moving at
                                                          most bank_rate_max
    Δroll      = PI_phi (phi_ref - phi) - k_p p           within +-surface_max
    Δyaw       = -k_r s/(s + a) r + PI_beta (beta_trim - beta)   the yaw damper (washout) and the
                                                          sideslip held at the trim's (the turns
                                                          coordinated as the trim is)

Mode logic: a localizer or VOR mode is *armed* until the signal is valid and ``|y|`` falls within
the capture distance ``intercept_max / k_y`` (where the track law's command stops being limited:
the turn onto the course starts without a jump); it flies the selected heading until then. The
track's integral starts once ``|y|`` is within a fifth of that distance (:data:`TRACK_SHARE`):
integrated through the turn-in it would overshoot the course. The glide slope is armed until the
localizer is captured and the aircraft is within the band ``|k_gs d| <= V_g tan(gamma_gs)`` (where
the path law's command lies between level flight and twice the path's descent), which an aircraft
holding its altitude below the path reaches at its lower edge, where the command equals level
flight; it holds the altitude until then. The vertical-speed command changes at most
``vertical_acceleration_max`` and the bank command at most ``bank_rate_max`` (captures and selects
without a jerk). Capture events are recorded in :attr:`Autopilot.events` (time, mode).

The radio signals come from the GPS position channels (``lat lon alt``, on the plant's planet over
its terrain; :class:`~uavtools.navigation.NavigationReceiver`), with the stations' beam noise if
given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Optional

from ..describe.autopilot import design_spec, stored_gains
from ..errors import InputError
from ..validate import real_number
from .blocks import PILoop, Washout, clip, wrap_angle

__all__ = ["Autopilot", "AutopilotModes", "LATERAL_MODES", "VERTICAL_MODES", "TRACK_SHARE"]

#: the share of the capture distance within which the track's integral starts
TRACK_SHARE = 0.2

LATERAL_MODES = ("roll", "heading", "vor", "localizer")
VERTICAL_MODES = ("pitch", "altitude", "glide_slope")


@dataclass(frozen=True)
class AutopilotModes:
    """Which modes fly and their selections (None: hold the trim's value).

    Parameters
    ----------
    lateral : {"roll", "heading", "vor", "localizer"}
    vertical : {"pitch", "altitude", "glide_slope"}
    airspeed_hold : bool
        Hold the airspeed with the thrust input (else the thrust stays at the trim).
    heading_rad : float, optional
        The heading to select (true); the heading flown before a localizer or VOR capture.
    altitude_m : float, optional
        The height to select (above the ground, the ``h`` channel).
    airspeed_mps : float, optional
        The airspeed to hold.
    vor_course_rad : float, optional
        The VOR course to track (true; default the selected heading).
    """

    lateral: str = "heading"
    vertical: str = "altitude"
    airspeed_hold: bool = True
    heading_rad: Optional[float] = None
    altitude_m: Optional[float] = None
    airspeed_mps: Optional[float] = None
    vor_course_rad: Optional[float] = None

    def __post_init__(self):
        if self.lateral not in LATERAL_MODES:
            raise InputError(f"{self.lateral!r}; allowed: {', '.join(LATERAL_MODES)}", field="lateral mode")
        if self.vertical not in VERTICAL_MODES:
            raise InputError(f"{self.vertical!r}; allowed: {', '.join(VERTICAL_MODES)}", field="vertical mode")
        if not isinstance(self.airspeed_hold, bool):
            raise InputError(f"True or False, not {self.airspeed_hold!r}", field="airspeed_hold")
        for name, low, high, unit in (("heading_rad", -2 * math.pi, 2 * math.pi, "rad"),
                                      ("vor_course_rad", -2 * math.pi, 2 * math.pi, "rad"),
                                      ("altitude_m", 0.0, 30000.0, "m"), ("airspeed_mps", 0.0, 300.0, "m/s")):
            value = getattr(self, name)
            if value is not None:
                real_number(name, value, low=low, high=high, low_open=unit != "rad", unit=unit)


class Autopilot:
    """The autopilot (see the module notes) for the SIL runner.

    Parameters
    ----------
    modes : AutopilotModes, optional
        Default heading and altitude hold with the airspeed held.
    runway : Runway, optional
        The ILS for the ``localizer`` and ``glide_slope`` modes.
    vor : Vor, optional
        The VOR (with a DME at it) for the ``vor`` mode.
    beam_noise : BeamNoise, optional
        Bends on the localizer and glide slope (:class:`uavtools.navigation.BeamNoise`).
    gains : mapping, optional
        Loop -> ``{k, w_i, a}`` (default the aircraft's designed gains).
    """

    def __init__(self, modes: Optional[AutopilotModes] = None, *, runway=None, vor=None, beam_noise=None,
                 gains: Optional[Mapping[str, Mapping[str, float]]] = None):
        self.modes = modes or AutopilotModes()
        if self.modes.lateral == "localizer" or self.modes.vertical == "glide_slope":
            if runway is None:
                raise InputError("the localizer and glide slope modes need a runway with its ILS",
                                 field="runway")
        if self.modes.lateral == "vor" and vor is None:
            raise InputError("the VOR mode needs a VOR", field="vor")
        self.runway, self.vor, self.beam_noise = runway, vor, beam_noise
        self.gains = gains
        self.name = "autopilot"
        self.events: list = []

    # ---------------------------------------------------------------------------------------------
    def reset(self, config) -> None:
        from ..navigation.receiver import NavigationReceiver
        gains = dict(self.gains) if self.gains is not None else stored_gains(config.aircraft)
        self.limits = design_spec(config.aircraft).limits
        self.config, self.dt = config, config.frame_period_s
        self.trim = trim = config.trim_sensors
        self.roles = roles = {r: config.roles[r] for r in ("pitch", "roll", "yaw", "thrust") if r in config.roles}
        for needed in ("pitch", "roll"):
            if needed not in roles:
                raise InputError(f"{config.aircraft} has no input with the role {needed!r}: the "
                                 "autopilot commands the pitch and roll role inputs", field="controller autopilot")
        limit, dt = self.limits["surface_rad"], self.dt
        g = gains

        def loop(name: str, low: float, high: float, rate: str = "") -> PILoop:
            """The PI (or P) law of design loop ``name``, with the rate damper of loop ``rate``."""
            k = g[name]["k"]
            return PILoop(k, k * g[name].get("w_i", 0.0), g[rate]["k"] if rate else 0.0, low, high, dt)

        self.pitch = loop("pitch", -limit, limit, "pitch_rate")
        self.roll = loop("roll", -limit, limit, "roll_rate")
        pitch_max = self.limits["pitch_rad"]
        self.vertical_speed = loop("vertical_speed", -pitch_max, pitch_max)
        self.k_altitude, self.k_glide = g["altitude"]["k"], g["glide_slope"]["k"]
        self.k_track = g["track"]["k"]
        bank = self.limits["bank_rad"]
        self.heading = loop("heading", -bank, bank)
        intercept = self.limits["intercept_rad"]
        self.track = loop("track", -intercept, intercept)
        self.yaw_damper = (Washout(-g["yaw_damper"]["k"], g["yaw_damper"]["a"], dt, trim["r"])
                           if "yaw" in roles and "yaw_damper" in g else None)
        self.sideslip = loop("sideslip", -limit, limit) if "yaw" in roles and "sideslip" in g else None
        self.speed = None
        if self.modes.airspeed_hold and "thrust" in roles and "airspeed" in g:
            low, high = config.input_ranges[roles["thrust"]]
            thrust = config.trim_inputs[roles["thrust"]]
            self.speed = loop("airspeed", low - thrust, high - thrust)
        m = self.modes
        self.heading_rad = trim["psi"] if m.heading_rad is None else m.heading_rad
        self.altitude_m = trim["h"] if m.altitude_m is None else m.altitude_m
        self.airspeed_mps = trim["ias"] if m.airspeed_mps is None else m.airspeed_mps
        self.course_rad = self.heading_rad if m.vor_course_rad is None else m.vor_course_rad
        self.receiver = (NavigationReceiver(config, runway=self.runway, vor=self.vor, beam_noise=self.beam_noise)
                         if (self.runway is not None or self.vor is not None) else None)
        self.phi_ref = trim["phi"]
        self.hdot_ref = self.hdot_target = 0.0
        self.lag_gain = 1.0 - math.exp(-g["altitude"].get("a", math.inf) * dt)
        self.track_captured = self.glide_captured = self.track_integrating = False
        self.events = []

    # ---------------------------------------------------------------------------------------------
    def _lateral(self, t, s, references) -> float:
        """The bank angle command."""
        m, limits = self.modes, self.limits
        if m.lateral == "roll":
            return self.trim["phi"] + references["phi_cmd"]
        heading = self.heading_rad + references["psi_cmd"]
        measured = s["psi"]
        if m.lateral in ("localizer", "vor"):
            course, cross_track, valid = self._track_signal(t, s)
            intercept = limits["intercept_rad"]
            if not self.track_captured and valid and abs(self.k_track * cross_track) <= intercept:
                self.track_captured = True
                self.events.append((t, f"{m.lateral} captured"))
            if self.track_captured:
                # the track's integral starts once the aircraft is on the course (within a fifth of
                # the capture distance): integrating the turn-in would overshoot the course
                if not self.track_integrating and abs(self.k_track * cross_track) <= TRACK_SHARE * intercept:
                    self.track_integrating = True
                if self.track_integrating:
                    heading = course + self.track.update(-cross_track)
                else:
                    heading = course + clip(-self.k_track * cross_track, -intercept, intercept)
                measured = math.atan2(s["ve"], s["vn"])
        return self.trim["phi"] + self.heading.update(wrap_angle(heading - measured))

    def _track_signal(self, t, s):
        """(course, m right of it, valid) of the localizer or the VOR radial."""
        if self.modes.lateral == "localizer":
            loc = self.receiver.localizer(t, s)
            return self.runway.heading_rad, loc.lateral_m, loc.valid
        vor = self.receiver.vor(s, self.course_rad)
        return self.course_rad, vor.lateral_m, vor.valid

    def _vertical_speed(self, t, s, references) -> float:
        """The vertical speed command (m/s, up)."""
        limit = self.limits["vertical_speed_mps"]
        if self.modes.vertical == "glide_slope":
            gs = self.receiver.glide_slope(t, s)
            path_rate = -math.hypot(s["vn"], s["ve"]) * math.tan(self.runway.glide_path_rad)
            ready = self.track_captured or self.modes.lateral != "localizer"
            # within the band where the path law's command lies between level flight and twice the
            # path's descent: reached from below in level flight (the path comes down onto the aircraft)
            if not self.glide_captured and ready and gs.valid and abs(self.k_glide * gs.vertical_m) <= -path_rate:
                self.glide_captured = True
                self.events.append((t, "glide slope captured"))
            if self.glide_captured:
                return clip(path_rate - self.k_glide * gs.vertical_m, -limit, limit)
        h_ref = self.altitude_m + references["h_cmd"]
        return clip(self.k_altitude * (h_ref - s["h"]), -limit, limit)

    def step(self, t, sensors, references) -> dict:
        s, trim = sensors, self.trim
        if self.modes.vertical == "pitch":
            theta_ref = trim["theta"] + references["theta_cmd"]
        else:
            # the vertical speed command through its first-order filter (the altitude and glide-slope
            # laws' lag, zero-order hold as blocks.LowPass), changing at most vertical_acceleration_max
            target, previous = self._vertical_speed(t, s, references), self.hdot_ref
            step = self.limits.get("vertical_acceleration_mps2", math.inf) * self.dt
            filtered = previous + self.lag_gain * (self.hdot_target - previous)
            hdot_ref = self.hdot_ref = clip(filtered, previous - step, previous + step)
            self.hdot_target = target
            theta_ref = trim["theta"] + self.vertical_speed.update(hdot_ref + s["vd"])
        commands = {self.roles["pitch"]: self.pitch.update(theta_ref - s["theta"], s["q"])}
        phi_ref = self._lateral(t, s, references)
        if self.modes.lateral != "roll":
            # the bank command moves at most bank_rate_rad_s (a comfortable roll into a turn)
            step = self.limits.get("bank_rate_rad_s", math.inf) * self.dt
            phi_ref = self.phi_ref = clip(phi_ref, self.phi_ref - step, self.phi_ref + step)
        commands[self.roles["roll"]] = self.roll.update(phi_ref - s["phi"], s["p"])
        if self.yaw_damper is not None:
            dr = self.yaw_damper.update(s["r"]) + (self.sideslip.update(self.trim["beta"] - s["beta"]) if self.sideslip else 0.0)
            commands[self.roles["yaw"]] = clip(dr, -self.limits["surface_rad"], self.limits["surface_rad"])
        if self.speed is not None:
            commands[self.roles["thrust"]] = self.speed.update(self.airspeed_mps + references["ias_cmd"] - s["ias"])
        return commands

