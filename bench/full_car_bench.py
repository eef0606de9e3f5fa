"""Benchmark (prints figures against the limits, no pass/fail) of the full car:

* one random-road evaluation (two ISO 8608 tracks, class C at 72 km/h, 400 lines: phasors of the 18-state
  loop, one period synthesised, four corners' drive power) — limit 1 s;
* one manoeuvre (0.5 g turn, 3 s at 1 kHz with every corner's force clipped to its drive's range) — limit 2 s;
* the whole ``python -m suspension vehicle`` table (4 scenarios × 6 controllers).

Each figure is the best of ``repeats`` runs, uncached (``evaluate_road`` and ``evaluate_manoeuvre`` directly),
after one warm-up run that builds the LQR gains and the drive. The machine may be shared: say so with the
figures.

    .venv/bin/python bench/full_car_bench.py [repeats]
"""

import sys
import time


def best(fn, repeats: int) -> float:
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t0)
    return min(runs)


def main(repeats: int = 3) -> None:
    from suspension.report.full_car import rows
    from suspension.system.full_car_eval import evaluate_manoeuvre, evaluate_road
    from suspension.vehicle.two_track import SCENARIOS, two_track_road

    road = two_track_road("C", 20.0)
    for name in ("skyhook", "lqr+ff"):
        evaluate_road(name, road)
        evaluate_manoeuvre(name, SCENARIOS["turn"])
    for name in ("skyhook", "lqr+ff"):
        t_road = best(lambda name=name: evaluate_road(name, two_track_road("C", 20.0)), repeats)
        t_turn = best(lambda name=name: evaluate_manoeuvre(name, SCENARIOS["turn"]), repeats)
        print(f"{name:8s} random road {t_road:5.2f} s (limit 1 s)   0.5 g turn {t_turn:5.2f} s (limit 2 s)")
    t0 = time.perf_counter()
    rows()
    print(f"vehicle table (24 rows)          {time.perf_counter() - t0:5.2f} s")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
