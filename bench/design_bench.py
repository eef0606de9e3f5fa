"""Design optimisation bench: the full NSGA-II study (every topology × cooling), its FEA verification and
run times on this machine, and the light study the chapter reads.

    python bench/design_bench.py            # full study (pymoo population 60 × 80 generations), timed
    python bench/design_bench.py --light    # the chapter's light study, timed, without writing it
    python bench/design_bench.py --record   # recompute the light study and store it (suspension/machine/design/design_study.json)
    python bench/design_bench.py --dask     # the verification sweep on a local Dask cluster instead of a process pool

Timings are wall-clock seconds (``time.perf_counter``) with ``--workers`` processes (default 2, the machine's cores).
"""

from __future__ import annotations

import argparse
import time

import pandas as pd

from suspension.machine import design as dz
from suspension.machine.design_topology import TOPOLOGIES
from suspension.machine.thermal import COOLINGS
from suspension.report.design import design_rows


def report(study: dict, label: str, wall: float) -> None:
    print(f"\n== {label}: wall {wall:.1f} s (optimisation {study['seconds']['optimisation']:.1f} s, "
          f"FEA verification {study['seconds']['verification']:.1f} s)")
    evals = sum(f.evaluations for f in study["fronts"].values())
    print(f"   {evals} design evaluations over {len(study['fronts'])} fronts; per front (s):")
    for c in COOLINGS:
        print("   " + c.ljust(11) + "  ".join(f"{t} {study['fronts'][(t, c)].seconds:5.1f} "
                                             f"({len(study['fronts'][(t, c)].designs)} designs)" for t in TOPOLOGIES))
    print(f"   FEA-checked designs: {len(study.get('checked', []))}")
    print(pd.DataFrame(design_rows(study)).set_index("cooling").to_string(na_rep="n/a"))
    print("   lightest per topology and cooling (analytical, kg):")
    for c in COOLINGS:
        print("   " + c.ljust(11) + "  ".join(
            f"{t} {study['fronts'][(t, c)].lightest.total_mass:6.2f}" if study["fronts"][(t, c)].lightest else f"{t}   none"
            for t in TOPOLOGIES))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--light", action="store_true")
    ap.add_argument("--record", action="store_true")
    ap.add_argument("--dask", action="store_true")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    if a.record:
        t = time.perf_counter()
        s = dz.record_study(workers=a.workers)
        report(s, "light study recorded", time.perf_counter() - t)
        return
    args = dz.LIGHT if a.light else dz.FULL
    scheduler = None
    cluster = None
    if a.dask:
        from distributed import LocalCluster

        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, dashboard_address=None)
        scheduler = cluster.scheduler_address
    try:
        t = time.perf_counter()
        s = dz.design_study(**args, seed=16, workers=a.workers, scheduler=scheduler)
        report(s, ("light" if a.light else "full") + f" study, {args}", time.perf_counter() - t)
    finally:
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    main()
