"""
The Ultra Stick 25e in FlightGear
=================================

Every generated aircraft folder is also a FlightGear package. ``scripts/flightgear_check.py`` flies
it in FlightGear 2020.3, headless (Xvfb with Mesa's software renderer, in its own D-Bus session):
FlightGear starts the aircraft in the air, trims it with its own JSBSim and flies it hands off; the
check then flies FlightGear's trimmed start again with the wheel's ``jsbsim`` program and compares
bank, pitch, airspeed and height. At the end it takes a screenshot of the helicopter view with
ImageMagick's ``import``.

When FlightGear (``fgfs``), ``Xvfb``, ``dbus-run-session`` and ``import`` are installed, this example
runs the check for 20 s of simulated flight (3 to 5 minutes of wall time on a 2-core machine:
some 40 s to load, then FlightGear flies at about a sixth of real time under the software renderer)
and shows the screenshot it took. Otherwise it shows the screenshot committed in
``docs/gallery/data/``, taken by the same command on 2026-12-25, and the numbers of that run. The
printed output says which of the two is shown.

What to look at: the printed table, how closely FlightGear's hands-off flight follows the wheel's
JSBSim from the same start (the check's bounds: 2 deg of bank, 0.4 deg of pitch, 0.1 m/s, 5 m);
FlightGear's flight log is the same to the last digit from run to run. The screenshot shows the view
the check selects over telnet once the flight runs (FlightGear's helicopter view, ``view-number=1``:
the package's chase distance, three spans, behind the aircraft and 0.3 of it above) over the
airfield FlightGear starts at, 100 m up, at midsummer noon: the generated model (the wing from the
description's span and chord, the fuselage and tails in fixed proportions, the control surfaces in
orange) seen from behind. FlightGear places its clouds at random, so the sky differs between runs.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

from uavtools import layout

SECONDS = 20.0

# %%
# Is FlightGear here?
# -------------------
# Debian installs ``fgfs`` in ``/usr/games``; the check script is in the project's ``scripts/``.
path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"
missing = [p for p in ("fgfs", "Xvfb", "dbus-run-session", "import") if shutil.which(p, path=path) is None]
tree = layout.source_tree()
check = tree / "scripts" / "flightgear_check.py" if tree is not None else None
if check is None or not check.is_file():
    missing.append("scripts/flightgear_check.py (a source tree)")
print("FlightGear check: " + ("runs now" if not missing else f"not run, missing {', '.join(missing)}"))

# %%
# Fly it, or take the committed screenshot
# ----------------------------------------
# The check writes its logs, its report (``flightgear_check.json``) and ``screenshot.png`` into
# ``--out``: a temporary folder. A free telnet port is picked, so that it does not collide with
# another FlightGear on this machine.
report, screenshot, source = None, None, None
if not missing:
    out = Path(tempfile.mkdtemp(prefix="uavtools-gallery-fg-"))
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    run = subprocess.run([sys.executable, str(check), "UltraStick25e", "--seconds", f"{SECONDS:g}",
                          "--out", str(out), "--port", str(port)],
                         capture_output=True, text=True, timeout=1800, cwd=out)
    print(run.stdout.strip())
    if (out / "screenshot.png").is_file() and (out / "flightgear_check.json").is_file():
        report = json.loads((out / "flightgear_check.json").read_text())
        screenshot, source = out / "screenshot.png", "taken just now by this example"
if screenshot is None:
    # data/ sits beside this file; sphinx-gallery runs an example from its own folder, without
    # ``__file__``
    try:
        here = Path(__file__).resolve().parent
    except NameError:
        here = Path.cwd()
    data = here / "data"
    report = json.loads((data / "flightgear_ultrastick25e.json").read_text())
    screenshot, source = data / "flightgear_ultrastick25e.png", f"committed, taken on {report['date']}"
print(f"screenshot shown: {source}")

# %%
# How the flight compared
# -----------------------
# The largest differences over the flight between FlightGear and the wheel's JSBSim 1.3.3 flying the
# same start, against the check's bounds, and the check's samples every 5 s.
print(f"status: {report['status']}; within the bounds: {report['ok']}; flown {report.get('flown_s', 0):.1f} s")
for quantity, value in report.get("flightgear_vs_wheel", {}).items():
    print(f"  |FlightGear - wheel| {quantity:<13} {value:8.4f}   (bound {report['bounds'][quantity]:g})")
for s in report.get("samples", []):
    print(f"  t {s['t_s']:5.1f} s  bank {s['bank_deg']:+6.3f} (wheel {s['wheel_bank_deg']:+6.3f}) deg  "
          f"pitch {s['pitch_deg']:+6.3f} ({s['wheel_pitch_deg']:+6.3f}) deg  "
          f"airspeed {s['airspeed_mps']:6.3f} ({s['wheel_airspeed_mps']:6.3f}) m/s")

# %%
# The screenshot
# --------------
image = plt.imread(screenshot)
fig, ax = plt.subplots(figsize=(8, 6))
ax.imshow(image)
ax.set_axis_off()
ax.set_title(f"UltraStick25e in FlightGear 2020.3 after {SECONDS:g} s hands off ({source})", fontsize=10)
fig.tight_layout()
