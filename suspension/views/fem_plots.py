"""Figures of the magnetic-design chapter: flux plots like paper Figs 10–11, gap field, forces, magnets.

Every figure uses the handbook style (:mod:`suspension.views.style`); lengths in mm, flux densities
in T, fields in kA/m, forces in N. Flux plots outline the magnet, pole (or rod), coils and armature.
"""

from __future__ import annotations

import html

import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np
from matplotlib.patches import Patch, Rectangle

from ..machine.fea import AIR, ARMATURE, COIL_A, COIL_B, GAP_LAYER, MAGNET, POLE, ROD
from ..machine.fea.pitch import Solution
from ..machine.magnets import MU0, grade, intrinsic_polarization, working_point
from . import style

OUTLINE = {"magnet": "#D55E00", "steel": "#CC79A7", "coil": "#56B4E9", "armature": "#F0E442"}


def _rectangles(model) -> list[tuple[str, float, float, float, float]]:
    """Material rectangles of one pitch (kind, r0, r1, z0, z1), m."""
    tau = model.tau
    r1, rc, r2, r3 = model.d1 / 2, model.d1 / 2 + model.clearance, model.d2 / 2, model.d3 / 2
    out = []
    if model.configuration == "axial":
        out += [("steel", 0, r1, -model.hp / 2, model.hp / 2), ("magnet", 0, r1, model.hp / 2, tau / 2),
                ("magnet", 0, r1, -tau / 2, -model.hp / 2)]
    else:
        out += [("steel", 0, model.rod_diameter / 2, -tau / 2, tau / 2),
                ("magnet", model.rod_diameter / 2, r1, -tau / 2, tau / 2)]
    s = ((model.shift + tau / 2) % tau) - tau / 2
    for zc in (s - tau / 2, s, s + tau / 2):
        z0, z1 = max(zc - tau / 4, -tau / 2), min(zc + tau / 4, tau / 2)
        if z1 > z0:
            out.append(("coil", rc, r2, z0, z1))
    out.append(("armature", r2, r3, -tau / 2, tau / 2))
    return out


def outline(ax: plt.Axes, model, pitches: int = 2) -> None:
    """Draw the outlines of magnet, pole/rod, coils and armature over ``pitches`` pole pitches (mm)."""
    for k in range(pitches):
        for kind, r0, r1, z0, z1 in _rectangles(model):
            ax.add_patch(Rectangle((1e3 * r0, 1e3 * (z0 + k * model.tau)), 1e3 * (r1 - r0), 1e3 * (z1 - z0), fill=False,
                                   ec=OUTLINE[kind], lw=1.3 if kind != "coil" else 1.0,
                                   ls="-" if kind != "coil" else (0, (3, 2))))


def _outline_legend(ax: plt.Axes, model) -> None:
    names = {"magnet": "magnet", "steel": "steel pole" if model.configuration == "axial" else "steel rod",
             "coil": "coils", "armature": "armature"}
    ax.legend(handles=[Patch(fc="none", ec=OUTLINE[k], label=v) for k, v in names.items()], loc="upper left",
              bbox_to_anchor=(0.0, -0.12), ncol=2, fontsize=9, frameon=False)


def plot_flux(solution: Solution, ax: plt.Axes | None = None, levels: int = 24, title: str = "",
              vmax: float | None = None, colorbar: bool = True, legend: bool = True) -> plt.Axes:
    """``|B|`` (colour, T) and flux lines (contours of ``r A_φ`` from the nodal DOFs) over two pole pitches
    (the second mirrored anti-periodically), with the material outlines. ``|B|`` is drawn per cell of the
    tensor mesh (the mean of its two triangles) and the flux lines are contours of the vertex values."""
    if ax is None:
        _, ax = style.figure(size=(4.2, 6.2))
    m = solution.model
    d = solution.disc
    nr, nz = d.r_lines.size, d.z_lines.size
    p = solution.mesh.p
    psi = (p[0] * solution.nodal_potential()).reshape(nr, nz)        # tensor mesh: vertices r-major
    bmag = solution.b_magnitude()
    cell_b = bmag[d._cell_tris].mean(axis=1).reshape(nr - 1, nz - 1)  # mean of the two triangles of a cell
    vmax = max(2.0, float(np.percentile(bmag, 99.5))) if vmax is None else vmax
    lim = float(np.abs(psi).max()) or 1.0
    lv = np.linspace(-lim, lim, levels)
    r_mm = 1e3 * d.r_lines
    for k, sign in ((0, 1.0), (1, -1.0)):
        z_mm = 1e3 * (d.z_lines + k * m.tau)
        pc = ax.pcolormesh(r_mm, z_mm, cell_b.T, cmap="viridis", vmin=0, vmax=vmax, shading="flat", rasterized=True)
        ax.contour(r_mm, z_mm, sign * psi.T, levels=lv, colors="w", linewidths=0.6, linestyles="solid")
    outline(ax, m)
    if colorbar:
        ax.figure.colorbar(pc, ax=ax, label="|B| (T)", shrink=0.8)
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.grid(False)
    ax.set_aspect("equal")
    ax.set_xlim(0, 1e3 * (m.d3 / 2 + m.outer_air))
    ax.set_ylim(-1e3 * m.tau / 2, 1e3 * 1.5 * m.tau)
    style.panel_title(ax, title or f"{m.configuration} magnetization")
    if legend:
        _outline_legend(ax, m)
    return ax


