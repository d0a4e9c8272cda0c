"""
Trim envelope of the Ultra Stick 25e
====================================

Trim the Ultra Stick 25e in level flight and in steady climbs of 5 and 10 deg over its whole speed
range, and plot the angle of attack, elevator and throttle of every trim against airspeed. The ends
of each curve are found by trims too: the slowest trim holds the elevator at its -25 deg stop and
frees the airspeed (the linear aerodynamics has no stall, so the stop is the low-speed limit), the
fastest holds the throttle at 1 (the 400 W motor's limit). The last part draws the whole
steady-flight envelope in airspeed and flight-path angle from trims with the throttle at 1, at 0
and with the elevator at its stop.

What to look at: the elevator and angle of attack fall steeply with speed at the slow end; the
throttle has its minimum near 8.7 m/s on the sweep's grid (the minimum-power speed) and reaches 1 at 23.6 m/s in level
flight, 21.6 m/s at 5 deg and 19.6 m/s at 10 deg. On the envelope, the motor's surplus power is
large: at full throttle the Ultra Stick climbs at up to 35 deg (at the slow end, where the elevator
reaches its stop) and fastest, at about 5.6 m/s, near 12.5 m/s; with the motor off it glides at
6.9 deg at best, near 10 m/s.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

import uavtools as ut

# %%
# One plant for every trim
# ------------------------
# ``open_plant`` loads JSBSim once; each trim starts from ``Plant.reset()``, so reusing the plant
# changes no result, only the time.
plant = ut.open_plant("UltraStick25e")
ELEVATOR_STOP = -math.radians(25.0)
climbs_deg = (0.0, 5.0, 10.0)

# %%
# The ends of each curve
# ----------------------
# ``None`` frees a field that a target would otherwise hold (here the airspeed); holding an input
# (``elevator``, ``throttle``) makes it a known of the trim instead of an unknown.
ends = {}
for gamma_deg in climbs_deg:
    gamma = math.radians(gamma_deg)
    slowest = ut.trim(plant, {"elevator": ELEVATOR_STOP, "gamma": gamma, "V_s": None})
    fastest = ut.trim(plant, {"throttle": 1.0, "gamma": gamma, "V_s": None})
    ends[gamma_deg] = (slowest.state["V_s"], fastest.state["V_s"])
    print(f"gamma {gamma_deg:4.1f} deg: slowest trim {slowest.state['V_s']:6.3f} m/s (elevator at its stop), "
          f"fastest {fastest.state['V_s']:6.3f} m/s (throttle 1)")

# %%
# Sweep each climb angle between its ends
# ---------------------------------------
sweeps = {}
for gamma_deg, (v_low, v_high) in ends.items():
    speeds = np.linspace(v_low + 0.05, v_high - 0.05, 15)
    results = [ut.trim(plant, ut.climb(v, math.radians(gamma_deg))) for v in speeds]
    sweeps[gamma_deg] = results
    worst = max(max(abs(x) for x in r.residuals.values()) for r in results)
    print(f"gamma {gamma_deg:4.1f} deg: {len(results)} trims, all converged: "
          f"{all(r.converged for r in results)}, largest residual {worst:.1e}")

level = sweeps[0.0]
cheapest = min(level, key=lambda r: r.inputs["throttle"])
print(f"level flight: least throttle {cheapest.inputs['throttle']:.3f} at {cheapest.state['V_s']:.2f} m/s")

fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
for i, (gamma_deg, results) in enumerate(sweeps.items()):
    V = [r.state["V_s"] for r in results]
    style = dict(color=f"C{i}", marker="o", ms=3, label=f"gamma {gamma_deg:g} deg")
    axes[0].plot(V, [math.degrees(r.state["alpha"]) for r in results], **style)
    axes[1].plot(V, [math.degrees(r.inputs["elevator"]) for r in results], **style)
    axes[2].plot(V, [r.inputs["throttle"] for r in results], **style)
axes[1].axhline(math.degrees(ELEVATOR_STOP), color="k", ls=":", lw=1, label="elevator stop")
axes[2].axhline(1.0, color="k", ls=":", lw=1, label="full throttle")
for ax, label in zip(axes, ("angle of attack [deg]", "elevator [deg] (+ trailing edge down)", "throttle [0..1]")):
    ax.set_ylabel(label)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
axes[0].set_title("Ultra Stick 25e: trims at h = 100 m")
axes[-1].set_xlabel("airspeed V_s [m/s]")
fig.tight_layout()

# %%
# The whole envelope
# ------------------
# Three edges, each a family of trims with one input held and one flight field freed:
#
# * full throttle, the flight-path angle free: the steepest steady climb at each airspeed;
# * throttle 0, the flight-path angle free: the glide (the propeller windmills);
# * the elevator at its stop, the airspeed free: the slowest trim at each flight-path angle.
#
# The corners, where the elevator stop meets full throttle and idle, are trims with two inputs held
# and both the airspeed and the flight-path angle free.
corners = {t: ut.trim(plant, {"elevator": ELEVATOR_STOP, "throttle": t, "gamma": None, "V_s": None})
           for t in (0.0, 1.0)}
for t, r in corners.items():
    print(f"elevator stop and throttle {t:g}: V_s {r.state['V_s']:.3f} m/s, gamma "
          f"{math.degrees(r.state['gamma']):+.2f} deg")


def edge(held, speeds):
    """gamma of the trims with ``held`` inputs at each airspeed, the flight-path angle free."""
    return np.array([ut.trim(plant, {**held, "V_s": v, "gamma": None}).state["gamma"] for v in speeds])


V_END = 26.0
top_speeds = np.linspace(corners[1.0].state["V_s"] + 0.02, V_END, 36)
glide_speeds = np.linspace(corners[0.0].state["V_s"] + 0.02, V_END, 36)
top = np.degrees(edge({"throttle": 1.0}, top_speeds))
glide = np.degrees(edge({"throttle": 0.0}, glide_speeds))
stop_gammas = np.linspace(corners[0.0].state["gamma"], corners[1.0].state["gamma"], 12)[1:-1]
stop_speeds = [ut.trim(plant, {"elevator": ELEVATOR_STOP, "gamma": g, "V_s": None}).state["V_s"]
               for g in stop_gammas]

best_climb = int(np.argmax(top))
climb_rate = top_speeds * np.sin(np.radians(top))
best_rate = int(np.argmax(climb_rate))
best_glide = int(np.argmax(glide))
print(f"steepest climb {top[best_climb]:.2f} deg at {top_speeds[best_climb]:.2f} m/s (the slow end); "
      f"fastest climb {climb_rate[best_rate]:.2f} m/s at {top_speeds[best_rate]:.2f} m/s")
print(f"flattest glide {glide[best_glide]:.2f} deg at {glide_speeds[best_glide]:.2f} m/s "
      f"(lift/drag with the windmilling propeller {1 / math.tan(math.radians(-glide[best_glide])):.1f})")

fig, ax = plt.subplots(figsize=(8, 5))
outline_v = np.concatenate([glide_speeds[::-1], [corners[0.0].state["V_s"]], stop_speeds,
                            [corners[1.0].state["V_s"]], top_speeds])
outline_g = np.concatenate([glide[::-1], [math.degrees(corners[0.0].state["gamma"])], np.degrees(stop_gammas),
                            [math.degrees(corners[1.0].state["gamma"])], top])
ax.fill(outline_v, outline_g, color="C0", alpha=0.12, label="steady trims exist")
ax.plot(top_speeds, top, "C0", lw=2, label="full throttle")
ax.plot(glide_speeds, glide, "C2", lw=2, label="throttle 0 (glide)")
stop_edge = ([corners[0.0].state["V_s"]] + stop_speeds + [corners[1.0].state["V_s"]],
             np.degrees([corners[0.0].state["gamma"], *stop_gammas, corners[1.0].state["gamma"]]))
ax.plot(*stop_edge, "C3", lw=2, marker="s", ms=3, label="elevator at its -25 deg stop")
for gamma_deg, (v_low, v_high) in ends.items():
    ax.plot([v_low, v_high], [gamma_deg, gamma_deg], color="0.35", lw=1.0, marker="|",
            label="swept climbs (above)" if gamma_deg == 0.0 else None)
ax.plot(top_speeds[best_rate], top[best_rate], "ko", ms=5, label="fastest climb rate")
ax.set_xlabel("airspeed V_s [m/s]")
ax.set_ylabel("flight-path angle gamma [deg]")
ax.set_title(f"Ultra Stick 25e: steady-flight envelope at h = 100 m (drawn up to {V_END:g} m/s)")
ax.legend(fontsize=8, loc="upper right")
ax.grid(True, lw=0.3)
fig.tight_layout()
