"""Stock-aircraft benchmark: uavtools' trim and JSBSim's own trim on every stock aircraft of the jsbsim
wheel, on the same rotating Earth (WGS84) in the same run.

Points: ``benchmarks/stock_points.toml`` (one cruise point per aircraft, two for the supersonic jets,
chosen per type, each with its reason; the files that are no aircraft to trim are listed there with
why). Per point, in a child process of its own (so that no aircraft can hang the run or kill it):

* uavtools: ``open_plant(name, "jsbsim", "wgs84", define=...)`` and ``uavtools.trim``: success or the
  one-line reason (the exception's class and first line), wall time;
* JSBSim: ``jsbsim_trim`` (``do_simple_trim``, full mode) on the same plant's session at the same
  point (for a free gamma it gets uavtools' trimmed gamma, else -0.05 rad): success, wall time;
* agreement: |alpha_uavtools - alpha_JSBSim| where both trim;
* free-flight hold: 10 s of JSBSim flight from each trim with no input change (uavtools':
  ``uavtools.simulation.simulate`` with sensors and actuators off; JSBSim's: ``run()`` from its trim),
  the largest change of the airspeed and of the pitch over the run; the bar of issue 28 is
  < 0.3 m/s and < 0.005 rad;
* time ratio: uavtools' trim time over JSBSim's, each the median of ``TIMING_REPEATS`` trims of
  the point on the same plant (the first call's time, which includes one-off work such as
  JSBSim's first pass through the aircraft's functions, is kept beside it);
* phugoid: uavtools' linear phugoid (``uavtools.linearize``, full model) against a fit of JSBSim's
  own nonlinear flight from uavtools' trim after a 1 s elevator pulse (the airspeed from 5 s on,
  2.5 uavtools phugoid periods, at most 300 s, fitted with c + d t + e^(sigma t) (a cos wt + b sin
  wt)), and the eigenvalue of JSBSim's ``FGLinearization`` at uavtools' trim nearest to the fit.
  FGLinearization runs last in the child (it segfaults on some aircraft): a crash is reported as
  such and the row keeps everything measured before it.

Baseline: JSBSim's own trim in the same process, same plant, same point. Ratios are reported, not
enforced.

Run:  python benchmarks/stock_aircraft.py [--json] [--only NAME ...] [--timeout S] [--fglin-timeout S]
      [--no-fglin] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import statistics
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

POINTS_FILE = Path(__file__).with_name("stock_points.toml")
#: the hold bar of issue 28: 10 s of free flight from a trim
HOLD_SECONDS = 10.0
HOLD_DV_MPS = 0.3
HOLD_DTHETA_RAD = 0.005
#: each successful trim is timed this many times on the same plant (uavtools') or session
#: (JSBSim's), and the median is the time compared; the first call's time is kept beside it
TIMING_REPEATS = 3
#: the guessed flight path JSBSim gets for a free-gamma point that uavtools did not trim, rad
GLIDE_GUESS_RAD = -0.05


def load_points(path: Path = POINTS_FILE):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    return data["point"], data.get("skip", {})


def _reason(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    return f"{type(error).__name__}: {text[0] if text else ''}"


def _hold(V, theta):
    dV = float(np.max(np.abs(np.asarray(V) - V[0])))
    dtheta = float(np.max(np.abs(np.asarray(theta) - theta[0])))
    return {"dV_mps": dV, "dtheta_rad": dtheta,
            "holds": bool(dV < HOLD_DV_MPS and dtheta < HOLD_DTHETA_RAD)}


def fit_phugoid(t, y, guess):
    """Fit y(t) = c + d t + e^(sigma t) (a cos wt + b sin wt) starting from ``guess`` (complex
    eigenvalue); the linear coefficients are solved exactly for each (sigma, w). Returns the fitted
    eigenvalue and the rms residual over the oscillation's amplitude."""
    from scipy.optimize import least_squares
    t = np.asarray(t) - t[0]
    y = np.asarray(y)

    def basis(p):
        sigma, w = p
        e = np.exp(sigma * t)
        return np.column_stack([np.ones_like(t), t, e * np.cos(w * t), e * np.sin(w * t)])

    def residual(p):
        B = basis(p)
        coef, *_ = np.linalg.lstsq(B, y, rcond=None)
        return B @ coef - y
    fit = least_squares(residual, [guess.real, abs(guess.imag)], x_scale=[0.01, 0.1])
    B = basis(fit.x)
    coef, *_ = np.linalg.lstsq(B, y, rcond=None)
    amplitude = float(np.hypot(coef[2], coef[3]))
    rms = float(np.sqrt(np.mean(fit.fun ** 2)))
    return complex(fit.x[0], abs(fit.x[1])), rms / amplitude if amplitude > 0 else float("inf")


