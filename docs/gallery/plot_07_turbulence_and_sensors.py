"""
Dryden turbulence and the UMN sensor suite
==========================================

A minute of hands-off flight of the Ultra Stick 25e from its 17 m/s trim in light turbulence
(MIL-F-8785C: a wind of 15 kt, 7.72 m/s, at 20 ft), with the aircraft's sensors. The Dryden
filters make body-axis gust velocities ``gust_u gust_v gust_w`` and rates ``turb_p turb_q turb_r``
that act on what the aerodynamics and the propeller see; the sensors add the UMN noise
(``y = x + noise``, bias 0 and scale factor 1 on this aircraft) to the true signals. The gyros read
the body rates plus the turbulence rates: that is the UMN sensor model's convention (a physical gyro
measures only the airframe's inertial rate), kept here as UMN has it.

What to look at: the true signals (black) and the measured ones (colour) of the air-data sensors
differ by white noise of the UMN noise power (printed: the measured spread of ``sensor - truth``
against ``sqrt(noise_psd / 0.02 s)``). The pitch gyro differs from the body pitch rate by much more,
since it also reads ``turb_q``; with that added the difference is the gyro noise alone. The gust
standard deviations of one minute scatter widely about the MIL values, because the u and v scale
lengths are 263 m here, 15.5 s of flight: a minute holds only a few correlation times.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

import uavtools as ut
from uavtools.describe import load_builtin
from uavtools.environment import Environment, Turbulence
from uavtools.environment.dryden import dryden_low_altitude
from uavtools.simulation import simulate

W20 = 7.72        # m/s, "light" in MIL-F-8785C (15 kt at 20 ft)

# %%
# Fly
# ---
# One seed drives the turbulence series and every sensor's noise, so the run is the same bits each
# time.
trim = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
log = simulate(trim=trim, env=Environment(turbulence=Turbulence(W20)), duration=60.0, seed=1)
t = log.time
print(f"run: {log.status}, {len(log)} frames at {log.metadata['frame_rate_hz']:g} Hz")

# %%
# The gusts against MIL-F-8785C
# -----------------------------
mil = dryden_low_altitude(trim.state["h"], W20)
for axis in "uvw":
    print(f"gust_{axis}: std over the run {np.std(log[f'gust_{axis}']):.3f} m/s, "
          f"MIL sigma {mil[f'sigma_{axis}']:.3f} m/s, scale length {mil[f'L_{axis}']:.0f} m "
          f"({mil[f'L_{axis}'] / trim.state['V_s']:.1f} s of flight)")

# %%
# Sensor noise: measured against the UMN noise power
# ---------------------------------------------------
# The UMN values are noise powers at the 0.02 s sample time: one sample has sigma =
# sqrt(noise_psd / 0.02 s). The gyro's truth is the body rate plus the turbulence rate.
sensors = load_builtin("UltraStick25e").sensors
truth = {"alpha": log["alpha"], "beta": log["beta"], "ias": log["V_s"], "h": log["h"],
         "q": log["q"] + log["turb_q"], "az": log["az"]}
frame = 1.0 / log.metadata["frame_rate_hz"]
print(f"{'channel':<8}{'std(sensor - truth)':>22}{'UMN sigma':>12}  unit")
for name, true in truth.items():
    sigma = math.sqrt(sensors.channels[name].noise_psd / frame)
    print(f"{name:<8}{np.std(log[f'sensor_{name}'] - true):22.5f}{sigma:12.5f}  {log.units[f'sensor_{name}']}")
print(f"pitch gyro against the body rate alone: std(sensor_q - q) = "
      f"{np.std(log['sensor_q'] - log['q']):.4f} rad/s (std of turb_q {np.std(log['turb_q']):.4f})")

# %%
# The gust field
# --------------
fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
for axis, color in zip("uvw", ("C0", "C1", "C2")):
    axes[0].plot(t, log[f"gust_{axis}"], color=color, lw=1, label=f"gust_{axis}")
for axis, color in zip("pqr", ("C0", "C1", "C2")):
    axes[1].plot(t, np.degrees(log[f"turb_{axis}"]), color=color, lw=1, label=f"turb_{axis}")
axes[0].set_ylabel("gust velocity, body axes [m/s]")
axes[1].set_ylabel("turbulence rate [deg/s]")
axes[1].set_xlabel("time [s]")
axes[0].set_title(f"Dryden turbulence, W20 = {W20:g} m/s, at {trim.state['V_s']:.0f} m/s and "
                  f"{trim.state['h']:.0f} m")
for ax in axes:
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, ncol=3, loc="upper right")
fig.tight_layout()

# %%
# True against measured
# ---------------------
# Ten seconds of the run, so that the noise shows.
window = (t >= 20.0) & (t <= 30.0)
panels = [("q", "sensor_q", 180 / math.pi, "pitch rate [deg/s]"),
          ("alpha", "sensor_alpha", 180 / math.pi, "angle of attack [deg]"),
          ("V_s", "sensor_ias", 1.0, "airspeed [m/s]"),
          ("h", "sensor_h", 1.0, "height above ground [m]"),
          ("az", "sensor_az", 1.0, "specific force z [m/s^2]"),
          ("phi", "sensor_phi", 180 / math.pi, "bank angle [deg]")]
fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
for ax, (true, measured, scale, label) in zip(axes.flat, panels):
    ax.plot(t[window], log[measured][window] * scale, color="C1", lw=0.9, label=f"measured ({measured})")
    ax.plot(t[window], log[true][window] * scale, color="k", lw=1.4, label=f"true ({true})")
    if true == "q":
        ax.plot(t[window], (log["q"] + log["turb_q"])[window] * scale, color="C0", lw=1.0, ls="--",
                label="q + turb_q")
    ax.set_ylabel(label)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper right")
for ax in axes[-1]:
    ax.set_xlabel("time [s]")
fig.suptitle("Ultra Stick 25e in light turbulence: true signals and the UMN sensors (the attitude is "
             "noise-free on the UMN sensor bus)", fontsize=10)
fig.tight_layout()
