"""Benchmark (prints figures, no pass/fail) of the control chapter:

* the verified H∞ bisection (SLICOT SB10FD) against python-control's ``hinfsyn`` (SB10AD) on the
  MathWorks benchmark: seconds, reported γ and the H∞ norm each controller actually achieves
  (``hinfsyn`` is run ``repeats`` times, for its timing);
* seconds for the ``python -m suspension control`` table (6 controllers × 4 classes × 6 speeds);
* seconds for one controller evaluation on a random road (phasors + drive model);
* the saturated loop (time integration with the drive's voltage-limited force range) against the linear
  result on class D at 130 km/h, where the linear rows flag the voltage limit.

    .venv/bin/python bench/control_bench.py [repeats]
"""

import sys
import time

import numpy as np


def main(repeats: int = 2) -> None:
    t0 = time.perf_counter()
    import control as ct

    print(f"import control                    {time.perf_counter() - t0:6.2f} s")
    from suspension.report import control as R
    from suspension.system import control as C
    from suspension.system import control_benchmark as cb
    from suspension.system.control_hinf import closed_loop_norm, generalized_plant, synthesize

    print("beta   ours: gamma (verified)  s    | hinfsyn: reported gamma, achieved norm, s")
    for beta in cb.BETAS:
        P = generalized_plant(cb.BENCHMARK_CAR, "passive", cb.ACTUATOR_BANDWIDTH, beta)
        t0 = time.perf_counter()
        res = synthesize(P)
        t_ours = time.perf_counter() - t0
        runs = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            K0, _, g0, _ = ct.hinfsyn(P, 2, 1)
            runs.append((float(g0), closed_loop_norm(P, K0), time.perf_counter() - t0))
        text = "; ".join(f"{g:.4f}, {n:.4f}, {s:.1f}" for g, n, s in runs)
        print(f"{beta:<5}  {res.gamma:.4f} ({res.calls} SB10FD calls) {t_ours:5.2f} | {text}")
    print("published (MathWorks example, as recalled):", cb.PUBLISHED["gamma"])

    t0 = time.perf_counter()
    C.controller("hinf")
    print(f"H∞ design for the paper's car      {time.perf_counter() - t0:6.2f} s")
    road = C.iso8608_road("C", 20.0)
    ctrl = C.controller("skyhook")
    t0 = time.perf_counter()
    for _ in range(20):
        C.evaluate(ctrl, road)
    print(f"one evaluation (phasors + drive)   {(time.perf_counter() - t0) / 20 * 1e3:6.1f} ms")
    t0 = time.perf_counter()
    rows = R.table_rows()
    print(f"control table ({len(rows)} rows)        {time.perf_counter() - t0:6.2f} s")
    ok = np.mean([r["within_limits"] for r in rows])
    print(f"share of rows within limits        {100 * ok:6.1f} %")

    from suspension.system.control_saturation import simulate_saturated

    road = C.iso8608_road("D", 130 / 3.6)
    print("class D, 130 km/h: law, a_w linear / saturated (m/s²), force RMS linear / saturated (N), clipped share, s")
    for name in ("passive", "skyhook", "lqr", "hinf"):
        c = C.controller(name)
        lin = C.evaluate(c, road)
        t0 = time.perf_counter()
        sat = simulate_saturated(c, road)
        dt = time.perf_counter() - t0
        print(f"  {name:<8} {lin['a_w']:.3f} / {sat['a_w']:.3f}   {lin['force_rms']:.0f} / {sat['force_rms']:.0f}   "
              f"{100 * sat['saturated_share']:.1f} %   {dt:.1f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2)
