"""
Software in the loop: the UMN baseline law in Python and in C
=============================================================

:func:`uavtools.control.sil.run_sil` trims the Ultra Stick 25e at 17 m/s and flies it with a
flight-control law in the loop: every 50 Hz frame the law gets the UMN sensor outputs (with their
noise, two samples late, as on the UMN flight computer) and the references, and its commands pass
the 8 Hz servos. The UMN baseline law exists twice: ``baseline`` in Python and ``baseline-c``, the
same law as C flight code compiled with the system C compiler on first use and called through
ctypes. Here both fly a 10 deg bank-angle step and a 5 deg pitch-attitude step.

If there is no C compiler the C law cannot be built: the example then flies the Python law alone
and says so in its output.

What to look at: the C and the Python runs lie on top of each other. They are not merely close: the
C is compiled without fused multiply-adds and performs the Python blocks' operations in the same
order, so the commands agree to the last bit (the printed largest difference is 0). The bank step
rises in about 0.4 s with some 6.5 % overshoot; the pitch step rises in about 0.5 s and barely
overshoots, but settles slowly on the phugoid.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

from uavtools.control.cbuild import FlightCodeBuildError
from uavtools.control.sil import run_sil
from uavtools.simulation import Step

# %%
# Which laws can fly here
# -----------------------
# Building the C law needs a C compiler ($CC, cc, gcc or clang); without one the build raises
# ``FlightCodeBuildError`` with a one-line reason.
laws = ["baseline", "baseline-c"]
try:
    run_sil("UltraStick25e", "baseline-c", duration=0.1)
except FlightCodeBuildError as exc:
    print(f"the C law is not flown: {exc}")
    laws = ["baseline"]
print(f"laws flown: {', '.join(laws)}")

# %%
# Two steps, each law
# -------------------
# A reference is a perturbation from the trim, here a step at t = 1 s. The runs are 20 s long, with
# the aircraft's sensor noise (seed 0: every run is the same bits).
steps = {"phi": Step("phi_cmd", 1.0, math.radians(10.0)), "theta": Step("theta_cmd", 1.0, math.radians(5.0))}
runs = {(loop, law): run_sil("UltraStick25e", law, references=ref, duration=20.0, seed=0)
        for loop, ref in steps.items() for law in laws}

print(f"{'loop':<7}{'law':<12}{'rise 10-90 % [s]':>18}{'overshoot [%]':>15}{'settling 2 % [s]':>18}")
for (loop, law), result in runs.items():
    m = result.metrics[loop]["step"]
    settle = f"{m['settling_time_s']:.2f}" if m["settling_time_s"] is not None else "not settled"
    print(f"{loop:<7}{law:<12}{m['rise_time_s']:18.2f}{m['overshoot_pct']:15.2f}{settle:>18}")
if len(laws) == 2:
    for loop in steps:
        py, c = runs[(loop, "baseline")].log, runs[(loop, "baseline-c")].log
        worst = max(float(np.max(np.abs(py[n] - c[n]))) for n in py.names if n.startswith("cmd_"))
        print(f"{loop} step: largest |C - Python| over every command and frame: {worst:g}")

# %%
# Responses and surfaces
# ----------------------
# The response is plotted with the trim's value; the reference likewise (trim + step).
fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
surface = {"phi": ("r_aileron_pos", "right aileron"), "theta": ("elevator_pos", "elevator")}
for col, loop in enumerate(steps):
    ref_name = f"{loop}_cmd"
    for i, law in enumerate(laws):
        result = runs[(loop, law)]
        log, trim_value = result.log, result.trim.state[loop]
        style = dict(color=f"C{i}", lw=2.4 if i == 0 else 1.0, ls="-" if i == 0 else "--", label=law)
        axes[0, col].plot(log.time, np.degrees(log[loop]), **style)
        axes[1, col].plot(log.time, np.degrees(log[surface[loop][0]]), **style)
    axes[0, col].plot(log.time, np.degrees(trim_value + result.references[ref_name]), "k:", label="reference")
    axes[0, col].set_ylabel(f"{loop} [deg]")
    axes[1, col].set_ylabel(f"{surface[loop][1]} [deg]")
    axes[1, col].set_xlabel("time [s]")
    axes[0, col].set_title(f"{loop} step of {math.degrees(steps[loop].amplitude):g} deg")
    for ax in axes[:, col]:
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8)
fig.suptitle("Ultra Stick 25e, UMN baseline law in the loop (17 m/s, sensor noise on)")
fig.tight_layout()
