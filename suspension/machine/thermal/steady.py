"""Steady state of the actuator's thermal network: the surface coefficients iterated to their fixed point (°C, W)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..._validate import choice, finite, non_negative
from .. import thermal_materials as mat
from ..sizing import COPPER_TEMPERATURE_COEFFICIENT
from .network import (
    COOLING_PRESETS,
    COOLINGS,
    Cooling,
    Network,
    ThermalGeometry,
    copper_loss_at,
    info_of,
    network_of,
    surface_coefficients,
    surface_system,
    with_cooling,
)


@dataclass(frozen=True)
class ThermalState:
    """A steady state of the network (°C, W, W/(m² K)).

    ``temperatures`` holds the mean temperature of each part (``PARTS``) and ``surface`` (outer side);
    ``copper_loss`` is the loss at the winding's temperature, ``iron_loss`` the armature's;
    ``coefficients`` the surface coefficients used; ``heat_to_side``/``heat_to_caps`` where the heat went.
    """

    temperatures: dict
    copper_loss: float
    iron_loss: float
    ambient: float
    coefficients: dict
    heat_to_side: float
    heat_to_caps: float
    iterations: int

    @property
    def winding(self) -> float:
        return self.temperatures["winding"]

    @property
    def magnet(self) -> float:
        return self.temperatures["mover"]


class ThermalRunaway(ValueError):
    """No steady state: the copper loss grows faster with temperature than the cooling can remove it, at every
    surface temperature the correlations cover (see :func:`steady_state`)."""


def surface_limit(ambient: float) -> float:
    """The hottest surface, °C, whose film temperature ``(T_s + T_a)/2`` the air-property table still covers."""
    return 2 * mat.AIR_MAX_TEMPERATURE - ambient


def _winding_conductance(Gm: np.ndarray, w: int, copper_growth: float) -> float:
    """W/K from the winding node to the sinks through the network, without the copper loss's own growth."""
    G0 = Gm.copy()
    G0[w, w] += copper_growth
    e = np.zeros(len(G0))
    e[w] = 1.0
    return float(1.0 / np.linalg.solve(G0, e)[w])


def _hot_spot(info: dict, T: np.ndarray, g: ThermalGeometry, loss: float, sink: float) -> float:
    """Winding hot-spot estimate, °C: the hotter radial face plus the mid-plane excess of a fin with generation.

    Along ``z`` the winding behaves as a fin with uniform generation, axial conductance ``k A`` and a
    radial conductance ``G'`` per unit length to the sink: ``T(z) - T_∞ = (T_end - T_∞) cosh(mz)/cosh(mℓ)``
    with ``m = √(G'/(kA))``. Then ``T(0) - T_mean = (T_mean - T_end)(φ - sech mℓ)/(1 - φ)``, ``φ = tanh(mℓ)/(mℓ)``
    (0.5 × the drop when all heat leaves axially). ``G'`` comes from the network's radial heat flow.
    """
    w = info["parts"]["winding"]
    tm, te = T[w["mean"]], T[w["end"]]
    radial = max(T[w["inner"]], T[w["outer"]], tm)
    ell = g.active_length / 2
    area = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2)
    kA = g.winding_conductivity * area
    q_ax = (tm - te) / (ell / (3 * kA))
    q_rad = max(0.5 * loss - q_ax, 1e-12)
    gp = q_rad / (ell * max(tm - sink, 1e-9))
    ml = ell * math.sqrt(gp / kA)
    if ml < 1e-3:
        ratio = 0.5
    else:
        phi = math.tanh(ml) / ml
        ratio = (phi - 1 / math.cosh(ml)) / (1 - phi)
    return float(radial + ratio * max(tm - te, 0.0))


