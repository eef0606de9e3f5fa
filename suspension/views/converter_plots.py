"""Figures of the converter chapter (drawing only; the numbers come from :mod:`suspension.drive`)."""

from __future__ import annotations

import numpy as np

from ..drive.converter import (
    DriveResult,
    HysteresisBridge,
    TwoPhaseActuator,
    max_switching_frequency,
    simulate_drive,
    switching_frequency,
)
from ..system.closed_loop import LoopResult
from ..vehicle.response import Response
from . import style

PHASE_COLORS = (style.PALETTE[0], style.PALETTE[4])


def plot_drive(result: DriveResult, band: float, window: tuple[float, float] | None = None, axes=None,
               zoom: float = 0.0008):
    """Both phases under hysteresis control, in four panels:

    (a) phase currents inside their ``±Δi`` bands over ``window`` (s); (b) a zoom of ``zoom`` s at the
    window's start, where the bridge-voltage pulses and the current ramps can be seen one by one;
    (c) the bridge voltage averaged over each switching period (duty cycle ``(1 + ū/U)/2``) — what the
    pulses deliver on average, rather than a solid block of pulses; (d) force and reference.
    """
    if axes is None:
        _, axes = style.figure(4, 1, size=(7.0, 8.4))
    t_all = result.t
    lo, hi = (t_all[0], t_all[-1]) if window is None else window
    m = (t_all >= lo) & (t_all <= hi)
    t = 1e3 * t_all[m]
    for i, iref, name, col in ((result.i_a, result.i_a_ref, "A", PHASE_COLORS[0]),
                               (result.i_b, result.i_b_ref, "B", PHASE_COLORS[1])):
        axes[0].plot(t, i[m], color=col, lw=0.9, label=f"$i_{name}$")
        axes[0].fill_between(t, iref[m] - band, iref[m] + band, color=col, alpha=0.18, lw=0)
    axes[0].set_ylabel("current (A)")
    axes[0].set_xlabel("t (ms)")
    axes[0].legend(loc="center right", ncols=2)
    style.panel_title(axes[0], f"(a) phase currents in their ±{band:g} A bands")

    z = (t_all >= lo) & (t_all <= lo + zoom)
    tz = 1e3 * t_all[z]
    ax = axes[1]
    ax.step(tz, result.u_a[z], where="post", color=PHASE_COLORS[0], lw=1.0, label="$u_A$")
    ax.set_ylabel("$u_A$ (V)")
    ax.set_xlabel("t (ms)")
    ax2 = ax.twinx()
    ax2.grid(False)
    ax2.plot(tz, result.i_a[z], color="k", lw=1.0, label="$i_A$")
    ax2.plot(tz, result.i_a_ref[z] + band, color="k", lw=0.6, ls=":")
    ax2.plot(tz, result.i_a_ref[z] - band, color="k", lw=0.6, ls=":")
    ax2.set_ylabel("$i_A$ (A)")
    style.panel_title(ax, f"(b) zoom on {1e3 * zoom:.1f} ms: pulses of $u_A$ and the ramps of $i_A$")

    for ph, name, col in ((0, "A", PHASE_COLORS[0]), (1, "B", PHASE_COLORS[1])):
        tm, um = result.mean_voltage(ph)
        k = (tm >= lo) & (tm <= hi)
        axes[2].plot(1e3 * tm[k], um[k], color=col, lw=1.2, label=f"$\\bar u_{name}$")
    axes[2].set_ylabel("mean voltage (V)")
    axes[2].set_xlabel("t (ms)")
    axes[2].legend(loc="center right", ncols=2)
    style.panel_title(axes[2], "(c) bridge voltage averaged over each switching period")

    axes[3].plot(t, result.force[m], color=style.PALETTE[2], lw=0.9)
    axes[3].axhline(result.force_reference, color="k", ls="--", lw=1.0)
    axes[3].set_ylabel("force (N)")
    axes[3].set_xlabel("t (ms)")
    style.panel_title(axes[3], "(d) actuator force (reference dashed)")
    return axes


def switching_sweep(actuator: TwoPhaseActuator, bridge: HysteresisBridge, speeds: np.ndarray,
                    forces: np.ndarray, duration: float = 0.004) -> np.ndarray:
    """Simulated device frequency of phase A (Hz) at ``θ ≈ π/2`` (``sin θ ≈ 1``, constant back-EMF)
    for each (force reference, speed): rows forces, columns speeds."""
    out = np.zeros((len(forces), len(speeds)))
    for i, F in enumerate(forces):
        for j, v in enumerate(speeds):
            r = simulate_drive(actuator, bridge, force_reference=float(F), speed=float(v), duration=duration)
            ts = r.switch_times[0]
            out[i, j] = (ts.size - 1) / 2 / (ts[-1] - ts[0]) if ts.size > 2 else 0.0
    return out


