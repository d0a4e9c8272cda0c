"""Campaign benchmark: cases per second on 1 and 2 local workers and a local Dask cluster.

Two campaigns of the Ultra Stick 25e, no airframe dispersions (one plant per chunk):
- SIL: ``--sil-cases`` (default 200) baseline-controller runs of 20 s in turbulence, wind and
  sensor bias dispersed;
- sweep: ``--sweep-points`` (default 1000) trim + linearize points over airspeed and height.

Baseline, measured in the same run: a plain loop over the same cases (one plant, opened once,
reused for every case; no records). Reported for every executor: wall time, cases per second,
per-case overhead against the plain loop ((campaign time x workers - plain time) / cases) and for
2 workers the scaling efficiency (plain time / (2 x campaign time)). Not enforced.

Run:  python benchmarks/campaign_benchmark.py [--sil-cases N] [--sweep-points N] [--json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time

from uavtools.campaigns import campaign, load_spec
from uavtools.campaigns.cases import _Plants, run_case


def _sil(cases: int) -> dict:
    return {"campaign": {"name": "bench-sil", "samples": cases, "seed": 5},
            "case": {"kind": "sil", "duration_s": 20.0, "environment": {"turbulence_wind20_mps": 2.0}},
            "dispersions": {"wind_speed_mps": {"distribution": "uniform", "low": 0.0, "high": 3.0},
                            "wind_from_rad": {"distribution": "uniform", "low": 0.0, "high": 6.28},
                            "sensor_bias.p": {"distribution": "normal", "mean": 0.0, "sigma": 0.005}}}


def _sweep(points: int) -> dict:
    heights = 4
    return {"campaign": {"name": "bench-sweep", "chunk_size": 25},
            "case": {"kind": "linearize"},
            "dispersions": {"target.h": {"grid": {"start": 50.0, "stop": 500.0, "num": heights}},
                            "target.V_s": {"grid": {"start": 14.0, "stop": 24.0, "num": max(1, points // heights)}}}}


def _plain(raw: dict) -> float:
    """The same cases in a plain loop on one plant (no chunks, no records)."""
    spec = load_spec(raw)
    cases = spec.cases()
    plants = _Plants(spec)
    started = time.perf_counter()
    for case in cases:
        run_case(spec, case, plants)
    wall = time.perf_counter() - started
    plants.close()
    return wall


def _measure(name: str, raw: dict, dask_address) -> dict:
    n = load_spec(raw).case_count
    warm = json.loads(json.dumps(raw))
    warm["campaign"]["samples"] = 2 if "samples" in warm["campaign"] else 1
    for d in warm["dispersions"].values():
        if "grid" in d and isinstance(d["grid"], dict):
            d["grid"]["num"] = min(d["grid"]["num"], 2)
    _plain(warm)                                 # imports and first plant out of the timing
    if dask_address is not None:
        campaign(warm, dask=dask_address, progress=False)     # the Dask workers' imports too
    plain = _plain(raw)
    rows = {"plain loop": {"wall_time_s": plain, "workers": 1}}
    for label, kwargs, workers in (("1 worker", {"workers": 1}, 1), ("2 workers", {"workers": 2}, 2),
                                   ("dask, 2 workers", {"dask": dask_address}, 2)):
        if kwargs.get("dask", 1) is None:
            continue
        with tempfile.TemporaryDirectory() as out:
            started = time.perf_counter()
            result = campaign(raw, out, plots=False, progress=False, **kwargs)
            wall = time.perf_counter() - started
        assert not result.missing, result.reasons
        rows[label] = {"wall_time_s": wall, "workers": workers}
    for row in rows.values():
        row["cases_per_second"] = n / row["wall_time_s"]
        row["overhead_per_case_ms"] = 1e3 * (row["wall_time_s"] * row["workers"] - plain) / n
        row["scaling_efficiency"] = plain / (row["workers"] * row["wall_time_s"])
    return {"campaign": name, "cases": n, "executors": rows}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sil-cases", type=int, default=200)
    parser.add_argument("--sweep-points", type=int, default=1000)
    parser.add_argument("--no-dask", action="store_true", help="skip the local Dask cluster")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    cluster = None
    if not args.no_dask:
        from distributed import LocalCluster
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    try:
        address = cluster.scheduler_address if cluster is not None else None
        results = [_measure("SIL, 20 s each", _sil(args.sil_cases), address),
                   _measure("trim + linearize sweep", _sweep(args.sweep_points), address)]
    finally:
        if cluster is not None:
            cluster.close()
    if args.json:
        print(json.dumps({"results": results}))
        return 0
    for r in results:
        print(f"{r['campaign']}: {r['cases']} cases")
        print(f"  {'executor':<18} {'wall s':>8} {'cases/s':>9} {'overhead ms/case':>17} {'scaling eff.':>13}")
        for label, row in r["executors"].items():
            print(f"  {label:<18} {row['wall_time_s']:8.2f} {row['cases_per_second']:9.2f} "
                  f"{row['overhead_per_case_ms']:17.2f} {row['scaling_efficiency']:13.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
