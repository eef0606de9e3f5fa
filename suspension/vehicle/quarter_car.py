"""Quarter-car models of the paper's Section II-A (Martins et al. 2006).

Three suspensions share one pair of masses (all SI units: kg, N/m, N·s/m):

``"passive"``
    spring ``k_s`` and damper ``b_s`` only (eqs (1)–(2) with ``F_A = F_f = 0``).
``"hydraulic"``
    spring, damper and a hydraulic actuator with the skyhook law ``F_A = -C ż_s``
    (eqs (1)–(3)); the seal friction ``F_f`` of eqs (1)–(2) is added by
    :func:`suspension.vehicle.response.simulate` because it is not linear.
``"electromagnetic"``
    spring and a linear electromagnetic actuator that replaces the damper,
    with the force law ``F_A = -b_s(ż_s - ż_u) - C ż_s`` (eqs (4)–(6)).

``"plant"`` is the bare spring/tyre system of eqs (4)–(5) whose actuator force is
an input: later chapters close the loop around it with a real drive.

Sign conventions: ``z`` upward; ``F_A`` pushes the sprung mass up and the
unsprung mass down; ``deflection = z_s - z_u``.

Every state-space model has the state ``x = [z_s, z_u, ż_s, ż_u]`` and the
inputs ``u = [z_r, F]``, where ``F`` is an extra force acting like ``F_A``
(friction enters as ``F = -F_f``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from .._validate import choice, non_negative, positive

KINDS = ("passive", "hydraulic", "electromagnetic", "plant")

STATES = ("z_s", "z_u", "v_s", "v_u")
INPUTS = ("z_r", "F")
OUTPUTS = (
    "z_s",          # sprung-mass displacement, m
    "z_u",          # unsprung-mass displacement, m
    "deflection",   # suspension deflection z_s - z_u (actuator stroke coordinate), m
    "v_s",          # sprung-mass velocity, m/s
    "v_u",          # unsprung-mass velocity, m/s
    "v_rel",        # relative velocity ż_s - ż_u (actuator velocity), m/s
    "a_s",          # sprung-mass acceleration, m/s²
    "a_u",          # unsprung-mass acceleration, m/s²
    "force",        # force of the controlled element (damper or actuator), N
    "tyre_load",    # dynamic tyre load k_t (z_r - z_u), N (compression positive)
)


RANGES = {
    "sprung_mass": (1e-3, 1e6, "kg"), "unsprung_mass": (1e-3, 1e6, "kg"),
    "spring_stiffness": (1e-3, 1e10, "N/m"), "tyre_stiffness": (1e-3, 1e10, "N/m"),
    "damping": (0.0, 1e8, "N·s/m"), "skyhook_gain": (0.0, 1e8, "N·s/m"),
    "friction_force": (0.0, 1e7, "N"), "friction_velocity": (1e-6, 10.0, "m/s"),
}
"""Accepted range of each parameter (far wider than any vehicle; it keeps every derived rate such
as ``k_t/m_u`` a normal, finite float, so that a 1e-320 kg mass is refused rather than turned into NaN)."""


@dataclass(frozen=True)
class QuarterCar:
    """Quarter-car parameters; the defaults are the paper's Table I.

    Parameters
    ----------
    sprung_mass : float
        ``m_s``, a quarter of the body mass, kg (Table I: 290).
    unsprung_mass : float
        ``m_u``, wheel, hub and brake, kg (59).
    spring_stiffness : float
        ``k_s``, suspension spring, N/m (16 812).
    tyre_stiffness : float
        ``k_t``, tyre vertical stiffness, N/m (190 000).
    damping : float
        ``b_s``, damper coefficient, N·s/m (1000). For the electromagnetic
        suspension it is the relative-velocity gain of force law (6).
    skyhook_gain : float
        ``C``, active force coefficient of laws (3) and (6), N·s/m (3000).
    friction_force : float
        Amplitude of the hydraulic actuator's Coulomb friction ``F_f`` in
        eqs (1)–(2), N. Table I gives none, so the default is 0.
    friction_velocity : float
        Velocity scale of the smoothed friction law
        ``F_f = friction_force·tanh(v_rel / friction_velocity)``, m/s.
    """

    sprung_mass: float = 290.0
    unsprung_mass: float = 59.0
    spring_stiffness: float = 16_812.0
    tyre_stiffness: float = 190_000.0
    damping: float = 1000.0
    skyhook_gain: float = 3000.0
    friction_force: float = 0.0
    friction_velocity: float = 0.005

    def __post_init__(self) -> None:
        for name in ("sprung_mass", "unsprung_mass", "spring_stiffness",
                     "tyre_stiffness", "friction_velocity"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        for name in ("damping", "skyhook_gain", "friction_force"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        for name, (lo, hi, unit) in RANGES.items():
            x = getattr(self, name)
            if not lo <= x <= hi:
                raise ValueError(f"{name} must lie in [{lo:g}, {hi:g}] {unit}, got {x!r}")

    def with_(self, **changes: float) -> QuarterCar:
        """A copy with some parameters changed (validated again)."""
        known = {f.name for f in fields(self)}
        for key in changes:
            if key not in known:
                raise ValueError(f"unknown quarter-car parameter {key!r}; known: {', '.join(sorted(known))}")
        return replace(self, **changes)


TABLE_I = QuarterCar()
"""The paper's Table I parameters."""


