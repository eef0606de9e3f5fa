"""Transient temperatures and time constants of the actuator's thermal network (s, °C, W)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from ..._validate import choice, finite
from ..sizing import COPPER_TEMPERATURE_COEFFICIENT
from .network import (
    COOLING_PRESETS,
    COOLINGS,
    Cooling,
    ThermalGeometry,
    copper_loss_at,
    solve_network,
    surface_coefficients,
    surface_system,
    with_cooling,
)
from .steady import steady_state


def _condensed(Gm: np.ndarray, b: np.ndarray, cap: np.ndarray):
    """Eliminate mass-less nodes: ``C_m dT_m/dt = -G_r T_m + b_r`` and the map back to all nodes."""
    m = cap > 0
    s = ~m
    Gss_inv = np.linalg.inv(Gm[np.ix_(s, s)])
    Gr = Gm[np.ix_(m, m)] - Gm[np.ix_(m, s)] @ Gss_inv @ Gm[np.ix_(s, m)]
    br = b[m] - Gm[np.ix_(m, s)] @ Gss_inv @ b[s]
    return m, Gr, br, Gss_inv


def time_constants(geometry: ThermalGeometry, cooling: Cooling | str = "natural", copper_loss: float = 100.0,
                   ambient: float = 40.0, loss_temperature: float = 20.0) -> np.ndarray:
    """Thermal time constants (s, longest first): ``1/λ`` for the eigenvalues ``λ`` of ``C⁻¹ G``.

    The network is linearised at the steady state of ``copper_loss`` (its surface coefficients), and the
    copper loss's growth with temperature is included (it lengthens the slowest constant).
    """
    st = steady_state(geometry, cooling, copper_loss, ambient, loss_temperature)
    cooling = COOLING_PRESETS[cooling] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    net, info, T, Gm = solve_network(g, cooling, copper_loss, loss_temperature, ambient, 0.0, st.coefficients)
    cap = net.capacity[0]
    m, Gr, _, _ = _condensed(Gm, np.zeros(len(cap)), cap)
    lam = np.linalg.eigvals(np.diag(1 / cap[m]) @ Gr)
    return np.sort(1.0 / np.real(lam))[::-1]


@dataclass(frozen=True)
class Transient:
    """Temperatures over time (s, °C) of each part in ``PARTS`` present, and the copper loss (W)."""

    t: np.ndarray
    temperatures: dict
    copper_loss: np.ndarray


MAX_TRANSIENT_STEPS = 20000


def transient(geometry: ThermalGeometry, cooling: Cooling | str, t: np.ndarray, copper_loss, ambient: float = 40.0,
              loss_temperature: float = 20.0, iron_loss: float = 0.0, initial: float | None = None) -> Transient:
    """Temperatures from a uniform start (``initial``, default ``ambient``) under a loss history.

    ``t`` is an increasing time grid (s, from 0, at most :data:`MAX_TRANSIENT_STEPS` points); ``copper_loss``
    a scalar or one value per interval (W at ``loss_temperature``, held over ``[t_k, t_k+1)``). Each step is
    exact for the network frozen at the step's start (matrix exponential); the surface coefficients and the
    copper resistance follow the temperatures from step to step.
    """
    cooling = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("t must be a 1-D increasing array of at least two finite times")
    if t.size > MAX_TRANSIENT_STEPS:
        raise ValueError(f"t has {t.size} points; the limit is {MAX_TRANSIENT_STEPS}: use a coarser grid")
    P = np.broadcast_to(np.asarray(copper_loss, dtype=float), (t.size - 1,)) if np.ndim(copper_loss) == 0 else \
        np.asarray(copper_loss, dtype=float)
    if P.shape != (t.size - 1,) or np.any(~np.isfinite(P)) or np.any(P < 0):
        raise ValueError("copper_loss must be a non-negative scalar or one finite value per interval of t")
    Ta = finite("ambient", ambient)
    T0 = Ta if initial is None else finite("initial", initial)
    coeff = surface_coefficients(g, cooling, T0, T0, Ta)
    net, info, _, _ = solve_network(g, cooling, 0.0, loss_temperature, Ta, 0.0, coeff)
    cap = net.capacity[0]
    mass = cap > 0
    Tm = np.full(int(mass.sum()), T0)
    idx = {name: int(np.flatnonzero(np.flatnonzero(mass) == p["mean"])[0]) for name, p in info["parts"].items()}
    out = {name: [T0] for name in idx}
    loss = []
    # the network is built once; per step only the loss (right-hand side) and the surface conductances change
    w = info["parts"]["winding"]["mean"]
    arm = info["parts"]["armature"]["mean"]
    a = COPPER_TEMPERATURE_COEFFICIENT
    unit = 0.5 / (1 + a * (loss_temperature - 20))   # half model, per watt at loss_temperature
    outer = info["outer"]
    cap_node = net.cap
    s_nodes = ~mass
    base = net.conductance()[0]
    for k in range(t.size - 1):
        Tw = Tm[idx["winding"]]
        pk = float(P[k]) * unit
        Gm, bvec = surface_system(net, coeff, Ta, base=base)
        Gm[w, w] -= pk * a
        bvec[w] += pk * (1 - 20 * a)
        bvec[arm] += 0.5 * iron_loss
        m, Gr, br, Gss_inv = _condensed(Gm, bvec, cap)
        A = -np.diag(1 / cap[m]) @ Gr
        dt = t[k + 1] - t[k]
        T_eq = np.linalg.solve(Gr, br)
        Tm = T_eq + expm(A * dt) @ (Tm - T_eq)
        Ts_all = Gss_inv @ (bvec[s_nodes] - Gm[np.ix_(s_nodes, m)] @ Tm)
        full = np.empty(cap.size)
        full[m], full[s_nodes] = Tm, Ts_all
        Tsurf = float(full[outer])
        tcap = float(full[cap_node]) if cap_node is not None else Tsurf
        coeff = surface_coefficients(g, cooling, Tsurf, tcap, Ta)
        loss.append(copper_loss_at(float(P[k]), Tw, loss_temperature))
        for name, i in idx.items():
            out[name].append(float(Tm[i]))
    return Transient(t=t, temperatures={k: np.array(v) for k, v in out.items()}, copper_loss=np.array(loss))