def _phugoid_of(models):
    for mode in models.modes():
        if mode.model == "full" and mode.name == "phugoid" and mode.imag > 0:
            return complex(mode.real, mode.imag)
    return None


def _nonlinear_phugoid(result, guess):
    """Fly JSBSim from uavtools' trim after a 1 s elevator pulse and fit the airspeed."""
    from uavtools.simulation import simulate
    from uavtools.simulation.signals import Step, Sum
    period = 2 * math.pi / guess.imag
    duration = min(300.0, max(30.0, 5.0 + 2.5 * period))
    last = None
    for amplitude in (0.02, -0.02):
        pulse = Sum((Step("elevator", 1.0, amplitude), Step("elevator", 2.0, -amplitude)))
        try:
            log = simulate(trim=result, inputs=pulse, duration=duration, sensors=None, actuators=None)
            break
        except Exception as error:          # a pulse beyond the elevator's travel: the other sign
            last = error
    else:
        raise last
    if log.status != "completed":
        return {"error": f"nonlinear run {log.status}: {log.message}"}
    keep = log.time >= 5.0
    fitted, rel_rms = fit_phugoid(log.time[keep], log["V_s"][keep], guess)
    return {"lambda": [fitted.real, fitted.imag], "rel_rms": rel_rms, "duration_s": duration}


def _jsbsim_hold(session, dt):
    fdm = session.fdm
    steps = int(round(HOLD_SECONDS / dt))
    V, theta = [fdm["velocities/vt-fps"] * 0.3048], [fdm["attitude/theta-rad"]]
    for _ in range(steps):
        fdm.run()
        V.append(fdm["velocities/vt-fps"] * 0.3048)
        theta.append(fdm["attitude/theta-rad"])
    return _hold(V, theta)


def _worker(point, conn, fglinearization):
    """Everything for one point; sends the row, then (maybe) the FGLinearization result."""
    import warnings
    warnings.filterwarnings("ignore")
    import uavtools as ut
    from uavtools.fdm import open_plant
    from uavtools.fdm.initial import initial_condition_of
    from uavtools.fdm.jsbsim_trim import jsbsim_trim
    from uavtools.simulation import simulate

    row = {"aircraft": point["aircraft"], "V_s": point["V_s"], "h": point["h"],
           "gamma": point.get("gamma", 0.0), "reason_point": point.get("reason", "")}
    free_gamma = point.get("gamma") == "free"
    target = {"V_s": float(point["V_s"]), "h": float(point["h"])}
    if free_gamma:
        target["gamma"] = None
    elif "gamma" in point:
        target["gamma"] = float(point["gamma"])
    target.update({name: float(v) for name, v in point.get("inputs", {}).items()})
    started = time.perf_counter()
    try:
        plant = open_plant(point["aircraft"], "jsbsim", "wgs84", define=point.get("define"))
    except BaseException as error:
        row.update(load_error=_reason(error), ut_ok=False, ut_reason=_reason(error), jsb_ok=None)
        conn.send(row)
        return
    row["load_s"] = time.perf_counter() - started
    ic = initial_condition_of(plant.session)
    result = None
    started = time.perf_counter()
    try:
        result = ut.trim(plant, target)
        times = [result.wall_time_s] + [ut.trim(plant, target).wall_time_s
                                         for _ in range(TIMING_REPEATS - 1)]
        row.update(ut_ok=True, ut_time_s=statistics.median(times), ut_first_time_s=times[0],
                   ut_alpha=result.state["alpha"], ut_gamma=result.state["gamma"],
                   ut_residual=result.max_residual)
    except BaseException as error:
        row.update(ut_ok=False, ut_time_s=time.perf_counter() - started, ut_reason=_reason(error))
    guess = None
    if result is not None:
        try:
            log = simulate(trim=result, duration=HOLD_SECONDS, sensors=None, actuators=None)
            row["ut_hold"] = _hold(log["V_s"], log["theta"]) if log.status == "completed" else \
                {"holds": False, "error": f"{log.status}: {log.message}"}
        except BaseException as error:
            row["ut_hold"] = {"holds": False, "error": _reason(error)}
        try:
            models = ut.linearize(result)
            guess = _phugoid_of(models)
            # the fastest growth of the open-loop linear model: a hold over 10 s is not to be had
            # from an equilibrium that doubles its disturbances within a second
            row["ut_growth_per_s"] = float(np.max(np.real(np.linalg.eigvals(models.full.A))))
            row["ut_phugoid"] = [guess.real, guess.imag] if guess is not None else None
        except BaseException as error:
            row["linearize_error"] = _reason(error)
        if guess is not None:
            try:
                row["nl_phugoid"] = _nonlinear_phugoid(result, guess)
            except BaseException as error:
                row["nl_phugoid"] = {"error": _reason(error)}
    jsb_target = {"V_s": target["V_s"], "h": target["h"], "psi": ic["psi"]}
    if free_gamma:
        jsb_target["gamma"] = row.get("ut_gamma", GLIDE_GUESS_RAD)
    elif "gamma" in target:
        jsb_target["gamma"] = target["gamma"]
    try:
        def jsbsim_once():
            return jsbsim_trim(plant.session, jsb_target, latitude=ic["latitude"],
                               longitude=ic["longitude"])
        outcome = jsbsim_once()
        times = [outcome.wall_time_s]
        for _ in range(TIMING_REPEATS - 1 if outcome.success else 0):
            outcome = jsbsim_once()          # the last one's state is where JSBSim's hold starts
            times.append(outcome.wall_time_s)
        row.update(jsb_ok=outcome.success, jsb_time_s=statistics.median(times),
                   jsb_first_time_s=times[0], jsb_alpha=outcome.values.get("alpha"))
        if outcome.success:
            row["jsb_hold"] = _jsbsim_hold(plant.session, plant.fdm.get_delta_t())
    except BaseException as error:
        row.update(jsb_ok=False, jsb_reason=_reason(error))
    conn.send(row)
    if not (fglinearization and result is not None and guess is not None):
        return
    import jsbsim
    plant.apply(result.x, result.u)
    dt = plant.fdm.get_delta_t()
    started = time.perf_counter()
    A = np.array(jsbsim.FGLinearization(plant.fdm).system_matrix)
    elapsed = time.perf_counter() - started
    plant.fdm.set_dt(dt)
    out = {"time_s": elapsed, "finite": bool(np.all(np.isfinite(A)))}
    if out["finite"]:
        out["eigenvalues"] = [[e.real, e.imag] for e in np.linalg.eigvals(A)]
    conn.send(out)


