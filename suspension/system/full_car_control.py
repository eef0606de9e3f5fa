"""Controllers of the full car and their closed loops with four real actuators (SI units: N, m, s).

Every law here is linear in the car's state ``x = [q, q̇]`` (:mod:`suspension.vehicle.full_car`), the road
heights ``z_r`` and the measured accelerations ``a = [a_y, a_x]``:

.. math::

    F^* = G_x x + G_r z_r + G_a a \\quad (4 \\text{ corner forces, N}).

* ``passive`` — each actuator emulates the Table I damper, ``F_i = -b_s ż_rel,i``;
* ``skyhook`` — per corner, paper law (6): ``F_i = -b_s ż_rel,i - C ż_s,i`` (``ż_s,i`` the body's velocity
  over the corner);
* ``modal`` — modal skyhook: the body's heave, pitch and roll velocities are damped by modal forces
  ``C_z ż``, ``C_θ θ̇``, ``C_φ φ̇`` distributed to the corners with the least squares of force,
  ``F = T (TᵀT)⁻¹ [..]``. ``C_z = 4C``; ``C_θ`` and ``C_φ`` give pitch and roll the same skyhook damping
  ratio as heave (a design choice; per-corner skyhook gives roll less, because the bars stiffen it);
* ``lqr`` — the linear-quadratic regulator of the whole car, on the state ``[q, q̇, z_r]`` with a first-order
  road model (see :func:`lqr_model` and :func:`lqr_design`): it feeds back the road heights as well, i.e. the
  tyre deflections, which in practice come from an observer;
* ``modal+ff``, ``lqr+ff`` — the same plus active roll and pitch compensation: ``G_a`` chosen so that the
  body's heave, pitch and roll are exactly zero in a steady turn or stop (least-squares corner forces).

The actuators follow their references through the current loop, a first-order lag at the drive's bandwidth
``ω_a`` (:attr:`suspension.system.control_energy.Drive.bandwidth`), as in :mod:`suspension.system.control`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.linalg import solve_continuous_are

from .._validate import choice, non_negative, positive
from ..vehicle.comfort_rotational import SEAT_FACTORS
from ..vehicle.full_car import (
    DEFAULT_CAR,
    FullCar,
    FullCarModel,
    deflection_map,
    deflection_stiffness,
    geometry,
    mass_matrix,
    state_space,
)

CONTROLLERS = ("passive", "skyhook", "modal", "lqr", "modal+ff", "lqr+ff")
"""Names accepted by :func:`full_car_controller`."""


@dataclass(frozen=True)
class CarController:
    """``F* = G_x x + G_r z_r + G_a a`` (N per state unit, per m of road, per m/s²) and its name."""

    name: str
    G_x: np.ndarray
    G_r: np.ndarray
    G_a: np.ndarray
    description: str = ""


def _relative_velocity_rows(car: FullCar) -> np.ndarray:
    """Rows (4×14) giving ``ż_rel = P q̇``."""
    return np.hstack([np.zeros((4, 7)), deflection_map(car)])


def _body_velocity_rows(car: FullCar) -> np.ndarray:
    """Rows (4×14) giving the body's vertical velocity over each corner, ``T q̇_b``."""
    out = np.zeros((4, 14))
    out[:, 7:10] = geometry(car)
    return out


def modal_gains(car: FullCar) -> tuple[float, float, float]:
    """``(C_z, C_θ, C_φ)`` of the modal skyhook: ``C_z = 4C`` (N·s/m); pitch and roll (N·m·s/rad) at the heave
    mode's skyhook damping ratio ``ζ = C_z/(2√(K_z m_s))`` on the body's spring stiffnesses (wheels held)."""
    T = geometry(car)
    Kb = T.T @ deflection_stiffness(car) @ T
    M = mass_matrix(car)[:3, :3]
    cz = 4 * car.skyhook_gain
    zeta = cz / (2 * math.sqrt(Kb[0, 0] * M[0, 0]))
    return cz, 2 * zeta * math.sqrt(Kb[1, 1] * M[1, 1]), 2 * zeta * math.sqrt(Kb[2, 2] * M[2, 2])


