"""Benchmark (prints figures, no pass/fail) of the corner as a whole:

* seconds per :func:`suspension.system.corner.evaluate` (one corner on one road, the thermal fixed point
  included), first call (controller synthesis) and repeated;
* seconds for the ``python -m suspension system`` table (4 actuators × 6 controllers × 3 roads);
* seconds for the co-design front (:func:`suspension.system.codesign.front`, 72 corner evaluations);
* duty-sized candidates per second (:func:`suspension.system.codesign.candidate`: the scalar
  ``machine.design.evaluate`` with its thermal network, then the drive model over the duty's waveforms),
  and one small :func:`~suspension.system.codesign.duty_design` search with its FEA verification.

Run: ``PYTHONPATH=. python bench/system_bench.py [--fea] [--scheduler tcp://host:port]``. On a shared machine
compare ratios measured in one run, not absolute times.
"""

from __future__ import annotations

import argparse
import time


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--fea", action="store_true", help="FEA-verify the duty design (about a minute)")
    ap.add_argument("--scheduler", default=None, help="Dask scheduler address for the FEA verification")
    ap.add_argument("--samples", type=int, default=64)
    a = ap.parse_args()

    from suspension.report.system import system_rows
    from suspension.system import codesign
    from suspension.system.corner import Corner, evaluate

    t0 = time.perf_counter()
    evaluate(Corner(design="forced-air", controller="skyhook"), "C", 72)
    first = time.perf_counter() - t0
    n = 10
    t0 = time.perf_counter()
    for k in range(n):
        evaluate(Corner(design="forced-air", controller="skyhook"), "C", 60 + k)
    each = (time.perf_counter() - t0) / n
    print(f"evaluate(): first {first:6.2f} s, then {1e3 * each:6.1f} ms per corner and road")

    t0 = time.perf_counter()
    rows = system_rows()
    print(f"system table ({len(rows)} rows)         {time.perf_counter() - t0:6.2f} s")

    t0 = time.perf_counter()
    front = codesign.front()
    print(f"co-design front ({len(front)} corners × {len(codesign.ROAD_MIX)} roads) {time.perf_counter() - t0:6.2f} s")

    d = codesign.duty("skyhook")
    from suspension.system.corner_actuator import actuator

    x = actuator("forced-air").design.x
    t0 = time.perf_counter()
    m = 20
    for _ in range(m):
        codesign.candidate("halbach", "forced-air", x, d)
    rate = m / (time.perf_counter() - t0)
    print(f"duty candidates (scalar machine.design path)  {rate:8.1f} per s")

    t0 = time.perf_counter()
    r = codesign.duty_design("forced-air", "axial", samples=a.samples, verify_fea=a.fea, scheduler=a.scheduler)
    print(f"duty_design: {r.evaluations} candidates in {r.seconds:.1f} s ({r.evaluations / r.seconds:.1f}/s), "
          f"{r.feasible_count} feasible; lightest {r.design.total_mass:.2f} kg, {r.turns} turns, "
          f"{r.energy:.1f} Wh/100 km; total {time.perf_counter() - t0:.1f} s")
    if r.verified is not None:
        v = r.verified
        print(f"  FEA: force {v.fea_force:.0f} N (ratio {v.fea_ratio:.3f}), corrected {v.corrected}, "
              f"demag margin {v.demag_margin} kA/m")


if __name__ == "__main__":
    main()