def steady_state(geometry: ThermalGeometry, cooling: Cooling | str = "natural", copper_loss: float = 100.0,
                 ambient: float = 40.0, loss_temperature: float = 20.0, iron_loss: float = 0.0,
                 tol: float = 1e-6, max_iter: int = 200) -> ThermalState:
    """Steady temperatures of the actuator.

    Parameters
    ----------
    geometry : ThermalGeometry
    cooling : Cooling or str
        One of :data:`COOLINGS` or a :class:`Cooling`; water adds its jacket (:func:`with_cooling`).
    copper_loss : float
        Copper loss of the whole winding at ``loss_temperature``, W (it follows ``ρ_Cu(T)``).
    ambient : float
        Air temperature, °C.
    loss_temperature : float
        Winding temperature at which ``copper_loss`` is given, °C.
    iron_loss : float
        Armature loss, W (see :func:`iron_loss_bound`).

    Notes
    -----
    The surface coefficients depend on the surface temperatures, which are iterated (damped by one half) to
    their fixed point; the copper loss's growth with temperature enters each linear solve exactly. A first
    guess (surface at ambient + 20 K) whose coefficients are too small to carry the loss gives no positive
    solution; the guess is then raised (its rise over ambient doubled, a continuation on the surface
    temperature) until the network has one, so the runaway decision is made on the fixed point and not on the
    guess.

    Raises
    ------
    ThermalRunaway
        A ``ValueError``: when no positive solution exists even with the surfaces at :func:`surface_limit` (the
        hottest the air-property table covers), when the fixed point lies beyond it, or when the surface
        temperatures do not settle within ``max_iter`` iterations. With the linear conduction
        inside, this is when the loss's growth ``α P_ref/(1 + α(T_ref - 20))`` (W/K) exceeds the conductance
        from the winding to the sinks at those surface coefficients; the message states both.
    """
    if not isinstance(geometry, ThermalGeometry):
        raise ValueError("geometry must be a ThermalGeometry")
    cooling = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    P = non_negative("copper_loss", copper_loss)
    Ta = finite("ambient", ambient)
    if not -40 <= Ta <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    Tref = finite("loss_temperature", loss_temperature)
    Pfe = non_negative("iron_loss", iron_loss)
    ts, tc = Ta + 20.0, Ta + 10.0
    t_max = surface_limit(Ta)
    growth = P * COPPER_TEMPERATURE_COEFFICIENT / (1 + COPPER_TEMPERATURE_COEFFICIENT * (Tref - 20))   # W/K
    # the network is built once; each iterate only changes its surface conductances (and the coolant's sink)
    net = network_of(g, cooling)
    outer, cap_node = net.outer, net.cap
    w_node = net.parts["winding"]["mean"]
    loss_terms = _loss_terms(net, P, Tref, Pfe)
    coeff = surface_coefficients(g, cooling, ts, tc, Ta)
    flowing = cooling.kind == "water" and cooling.coolant_flow is not None   # the sink follows the heat carried
    side_heat = 0.0
    iterations = 0
    for _ in range(max_iter):
        iterations += 1
        Gm, T = _solved(net, coeff, Ta, loss_terms)
        w = T[w_node]
        if not np.all(np.isfinite(T)) or w < Ta - 1e-6:
            # no positive solution with the coefficients of this guess: the fixed point, if any, is hotter
            if max(ts, tc) >= t_max:
                conductance = 2 * _winding_conductance(Gm, w_node, 0.5 * growth)
                raise ThermalRunaway(
                    f"copper_loss {P:.4g} W at {Tref:g} °C has no steady state with {cooling.kind} cooling: with the "
                    f"surfaces at {t_max:.0f} °C (the hottest the air-property table covers) the network conducts "
                    f"{conductance:.4g} W/K from the winding, while its copper loss grows by {growth:.4g} W/K: "
                    "reduce the loss or improve the cooling")
            ts, tc = min(Ta + 2 * (ts - Ta), t_max), min(Ta + 2 * (tc - Ta), t_max)
            coeff = surface_coefficients(g, cooling, ts, tc, Ta)
            continue
        ts_new = float(T[outer])
        tc_new = float(T[cap_node]) if cap_node is not None else ts_new
        done = abs(ts_new - ts) < tol and abs(tc_new - tc) < tol
        if max(ts_new, tc_new) > t_max and max(ts, tc) >= t_max:
            raise ThermalRunaway(f"copper_loss {P:.4g} W at {Tref:g} °C with {cooling.kind} cooling: the steady state "
                                 f"would put a surface above {t_max:.0f} °C, beyond the air-property table")
        ts, tc = min(0.5 * (ts + ts_new), t_max), min(0.5 * (tc + tc_new), t_max)
        if flowing:
            q = _heat_flows(net, coeff, T, Ta)[0]
            done = done and abs(q - side_heat) < tol * max(abs(q), 1.0)
            side_heat = 0.5 * (side_heat + q)
        if done:
            break
        coeff = surface_coefficients(g, cooling, ts, tc, Ta, side_heat)
    else:
        raise ThermalRunaway(f"copper_loss {P:.4g} W at {Tref:g} °C with {cooling.kind} cooling: the surface "
                             f"temperatures did not settle within {max_iter} iterations (no steady state found)")
    _, T = _solved(net, coeff, Ta, loss_terms)
    temps = {name: float(T[p["mean"]]) for name, p in net.parts.items()}
    temps["surface"] = float(T[outer])
    p_now = copper_loss_at(P, temps["winding"], Tref)
    temps["hot spot"] = _hot_spot(info_of(net), T, g, p_now, coeff["sink"])
    side, caps = _heat_flows(net, coeff, T, Ta)
    return ThermalState(temperatures=temps, copper_loss=p_now, iron_loss=Pfe, ambient=Ta, coefficients=dict(coeff),
                        heat_to_side=side, heat_to_caps=caps, iterations=iterations)


def _loss_terms(net: Network, loss_ref: float, reference: float, iron_loss: float) -> tuple:
    """The losses of the half model as ``(winding node, -dP/dT, armature node, P at 0 °C, iron loss)`` (W/K, W):
    ``P(T) = p (1 + a (T - 20))`` enters the winding's diagonal and the right-hand side; then the internal
    conductance matrix (W/K) of the network's one design."""
    a = COPPER_TEMPERATURE_COEFFICIENT
    p_half = 0.5 * loss_ref / (1 + a * (reference - 20))
    return net.parts["winding"]["mean"], p_half * a, net.parts["armature"]["mean"], p_half * (1 - 20 * a), \
        0.5 * iron_loss, net.conductance()[0]


def _solved(net: Network, coeff: dict, ambient: float, loss_terms: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The conductance matrix (W/K, the copper term included) and node temperatures (°C) of the one design of
    ``net`` at the surface coefficients ``coeff``."""
    w, growth, arm, p0, pfe, base = loss_terms
    Gm, b = surface_system(net, coeff, ambient, base=base)
    Gm[w, w] -= growth
    b[w] += p0
    b[arm] += pfe
    return Gm, np.linalg.solve(Gm, b)


def _heat_flows(net: Network, coeff: dict, T: np.ndarray, ambient: float) -> tuple[float, float]:
    """Heat (W, whole actuator) leaving by the outer side to its sink and by the caps to the ambient."""
    side = 2 * (coeff["side"] + coeff["side_radiation"]) * float(net.side_area[0]) * (T[net.outer] - coeff["sink"])
    h_cap = coeff["cap"] + coeff["cap_radiation"]
    caps = 2 * sum(h_cap * float(np.ravel(area)[0]) * (T[node] - ambient) for node, area in net.cap_faces)
    return float(side), float(caps)