@dataclass(frozen=True)
class StateSpace:
    """Linear model ``ẋ = A x + B u``, ``y = C x + D u`` (SI units).

    ``states``, ``inputs`` and ``outputs`` name the rows/columns; see the
    module docstring for their meaning.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    kind: str
    states: tuple[str, ...] = STATES
    inputs: tuple[str, ...] = INPUTS
    outputs: tuple[str, ...] = OUTPUTS

    def output_index(self, name: str) -> int:
        """Row of output ``name`` in ``C`` and ``D``."""
        return self.outputs.index(choice("output", name, self.outputs))


def force_law(params: QuarterCar, kind: str) -> np.ndarray:
    """Row vector ``g`` with the element force ``F = g · x`` of each suspension, N.

    passive: ``-b_s(ż_s-ż_u)``; hydraulic: ``-C ż_s`` (eq. (3)); electromagnetic:
    ``-b_s(ż_s-ż_u) - C ż_s`` (eq. (6)); plant: zero (the force is an input).
    """
    choice("kind", kind, KINDS)
    b, c = params.damping, params.skyhook_gain
    if kind == "passive":
        return np.array([0.0, 0.0, -b, b])
    if kind == "hydraulic":
        return np.array([0.0, 0.0, -c, 0.0])
    if kind == "electromagnetic":
        return np.array([0.0, 0.0, -b - c, b])
    return np.zeros(4)


def state_space(params: QuarterCar = TABLE_I, kind: str = "electromagnetic") -> StateSpace:
    """State-space form of eqs (1)–(2) (hydraulic, passive) or (4)–(5) (electromagnetic, plant).

    Parameters
    ----------
    params : QuarterCar
        Masses (kg), stiffnesses (N/m) and gains (N·s/m).
    kind : {"passive", "hydraulic", "electromagnetic", "plant"}
        Which suspension.

    Returns
    -------
    StateSpace
        With state ``[z_s, z_u, ż_s, ż_u]`` (m, m/s), inputs ``[z_r (m), F (N)]``
        and the outputs listed in :data:`OUTPUTS`.
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    choice("kind", kind, KINDS)
    ms, mu = params.sprung_mass, params.unsprung_mass
    ks, kt = params.spring_stiffness, params.tyre_stiffness
    # the damper b_s is a physical part of the passive and hydraulic layouts;
    # in the electromagnetic one the same term comes from the actuator law (6)
    g = force_law(params, kind)
    damper = np.zeros(4)
    if kind == "hydraulic":
        damper = np.array([0.0, 0.0, -params.damping, params.damping])
    # net force on the sprung mass from spring + elements (the unsprung mass gets minus it)
    f_between = np.array([-ks, ks, 0.0, 0.0]) + g + damper
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    A[2] = f_between / ms
    A[3] = -f_between / mu
    A[3, 1] -= kt / mu
    B = np.zeros((4, 2))
    B[3, 0] = kt / mu
    B[2, 1] = 1.0 / ms
    B[3, 1] = -1.0 / mu

    eye = np.eye(4)
    C = np.zeros((len(OUTPUTS), 4))
    D = np.zeros((len(OUTPUTS), 2))
    C[0], C[1] = eye[0], eye[1]
    C[2] = eye[0] - eye[1]
    C[3], C[4] = eye[2], eye[3]
    C[5] = eye[2] - eye[3]
    C[6], D[6] = A[2], B[2]
    C[7], D[7] = A[3], B[3]
    C[8] = g
    if kind == "plant":
        D[8, 1] = 1.0
    C[9, 1] = -kt
    D[9, 0] = kt
    return StateSpace(A=A, B=B, C=C, D=D, kind=kind)