def run_point(point, timeout_s, fglin_timeout_s, fglinearization):
    context = mp.get_context("spawn")
    parent, child = context.Pipe(duplex=False)
    process = context.Process(target=_worker, args=(point, child, fglinearization))
    started = time.perf_counter()
    process.start()
    child.close()
    row = None
    if parent.poll(timeout_s):
        try:
            row = parent.recv()
        except EOFError:                    # the child died: let it finish dying
            process.join(5)
    if row is None:
        alive = process.is_alive()
        if alive:
            process.terminate()
        process.join()
        why = (f"timed out after {timeout_s:g} s" if alive else
               f"child died (exit code {process.exitcode})")
        return {"aircraft": point["aircraft"], "V_s": point["V_s"], "h": point["h"],
                "gamma": point.get("gamma", 0.0), "ut_ok": False, "ut_reason": why, "jsb_ok": None,
                "wall_s": time.perf_counter() - started}
    fg = None
    if fglinearization and row.get("ut_phugoid"):
        if parent.poll(fglin_timeout_s):
            try:
                fg = parent.recv()
            except EOFError:
                fg = None
        if fg is None:
            process.join(5)                 # the pipe closed: let a crashing child finish dying
            alive = process.is_alive()
            if alive:
                process.terminate()
            process.join()
            code = process.exitcode
            fg = {"error": f"timed out after {fglin_timeout_s:g} s" if alive else
                  f"crashed (signal {-code})" if code is not None and code < 0 else f"exit code {code}"}
    process.join(5)
    if process.is_alive():
        process.terminate()
        process.join()
    if fg is not None:
        row["fglin"] = fg
    row["wall_s"] = time.perf_counter() - started
    _compare_phugoids(row)
    return row


def _compare_phugoids(row):
    nl = row.get("nl_phugoid") or {}
    if "lambda" not in nl:
        return
    fitted = complex(*nl["lambda"])
    ours = complex(*row["ut_phugoid"])
    row["ut_phugoid_error"] = abs(ours - fitted) / abs(fitted)
    fg = row.get("fglin") or {}
    if fg.get("eigenvalues"):
        eig = [complex(*e) for e in fg["eigenvalues"]]
        nearest = min(eig, key=lambda e: abs(e - fitted))
        fg["phugoid"] = [nearest.real, nearest.imag]
        row["fglin_phugoid_error"] = abs(nearest - fitted) / abs(fitted)


