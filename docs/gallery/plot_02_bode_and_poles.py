"""
Bode plots and pole map of the Ultra Stick 25e
==============================================

:func:`uavtools.linearize` returns python-control ``StateSpace`` models with named states, inputs
and outputs: the full 13-state model and the truncated longitudinal, short-period and lateral ones,
as UMN ``linearize_UAV`` makes them. ``LinearModels.transfer_functions()`` gives the usual SISO
transfer functions of the reduced models, and ``LinearModels.modes()`` the mode table, each mode
named from its participation factors.

What to look at: the pitch-attitude response to the elevator has the phugoid peak near 0.66 rad/s
and rolls off past the short period (15 rad/s); the bank-angle response to the aileron is a pure
integrator above the spiral and below the roll subsidence, with the Dutch roll (5.6 rad/s) barely
visible on it but clear in the yaw rate over the rudder. On the pole map the reduced models' poles
sit on the full model's, except the spiral: in the full model it couples with the height and becomes
a very slow oscillation (period 2.5 h), in the lateral model it is the familiar real root (time
constant 111 s).
"""


import matplotlib.pyplot as plt
import numpy as np

import uavtools as ut

# %%
# Trim and linearize
# ------------------
trim = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
models = ut.linearize(trim)
for name, model in models.models.items():
    print(f"{name:<13} {model.nstates:2d} states, inputs {', '.join(model.input_labels)}")

# %%
# The mode table
# --------------
# One row per real mode or complex pair (the one with positive imaginary part). The zero modes of
# heading and position are left out here.
print(f"{'model':<13}{'mode':<17}{'eigenvalue [1/s]':>24}{'zeta':>8}{'wn [rad/s]':>12}{'period [s]':>12}"
      f"{'T [s]':>9}")
modes = [m for m in models.modes() if m.wn > 1e-3]
for m in modes:
    eig = f"{m.real:+.4f} {m.imag:+.4f}j" if m.imag else f"{m.real:+.4f}"
    period = f"{m.period:.2f}" if m.period else "-"
    tau = f"{m.time_constant:.3f}" if m.time_constant else "-"
    print(f"{m.model:<13}{m.name:<17}{eig:>24}{m.zeta:8.3f}{m.wn:12.3f}{period:>12}{tau:>9}")
full_spiral = next(m for m in models.modes() if m.model == "full" and m.name == "spiral")
print(f"full-model spiral: period {full_spiral.period / 3600:.1f} h")

# %%
# Bode plots
# ----------
# Each transfer function is a python-control ``TransferFunction``; evaluating it at ``1j * omega``
# gives the frequency response. The vertical lines mark the natural frequencies of the modes of the
# reduced model each plot comes from.
omega = np.logspace(-2, 2.5, 600)
tfs = models.transfer_functions()
wn = {(m.model, m.name): m.wn for m in modes}


def bode(axes, key, color, label):
    h = np.squeeze(tfs[key](1j * omega))
    axes[0].semilogx(omega, 20 * np.log10(np.abs(h)), color=color, label=label)
    axes[1].semilogx(omega, np.degrees(np.unwrap(np.angle(h))), color=color)


def mark(axes, model, names):
    for name in names:
        for ax in axes:
            ax.axvline(wn[(model, name)], color="0.5", ls=":", lw=1.0)
        axes[0].annotate(name, (wn[(model, name)], 0.0), xycoords=("data", "axes fraction"),
                         xytext=(3, 4), textcoords="offset points", fontsize=8, color="0.3",
                         rotation=90, va="bottom")


fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex=True)
bode(axes[:, 0], "theta/elevator", "C0", r"$\theta/\delta_e$")
bode(axes[:, 0], "q/elevator", "C1", r"$q/\delta_e$")
bode(axes[:, 0], "alpha/elevator", "C2", r"$\alpha/\delta_e$")
mark(axes[:, 0], "longitudinal", ["phugoid", "short period"])
bode(axes[:, 1], "phi/aileron", "C0", r"$\phi/\delta_a$")
bode(axes[:, 1], "p/aileron", "C1", r"$p/\delta_a$")
bode(axes[:, 1], "r/rudder", "C2", r"$r/\delta_r$")
bode(axes[:, 1], "beta/rudder", "C3", r"$\beta/\delta_r$")
mark(axes[:, 1], "lateral", ["spiral", "Dutch roll", "roll subsidence"])
axes[0, 0].set_title("longitudinal model (elevator)")
axes[0, 1].set_title("lateral-directional model (aileron, rudder)")
for ax in axes[0]:
    ax.set_ylabel("magnitude [dB] (rad/rad, 1/s)")
    ax.legend(fontsize=8, loc="upper right")
for ax in axes[1]:
    ax.set_ylabel("phase [deg]")
    ax.set_xlabel("frequency [rad/s]")
for ax in axes.flat:
    ax.grid(True, which="both", lw=0.3)
fig.suptitle("Ultra Stick 25e at 17 m/s: transfer functions of the reduced models")
fig.tight_layout()

# %%
# The pole map
# ------------
# Every model's eigenvalues, the full model's named. The right panel zooms on the origin, where the
# spirals lie beside the zero modes of heading and position (and the lateral model's heading, the
# longitudinal model's altitude).
markers = {"full": ("o", 9), "longitudinal": ("s", 6), "short_period": ("^", 6), "lateral": ("D", 5)}
fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [2, 1]})
for target in (ax, zoom):
    for i, (model, (marker, size)) in enumerate(markers.items()):
        chosen = [m for m in models.modes() if m.model == model]
        re = [m.real for m in chosen for s in ((1, -1) if m.imag else (1,))]
        im = [s * m.imag for m in chosen for s in ((1, -1) if m.imag else (1,))]
        target.plot(re, im, marker, ms=size, mfc="none", color=f"C{i}", ls="none", label=model)
    target.axhline(0.0, color="0.6", lw=0.8)
    target.axvline(0.0, color="0.6", lw=0.8)
    target.set_xlabel("real part [1/s]")
    target.set_ylabel("imaginary part [rad/s]")
    target.grid(True, lw=0.3)
for m in modes:
    if m.model == "full" and m.wn > 0.1:
        ax.annotate(m.name, (m.real, abs(m.imag)), xytext=(4, 4), textcoords="offset points", fontsize=8)
lateral_spiral = next(m for m in modes if m.model == "lateral" and m.name == "spiral")
zoom.set_xlim(-0.0105, 0.0015)
zoom.set_ylim(-0.0012, 0.0012)
zoom.ticklabel_format(style="sci", scilimits=(-2, 2))
zoom.annotate(f"full model: spiral\n(period {full_spiral.period / 3600:.1f} h)",
              (full_spiral.real, full_spiral.imag), xytext=(-80, 10), textcoords="offset points", fontsize=8,
              arrowprops=dict(arrowstyle="-", lw=0.5))
zoom.annotate(f"lateral model: spiral\n(T = {lateral_spiral.time_constant:.0f} s)",
              (lateral_spiral.real, 0.0), xytext=(5, -40), textcoords="offset points", fontsize=8,
              arrowprops=dict(arrowstyle="-", lw=0.5))
zoom.annotate("heading, position,\naltitude (near 0)", (0.0, 0.0), xytext=(-60, 45),
              textcoords="offset points", fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.5))
ax.legend(fontsize=8, loc="upper left")
ax.set_title("all poles")
zoom.set_title("near the origin")
fig.suptitle("Ultra Stick 25e at 17 m/s: poles of the linear models")
fig.tight_layout()