def plot_gap_field(solutions: dict[str, Solution], ax: plt.Axes | None = None) -> plt.Axes:
    """Radial flux density (T) at the mean winding radius along one pitch."""
    if ax is None:
        _, ax = style.figure(size="wide")
    for (label, s), ls in zip(solutions.items(), ("-", (0, (6, 3)), (0, (2, 2)))):
        z, br = s.gap_profile()
        ax.plot(z / s.model.tau * 180, br, label=label, linestyle=ls)
    ax.set_xlabel("electrical angle along the pitch (°)")
    ax.set_ylabel("$B_r$ at mid-winding (T)")
    ax.axhline(0, color="k", lw=0.6)
    ax.legend()
    return ax


def plot_regions(solution: Solution, ax: plt.Axes | None = None, legend: bool = True) -> plt.Axes:
    """The materials of one pole pitch (the geometry the FEA solves), lengths in mm."""
    from matplotlib.colors import ListedColormap

    if ax is None:
        _, ax = style.figure(size=(3.6, 4.4))
    names = {AIR: "air", MAGNET: "magnet", POLE: "steel pole", ARMATURE: "laminated armature",
             COIL_A: "coil A", COIL_B: "coil B", ROD: "steel rod", GAP_LAYER: "clearance"}
    colors = {AIR: "#ffffff", MAGNET: "#d9534f", POLE: "#999999", ARMATURE: "#555555", COIL_A: "#e6a23c",
              COIL_B: "#f3d19e", ROD: "#999999", GAP_LAYER: "#dff0ff"}
    codes = sorted(names)
    cmap = ListedColormap([colors[c] for c in codes])
    p, t = solution.mesh.p, solution.mesh.t
    tri = mtri.Triangulation(1e3 * p[0], 1e3 * p[1], t.T)
    ax.tripcolor(tri, facecolors=np.searchsorted(codes, solution.regions), cmap=cmap, vmin=-0.5,
                 vmax=len(codes) - 0.5, shading="flat", rasterized=True)
    present = [c for c in codes if np.any(solution.regions == c)]
    if legend:
        ax.legend(handles=[Patch(fc=colors[c], ec="k", label=names[c]) for c in present], fontsize=9,
                  loc="upper left", bbox_to_anchor=(1.0, 1.0))
    ax.set_aspect("equal")
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.grid(False)
    style.panel_title(ax, f"{solution.model.configuration}: one pole pitch")
    return ax


def plot_grades(names: list[str], t_min: float = -40.0, t_max: float = 220.0, axes=None):
    """Remanence (T) and intrinsic coercivity (kA/m) of some grades against temperature (°C), up to their ``T_max``."""

    if axes is None:
        _, axes = style.figure(1, 2, size="row2")
    dashes = ["-", (0, (6, 3)), (0, (2, 2)), (0, (5, 2, 1, 2)), (0, (8, 2)), (0, (1, 1))]
    for n, ls in zip(names, dashes * 3):
        g = grade(n)
        T = np.linspace(max(t_min, g.valid_min), min(t_max, g.max_temperature), 100)
        axes[0].plot(T, [g.remanence_at(x) for x in T], label=n, linestyle=ls)
        axes[1].plot(T, [g.coercivity_j_at(x) / 1e3 for x in T], label=n, linestyle=ls)
    axes[0].set_ylabel("$B_r$ (T)")
    axes[1].set_ylabel("$H_{cJ}$ (kA/m)")
    style.panel_title(axes[0], "(a) remanence")
    style.panel_title(axes[1], "(b) intrinsic coercivity")
    for ax in axes:
        ax.set_xlabel("magnet temperature (°C)")
    axes[1].legend(fontsize=9, ncol=2)
    return axes


