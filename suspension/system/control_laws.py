"""Suspension controllers as linear laws on the quarter-car plant, and the closed loop they make
(SI units: m, m/s, N, N·s/m, rad/s).

Every controller here is a linear system from a *measurement vector*

    m = [z_s, z_u, ż_s, ż_u, z_r, F]      (m, m, m/s, m/s, m, N)

to the actuator's force reference ``F*`` (N): ``ẋ_k = A_k x_k + B_k m``, ``F* = C_k x_k + D_k m``.
A static force law (skyhook, groundhook, LQR state feedback) has no state and only ``D_k``; the
H∞ controllers of :mod:`suspension.system.control_hinf` have states. ``F`` is the force the
actuator actually produces (a controller that measures body acceleration needs it).

The actuator follows its reference through the current loop of the drive, modelled as a first
order lag ``Ḟ = ω_a (F* - F)`` (``ω_a`` in rad/s; ``None`` means an ideal actuator, ``F = F*``).
:attr:`suspension.system.control_energy.Drive.bandwidth` derives ``ω_a`` from the drive
(:func:`suspension.drive.budget.current_loop_bandwidth_rad_s`): a hysteresis current loop is limited by
how fast the bus can change the phase current, ``di/dt = U/L``.

Sign conventions are those of :mod:`suspension.vehicle.quarter_car`: ``z`` upward, ``F`` pushes the
sprung mass up and the unsprung mass down.

Laws (the paper's eq. (6) and the field's usual alternatives; Karnopp et al. 1974, Savaresi et al. 2010):

* ``passive``    ``F* = -b_s (ż_s - ż_u)``: the actuator emulates the damper it replaces;
* ``skyhook``    ``F* = -b_s (ż_s - ż_u) - C ż_s`` — paper eq. (6), ``C`` = 3000 N·s/m (Table I);
* ``groundhook`` ``F* = -b_s (ż_s - ż_u) + G ż_u``: a damper from the wheel to the ground;
* ``hybrid``     ``F* = -b_s (ż_s - ż_u) - C [α ż_s - (1 - α) ż_u]``, ``0 ≤ α ≤ 1``;
* ``lqr``        ``F* = -K x'`` with ``x' = [z_s - z_u, z_u - z_r, ż_s, ż_u]`` (see :mod:`.control_lqr`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validate import finite, non_negative, positive
from ..vehicle.quarter_car import TABLE_I, QuarterCar, StateSpace, state_space

MEASUREMENTS = ("z_s", "z_u", "v_s", "v_u", "z_r", "F")
"""Signals a controller may use, in the order of its input vector ``m``."""

CLOSED_OUTPUTS = ("z_s", "z_u", "deflection", "v_s", "v_u", "v_rel", "a_s", "a_u", "force",
                  "tyre_load", "force_reference", "road_velocity")
"""Outputs of :func:`closed_loop` (SI units; ``force`` is the actuator's actual force, N)."""


@dataclass(frozen=True)
class Controller:
    """A linear controller ``m → F*`` (N) with optional states; see the module docstring.

    Parameters
    ----------
    name : str
        Short name (``"skyhook"``, ``"lqr"``, ...).
    A, B, C, D : ndarray
        ``A_k`` (n×n), ``B_k`` (n×6), ``C_k`` (1×n), ``D_k`` (1×6); ``D_k`` in N per unit of each
        measurement (N/m, N·s/m, N/N).
    description : str
        The law in words, with its gains.
    """

    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    description: str = ""
    info: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        n = 0 if np.size(self.A) == 0 else np.atleast_2d(self.A).shape[0]
        A = np.zeros((0, 0)) if n == 0 else np.atleast_2d(np.asarray(self.A, dtype=float))
        B = np.zeros((0, 6)) if n == 0 else np.atleast_2d(np.asarray(self.B, dtype=float))
        C = np.zeros((1, 0)) if n == 0 else np.atleast_2d(np.asarray(self.C, dtype=float))
        D = np.atleast_2d(np.asarray(self.D, dtype=float))
        if A.shape != (n, n) or B.shape != (n, 6) or C.shape != (1, n) or D.shape != (1, 6):
            raise ValueError(f"controller matrices must be A {n}×{n}, B {n}×6, C 1×{n}, D 1×6; got "
                             f"{A.shape}, {B.shape}, {C.shape}, {D.shape}")
        for name, M in (("A", A), ("B", B), ("C", C), ("D", D)):
            if not np.all(np.isfinite(M)):
                raise ValueError(f"controller matrix {name} must be finite")
        for name, M in (("A", A), ("B", B), ("C", C), ("D", D)):
            object.__setattr__(self, name, M)

    @property
    def order(self) -> int:
        """Number of controller states."""
        return self.A.shape[0]

    def gain(self, measurement: str) -> float:
        """Static gain ``∂F*/∂m_i`` of one measurement (N per unit), for a stateless law."""
        if measurement not in MEASUREMENTS:
            raise ValueError(f"measurement must be one of {MEASUREMENTS}, got {measurement!r}")
        return float(self.D[0, MEASUREMENTS.index(measurement)])


def static_law(name: str, gains: dict[str, float], description: str = "", info: dict | None = None) -> Controller:
    """A stateless controller ``F* = Σ g_i m_i`` from gains named after :data:`MEASUREMENTS`."""
    D = np.zeros((1, 6))
    for key, g in gains.items():
        if key not in MEASUREMENTS:
            raise ValueError(f"gains must be keyed by {MEASUREMENTS}, got {key!r}")
        D[0, MEASUREMENTS.index(key)] = finite(f"gain {key}", g)
    return Controller(name, np.zeros((0, 0)), np.zeros((0, 6)), np.zeros((1, 0)), D, description, info or {})


def passive(params: QuarterCar = TABLE_I) -> Controller:
    """The actuator as the damper it replaces: ``F* = -b_s (ż_s - ż_u)`` (paper eq. (6) with C = 0), N."""
    b = params.damping
    return static_law("passive", {"v_s": -b, "v_u": b}, f"F* = -b_s(ż_s-ż_u), b_s = {b:.0f} N·s/m")


def skyhook(params: QuarterCar = TABLE_I, gain: float | None = None) -> Controller:
    """Paper eq. (6): ``F* = -b_s (ż_s - ż_u) - C ż_s`` with ``C`` = ``gain`` or Table I's 3000 N·s/m."""
    b = params.damping
    c = params.skyhook_gain if gain is None else non_negative("gain", gain)
    return static_law("skyhook", {"v_s": -b - c, "v_u": b},
                      f"F* = -b_s(ż_s-ż_u) - C ż_s, b_s = {b:.0f}, C = {c:.0f} N·s/m (paper eq. (6))")


def groundhook(params: QuarterCar = TABLE_I, gain: float = 3000.0) -> Controller:
    """Groundhook: ``F* = -b_s (ż_s - ż_u) + G ż_u`` (a damper ``G``, N·s/m, from the wheel to the ground)."""
    b, g = params.damping, non_negative("gain", gain)
    return static_law("groundhook", {"v_s": -b, "v_u": b + g},
                      f"F* = -b_s(ż_s-ż_u) + G ż_u, b_s = {b:.0f}, G = {g:.0f} N·s/m")


def hybrid(params: QuarterCar = TABLE_I, gain: float = 3000.0, alpha: float = 0.5) -> Controller:
    """Hybrid skyhook–groundhook: ``F* = -b_s(ż_s-ż_u) - C[α ż_s - (1-α) ż_u]``; α = 1 is skyhook, 0 groundhook."""
    b, c = params.damping, non_negative("gain", gain)
    a = finite("alpha", alpha)
    if not 0.0 <= a <= 1.0:
        raise ValueError(f"alpha must lie in [0, 1], got {alpha!r}")
    return static_law("hybrid", {"v_s": -b - a * c, "v_u": b + (1 - a) * c},
                      f"F* = -b_s(ż_s-ż_u) - C[α ż_s - (1-α) ż_u], b_s = {b:.0f}, C = {c:.0f} N·s/m, α = {a:.2f}")


def closed_loop(params: QuarterCar, controller: Controller, bandwidth: float | None = None,
                plant_kind: str = "plant", force_scale: float = 1.0) -> StateSpace:
    """The closed loop of ``controller`` on the quarter car, with the actuator lag, as a :class:`StateSpace`.

    Parameters
    ----------
    params : QuarterCar
        kg, N/m, N·s/m.
    controller : Controller
        Law ``m → F*`` (N).
    bandwidth : float or None
        Current-loop bandwidth ``ω_a``, rad/s (``Ḟ = ω_a(F* - F)``); ``None``: ideal actuator ``F = F*``
        (then the law must not use the measured force ``F``).
    plant_kind : {"plant", "passive"}
        ``"plant"``: paper eqs (4)–(5), the actuator alone between the masses (the damping, if any,
        is in the law); ``"passive"``: a physical damper ``b_s`` in parallel (the MathWorks benchmark).
    force_scale : float
        Actuator force per unit of the controller's output (1 for N; 1000 for a law in kN).

    Returns
    -------
    StateSpace
        States ``[z_s, z_u, ż_s, ż_u, (F), x_k...]``, the single input ``z_r`` (m), and the outputs
        :data:`CLOSED_OUTPUTS`; ``road_velocity`` is ``ż_r`` and is only meaningful through
        :func:`suspension.vehicle.response.frequency_response` (its ``D`` entry is zero and it is
        filled in there as ``jω``).
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    if not isinstance(controller, Controller):
        raise ValueError("controller must be a Controller")
    if plant_kind not in ("plant", "passive"):
        raise ValueError(f"plant_kind must be 'plant' or 'passive', got {plant_kind!r}")
    s = positive("force_scale", force_scale)
    p = state_space(params, plant_kind)
    Ap, Br, Bf = p.A, p.B[:, 0], p.B[:, 1]
    nk = controller.order
    Ak, Bk, Ck, Dk = controller.A, controller.B, s * controller.C, s * controller.D
    # measurement m = Mx x_p + Mr z_r + MF F
    Mx = np.zeros((6, 4)); Mx[:4] = np.eye(4)
    Mr = np.zeros(6); Mr[4] = 1.0
    MF = np.zeros(6); MF[5] = 1.0
    if bandwidth is None:
        if abs(Dk[0, 5]) > 0 or (nk and np.any(Bk[:, 5] != 0)):
            raise ValueError("an ideal actuator (bandwidth=None) cannot be used with a law that measures F")
        n = 4 + nk
        A = np.zeros((n, n)); B = np.zeros((n, 1))
        # F = Ck x_k + Dk (Mx x + Mr z_r)
        Fx = np.zeros(n); Fx[:4] = Dk[0] @ Mx; Fx[4:] = Ck[0]
        Fr = float(Dk[0] @ Mr)
        A[:4, :4] = Ap
        A[:4] += np.outer(Bf, Fx)
        B[:4, 0] = Br + Bf * Fr
        if nk:
            A[4:, :4] = Bk @ Mx
            B[4:, 0] = Bk @ Mr
            A[4:, 4:] += Ak
        iF = None
    else:
        w = positive("bandwidth", bandwidth)
        n = 5 + nk
        A = np.zeros((n, n)); B = np.zeros((n, 1))
        A[:4, :4] = Ap
        A[:4, 4] = Bf
        B[:4, 0] = Br
        # F* = Ck x_k + Dk (Mx x + Mr z_r + MF F)
        ref = np.zeros(n); ref[:4] = Dk[0] @ Mx; ref[4] = float(Dk[0] @ MF); ref[5:] = Ck[0]
        ref_r = float(Dk[0] @ Mr)
        A[4] = w * ref
        A[4, 4] -= w
        B[4, 0] = w * ref_r
        if nk:
            A[5:, :4] = Bk @ Mx
            A[5:, 4] = Bk @ MF
            A[5:, 5:] += Ak
            B[5:, 0] = Bk @ Mr
        Fx = np.zeros(n); Fx[4] = 1.0
        Fr = 0.0
        iF = 4
    # outputs
    C = np.zeros((len(CLOSED_OUTPUTS), n)); D = np.zeros((len(CLOSED_OUTPUTS), 1))
    e = np.eye(n)
    C[0], C[1], C[2] = e[0], e[1], e[0] - e[1]
    C[3], C[4], C[5] = e[2], e[3], e[2] - e[3]
    C[6], D[6] = A[2], B[2]
    C[7], D[7] = A[3], B[3]
    C[8], D[8, 0] = Fx, Fr
    C[9, 1] = -params.tyre_stiffness
    D[9, 0] = params.tyre_stiffness
    if bandwidth is None:
        C[10], D[10, 0] = Fx, Fr
    else:
        C[10], D[10, 0] = A[4] / w + e[4], B[4, 0] / w
    states = ("z_s", "z_u", "v_s", "v_u") + (("F",) if iF is not None else ()) + tuple(f"x_k{i}" for i in range(nk))
    if not np.all(np.isfinite(A)):
        raise ValueError("the closed loop overflowed: check the controller gains and parameters")
    return StateSpace(A=A, B=B, C=C, D=D, kind=controller.name, states=states, inputs=("z_r",), outputs=CLOSED_OUTPUTS)


def is_stable(ss: StateSpace) -> bool:
    """Whether every eigenvalue of the closed loop has a negative real part."""
    return bool(np.max(np.linalg.eigvals(ss.A).real) < 0)


def frequency_responses(ss: StateSpace, frequencies: np.ndarray, outputs: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Complex gains road → each output at ``frequencies`` (Hz), one linear solve per frequency.

    ``road_velocity`` is ``jω`` (m/s per m). Units: output unit per metre of road.
    """
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError("frequencies must be finite and non-negative")
    for o in outputs:
        if o not in ss.outputs:
            raise ValueError(f"output must be one of {ss.outputs}, got {o!r}")
    s = 2j * math.pi * f
    n = ss.A.shape[0]
    M = s[:, None, None] * np.eye(n)[None] - ss.A[None]
    X = np.linalg.solve(M, np.broadcast_to(ss.B[:, 0], (f.size, n))[..., None])[..., 0]
    out = {}
    for o in outputs:
        i = ss.outputs.index(o)
        out[o] = s if o == "road_velocity" else X @ ss.C[i] + ss.D[i, 0]
    return out