def summary(rows):
    both = [r for r in rows if r["ut_ok"] and r.get("jsb_ok")]
    only_jsb = [r for r in rows if not r["ut_ok"] and r.get("jsb_ok")]
    only_ut = [r for r in rows if r["ut_ok"] and not r.get("jsb_ok")]
    ratios = [r["ut_time_s"] / r["jsb_time_s"] for r in both if r["jsb_time_s"] > 0]
    ut_times = [r["ut_time_s"] for r in rows if "ut_time_s" in r]
    jsb_times = [r["jsb_time_s"] for r in rows if "jsb_time_s" in r]
    alpha = [abs(r["ut_alpha"] - r["jsb_alpha"]) for r in both]
    worst = max(zip(alpha, (r["aircraft"] for r in both)), default=(float("nan"), None))
    ut_trimmed = [r for r in rows if r["ut_ok"]]
    ut_holds = [r for r in ut_trimmed if r.get("ut_hold", {}).get("holds")]
    jsb_trimmed = [r for r in rows if r.get("jsb_ok")]
    jsb_holds = [r for r in jsb_trimmed if r.get("jsb_hold", {}).get("holds")]
    return {
        "points": len(rows), "aircraft": len({r["aircraft"] for r in rows}),
        "both_trim": len(both), "only_jsbsim": len(only_jsb), "only_uavtools": len(only_ut),
        "neither": len(rows) - len(both) - len(only_jsb) - len(only_ut),
        "median_ratio_uavtools_to_jsbsim_where_both": statistics.median(ratios) if ratios else None,
        "median_uavtools_s_all_points": statistics.median(ut_times) if ut_times else None,
        "median_jsbsim_s_all_points": statistics.median(jsb_times) if jsb_times else None,
        "slowest_uavtools_s": max(ut_times, default=None),
        "worst_alpha_diff_rad": worst[0], "worst_alpha_diff_aircraft": worst[1],
        "uavtools_holds": f"{len(ut_holds)}/{len(ut_trimmed)}",
        "jsbsim_holds": f"{len(jsb_holds)}/{len(jsb_trimmed)}",
        "converged_but_does_not_hold": [f"{r['aircraft']}@{r['V_s']:g}" + _growth_note(r)
                                        for r in ut_trimmed if not r.get("ut_hold", {}).get("holds")],
        "only_jsbsim_list": [f"{r['aircraft']}@{r['V_s']:g}" for r in only_jsb],
        "only_uavtools_list": [f"{r['aircraft']}@{r['V_s']:g}" for r in only_ut],
        "phugoid_uavtools_error": [(r["aircraft"], r["ut_phugoid_error"]) for r in rows
                                   if "ut_phugoid_error" in r],
        "phugoid_fglin_error": [(r["aircraft"], r["fglin_phugoid_error"]) for r in rows
                                if "fglin_phugoid_error" in r],
        "fglin_failures": [(r["aircraft"], r["fglin"]["error"]) for r in rows
                           if "error" in r.get("fglin", {})],
    }


def _growth_note(row) -> str:
    """For a trim that does not hold: how fast its open-loop linear model grows, if it does."""
    growth = row.get("ut_growth_per_s")
    if growth is None or growth <= 0.0:
        return ""
    return f" (open-loop unstable: +{growth:.2f}/s, doubles in {math.log(2) / growth:.2g} s)"


def _ms(value):
    return f"{1e3 * value:.1f}" if value is not None else ""


def _hold_cell(hold):
    if not hold:
        return ""
    if "error" in hold:
        return f"no: {hold['error'][:60]}"
    mark = "ok" if hold["holds"] else "**no**"
    return f"{hold['dV_mps']:.2g} / {hold['dtheta_rad']:.2g} {mark}"