def plot_working_points(name: str, permeance_coefficient: float, temperatures: list[float],
                        opposing_field: float = 0.0, ax: plt.Axes | None = None) -> plt.Axes:
    """Second-quadrant B–H (T, kA/m): recoil lines, the intrinsic curve's knee and the load line at several temperatures."""

    g = grade(name)
    if ax is None:
        _, ax = style.figure(size="wide")
    hmin = -1.1 * g.coercivity_j
    H = np.linspace(hmin, 0, 300)
    for T, ls in zip(temperatures, ("-", (0, (6, 3)), (0, (2, 2)), (0, (5, 2, 1, 2)))):
        hk = g.knee_field_at(T)
        line, = ax.plot(H / 1e3, MU0 * H + intrinsic_polarization(g, H, T), label=f"{T:.0f} °C", linestyle=ls)
        ax.plot([hk / 1e3], [MU0 * hk + 0.9 * g.remanence_at(T)], "x", color=line.get_color(), ms=8)
        wp = working_point(g, permeance_coefficient, T, opposing_field)
        ax.plot(wp.field / 1e3, wp.flux_density, "o", color=line.get_color())
    ax.plot(H / 1e3, -MU0 * permeance_coefficient * (H + opposing_field), "k--", lw=1,
            label=f"load line $P_c$ = {permeance_coefficient:.2f}")
    ax.set_xlim(hmin / 1e3, 0)
    ax.set_ylim(0, 1.1 * g.remanence)
    ax.set_xlabel("H (kA/m)")
    ax.set_ylabel("B (T)")
    style.panel_title(ax, f"{name}: B–H (× knee, ● working point)")
    ax.legend(fontsize=9)
    return ax


def plot_force_curves(currents: np.ndarray, forces: dict[str, np.ndarray], positions: np.ndarray,
                      position_forces: dict[str, np.ndarray], tau: float, axes=None):
    """Force per pole (N) against coil current (A·turns), and against position over a pitch (electrical °)."""
    if axes is None:
        _, axes = style.figure(1, 2, size="row2")
    marks = ("o-", "s--", "^:")
    for (label, f), mk in zip(forces.items(), marks):
        axes[0].plot(currents, f, mk, label=label, ms=4)
    axes[0].set_xlabel("coil current (A·turns)")
    axes[0].set_ylabel("force per pole (N)")
    style.panel_title(axes[0], "(a) against current")
    for (label, f), mk in zip(position_forces.items(), marks):
        axes[1].plot(positions / tau * 180, f, mk, label=label, ms=4)
    axes[1].set_xlabel("position (electrical °)")
    axes[1].set_ylabel("force per pole (N)")
    style.panel_title(axes[1], "(b) against position")
    for ax in axes:
        ax.legend(fontsize=9)
    return axes


def plot_demagnetization(rows: list[dict], ax: plt.Axes | None = None) -> plt.Axes:
    """Magnet volume beyond the knee (%) against temperature (°C), one curve per coil current (A·turns)."""
    if ax is None:
        _, ax = style.figure(size="wide")
    currents = sorted({r["ampere_turns"] for r in rows})
    for at, ls in zip(currents, ("-", (0, (6, 3)), (0, (2, 2)), (0, (5, 2, 1, 2)))):
        sel = [r for r in rows if r["ampere_turns"] == at]
        ax.plot([r["temperature_C"] for r in sel], [r["beyond_knee_pct"] for r in sel], "o", linestyle=ls,
                label=f"{at:.0f} A·turns: beyond the knee")
        ax.plot([r["temperature_C"] for r in sel], [r["beyond_onset_pct"] for r in sel], ".", linestyle=ls, alpha=0.5,
                label=f"{at:.0f} A·turns: beyond the onset")
    ax.set_xlabel("magnet temperature (°C)")
    ax.set_ylabel("magnet volume (%)")
    ax.set_yscale("symlog", linthresh=1.0)
    ax.legend(fontsize=8.5, ncol=2)
    return ax


def fea_figure(solution: Solution, quantities: dict, demag=None):
    """The FEA view's figure (flux plot) and its HTML table of numbers (for the live and precomputed explorers)."""

    fig, ax = style.figure(size=(4.6, 6.4))
    plot_flux(solution, ax, legend=True)
    rows = [("force per pole", "N", f"{quantities['force_per_pole']:.1f}"),
            ("Maxwell-stress check", "N", f"{quantities['maxwell_force']:.1f}"),
            ("one-pole flux", "mWb", f"{1e3 * quantities['one_pole_flux']:.2f}"),
            ("mean |B| near the pole", "T", f"{quantities['flux_density_pole']:.3f}"),
            ("mean |B| at the winding", "T", f"{quantities['flux_density_armature']:.3f}")]
    if demag is not None:
        rows += [("magnet volume beyond the knee", "%", f"{100 * demag.fraction_beyond_knee:.1f}"),
                 ("most negative H in the magnet", "kA/m", f"{demag.min_field / 1e3:.0f}")]
    body = "".join(f"<tr><td style='text-align:left'>{html.escape(q)}</td><td>{html.escape(u)}</td><td>{v}</td></tr>"
                   for q, u, v in rows)
    table = f"<table class='hb-numbers'><tr><th>quantity</th><th>unit</th><th>value</th></tr>{body}</table>"
    if demag is not None and demag.fraction_beyond_onset > 0:
        table += ("<p style='color:#b00'><b>Demagnetization:</b> "
                  f"{100 * demag.fraction_beyond_onset:.1f} % of the magnet volume is past the onset of irreversible "
                  f"loss at {demag.temperature:.0f} °C (knee at {demag.knee_field / 1e3:.0f} kA/m); choose a "
                  "higher-coercivity grade or a lower temperature.</p>")
    return fig, table
