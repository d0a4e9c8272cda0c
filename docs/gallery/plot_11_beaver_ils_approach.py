"""
An ILS approach of the Beaver
=============================

:func:`uavtools.control.approach.fly_approach` trims the Beaver at its 45 m/s approach speed 10 km
before a runway's threshold, below the glide path, and lets the autopilot fly: heading and height
held with the localizer and the glide slope armed, both captured and tracked down to the 200 ft
decision height, the airspeed held by the throttle (``pz``). The autopilot's gains were designed on
the linear models with python-control. Here the start is 1.5 km right of the extended centreline,
heading 30 deg towards it, and the approach is flown twice: on ideal beams and on beams with the
ICAO CAT I bends (:class:`uavtools.navigation.BeamNoise`, seeded).

What to look at: the localizer is captured during the intercept and the glide slope some 14 s later,
from below. At the 1000, 500 and 200 ft gates the deviations are within 0.05 dots on the ideal
beams and 0.21 dots on the bent ones, well inside the one-dot window that a stabilised approach needs
at the decision height. The deviations are measured from the aircraft's position
against the nominal beams; on the bent beams the autopilot follows the bends, so its track wanders
about the nominal path.
"""


import matplotlib.pyplot as plt
import numpy as np

from uavtools.control.approach import DECISION_HEIGHT_M, fly_approach

# %%
# Fly the two approaches
# ----------------------
runs = {"ideal beams": fly_approach("Beaver", start_distance_m=10000.0, start_offset_m=1500.0, seed=3),
        "CAT I beam bends": fly_approach("Beaver", start_distance_m=10000.0, start_offset_m=1500.0,
                                         beam_noise=True, seed=3)}
for label, result in runs.items():
    print(f"--- {label}")
    print(result.format())

# %%
# The vertical and horizontal profiles
# ------------------------------------
# Against the distance before the threshold. The glide path's one-dot edges are 0.12 of its angle
# above and below it (full scale two dots); the localizer's one dot is half its half-sector.
runway = runs["ideal beams"].runway
reach = np.linspace(0.0, 11.0, 50)          # km before the threshold
theta, half = runway.glide_path_rad, runway.localizer_half_sector_rad
fig, (vertical, horizontal) = plt.subplots(2, 1, figsize=(9, 8))
for share, style, label in ((0.0, "k-", "glide path"), (0.12, "k--", "one dot"), (0.24, "k:", "full scale")):
    for sign in ((1,) if share == 0 else (1, -1)):
        vertical.plot(reach, (reach * 1000.0 + runway.glide_path_distance_m) * np.tan(theta * (1 + sign * share)),
                      style, lw=0.8, label=label if sign == 1 else None)
for share, style, label in ((0.5, "k--", "one dot"), (1.0, "k:", "full scale")):
    for sign in (1, -1):
        horizontal.plot(reach, sign * (reach * 1000.0 + runway.localizer_distance_m) * np.tan(share * half),
                        style, lw=0.8, label=label if sign == 1 else None)
horizontal.axhline(0.0, color="k", lw=0.8, label="centreline")
for i, (label, result) in enumerate(runs.items()):
    s = result.signals
    distance = -s["runway_along_m"] / 1000.0
    vertical.plot(distance, result.height_above_threshold_m, color=f"C{i}", lw=1.5, label=label)
    horizontal.plot(distance, s["runway_right_m"], color=f"C{i}", lw=1.5, label=label)
vertical.axhline(DECISION_HEIGHT_M, color="C3", lw=0.8, label="decision height 200 ft")
vertical.set_ylabel("height above the threshold [m]")
vertical.set_ylim(0.0, 600.0)
vertical.set_title("Beaver: vertical profile against the glide slope")
horizontal.set_ylabel("right of the centreline [m]")
horizontal.set_ylim(-400.0, 1700.0)
horizontal.set_title("horizontal profile against the localizer")
for ax in (vertical, horizontal):
    ax.set_xlim(11.0, 0.0)
    ax.set_xlabel("distance before the threshold [km]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper left", ncol=2)
fig.tight_layout()

# %%
# The deviations in dots
# ----------------------
# What a pilot's ILS indicator shows, from the aircraft's position against the nominal beams (+ on
# the localizer: the runway is to the left, fly left; + on the glide slope: above the path, fly
# down). Each signal is shown where the aircraft is inside the beam's coverage.
fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
for i, (label, result) in enumerate(runs.items()):
    s = result.signals
    for ax, name in zip(axes, ("localizer", "glide_slope")):
        ax.plot(s["time"], np.where(s[f"{name}_valid"], s[f"{name}_dots"], np.nan), color=f"C{i}", lw=1.2,
                label=label)
    for time_s, event in result.events:
        for ax in axes:
            ax.axvline(time_s, color=f"C{i}", lw=0.6, ls=":")
for time_s, event in runs["ideal beams"].events:
    axes[1].annotate(event, (time_s, 0.55), xycoords=("data", "axes fraction"), xytext=(-10, 0),
                     textcoords="offset points", fontsize=7, rotation=90, va="bottom")
for ax, label in zip(axes, ("localizer [dots, + fly left]", "glide slope [dots, + fly down]")):
    ax.axhspan(-1.0, 1.0, color="C2", alpha=0.1, label="one-dot window")
    ax.set_ylabel(label)
    ax.set_ylim(-2.5, 2.5)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="lower left")
axes[-1].set_xlabel("time [s]")
axes[0].set_title("Beaver ILS approach: deviations (dotted: the captures)")
fig.tight_layout()

# %%
# The gates
# ---------
for label, result in runs.items():
    worst = max(abs(g[k]) for g in result.gates.values() for k in ("localizer_dots", "glide_slope_dots"))
    print(f"{label}: in the window at 200 ft: {result.in_window}; largest deviation at the "
          f"1000/500/200 ft gates {worst:.3f} dots; glide slope captured at "
          f"{dict((e, t) for t, e in result.events)['glide slope captured']:.1f} s")