def markdown(rows, s):
    lines = ["| aircraft | point | JSBSim trim (ms) | uavtools trim (ms) | ratio | d alpha (rad) | "
             "hold uavtools dV m/s / dtheta rad | hold JSBSim | phugoid: uavtools / FGLinearization "
             "vs nonlinear fit |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        gamma = " gamma free" if r.get("gamma") == "free" else ""
        point = f"{r['V_s']:g} m/s, {r['h'] / 1000:g} km{gamma}"
        if r.get("jsb_ok") is None:
            jsb = "not run"
        else:
            jsb = ("yes " if r["jsb_ok"] else "no ") + _ms(r.get("jsb_time_s"))
            if r.get("jsb_reason"):
                jsb += f" (not run: {r['jsb_reason'][:60]})"
        if r["ut_ok"]:
            ours = f"yes {_ms(r['ut_time_s'])}"
        else:
            reason = r.get("ut_reason", "").replace("|", "/")
            ours = f"no {_ms(r.get('ut_time_s'))}: {reason[:140]}"
        ratio = (f"{r['ut_time_s'] / r['jsb_time_s']:.2f}" if r["ut_ok"] and r.get("jsb_ok")
                 and r.get("jsb_time_s") else "")
        dalpha = (f"{abs(r['ut_alpha'] - r['jsb_alpha']):.1e}" if r["ut_ok"] and r.get("jsb_ok")
                  else "")
        phugoid = ""
        if "ut_phugoid_error" in r:
            phugoid = f"{100 * r['ut_phugoid_error']:.2g} %"
            if "fglin_phugoid_error" in r:
                phugoid += f" / {100 * r['fglin_phugoid_error']:.2g} %"
            elif "fglin" in r:
                phugoid += f" / {r['fglin'].get('error', 'not finite')}"
        elif "error" in (r.get("nl_phugoid") or {}):
            phugoid = f"fit: {r['nl_phugoid']['error'][:50]}"
        elif r["ut_ok"] and not r.get("ut_phugoid"):
            phugoid = r.get("linearize_error", "no oscillatory phugoid")[:60]
        lines.append(f"| {r['aircraft']} | {point} | {jsb} | {ours} | {ratio} | {dalpha} | "
                     f"{_hold_cell(r.get('ut_hold'))} | {_hold_cell(r.get('jsb_hold'))} | {phugoid} |")
    ratio = s["median_ratio_uavtools_to_jsbsim_where_both"]
    lines += ["", f"{s['points']} points on {s['aircraft']} aircraft: both trim {s['both_trim']}, only "
              f"JSBSim {s['only_jsbsim']}, only uavtools {s['only_uavtools']}, neither {s['neither']}. "
              f"Median time ratio uavtools / JSBSim where both trim: "
              f"{ratio:.2f}" if ratio is not None else "n/a",
              f"Median trim time over all points: uavtools {_ms(s['median_uavtools_s_all_points'])} ms, "
              f"JSBSim {_ms(s['median_jsbsim_s_all_points'])} ms; slowest uavtools "
              f"{_ms(s['slowest_uavtools_s'])} ms. Worst alpha difference {s['worst_alpha_diff_rad']:.2e} "
              f"rad ({s['worst_alpha_diff_aircraft']}). Free-flight holds (< {HOLD_DV_MPS} m/s, "
              f"< {HOLD_DTHETA_RAD} rad over {HOLD_SECONDS:g} s): uavtools {s['uavtools_holds']}, "
              f"JSBSim {s['jsbsim_holds']}."]
    if s["converged_but_does_not_hold"]:
        lines.append("uavtools trims that converged but do not hold: "
                     + ", ".join(s["converged_but_does_not_hold"]) + ".")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="only these aircraft")
    parser.add_argument("--points", type=Path, default=POINTS_FILE, help="the points file (TOML)")
    parser.add_argument("--timeout", type=float, default=120.0,
                        help="seconds one point may take before FGLinearization (default 120)")
    parser.add_argument("--fglin-timeout", type=float, default=30.0,
                        help="seconds FGLinearization may take per point (default 30)")
    parser.add_argument("--no-fglin", action="store_true", help="skip FGLinearization")
    parser.add_argument("--markdown", type=Path, help="also write the markdown table to this file")
    args = parser.parse_args(argv)
    points, skipped = load_points(args.points)
    if args.only:
        points = [p for p in points if p["aircraft"] in args.only]
    started = time.perf_counter()
    rows = []
    for point in points:
        row = run_point(point, args.timeout, args.fglin_timeout, not args.no_fglin)
        rows.append(row)
        if True:
            print(f"{row['aircraft']} {row['V_s']:g} m/s: uavtools {'ok' if row['ut_ok'] else 'no'}, "
                  f"JSBSim {row.get('jsb_ok')}, {row['wall_s']:.1f} s", file=sys.stderr, flush=True)
    s = summary(rows)
    s["wall_s"] = time.perf_counter() - started
    table = markdown(rows, s)
    if args.markdown:
        args.markdown.write_text(table + "\n")
    if args.json:
        print(json.dumps({"rows": rows, "summary": s, "skipped": skipped}, default=str))
        return 0
    print(table)
    print("\nskipped: " + "; ".join(f"{k}: {v}" for k, v in skipped.items()))
    print(f"wall time {s['wall_s']:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
