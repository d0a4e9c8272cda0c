"""
Rauf et al.'s Aerosonde derivatives, imported and trimmed
=========================================================

``examples/rauf.csv`` is Table I of Rauf et al. (2011): the stability and control derivatives of
the Aerosonde, per rad, in the paper's own names. :func:`uavtools.describe.importer.import_derivatives`
turns such a table into a new aircraft description that keeps the base aircraft's mass, fuel,
geometry, engine, actuators and sensors (here the built-in AeroSim ``Aerosonde``) and replaces only
its aerodynamics; :func:`uavtools.build` generates its JSBSim files. Both go to a temporary folder.

The example trims the imported aircraft and the built-in one in level flight at 210 m with 2 kg of
fuel over their common speed range and prints the trim table and the modes at 20 m/s.

What to look at: the imported aerodynamics need far more nose-up elevator than AeroSim's (-41 deg
against -14 deg at 20 m/s): Table I's pitching moment (Cm0 0.0046 against AeroSim's 0.135) does not
fit this airframe's c.g. and reference point, and the paper does not state its own. With the
Aerosonde's +-45 deg elevator the imported aircraft cannot fly level slower than 19.5 m/s; with the
+-25 deg of the UMN servos it would need 23 m/s.
"""

import math
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import uavtools as ut
from uavtools import layout
from uavtools.describe.importer import import_derivatives

# %%
# Import the table and generate the aircraft
# ------------------------------------------
# The table is one of the repository's example inputs (``examples/``, found through
# :func:`uavtools.layout.source_tree`). The new description and its JSBSim root are written into a
# temporary folder, never into the project.
table = layout.source_tree() / "examples" / "rauf.csv"
folder = Path(tempfile.mkdtemp(prefix="uavtools-rauf-"))
description, derivatives = import_derivatives(table, "Aerosonde", folder / "AerosondeRauf.toml")
ut.build(folder / "root", [description])
print(f"{len(derivatives)} derivatives read from {table.name}: {', '.join(sorted(derivatives))}")
print(f"Cm0 {derivatives['Cm0'].value:g}, Cma {derivatives['Cma'].value:g} /rad, "
      f"Cmde {derivatives['Cmde'].value:g} /rad")

FUEL_KG, HEIGHT_M = 2.0, 210.0
plants = {"Rauf et al. Table I": ut.open_plant("AerosondeRauf", folder / "root", fuel_kg=FUEL_KG),
          "AeroSim (built in)": ut.open_plant("Aerosonde", fuel_kg=FUEL_KG)}

# %%
# The slowest level trims
# -----------------------
# The elevator at its stop, the airspeed free: the low-speed end of level flight.
for label, plant in plants.items():
    for stop_deg in (-45.0, -25.0):
        target = {"elevator": math.radians(stop_deg), "gamma": 0.0, "V_s": None, "h": HEIGHT_M}
        slowest = ut.trim(plant, target)
        print(f"{label:<20} elevator at {stop_deg:+.0f} deg: slowest level trim {slowest.state['V_s']:6.2f} m/s")

# %%
# The trim table
# --------------
speeds = np.arange(20.0, 36.1, 2.0)
trims = {label: [ut.trim(plant, {"V_s": v, "h": HEIGHT_M}) for v in speeds] for label, plant in plants.items()}
print(f"\n{'':<20}{'V_s':>6}{'alpha':>9}{'elevator':>10}{'throttle':>10}{'engine':>8}")
print(f"{'':<20}{'m/s':>6}{'rad':>9}{'deg':>10}{'':>10}{'rpm':>8}")
for label, results in trims.items():
    for r in results:
        print(f"{label:<20}{r.state['V_s']:6.1f}{r.state['alpha']:9.4f}{math.degrees(r.inputs['elevator']):10.2f}"
              f"{r.inputs['throttle']:10.3f}{r.state['engine_speed'] * 30 / math.pi:8.0f}")

fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
for i, (label, results) in enumerate(trims.items()):
    style = dict(color=f"C{i}", marker="o", ms=4, label=label)
    axes[0].plot(speeds, [math.degrees(r.state["alpha"]) for r in results], **style)
    axes[1].plot(speeds, [math.degrees(r.inputs["elevator"]) for r in results], **style)
    axes[2].plot(speeds, [r.inputs["throttle"] for r in results], **style)
axes[1].axhline(-45.0, color="k", ls=":", lw=1, label="Aerosonde elevator stop (-45 deg)")
axes[1].axhline(-25.0, color="0.5", ls="--", lw=1, label="UMN servo travel (-25 deg)")
for ax, label in zip(axes, ("angle of attack [deg]", "elevator [deg] (+ trailing edge down)", "throttle [0..1]")):
    ax.set_ylabel(label)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
axes[0].set_title(f"Aerosonde, level flight at {HEIGHT_M:g} m with {FUEL_KG:g} kg of fuel")
axes[-1].set_xlabel("airspeed V_s [m/s]")
fig.tight_layout()

# %%
# Modes at 20 m/s
# ---------------
# The Aerosonde's linear models are in AeroSim's state set (longitudinal ``u w q theta h Omega``,
# lateral ``v p r phi psi``), as Rauf et al. print them.
print(f"\n{'':<20}{'model':<14}{'mode':<17}{'eigenvalue [1/s]':>20}")
for label, results in trims.items():
    for m in ut.linearize(results[0]).modes():
        if m.model in ("longitudinal", "lateral") and m.name not in ("heading", "altitude"):
            eig = f"{m.real:+.3f} {m.imag:+.3f}j" if m.imag else f"{m.real:+.3f}"
            print(f"{label:<20}{m.model:<14}{m.name:<17}{eig:>20}")
