"""Benchmark (prints figures, no pass/fail) of the drive and rig engines, side by side in one run.

Closed loop of paper Fig. 5 at the paper's values (U = 50 V, Δi = 0.5 A, L = 5 mH), on the Table II road and
Table III case 3:

* ``compiled``  — :func:`simulate_loop` (numba event loop, θ continuous, RK4 ≤ 5 µs), after warm-up;
* ``held-theta`` — the pure-numpy event loop (θ held ≤ 0.2 ms, eigen-decomposition);
* ``fixed 1 µs`` — the pure-Python RK4 reference at 1 µs with the bands checked every step; run over
  ``fixed_duration`` s and scaled to one simulated second (it costs about a minute per second).

Drum rig, generator mode (4 s from rest): the compiled RK4 against scipy LSODA (rtol 1e-9).

Times are CPU seconds of this process (``time.process_time``, robust to other load on a shared machine)
and wall seconds; ratios use CPU time. Also printed: switching counts and energies of the runs, the largest
device frequency against eq. (25).

    .venv/bin/python bench/converter_bench.py [duration_s] [fixed_duration_s]
"""

import sys
import time

import numpy as np

from suspension import table_ii_road, table_iii_road
from suspension.drive.converter import max_switching_frequency
from suspension.rig.workbench import phase_inductance_fea, simulate_rig
from suspension.system.closed_loop import simulate_loop, simulate_loop_fixed_step


def timed(fn):
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c0, time.perf_counter() - w0


def main(duration: float = 1.0, fixed_duration: float = 0.1) -> None:
    f25 = max_switching_frequency(50.0, 0.5, 5e-3)
    simulate_loop(road=table_ii_road(), duration=0.01)  # warm-up: numba compile or cache load
    print(f"closed loop, {duration:g} s simulated (CPU s / wall s); fixed step run over {fixed_duration:g} s and scaled")
    print(f"{'road':<12}{'compiled':>18}{'held-theta':>18}{'fixed 1 µs':>18}{'held/comp':>11}{'fixed/comp':>11}")
    for name, road in (("Table II", table_ii_road()), ("Table III-3", table_iii_road(3))):
        comp, cc, cw = timed(lambda road=road: simulate_loop(road=road, duration=duration))
        held, hc, hw = timed(lambda road=road: simulate_loop(road=road, duration=duration, method="held-theta"))
        _, fc, fw = timed(lambda road=road: simulate_loop_fixed_step(road=road, duration=fixed_duration, dt=1e-6))
        scale = duration / fixed_duration
        print(f"{name:<12}{cc:>9.3f} /{cw:>7.3f}{hc:>9.2f} /{hw:>7.2f}{fc * scale:>9.1f} /{fw * scale:>7.1f}"
              f"{hc / cc:>10.0f}×{fc * scale / cc:>10.0f}×")
        ec, eh = comp.energy(), held.energy()
        print(f"{'':<12}events {sum(s.size for s in comp.switch_times)} vs {sum(s.size for s in held.switch_times)}; "
              f"DC-side net {ec['battery_net']:.3f} vs {eh['battery_net']:.3f} J; copper {ec['copper_loss']:.3f} vs "
              f"{eh['copper_loss']:.3f} J; largest device frequency {comp.max_device_frequency:.0f} vs "
              f"{held.max_device_frequency:.0f} Hz (eq. (25): {f25:.0f} Hz)")
        print(f"{'':<12}compiled: {cc / duration:.3f} CPU s per simulated second")
    L = phase_inductance_fea()
    simulate_rig("generator", duration=0.1, inductance=L)  # warm-up
    a, ac, aw = timed(lambda: simulate_rig("generator", duration=4.0, inductance=L))
    b, bc, bw = timed(lambda: simulate_rig("generator", duration=4.0, inductance=L, method="lsoda"))
    err = np.abs(a.a_s - b.a_s).max() / np.abs(b.a_s).max()
    print(f"drum rig, generator, 4 s: compiled {ac:.3f} / {aw:.3f} s, LSODA {bc:.2f} / {bw:.2f} s, "
          f"ratio {bc / ac:.0f}×, largest relative difference of a_s {err:.1e}")


if __name__ == "__main__":
    args = [float(x) for x in sys.argv[1:3]]
    main(*args)
