"""Benchmark (prints figures, no pass/fail) of the axisymmetric FEA: scikit-fem form assembly against the
precomputed element data, in one run.

* "forms": a new mesh and basis per solve, the module-level weak forms of
  :mod:`suspension.machine.fea.forms` assembled by ``skfem.asm`` at every Newton step (B–H curves evaluated
  at the quadrature points each time), ``Tᵀ K T`` condensation, cold start;
* "fast": :func:`suspension.machine.fea.solve` — cached mesh and element data, one material evaluation
  per step, bincount assembly, warm start across widget updates, memoised repeats.

Both run the same damped Newton (:func:`suspension.machine.fea.newton`). Every time is reported also in
*LU-equivalents*: seconds divided by the best time of one sparse LU of a P2 Laplace-type matrix of the same
mesh (same ordering options), which removes most of the machine's speed and load from the comparison. The
FEA view's end-to-end update (solve + figure + PNG) is timed in-process and, if ``jupyter_client`` can start
the venv's kernel, inside a real kernel.

    .venv/bin/python bench/fem_bench.py
"""

from __future__ import annotations

import statistics
import time
from dataclasses import replace

import numpy as np
from scipy.sparse import coo_matrix
from skfem import Basis, ElementTriP0, ElementTriP2, MeshTri

from suspension.machine.fea import (
    COARSE_H,
    CONVERGED_H,
    clear_cache,
    coil_current_density,
    laplace_lu_seconds,
    newton,
    solve,
    table_v_model,
)
from suspension.machine.fea.forms import FormProblem
from suspension.machine.fea.pitch import ARMATURE, MAGNET, POLE, ROD, _easy_axis, _lines, _regions
from suspension.machine.magnets import MU0


def forms_solve(model, h):
    """A solve through scikit-fem's forms: new mesh and basis, materials evaluated in every assembly, cold Newton."""
    r, z = _lines(model, h, 3.0)
    mesh = MeshTri.init_tensor(r, z)
    basis = Basis(mesh, ElementTriP2())
    reg = _regions(model, mesh)
    g = model.grade
    mag = reg == MAGNET
    nu_mag = 1 / (MU0 * g.recoil_permeability)
    er, ez = _easy_axis(model, mesh.p[:, mesh.t].mean(axis=1))
    br0 = g.remanence_at(model.magnet_temperature)
    J = coil_current_density(model, mesh)
    x = basis.doflocs
    tol = 1e-9 * model.tau
    fixed = (np.abs(x[0]) < tol) | (np.abs(x[0] - x[0].max()) < tol)
    top = (np.abs(x[1] - x[1].max()) < tol) & ~fixed
    bot = (np.abs(x[1] - x[1].min()) < tol) & ~fixed
    free = np.flatnonzero(~fixed & ~top)
    col = -np.ones(basis.N, int)
    col[free] = np.arange(free.size)
    ti, bi = np.flatnonzero(top), np.flatnonzero(bot)
    ti, bi = ti[np.argsort(x[0, ti])], bi[np.argsort(x[0, bi])]
    T = coo_matrix((np.r_[np.ones(free.size), -np.ones(ti.size)], (np.r_[free, ti], np.r_[col[free], col[bi]])),
                   shape=(basis.N, free.size)).tocsr()
    problem = FormProblem(basis, T, np.where(mag, nu_mag, 1 / MU0), J,
                          steel=[(reg == ARMATURE, model.armature_steel), (np.isin(reg, (POLE, ROD)), model.pole_steel)],
                          nu_magnet=np.where(mag, nu_mag, 0.0), brr=np.where(mag, er * br0, 0.0),
                          brz=np.where(mag, ez * br0, 0.0))
    result = newton(problem, 1e-8, 30)
    u = basis.interpolate(T @ result.a)
    rq = np.asarray(basis.global_coordinates())[0]
    Jq = np.asarray(basis.with_element(ElementTriP0()).interpolate(J))
    force = float(np.sum(Jq * (-u.grad[1]) * 2 * np.pi * rq * basis.dx))
    return force, result.factorizations, free.size


def best(fn, repeats=3):
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = fn()
        out.append(time.perf_counter() - t0)
    return min(out), value


