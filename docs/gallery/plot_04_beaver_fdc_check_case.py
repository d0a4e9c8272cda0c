"""
The Beaver against FDC's own check case
=======================================

Delft's FDC toolbox prints a check case of its DHC-2 Beaver model (FDC 1.2 manual, figs.
10.18-10.19): a state at 35 m/s at sea level, the inputs, and the state derivatives that its
``sfun`` gives there, each to 5 significant digits. :func:`uavtools.derivatives` evaluates the same
thing through JSBSim: the forces and moments of the generated Beaver at that state and those inputs,
nothing integrated, in FDC's state set (``V alpha beta p q r psi theta phi xe ye H``). The ``fdc``
planet is FDC's flat, non-rotating Earth with its gravity law and no ground.

Printed to 5 digits, the check case leaves some room: half a unit of the last digit of every
printed state and input, carried through the derivatives, plus half a unit of the printed
derivative's own last digit. What to look at: seven of the eight printed derivatives lie within that
room (the bars below the markers); the sideslip rate is 3.3e-6 rad/s off, about 16 times it, as in
an independent implementation of the same published model (4.669e-4 against FDC's 4.6356e-4). The
trim at the check case's engine setting (n and pz held, as FDC's ACTRIM) lands within 0.003 deg of
FDC's printed angles; the printed point itself is not quite an equilibrium, and
``tests/test_beaver.py`` shows that the trim is where FDC's model has its equilibrium near it.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

import uavtools as ut

# %%
# FDC's printed check case
# ------------------------
# As transcribed in ``tests/test_beaver.py`` (SI units and radians; n in rpm, pz in inHg).
STATE = dict(V=35.0, alpha=2.1131e-1, beta=-2.0667e-2, p=0.0, q=0.0, r=0.0, psi=0.0,
             theta=1.9190e-1, phi=0.0, xe=0.0, ye=0.0, H=0.0)
INPUTS = dict(deltae=-9.3083e-2, deltaa=9.6242e-3, deltar=-4.9506e-2, deltaf=0.0, n=1800.0, pz=20.0)
FDC_XDOT = dict(Vdot=-1.8871e-4, alphadot=-1.2348e-5, betadot=4.6356e-4, pdot=-2.5027e-5,
                qdot=-2.0660e-5, rdot=-5.2604e-5, yedot=-7.2330e-1, Hdot=-6.7909e-1)

beaver = ut.open_plant("Beaver", planet="fdc")


def xdot(state, inputs):
    return ut.derivatives(beaver, state, inputs, state_set="fdc")["derivatives"]


ours = xdot(STATE, INPUTS)

# %%
# What the printout's 5 digits leave open
# ---------------------------------------
# Move each printed number by half a unit of its last digit, one at a time, and add up how far each
# derivative moves; then add half a unit of the printed derivative's own last digit.


def half_digit(value, digits=5):
    return 0.0 if value == 0.0 else 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - digits + 1)


slack = {name: half_digit(value) for name, value in FDC_XDOT.items()}
for values, is_state in ((STATE, True), (INPUTS, False)):
    for key, value in values.items():
        if value == 0.0:
            continue
        moved = dict(values, **{key: value + half_digit(value)})
        shifted = xdot(moved, INPUTS) if is_state else xdot(STATE, moved)
        for name in slack:
            slack[name] += abs(shifted[name] - ours[name])

print(f"{'derivative':<10}{'uavtools':>14}{'FDC printed':>14}{'difference':>13}{'print room':>12}  within")
for name, printed in FDC_XDOT.items():
    diff = ours[name] - printed
    print(f"{name:<10}{ours[name]:14.5e}{printed:14.5e}{diff:13.2e}{slack[name]:12.2e}  "
          f"{'yes' if abs(diff) <= slack[name] else f'no ({abs(diff) / slack[name]:.0f} x)'}")

# %%
# The comparison, to scale
# ------------------------
# A log scale: the derivatives span from 1e-5 to 1 in their units. Each bar is the difference from
# FDC's printed value, each marker the room the printout leaves.
names = list(FDC_XDOT)
units = dict(Vdot="m/s^2", alphadot="rad/s", betadot="rad/s", pdot="rad/s^2", qdot="rad/s^2",
             rdot="rad/s^2", yedot="m/s", Hdot="m/s")
diffs = np.array([abs(ours[n] - FDC_XDOT[n]) for n in names])
room = np.array([slack[n] for n in names])
x = np.arange(len(names))
fig, ax = plt.subplots(figsize=(9, 4.5))
colors = ["C2" if d <= r else "C3" for d, r in zip(diffs, room)]
ax.bar(x, diffs, color=colors, width=0.6, label="|uavtools - FDC| (green: within the room)")
ax.plot(x, room, "kD", ms=6, mfc="none", label="room left by the 5-digit printout")
ax.set_yscale("log")
ax.set_xticks(x, [f"{n}\n[{units[n]}]" for n in names], fontsize=8)
ax.set_ylabel("absolute difference [unit of each derivative]")
ax.set_title("Beaver at FDC's check case (35 m/s, sea level): state derivatives against FDC's printout")
ax.legend(fontsize=8, loc="upper left")
ax.grid(True, axis="y", which="both", lw=0.3)
fig.tight_layout()

# %%
# The trim at the check case's engine setting
# -------------------------------------------
# FDC's ACTRIM found the check case with n and pz held and the flight-path angle free; so does
# ``uavtools trim Beaver --planet fdc --V_s 35 --h 0 --n 1800 --pz 20``. The printed point is not
# quite an equilibrium (its derivatives reach 4.6e-4 rad/s): the trim lands near it.
result = ut.trim(beaver, {"V_s": 35.0, "h": 0.0, "n": 1800.0, "pz": 20.0})
fdc_trim = dict(gamma=-1.1117, alpha=12.107, theta=10.995, deltae=-5.3333)
found = dict(gamma=math.degrees(result.state["gamma"]), alpha=math.degrees(result.state["alpha"]),
             theta=math.degrees(result.state["theta"]), deltae=math.degrees(result.inputs["deltae"]))
print(f"trim converged: {result.converged}, largest residual "
      f"{max(abs(v) for v in result.residuals.values()):.1e}")
for key, printed in fdc_trim.items():
    print(f"  {key:<7} uavtools {found[key]:+9.4f} deg   FDC {printed:+9.4f} deg")