def plot_switching(actuator: TwoPhaseActuator, bridge: HysteresisBridge, speeds: np.ndarray, forces: np.ndarray,
                   ax=None):
    """Simulated switching frequency against back-EMF, beside the closed form and paper eq. (25)."""
    if ax is None:
        _, ax = style.figure(size="wide")
    sim = switching_sweep(actuator, bridge, speeds, forces)
    emf = actuator.force_constant * np.asarray(speeds)
    U, di, L = bridge.supply_voltage, bridge.band, actuator.inductance
    for k, (F, row) in enumerate(zip(forces, sim)):
        col = style.PALETTE[k % len(style.PALETTE)]
        ax.plot(emf, row / 1e3, "o", color=col, label=f"simulated, F* = {F:.0f} N")
        drop = emf + actuator.resistance * F / actuator.force_constant
        ax.plot(emf, [switching_frequency(U, di, L, e) / 1e3 for e in drop], "-", color=col, lw=1.0)
    ax.axhline(max_switching_frequency(U, di, L) / 1e3, color="k", ls="--", lw=1.2, label="paper eq. (25)")
    ax.set_xlabel("back-EMF $K\\Phi v$ (V)")
    ax.set_ylabel("device frequency (kHz)")
    ax.legend(loc="lower left")
    return ax


def plot_force_current(actuator: TwoPhaseActuator, fea_currents: np.ndarray | None = None,
                       fea_forces: np.ndarray | None = None, i_max: float = 60.0, ax=None):
    """Paper Fig. 16 recomputed: force against the RMS current per phase (linear, slope ``√2 KΦ``)."""
    if ax is None:
        _, ax = style.figure(size="wide")
    I = np.linspace(0, i_max, 50)
    ax.plot(I / np.sqrt(2), actuator.force_constant * I, color=style.PALETTE[0],
            label=f"sizing, KΦ = {actuator.force_constant:.1f} N/A")
    if fea_currents is not None:
        ax.plot(np.asarray(fea_currents) / np.sqrt(2), fea_forces, "o", color=style.PALETTE[4],
                label="finite elements (7 poles)")
    ax.set_xlabel("current per phase, RMS (A)")
    ax.set_ylabel("actuator force (N)")
    ax.legend(loc="upper left")
    return ax


def plot_commutation(actuator: TwoPhaseActuator, deflection: np.ndarray, currents: tuple[np.ndarray, np.ndarray],
                     force: np.ndarray, ax=None):
    """Commutated references over two pole pitches: ``i_A*``, ``i_B*`` and ``F/KΦ`` (A) against deflection (mm)."""
    if ax is None:
        _, ax = style.figure(size="wide")
    x = 1e3 * np.asarray(deflection)
    ax.plot(x, currents[0], color=PHASE_COLORS[0], label="$i_A^*$")
    ax.plot(x, currents[1], color=PHASE_COLORS[1], ls=(0, (6, 2)), label="$i_B^*$")
    ax.plot(x, np.asarray(force) / actuator.force_constant, "k--", lw=1.2, label="$F/K\\Phi$")
    ax.set_xlabel("deflection $z_s - z_u$ (mm)")
    ax.set_ylabel("current (A)")
    ax.legend(loc="lower left", ncols=3)
    return ax


def plot_loop(result: LoopResult, ideal: Response, axes=None):
    """Closed loop against the ideal-force model: force, sprung acceleration, phase currents."""
    if axes is None:
        _, axes = style.figure(3, 1, size="tall", sharex=True)
    ideal_style = dict(color="k", ls=(0, (5, 2)), lw=1.3)
    axes[0].plot(result.t, result.force, lw=0.6, color=style.PALETTE[0], label="drive")
    axes[0].plot(ideal.t, ideal["force"], label="ideal force, paper eq. (6)", **ideal_style)
    axes[0].set_ylabel("force (N)")
    style.panel_title(axes[0], "(a) actuator force")
    axes[1].plot(result.t, result.a_s, lw=0.7, color=style.PALETTE[1], label="drive")
    axes[1].plot(ideal.t, ideal["a_s"], label="ideal", **ideal_style)
    axes[1].set_ylabel("$\\ddot z_s$ (m/s²)")
    style.panel_title(axes[1], "(b) body acceleration")
    axes[2].plot(result.t, result.i_a, lw=0.6, color=PHASE_COLORS[0], label="$i_A$")
    axes[2].plot(result.t, result.i_b, lw=0.6, color=PHASE_COLORS[1], label="$i_B$")
    axes[2].set_ylabel("current (A)")
    axes[2].set_xlabel("t (s)")
    style.panel_title(axes[2], "(c) phase currents")
    for ax in axes:
        ax.legend(loc="upper right", ncols=2)
    return axes


def plot_dc_link(result: LoopResult, window: tuple[float, float] = (1.0, 1.01), axes=None):
    """DC link over ``window`` (s): bridges' DC-side current, battery current, capacitor voltage."""
    if result.i_bat is None:
        raise ValueError("plot_dc_link needs a run of the compiled loop (method='compiled')")
    if axes is None:
        _, axes = style.figure(2, 1, size=(7.0, 5.0), sharex=True)
    m = (result.t >= window[0]) & (result.t <= window[1])
    t = 1e3 * result.t[m]
    U = result.supply_voltage
    axes[0].plot(t, result.supply_power[m] / U, color=style.PALETTE[5], lw=0.7, label="bridges $i_{dc}$")
    axes[0].plot(t, result.i_bat[m], color=style.PALETTE[4], lw=1.6, label="battery $i_{bat}$")
    axes[0].set_ylabel("current (A)")
    axes[0].legend(loc="upper right", ncols=2)
    style.panel_title(axes[0], "(a) what the bridges draw, and what the battery supplies")
    axes[1].plot(t, result.v_c[m], color=style.PALETTE[0], lw=1.0)
    axes[1].set_ylabel("$v_C$ (V)")
    axes[1].set_xlabel("t (ms)")
    style.panel_title(axes[1], "(b) DC-link capacitor voltage")
    return axes