def kernel_widget_latency(updates=8):
    """Median and max (s) of FEA-view updates driven inside a real IPython kernel (jupyter_client)."""
    try:
        from jupyter_client.manager import start_new_kernel
    except ImportError:
        return None
    code_setup = (
        "import time, matplotlib\nmatplotlib.use('module://matplotlib_inline.backend_inline')\n"
        "from suspension.views.machine_widgets import fea_explorer\nfrom suspension.views.controls import find_sliders\n"
        "v = fea_explorer(); sl = {s.description: s for s in find_sliders(v)}\n")
    code_run = (
        f"ts = []\nfor k in range({updates}):\n    t0 = time.perf_counter(); sl['coil NI (A·turns)'].value = 1250 + 25 * k\n"
        "    ts.append(time.perf_counter() - t0)\nprint('LAT', ' '.join(f'{t:.4f}' for t in ts))\n")
    km, kc = start_new_kernel(kernel_name="python3")
    try:
        kc.execute_interactive(code_setup, timeout=120, output_hook=lambda m: None)
        lines = []

        def hook(msg):
            if msg["msg_type"] == "stream":
                lines.append(msg["content"]["text"])
        kc.execute_interactive(code_run, timeout=240, output_hook=hook)
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    text = "".join(lines)
    if "LAT" not in text:
        return None
    ts = [float(x) for x in text.split("LAT", 1)[1].split()]
    return statistics.median(ts), max(ts)


def main() -> None:
    model = table_v_model("axial")
    solve(model, 0.006, cache=False)
    forms_solve(model, 0.006)  # warm-up (imports, first assembly)
    print("Axisymmetric FEA of one pole pitch, axial Table V design (forces in N; times best of 3)\n")
    print(f"{'h (mm)':>6} {'DOFs':>6} {'LU (s)':>8} {'forms (s)':>10} {'LU-eq':>6} {'N_LU':>4} | {'fast cold':>10} "
          f"{'LU-eq':>6} {'N_LU':>4} | {'fast warm':>10} {'LU-eq':>6} {'N_LU':>4} | {'F forms':>9} {'F fast':>9}")
    for h in (COARSE_H, CONVERGED_H):
        lu = laplace_lu_seconds(model, h)
        t_old, (f_old, n_old, dofs) = best(lambda h=h: forms_solve(model, h))

        def cold(h=h):
            clear_cache()
            return solve(model, h)
        t_cold, s_cold = best(cold)
        prev = solve(replace(model, ampere_turns_a=1200.0), h)
        t_warm, s_warm = best(lambda h=h, prev=prev: solve(replace(model, ampere_turns_a=1251.0), h, cache=False, initial=prev))
        print(f"{1e3 * h:6.1f} {dofs:6d} {lu:8.4f} {t_old:10.3f} {t_old / lu:6.1f} {n_old:4d} | {t_cold:10.3f} "
              f"{t_cold / lu:6.1f} {s_cold.lu_factorizations:4d} | {t_warm:10.3f} {t_warm / lu:6.1f} "
              f"{s_warm.lu_factorizations:4d} | {f_old:9.4f} {s_cold.lorentz_force():9.4f}")
    t_memo, _ = best(lambda: solve(model, CONVERGED_H))
    print(f"\nrepeated solve of the same model (memoised): {1e3 * t_memo:.3f} ms")

    # the FEA view, end to end in this process: solve (warm) + quantities + figure + PNG
    import io

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from suspension.views.machine_widgets import render_fea
    _, _, s = render_fea(1226.0, 20.0)
    times = []
    for k in range(6):
        t0 = time.perf_counter()
        fig, _, s = render_fea(1250.0 + 25 * k, 20.0, initial=s)
        fig.savefig(io.BytesIO(), format="png")
        plt.close(fig)
        times.append(time.perf_counter() - t0)
    print(f"FEA view update in-process (solve + figure + PNG): median {1e3 * statistics.median(times):.0f} ms, "
          f"max {1e3 * max(times):.0f} ms")
    lat = kernel_widget_latency()
    if lat is None:
        print("FEA view update in a real kernel: not measured (jupyter_client or the kernel unavailable)")
    else:
        print(f"FEA view update in a real kernel (slider change to PNG in the widget): median {1e3 * lat[0]:.0f} ms, "
              f"max {1e3 * lat[1]:.0f} ms")


if __name__ == "__main__":
    main()
