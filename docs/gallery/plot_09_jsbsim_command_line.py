"""
A committed script in JSBSim's own program
==========================================

The generated aircraft fly in JSBSim's ``jsbsim`` program too. ``scripts/`` holds scripts written by
``uavtools script`` from trims on the rotating WGS84 Earth (the ``jsbsim`` program's): they set the
trimmed inputs, hold the airframe while the propeller spins up for 4 s, release it and log a CSV of
the UMN signals in SI units. This example runs ``scripts/UltraStick25e_elevator_doublet.xml`` (a
2 deg elevator doublet of 1 s, 1 s after the release) with the ``jsbsim`` executable that the jsbsim
wheel installs, writes the CSV into a temporary folder, and plots it. It then flies the same case
with uavtools' Python runner (same trim, same planet, the surfaces set directly, 100 Hz) and
plots that on top.

What to look at: the program's CSV and the Python runner are the same flight: the printed largest
differences are below 1e-8 of each response's peak, the largest in the height
(``tests/test_scripts.py`` asks for 1 %).
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from uavtools import layout
from uavtools.simulation import Doublet, simulate
from uavtools.simulation.jsbsim_script import PROJECT_SCRIPTS, SCRIPT_RATE_HZ, make_script

STEM = "UltraStick25e_elevator_doublet"

# %%
# Run the ``jsbsim`` program
# --------------------------
# The wheel puts ``jsbsim`` beside the Python executable. The program reads ``--script`` relative to
# ``--root`` unless it is absolute, and writes nothing unless the ``--outputpath`` folder exists;
# it ignores the script's ``dt``, so the rate it was trimmed at is given on the command line.
jsbsim = shutil.which("jsbsim", path=str(Path(sys.executable).parent)) or shutil.which("jsbsim")
root, scripts = layout.default_root(), layout.project_scripts()
out = Path(tempfile.mkdtemp(prefix="uavtools-jsbsim-"))
command = [jsbsim, "--root", str(root), "--script", str(scripts / f"{STEM}.xml"), "--outputpath", str(out),
           "--simulation-rate", f"{SCRIPT_RATE_HZ:g}", "--nohighlight"]
run = subprocess.run(command, capture_output=True, text=True, cwd=out, timeout=300)
print(f"{Path(jsbsim).name} exited with {run.returncode}; "
      f"warnings in its output: {sum('warning' in line.lower() for line in run.stdout.splitlines())}")
rows = np.genfromtxt(out / f"{STEM}.csv", delimiter=",", names=True)
print(f"{len(rows)} rows, columns: {', '.join(rows.dtype.names)}")

# %%
# The same flight in the Python runner
# ------------------------------------
# :data:`~uavtools.simulation.jsbsim_script.PROJECT_SCRIPTS` holds how each committed script was
# made. :func:`~uavtools.simulation.jsbsim_script.make_script` makes it again (into the temporary
# folder) and returns its trim; the Python runner flies that trim with the same doublet, no servos
# (the script sets the surfaces directly) and JSBSim at the script's rate.
aircraft, kwargs = PROJECT_SCRIPTS[STEM]
files = make_script(aircraft, output=out / f"{STEM}.xml", **kwargs)
doublet = kwargs["signals"][0]
log = simulate(trim=files.trim, inputs=Doublet(doublet.input, doublet.start_s, doublet.duration_s, doublet.amplitude),
               actuators=None, sensors=None, duration=kwargs["end_s"], jsbsim_rate=SCRIPT_RATE_HZ)
release = files.case.release_s
flown = rows["Time"] >= release - 1e-9
n = min(len(log), int(flown.sum()))

columns = [("uavtoolslogV_s_mps", "V_s", 1.0, "airspeed [m/s]"),
           ("alpha_rad", "alpha", 180 / np.pi, "angle of attack [deg]"),
           ("q_rad_s", "q", 180 / np.pi, "pitch rate [deg/s]"),
           ("theta_rad", "theta", 180 / np.pi, "pitch attitude [deg]"),
           ("uavtoolslogh_m", "h", 1.0, "height [m]")]
print(f"{'signal':<8}{'largest |jsbsim - python|':>27}{'/ response peak':>17}")
for column, signal, _, _ in columns:
    script, python = rows[column][flown][:n], log[signal][:n]
    peak = np.max(np.abs(python - python[0]))
    print(f"{signal:<8}{np.max(np.abs(script - python)):27.3e}{np.max(np.abs(script - python)) / peak:17.2e}")

# %%
# Plot the CSV
# ------------
# The program's time runs from the start of the spin-up; the release is at 4 s.
fig, axes = plt.subplots(len(columns), 1, figsize=(8, 10), sharex=True)
for ax, (column, signal, scale, label) in zip(axes, columns):
    ax.plot(rows["Time"], rows[column] * scale, "k", lw=2.2, label="jsbsim program (CSV)")
    ax.plot(release + log.time[:n], log[signal][:n] * scale, "C1--", lw=1.2, label="uavtools Python runner")
    ax.axvline(release, color="0.6", lw=0.8)
    ax.set_ylabel(label)
    ax.grid(True, lw=0.3)
axes[0].annotate("release", (release, 0.02), xycoords=("data", "axes fraction"), xytext=(3, 0),
                 textcoords="offset points", fontsize=8, color="0.4")
axes[0].legend(fontsize=8, loc="lower right")
axes[0].set_title("scripts/UltraStick25e_elevator_doublet.xml in the jsbsim program")
axes[-1].set_xlabel("time since the script's start [s]")
fig.tight_layout()