@dataclass(frozen=True)
class Mode:
    """One vibration mode of a linear quarter car.

    Attributes
    ----------
    natural_frequency : float
        Undamped natural frequency ``|λ|/2π``, Hz.
    damped_frequency : float
        ``Im(λ)/2π``, Hz (0 for an over-damped mode).
    damping_ratio : float
        ``-Re(λ)/|λ|``, dimensionless.
    sprung_share : float
        Share of the mode's displacement carried by the sprung mass, 0–1
        (near 1 for the body mode, near 0 for the wheel-hop mode).
    """

    natural_frequency: float
    damped_frequency: float
    damping_ratio: float
    sprung_share: float


def uncoupled_frequencies(params: QuarterCar = TABLE_I) -> tuple[float, float]:
    """Eqs (7) and (8): ``f_S0 = √(k_s/m_s)/2π`` and ``f_U0 = √(k_t/m_u)/2π``, Hz."""
    fs = math.sqrt(params.spring_stiffness / params.sprung_mass) / (2 * math.pi)
    fu = math.sqrt(params.tyre_stiffness / params.unsprung_mass) / (2 * math.pi)
    return fs, fu


def modes(params: QuarterCar = TABLE_I, kind: str = "electromagnetic") -> list[Mode]:
    """Coupled modes of a suspension from the eigenvalues of its ``A`` matrix.

    Returns one :class:`Mode` per complex-conjugate pair (or per real
    eigenvalue), sorted by natural frequency.
    """
    ss = state_space(params, kind)
    lam, vec = np.linalg.eig(ss.A)
    out: list[Mode] = []
    seen: list[complex] = []
    for k in np.argsort(np.abs(lam)):
        l = lam[k]
        if any(abs(l - np.conj(s)) < 1e-9 * max(1.0, abs(l)) for s in seen):
            continue
        seen.append(l)
        wn = abs(l)
        disp = np.abs(vec[:2, k])
        share = float(disp[0] / disp.sum()) if disp.sum() > 0 else 0.0
        out.append(Mode(natural_frequency=wn / (2 * math.pi),
                        damped_frequency=abs(l.imag) / (2 * math.pi),
                        damping_ratio=float(-l.real / wn) if wn > 0 else 1.0,
                        sprung_share=share))
    return sorted(out, key=lambda m: m.natural_frequency)


def invariant_point(params: QuarterCar = TABLE_I) -> tuple[float, float]:
    """The invariant point of body acceleration: ``(f_U0 Hz, k_t/m_s 1/s²)``.

    At ``ω² = k_t/m_u`` (eq. (8)'s frequency) the unsprung mass and the tyre cancel in the sum of
    the two equations of motion, ``m_s s² Z_s + m_u s² Z_u = k_t (Z_r - Z_u)``, whatever force acts
    between the masses: ``|s² Z_s / Z_r| = k_t/m_s`` for every damper, spring force law or actuator
    (Hedrick and Butsuen, 1990). No suspension force can change the body acceleration there.
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    return uncoupled_frequencies(params)[1], params.tyre_stiffness / params.sprung_mass


def with_moving_mass(params: QuarterCar, moving_mass: float) -> QuarterCar:
    """``params`` with an actuator's moving part (kg) added to the unsprung mass ``m_u``.

    The paper puts the magnets (the mover) on the wheel side (its Section III-B), so the mover
    is unsprung mass; Table I's 59 kg does not include it.
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    m = non_negative("moving_mass", moving_mass)
    return params.with_(unsprung_mass=params.unsprung_mass + m)
