"""
A campaign: an envelope sweep and a Monte Carlo run
===================================================

:func:`uavtools.campaigns.campaign` expands a declarative specification (a TOML file of
``campaigns/``, or the same tables as a Python dict, as here) into independent cases, runs them and
records each one as it finishes. Two small campaigns of the Ultra Stick 25e, both run in this
process (``workers=1``) with their records in a temporary folder:

* an **envelope**: ``linearize`` cases on a grid of airspeed (8..26 m/s) and height (50, 300,
  1000 m), 30 cases; a case that cannot be trimmed is recorded with status ``no_trim`` and its
  reason, and the campaign goes on;
* a **Monte Carlo** run: 40 ``sil`` cases of the UMN baseline law flying UMN's bank-angle steps for
  20 s, each with a random turbulence intensity, steady wind and bank-angle sensor bias.

What to look at: the motor holds level flight up to 22 m/s at every height, 24 m/s only at
1000 m, where the thinner air has less drag (throttle 0.98), and 26 m/s nowhere; at the slow end the
throttle needed rises a little with height, at the fast end it falls. The short-period frequency
grows with airspeed and falls with height. In the Monte Carlo run the first bank step is a small
one (5 deg) against the gusts, and the bank-sensor bias (sigma 0.57 deg) moves where the
response settles: its overshoot scatters from 0 to over 50 % and tends to grow with the turbulence
intensity (a correlation of about 0.5), while the rise time averages 0.44 s.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from uavtools.campaigns import campaign

results_folder = Path(tempfile.mkdtemp(prefix="uavtools-campaign-"))

# %%
# The envelope
# ------------
# A grid of two parameters: their Cartesian product, in the order written. The spec is the same as
# the TOML tables ``[campaign]``, ``[case]`` and ``[dispersions]``.
envelope_spec = {
    "campaign": {"name": "ultrastick-envelope", "aircraft": "UltraStick25e", "seed": 0},
    "case": {"kind": "linearize", "target": {"gamma": 0.0}},
    "dispersions": {"target.V_s": {"grid": {"start": 8.0, "stop": 26.0, "num": 10}},
                    "target.h": {"grid": [50.0, 300.0, 1000.0]}},
}
envelope = campaign(envelope_spec, results_folder / "envelope", workers=1, plots=False)
rows = envelope.rows
status = {}
for r in rows:
    status[r["status"]] = status.get(r["status"], 0) + 1
print(f"{len(rows)} cases in {envelope.wall_time_s:.1f} s: {status}")
for r in rows:
    if r["status"] != "ok":
        print(f"  V_s {r['param.target.V_s']:4.0f} m/s, h {r['param.target.h']:6.0f} m: {r['status']}: "
              f"{r['reason'][:120]} ...")

# %%
# The envelope plots
# ------------------
# Every record is a flat row: ``param.*`` (the case's parameters), ``trim.*`` and
# ``mode.<model>.<mode>.{wn,zeta,real,imag}``.
heights = sorted({r["param.target.h"] for r in rows})
fig, axes = plt.subplots(1, 3, figsize=(12, 4.2))
for i, h in enumerate(heights):
    at = sorted((r for r in rows if r["param.target.h"] == h), key=lambda r: r["param.target.V_s"])
    ok = [r for r in at if r["status"] == "ok"]
    failed = [r for r in at if r["status"] != "ok"]
    V = [r["param.target.V_s"] for r in ok]
    style = dict(color=f"C{i}", marker="o", ms=4, label=f"h {h:g} m")
    axes[0].plot(V, [r["trim.input.throttle"] for r in ok], **style)
    axes[0].plot([r["param.target.V_s"] for r in failed], [1.02 + 0.02 * i] * len(failed), "x",
                 color=f"C{i}", ms=7, label="no trim" if i == len(heights) - 1 else None)
    axes[1].plot(V, [r["mode.longitudinal.short period.wn"] for r in ok], **style)
    axes[2].plot(V, [r["mode.longitudinal.phugoid.zeta"] for r in ok], **style)
axes[0].axhline(1.0, color="k", ls=":", lw=1)
axes[0].set_ylabel("trim throttle [0..1] (x: no trim)")
axes[1].set_ylabel("short-period natural frequency [rad/s]")
axes[2].set_ylabel("phugoid damping ratio [-]")
for ax in axes:
    ax.set_xlabel("airspeed V_s [m/s]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
fig.suptitle("Ultra Stick 25e: level-flight envelope campaign (linearize cases on a 10 x 3 grid)")
fig.tight_layout()

# %%
# The Monte Carlo run
# -------------------
# ``samples`` random draws; each dispersion has its own generator (from the campaign seed and its
# name), and every case its own seed for the turbulence and the sensor noise.
monte_carlo_spec = {
    "campaign": {"name": "ultrastick-sil-mc", "aircraft": "UltraStick25e", "samples": 40, "seed": 7},
    "case": {"kind": "sil", "controller": "baseline", "duration_s": 20.0},
    "dispersions": {
        "turbulence_wind20_mps": {"distribution": "uniform", "low": 0.5, "high": 4.0},
        "wind_speed_mps": {"distribution": "uniform", "low": 0.0, "high": 4.0},
        "wind_from_rad": {"distribution": "uniform", "low": 0.0, "high": 6.283185307179586},
        "sensor_bias.phi": {"distribution": "normal", "mean": 0.0, "sigma": 0.01},
    },
}
mc = campaign(monte_carlo_spec, results_folder / "monte-carlo", workers=1, plots=False)
ok = [r for r in mc.rows if r["status"] == "ok"]
print(f"{len(mc.rows)} SIL cases in {mc.wall_time_s:.1f} s, {len(ok)} ok")
summary = mc.summary()["metrics"]
for name in ("metric.phi.overshoot_pct", "metric.phi.rise_time_s", "metric.phi.rms_error", "metric.max_abs_beta"):
    s = summary[name]
    print(f"{name:<28} mean {s['mean']:8.4f}  std {s['std']:8.4f}  min {s['min']:8.4f}  max {s['max']:8.4f}")

# %%
# Histograms and one dependence
# -----------------------------
# A metric that a case could not measure (a step that never crossed 90 %) is missing from its row.
def column(name, rows=ok):
    return np.array([r.get(name, np.nan) for r in rows], dtype=float)


overshoot, rise = column("metric.phi.overshoot_pct"), column("metric.phi.rise_time_s")
rms, w20 = np.degrees(column("metric.phi.rms_error")), column("param.turbulence_wind20_mps")
print(f"cases without a rise time: {int(np.sum(np.isnan(rise)))}")
print(f"correlation of the overshoot with W20: {np.corrcoef(w20, overshoot)[0, 1]:.2f}")
fig, axes = plt.subplots(1, 3, figsize=(12, 4))
axes[0].hist(overshoot, bins=12, color="C0", edgecolor="k")
axes[0].set_xlabel("overshoot of the first bank step [%]")
axes[1].hist(rms, bins=12, color="C1", edgecolor="k")
axes[1].set_xlabel("RMS bank-angle tracking error [deg]")
for ax in axes[:2]:
    ax.set_ylabel("cases")
axes[2].plot(w20, overshoot, "C0o", ms=4)
axes[2].set_xlabel("turbulence: wind at 20 ft, W20 [m/s]")
axes[2].set_ylabel("overshoot of the first bank step [%]")
for ax in axes:
    ax.grid(True, lw=0.3)
axes[0].set_title(f"{len(ok)} SIL cases")
axes[1].set_title(f"rise time {np.nanmean(rise):.2f} +- {np.nanstd(rise, ddof=1):.2f} s")
axes[2].set_title("overshoot against turbulence")
fig.suptitle("Ultra Stick 25e, baseline law: Monte Carlo over turbulence, wind and bank-sensor bias")
fig.tight_layout()