@dataclass(frozen=True)
class CarLQRWeights:
    """LQR cost weights, each per square of its quantity's SI unit.

    ``heave``, ``pitch``, ``roll`` on the body accelerations (1/(m/s²)², and (m/rad)² on rad/s²: by default the
    ISO 2631-1 seat factors squared, so the cost counts them as the seat does); ``travel`` (1/m²), ``tyre``
    (1/N²) and ``force`` (1/N²) per corner. The defaults mirror :class:`suspension.system.control_lqr.LQRWeights`
    (travel per 80 mm, tyre load per 1.5 kN, force per 2 kN); a design choice.
    """

    heave: float = 1.0
    pitch: float = SEAT_FACTORS["pitch"] ** 2
    roll: float = SEAT_FACTORS["roll"] ** 2
    travel: float = 1.0 / 0.08 ** 2
    tyre: float = 1.0 / 1500.0 ** 2
    force: float = 1.0 / 2000.0 ** 2

    def __post_init__(self) -> None:
        for name in ("heave", "pitch", "roll", "travel", "tyre"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        object.__setattr__(self, "force", positive("force", self.force))


ROAD_CORNER = 2 * math.pi * 0.1
"""Corner of the road model in the LQR design, rad/s — ``ż_r = -ω_0 z_r + white`` (a design choice; it keeps the
road's warp, which no corner force can change, a stable mode so that the Riccati equation has a stabilising
solution)."""


def lqr_model(car: FullCar) -> tuple[np.ndarray, ...]:
    """Design model in ``x' = [q (7), q̇ (7), z_r (4)]`` (m, rad, m/s, rad/s, m): ``(A, B, G, Cz, Dz)`` with
    ``ẋ' = A x' + B F + G ξ`` (``ξ`` white road velocities through the first-order road model of
    :data:`ROAD_CORNER`) and cost outputs ``[body accelerations (3), d (4), F_t (4), F (4)] = Cz x' + Dz F``."""
    p = state_space(car)
    A = np.block([[p.A, p.B_w[:, :4]], [np.zeros((4, 14)), -ROAD_CORNER * np.eye(4)]])
    B = np.vstack([p.B_u, np.zeros((4, 4))])
    Gd = np.vstack([np.zeros((14, 4)), np.eye(4)])
    acc, defl, tyre = slice(3, 6), slice(7, 11), slice(15, 19)
    Cz = np.vstack([np.hstack([p.C[acc], p.D_w[acc, :4]]), np.hstack([p.C[defl], p.D_w[defl, :4]]),
                    np.hstack([p.C[tyre], p.D_w[tyre, :4]]), np.zeros((4, 18))])
    Dz = np.vstack([p.D_u[acc], p.D_u[defl], p.D_u[tyre], np.eye(4)])
    return A, B, Gd, Cz, Dz


def lqr_cost(car: FullCar, weights: CarLQRWeights) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(Q, R, N)`` of ``J = E[x'ᵀQx' + 2x'ᵀN F + Fᵀ R F]``."""
    _, _, _, Cz, Dz = lqr_model(car)
    W = np.diag([weights.heave, weights.pitch, weights.roll] + [weights.travel] * 4 + [weights.tyre] * 4
                + [weights.force] * 4)
    Q, R = Cz.T @ W @ Cz, Dz.T @ W @ Dz
    return (Q + Q.T) / 2, (R + R.T) / 2, Cz.T @ W @ Dz


@lru_cache(maxsize=64)
def lqr_design(car: FullCar = DEFAULT_CAR, weights: CarLQRWeights = CarLQRWeights()) -> np.ndarray:
    """The gain ``K`` (4×18) with ``F = -K x'`` minimising :func:`lqr_cost`, from
    :func:`scipy.linalg.solve_continuous_are` with the cross term (``K = R⁻¹(BᵀP + Nᵀ)``)."""
    if not isinstance(weights, CarLQRWeights):
        raise ValueError("weights must be a CarLQRWeights")
    A, B, _, _, _ = lqr_model(car)
    Q, R, N = lqr_cost(car, weights)
    Pr = solve_continuous_are(A, B, Q, R, s=N)
    return np.linalg.solve(R, B.T @ Pr + N.T)


def _level_feedforward(car: FullCar, G_x: np.ndarray) -> np.ndarray:
    """``G_a`` (4×2) making the body's steady ``[z, θ, φ]`` zero under constant ``[a_y, a_x]`` with the loop
    ``F = G_x x + G_a a`` closed (least-squares corner forces)."""
    p = state_space(car)
    Acl = p.A + p.B_u @ G_x
    Ai = np.linalg.inv(Acl)
    S = np.zeros((3, 14))
    S[:, :3] = np.eye(3)
    # x_ss = -Acl⁻¹ (B_u G_a + B_a) a  → want S x_ss = 0
    Mx = S @ Ai @ p.B_u
    rhs = -S @ Ai @ p.B_w[:, 4:6]
    return np.linalg.lstsq(Mx, rhs, rcond=None)[0]


def full_car_controller(name: str, car: FullCar = DEFAULT_CAR, weights: CarLQRWeights | None = None) -> CarController:
    """The law ``name`` (:data:`CONTROLLERS`) for ``car`` (``weights`` for the LQR ones)."""
    choice("controller", name, CONTROLLERS)
    if not isinstance(car, FullCar):
        raise ValueError("car must be a FullCar")
    vrel = _relative_velocity_rows(car)
    G_r = np.zeros((4, 4))
    G_a = np.zeros((4, 2))
    base = name.removesuffix("+ff")
    if base == "passive":
        G_x, text = -car.damping * vrel, "actuators emulate the Table I damper"
    elif base == "skyhook":
        G_x = -car.damping * vrel - car.skyhook_gain * _body_velocity_rows(car)
        text = "paper law (6) at each corner"
    elif base == "modal":
        T = geometry(car)
        dist = T @ np.linalg.inv(T.T @ T)
        body = np.zeros((3, 14))
        body[:, 7:10] = np.diag(modal_gains(car))
        G_x = -car.damping * vrel - dist @ body
        text = "heave, pitch and roll skyhook at one damping ratio"
    else:
        K = lqr_design(car, CarLQRWeights() if weights is None else weights)
        G_x, G_r = -K[:, :14], -K[:, 14:]
        text = "LQR on the whole car (full state)"
    if name.endswith("+ff"):
        G_a = _level_feedforward(car, G_x)
        text += ", plus roll and pitch compensation fed forward from a_y and a_x"
    return CarController(name=name, G_x=G_x, G_r=G_r, G_a=G_a, description=text)


@dataclass(frozen=True)
class CarLoop:
    """Closed loop ``Ẋ = A X + B w``, ``y = C X + D w`` with ``X = [x (14), F (4)]`` (``F`` the actuator forces,
    N) and ``w = [z_r (4), a_y, a_x]``; ``outputs`` are the plant's plus ``force_*`` and ``force_reference_*``."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    outputs: tuple[str, ...]
    plant: FullCarModel
    controller: CarController
    bandwidth: float | None

    def index(self, name: str) -> int:
        """Row of output ``name``."""
        if name not in self.outputs:
            raise ValueError(f"output must be one of {', '.join(self.outputs)}; got {name!r}")
        return self.outputs.index(name)


def close_loop(car: FullCar, ctrl: CarController, bandwidth: float | None) -> CarLoop:
    """The loop of ``ctrl`` on ``car`` with the actuators' lag at ``bandwidth`` (rad/s; ``None``: ideal, ``F = F*``)."""
    if not isinstance(ctrl, CarController):
        raise ValueError("ctrl must be a CarController (see full_car_controller)")
    p = state_space(car)
    Gw = np.hstack([ctrl.G_r, ctrl.G_a])
    names = p.outputs + tuple(f"force_{c}" for c in ("FL", "FR", "RL", "RR")) \
        + tuple(f"force_reference_{c}" for c in ("FL", "FR", "RL", "RR"))
    if bandwidth is None:
        A = p.A + p.B_u @ ctrl.G_x
        B = p.B_w + p.B_u @ Gw
        C = np.vstack([p.C + p.D_u @ ctrl.G_x, ctrl.G_x, ctrl.G_x])
        D = np.vstack([p.D_w + p.D_u @ Gw, Gw, Gw])
        A = np.block([[A, np.zeros((14, 4))], [np.zeros((4, 14)), -np.eye(4)]])  # unused force states, stable
        B = np.vstack([B, np.zeros((4, 6))])
        C = np.hstack([C, np.zeros((C.shape[0], 4))])
    else:
        w = positive("bandwidth", bandwidth)
        A = np.block([[p.A, p.B_u], [w * ctrl.G_x, -w * np.eye(4)]])
        B = np.vstack([p.B_w, w * Gw])
        Z = np.zeros((4, 14))
        C = np.vstack([np.hstack([p.C, p.D_u]), np.hstack([Z, np.eye(4)]), np.hstack([ctrl.G_x, np.zeros((4, 4))])])
        D = np.vstack([p.D_w, np.zeros((4, 6)), Gw])
    return CarLoop(A=A, B=B, C=C, D=D, outputs=names, plant=p, controller=ctrl, bandwidth=bandwidth)


def is_stable(loop: CarLoop) -> bool:
    """All closed-loop poles in the open left half-plane."""
    return bool(np.max(np.linalg.eigvals(loop.A).real) < 0)


def frequency_response(loop: CarLoop, frequencies: np.ndarray, outputs: tuple[str, ...]) -> np.ndarray:
    """``H`` (len(outputs) × lines × 6): output phasor per unit input phasor of each of ``w``'s six entries."""
    f = np.asarray(frequencies, dtype=float)
    if f.ndim != 1 or np.any(~np.isfinite(f)) or np.any(f < 0):
        raise ValueError("frequencies must be a 1-D array of finite, non-negative values (Hz)")
    rows = [loop.index(o) for o in outputs]
    s = 2j * math.pi * f
    n = loop.A.shape[0]
    X = np.linalg.solve(s[:, None, None] * np.eye(n)[None] - loop.A[None], np.broadcast_to(loop.B, (f.size, n, 6)))
    H = np.einsum("oi,lij->olj", loop.C[rows], X) + loop.D[rows][:, None, :]
    return H
