"""Benchmark of the vehicle engine and views (prints figures, no pass/fail).

    .venv/bin/python bench/vehicle_bench.py [--views]

1. ``from_rest`` on the Table II road over 1.5 s (the book's grid, 1800 samples per second): the
   modal propagation of today's package against scipy ``solve_ivp`` (RK45, rtol 1e-8, atol 1e-12,
   dense output at the same times) and against the previous implementation (one 4×4 product per
   sample after ``expm`` of the step; one ``expm`` per sample on a non-uniform grid), all timed in
   this run, with the largest deviation from the modal result.
2. ``--views``: update latency of the quarter-car views in a real IPython kernel on the inline PNG
   path (the slider's value set from the kernel, the view's callback run, the PNG rendered by the
   inline backend's ``display``), median and 95th percentile.
"""

from __future__ import annotations

import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from suspension.vehicle.quarter_car import state_space
from suspension.vehicle.requirements import time_grid
from suspension.vehicle.response import _steady_states, from_rest
from suspension.vehicle.road import table_ii_road


def previous_from_rest_states(ss, road, t):
    """The previous implementation's state trajectory (kept here as the timing reference)."""
    xss = _steady_states(ss, road, t)
    tau = t - t[0]
    out = np.empty((t.size, 4, 4))
    dt = tau[1]
    if np.allclose(np.diff(tau), dt, rtol=1e-9, atol=1e-15):
        step = expm(ss.A * dt)
        out[0] = np.eye(4)
        for k in range(1, t.size):
            out[k] = step @ out[k - 1]
    else:
        for k, tk in enumerate(tau):
            out[k] = expm(ss.A * tk)
    return xss + out @ (-xss[0])


def best_of(fn, repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def engine() -> None:
    ss, road = state_space(), table_ii_road()
    t = time_grid(road, 1.5)
    rng = np.random.default_rng(1)
    t_nu = np.r_[0.0, np.sort(rng.uniform(0, 1.5, t.size - 1))]

    def rhs(tt, x):
        return ss.A @ x + ss.B[:, 0] * road.displacement(tt)

    ref = lambda: solve_ivp(rhs, (0, 1.5), np.zeros(4), method="RK45", t_eval=t, rtol=1e-8, atol=1e-12)  # noqa: E731
    exact = from_rest(ss, road, t)
    x = np.column_stack([exact[k] for k in ("z_s", "z_u", "v_s", "v_u")])
    scale = np.abs(x).max(axis=0)
    t_new = best_of(lambda: from_rest(ss, road, t))
    t_ivp = best_of(ref, 3)
    t_old = best_of(lambda: previous_from_rest_states(ss, road, t), 3)
    t_new_nu = best_of(lambda: from_rest(ss, road, t_nu))
    t_old_nu = best_of(lambda: previous_from_rest_states(ss, road, t_nu), 1)
    err_ivp = np.max(np.abs(ref().y.T - x) / scale)
    err_old = np.max(np.abs(previous_from_rest_states(ss, road, t) - x) / scale)
    nu = from_rest(ss, road, t_nu)
    x_nu = np.column_stack([nu[k] for k in ("z_s", "z_u", "v_s", "v_u")])
    err_nu = np.max(np.abs(previous_from_rest_states(ss, road, t_nu) - x_nu) / scale)
    print(f"from_rest, Table II road, 1.5 s, {t.size} samples (best of repeated runs, this process)")
    print(f"  modal propagation (package)          {1e3 * t_new:9.2f} ms")
    print(f"  solve_ivp RK45 rtol 1e-8             {1e3 * t_ivp:9.2f} ms   ratio {t_ivp / t_new:7.1f}x   "
          f"max deviation {err_ivp:.1e} (relative to each state's peak)")
    print(f"  previous: expm step + 4x4 loop       {1e3 * t_old:9.2f} ms   ratio {t_old / t_new:7.1f}x   "
          f"max deviation {err_old:.1e}")
    print(f"  non-uniform grid, modal              {1e3 * t_new_nu:9.2f} ms")
    print(f"  non-uniform grid, previous expm/smpl {1e3 * t_old_nu:9.2f} ms   ratio {t_old_nu / t_new_nu:7.1f}x   "
          f"max deviation {err_nu:.1e}")


if __name__ == "__main__":
    engine()
    if "--views" in sys.argv:
        sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
        from vehicle_views_bench import main as views  # noqa: E402  (kernel-based, see that file)

        views()
