"""
Elevator doublet: JSBSim against the linear models
==================================================

The UMN ``example1`` workflow on the Ultra Stick 25e: trim straight and level at 17 m/s, linearize
about that trim, fly a 2 deg elevator doublet (1 s, through the 8 Hz servos) in JSBSim, and feed the
same servo output to the full and to the longitudinal linear model.
:func:`uavtools.simulation.workflows.doublet_response` does all four steps and returns the three
responses as perturbations from the trim's steady motion.

What to look at: the dashed linear responses lie on the nonlinear one during the doublet and drift
apart slowly afterwards, in the lightly damped phugoid. The printed table gives the largest
difference of each output as a fraction of its nonlinear peak: the largest, 5 to 7 % in airspeed and
height, build up in the phugoid after the doublet; the second run, a 0.5 deg doublet over 3 s (what
``tests/test_simulation.py`` checks), stays within 3 % on every output.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

from uavtools.simulation.workflows import doublet_response

# %%
# Trim, linearize and fly
# -----------------------
# The default doublet of ``uavtools doublet``: 2 deg, starting at 1 s, 1 s long (0.5 s up, 0.5 s
# down), in a 10 s run. JSBSim steps at 100 Hz, the log has 50 Hz frames.
response = doublet_response("UltraStick25e", {"V_s": 17.0}, surface="elevator",
                            amplitude=math.radians(2.0), start=1.0, doublet_duration=1.0,
                            run_time=10.0)
trim = response.trim
print(f"trim at V_s {trim.state['V_s']:.2f} m/s: alpha {math.degrees(trim.state['alpha']):.3f} deg, "
      f"elevator {math.degrees(trim.inputs['elevator']):.3f} deg, throttle {trim.inputs['throttle']:.4f}")

# %%
# The responses
# -------------
# ``response.responses`` holds ``nonlinear``, ``full`` and ``longitudinal``, each a dict of output
# arrays (SI units, radians). Angles are shown in degrees.
SCALE = {"V_s": (1.0, "m/s"), "alpha": (180 / math.pi, "deg"), "q": (180 / math.pi, "deg/s"),
         "theta": (180 / math.pi, "deg"), "h": (1.0, "m")}
STYLE = {"nonlinear": dict(color="k", lw=1.6, label="JSBSim (nonlinear)"),
         "full": dict(color="C0", ls="--", label="full linear model"),
         "longitudinal": dict(color="C1", ls=":", lw=2.0, label="longitudinal model")}

fig, axes = plt.subplots(len(response.outputs), 1, figsize=(8, 10), sharex=True)
for ax, output in zip(axes, response.outputs):
    scale, unit = SCALE[output]
    for model, values in response.responses.items():
        ax.plot(response.time, values[output] * scale, **STYLE[model])
    ax.set_ylabel(f"$\\Delta${output} [{unit}]")
    ax.grid(True, lw=0.3)
axes[0].legend(loc="upper right", fontsize=8)
axes[0].set_title("Ultra Stick 25e, 2 deg elevator doublet at 17 m/s")
axes[-1].set_xlabel("time [s]")
fig.tight_layout()

# %%
# The servo output the models were given
# --------------------------------------
# The nonlinear log holds the commanded and the actual elevator: the 8 Hz servo rounds the corners
# of the doublet, and the linear models get the same deflection.
log = response.log
fig, ax = plt.subplots(figsize=(8, 3))
ax.plot(log.time, np.degrees(log["cmd_elevator"]), "C3--", label="command")
ax.plot(log.time, np.degrees(log["elevator_pos"]), "k", label="servo output (surface)")
ax.set_xlim(0.0, 4.0)
ax.set_xlabel("time [s]")
ax.set_ylabel("elevator [deg]")
ax.set_title("Elevator command and position (trim included)")
ax.legend(fontsize=8)
ax.grid(True, lw=0.3)
fig.tight_layout()

# %%
# How far apart
# -------------
# ``response.errors[model][output]`` is ``max |linear - nonlinear| / max |nonlinear|`` over the run.
small = doublet_response("UltraStick25e", {"V_s": 17.0}, surface="elevator",
                         amplitude=math.radians(0.5), start=0.5, doublet_duration=1.0, run_time=3.0)
print("largest difference from the nonlinear response, % of its peak")
print(f"{'output':<8}{'2 deg, 10 s: full':>20}{'longitudinal':>14}{'0.5 deg, 3 s: full':>21}"
      f"{'longitudinal':>14}")
for output in response.outputs:
    row = [response.errors[m][output] for m in ("full", "longitudinal")]
    row += [small.errors[m][output] for m in ("full", "longitudinal")]
    print(f"{output:<8}" + "".join(f"{100 * e:{w}.2f}" for e, w in zip(row, (20, 14, 21, 14))))
