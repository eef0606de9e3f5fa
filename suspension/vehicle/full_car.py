"""The linear 7-DOF full car: heave, pitch and roll of the body on four corners (SI units: kg, m, rad, N).

Coordinates (ISO 8855 axes: ``x`` forward, ``y`` left, ``z`` up) and degrees of freedom

.. math::

    q = [z,\\ \\theta,\\ \\varphi,\\ z_{u,FL},\\ z_{u,FR},\\ z_{u,RL},\\ z_{u,RR}]

``z`` the heave of the centre of gravity (m), ``θ`` the pitch (rad, positive nose down), ``φ`` the roll
(rad, positive left side up), ``z_u`` the four wheel (unsprung) displacements. Corner ``i`` sits at
``(x_i, y_i)`` from the CG; the body moves there by ``z_s,i = z - x_i θ + y_i φ``, i.e. ``z_s = T q_b``.
The suspension deflection ``d = T q_b - z_u`` (= the actuator stroke coordinate ``z_s - z_u`` of the
quarter car) carries the corner springs and the two anti-roll bars, whose torsion is the difference
of the left and right deflections over the track:

.. math::

    V = \\tfrac12 d^T K_d d + \\tfrac12 \\sum_i k_t (z_{u,i} - z_{r,i})^2,\\qquad
    K_d = \\mathrm{diag}(k_i) + \\sum_{axle} \\frac{K_{bar}}{t^2} v v^T,\\ v = (1, -1).

The four actuator forces ``F_i`` push body up and wheel down (as in paper eqs (4)–(5)); in the plant
there is no damper: the passive car is the actuator emulating one (``F = -b_s ż_rel``), as in
:mod:`suspension.vehicle.quarter_car`.

Manoeuvres enter as the inertial loads of a lateral acceleration ``a_y`` and a longitudinal one
``a_x`` (both m/s², positive left and forward):

* turning: the body's share ``m_s a_y (h - h_rc)`` is a roll moment on the springs (the roll axis
  height ``h_rc`` at the CG interpolates the axles' roll-centre heights); the rest, ``m_s a_y h_rc``
  per axle plus the wheels' own ``m_u a_y r_w``, crosses the links and only changes tyre loads;
* braking: the same with a pitch centre at ``h_pc = ε h`` (anti-dive = anti-lift = ``ε``, the share
  of the load transfer the links carry): the pitch moment on the springs is ``-m_s a_x (h - h_pc)``.

Jacking forces, tyre lateral compliance and the change of speed during braking are outside this
linear model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from .._validate import finite, non_negative, positive
from .quarter_car import TABLE_I, QuarterCar

CORNERS = ("FL", "FR", "RL", "RR")
DOF = ("z", "theta", "phi", "z_u_FL", "z_u_FR", "z_u_RL", "z_u_RR")
G = 9.81
"""Standard gravity used for the manoeuvres' 'g', m/s²."""

PARAMETERS = {
    # name: (value, unit, source, basis)
    "sprung_mass": (4 * TABLE_I.sprung_mass, "kg", "4 × 290 kg, paper Table I", "given"),
    "unsprung_mass_front": (TABLE_I.unsprung_mass, "kg", "paper Table I", "given"),
    "unsprung_mass_rear": (TABLE_I.unsprung_mass, "kg", "paper Table I", "given"),
    "spring_front": (TABLE_I.spring_stiffness, "N/m", "paper Table I", "given"),
    "spring_rear": (TABLE_I.spring_stiffness, "N/m", "paper Table I", "given"),
    "tyre_stiffness": (TABLE_I.tyre_stiffness, "N/m", "paper Table I", "given"),
    "damping": (TABLE_I.damping, "N·s/m", "paper Table I (b_s of law (6))", "given"),
    "skyhook_gain": (TABLE_I.skyhook_gain, "N·s/m", "paper Table I (C of law (6))", "given"),
    "wheelbase": (2.888, "m", "BMW 5 Series sedan (E60) published dimensions", "given"),
    "track_front": (1.558, "m", "BMW 5 Series sedan (E60) published dimensions", "given"),
    "track_rear": (1.582, "m", "BMW 5 Series sedan (E60) published dimensions", "given"),
    "cg_to_front": (2.888 / 2, "m", "half the wheelbase: Table I's four equal corners (BMW quotes 50:50)", "design"),
    "cg_height": (0.55, "m", "typical sedan CG height (Gillespie 1992, ch. 2)", "design"),
    "pitch_inertia": (4 * TABLE_I.sprung_mass * (2.888 / 2) ** 2, "kg·m²",
                      "dynamic index k_y²/(a b) = 1, typical of cars (Gillespie 1992, ch. 5)", "design"),
    "roll_inertia": (500.0, "kg·m²", "radius of gyration 0.66 m, the order of sedans' sprung roll inertia", "design"),
    "bar_front": (30_000.0, "N·m/rad", "with the rear bar: about 4°/g of roll (tyres included)", "design"),
    "bar_rear": (15_000.0, "N·m/rad", "with the front bar: about 4°/g of roll (tyres included)", "design"),
    "roll_centre_front": (0.09, "m", "typical MacPherson front roll-centre height", "design"),
    "roll_centre_rear": (0.12, "m", "typical multilink rear roll-centre height", "design"),
    "anti_pitch": (0.25, "-", "anti-dive = anti-lift = 25 % (pitch centre at 0.25 h)", "design"),
    "wheel_radius": (0.32, "m", "loaded radius of a 225/55 R16 tyre", "design"),
    "seat_x": (0.10, "m", "driver's hip point 1.34 m behind the front axle", "design"),
    "seat_y": (0.37, "m", "left-hand drive: driver 0.37 m left of the centre line", "design"),
}
"""Every parameter of the default car — ``(value, unit, source, basis)``; basis ``given`` (from the paper or
published data) or ``design`` (our choice, with the reason)."""


@dataclass(frozen=True)
class FullCar:
    """Parameters of the 7-DOF car (SI units); the defaults are :data:`PARAMETERS` (a mid-size sedan on the
    paper's Table I corners).

    Parameters
    ----------
    sprung_mass : float
        Body mass ``m_s``, kg.
    unsprung_mass_front, unsprung_mass_rear : float
        Mass of one wheel, hub and brake, kg.
    spring_front, spring_rear : float
        Corner spring ``k_s``, N/m.
    tyre_stiffness : float
        ``k_t``, N/m.
    damping, skyhook_gain : float
        ``b_s`` and ``C`` of the corner laws, N·s/m.
    wheelbase, track_front, track_rear : float
        ``L``, ``t_f``, ``t_r``, m.
    cg_to_front : float
        ``a``, CG behind the front axle, m (``b = L - a``).
    cg_height : float
        ``h``, m above the ground.
    pitch_inertia, roll_inertia : float
        ``I_y``, ``I_x`` of the body about its CG, kg·m².
    bar_front, bar_rear : float
        Anti-roll bar stiffness, N·m per rad of axle roll (body against wheels).
    roll_centre_front, roll_centre_rear : float
        Roll-centre heights, m.
    anti_pitch : float
        ``ε``: share of the braking load transfer the links carry (anti-dive = anti-lift), 0–1.
    wheel_radius : float
        Height of the wheel centre, m.
    seat_x, seat_y : float
        Driver's seat from the CG (forward, left), m.
    """

    sprung_mass: float = PARAMETERS["sprung_mass"][0]
    unsprung_mass_front: float = PARAMETERS["unsprung_mass_front"][0]
    unsprung_mass_rear: float = PARAMETERS["unsprung_mass_rear"][0]
    spring_front: float = PARAMETERS["spring_front"][0]
    spring_rear: float = PARAMETERS["spring_rear"][0]
    tyre_stiffness: float = PARAMETERS["tyre_stiffness"][0]
    damping: float = PARAMETERS["damping"][0]
    skyhook_gain: float = PARAMETERS["skyhook_gain"][0]
    wheelbase: float = PARAMETERS["wheelbase"][0]
    track_front: float = PARAMETERS["track_front"][0]
    track_rear: float = PARAMETERS["track_rear"][0]
    cg_to_front: float = PARAMETERS["cg_to_front"][0]
    cg_height: float = PARAMETERS["cg_height"][0]
    pitch_inertia: float = PARAMETERS["pitch_inertia"][0]
    roll_inertia: float = PARAMETERS["roll_inertia"][0]
    bar_front: float = PARAMETERS["bar_front"][0]
    bar_rear: float = PARAMETERS["bar_rear"][0]
    roll_centre_front: float = PARAMETERS["roll_centre_front"][0]
    roll_centre_rear: float = PARAMETERS["roll_centre_rear"][0]
    anti_pitch: float = PARAMETERS["anti_pitch"][0]
    wheel_radius: float = PARAMETERS["wheel_radius"][0]
    seat_x: float = PARAMETERS["seat_x"][0]
    seat_y: float = PARAMETERS["seat_y"][0]

    def __post_init__(self) -> None:
        pos = ("sprung_mass", "unsprung_mass_front", "unsprung_mass_rear", "spring_front", "spring_rear",
               "tyre_stiffness", "wheelbase", "track_front", "track_rear", "cg_to_front", "cg_height",
               "pitch_inertia", "roll_inertia", "wheel_radius")
        for name in pos:
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        for name in ("damping", "skyhook_gain", "bar_front", "bar_rear", "roll_centre_front", "roll_centre_rear",
                     "anti_pitch"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        for name in ("seat_x", "seat_y"):
            object.__setattr__(self, name, finite(name, getattr(self, name)))
        limits = {"sprung_mass": 1e5, "unsprung_mass_front": 1e4, "unsprung_mass_rear": 1e4, "spring_front": 1e8,
                  "spring_rear": 1e8, "tyre_stiffness": 1e9, "damping": 1e7, "skyhook_gain": 1e7, "wheelbase": 20.0,
                  "track_front": 5.0, "track_rear": 5.0, "cg_height": 5.0, "pitch_inertia": 1e7, "roll_inertia": 1e7,
                  "bar_front": 1e8, "bar_rear": 1e8, "anti_pitch": 1.0, "wheel_radius": 2.0}
        for name, hi in limits.items():
            if getattr(self, name) > hi:
                raise ValueError(f"{name} must be at most {hi:g}, got {getattr(self, name)!r}")
        if self.cg_to_front >= self.wheelbase:
            raise ValueError(f"cg_to_front must lie between the axles (below wheelbase {self.wheelbase:g} m), "
                             f"got {self.cg_to_front!r}")
        for name in ("roll_centre_front", "roll_centre_rear"):
            if getattr(self, name) > self.cg_height:
                raise ValueError(f"{name} must not be above cg_height ({self.cg_height:g} m), got {getattr(self, name)!r}")
        if abs(self.seat_x) > self.wheelbase or abs(self.seat_y) > max(self.track_front, self.track_rear):
            raise ValueError("seat_x and seat_y must place the seat within the car's footprint")

    def with_(self, **changes: float) -> FullCar:
        """A copy with some parameters changed (validated again); an unknown name raises ``ValueError``."""
        known = {f.name for f in fields(self)}
        for key in changes:
            if key not in known:
                raise ValueError(f"unknown full-car parameter {key!r}; known: {', '.join(sorted(known))}")
        return replace(self, **changes)

    @property
    def cg_to_rear(self) -> float:
        """``b = L - a``, m."""
        return self.wheelbase - self.cg_to_front

    @property
    def corner_x(self) -> np.ndarray:
        """Corner positions forward of the CG (FL, FR, RL, RR), m."""
        a, b = self.cg_to_front, self.cg_to_rear
        return np.array([a, a, -b, -b])

    @property
    def corner_y(self) -> np.ndarray:
        """Corner positions left of the CG, m."""
        f, r = self.track_front / 2, self.track_rear / 2
        return np.array([f, -f, r, -r])

    @property
    def roll_axis_height(self) -> float:
        """Height of the roll axis under the CG, m (linear between the axles' roll centres)."""
        return (self.cg_to_rear * self.roll_centre_front + self.cg_to_front * self.roll_centre_rear) / self.wheelbase

    @property
    def pitch_centre_height(self) -> float:
        """``h_pc = ε h``, m."""
        return self.anti_pitch * self.cg_height

    def corner(self, i: int) -> QuarterCar:
        """Quarter car of corner ``i`` (0..3) with the static share of the body mass over it (kg, N/m)."""
        front = i < 2
        share = (self.cg_to_rear if front else self.cg_to_front) / self.wheelbase / 2
        return QuarterCar(sprung_mass=self.sprung_mass * share,
                          unsprung_mass=self.unsprung_mass_front if front else self.unsprung_mass_rear,
                          spring_stiffness=self.spring_front if front else self.spring_rear,
                          tyre_stiffness=self.tyre_stiffness, damping=self.damping, skyhook_gain=self.skyhook_gain)


DEFAULT_CAR = FullCar()


def geometry(car: FullCar) -> np.ndarray:
    """``T`` (4×3): body displacement at each corner per ``[z, θ, φ]``, rows ``[1, -x_i, y_i]``."""
    return np.column_stack([np.ones(4), -car.corner_x, car.corner_y])


def deflection_map(car: FullCar) -> np.ndarray:
    """``P`` (4×7): suspension deflections ``d = P q = T q_b - z_u`` (m per DOF unit)."""
    return np.hstack([geometry(car), -np.eye(4)])


def deflection_stiffness(car: FullCar) -> np.ndarray:
    """``K_d`` (4×4, N/m): springs on the diagonal plus each anti-roll bar ``K_bar/t²`` on (L - R)²."""
    K = np.diag([car.spring_front, car.spring_front, car.spring_rear, car.spring_rear])
    for k, t, idx in ((car.bar_front, car.track_front, (0, 1)), (car.bar_rear, car.track_rear, (2, 3))):
        v = np.zeros(4)
        v[list(idx)] = (1.0, -1.0)
        K += k / t ** 2 * np.outer(v, v)
    return K


def mass_matrix(car: FullCar) -> np.ndarray:
    """``M`` (7×7, kg and kg·m²)."""
    mu = [car.unsprung_mass_front] * 2 + [car.unsprung_mass_rear] * 2
    return np.diag([car.sprung_mass, car.pitch_inertia, car.roll_inertia, *mu])


def stiffness_matrix(car: FullCar) -> np.ndarray:
    """``K = Pᵀ K_d P + diag(0, 0, 0, k_t, k_t, k_t, k_t)`` (N/m, N·m/rad)."""
    P = deflection_map(car)
    return P.T @ deflection_stiffness(car) @ P + np.diag([0.0] * 3 + [car.tyre_stiffness] * 4)


def manoeuvre_loads(car: FullCar) -> np.ndarray:
    """``E`` (7×2): generalised forces (N, N·m) per unit ``[a_y, a_x]`` (m/s²); see the module docstring."""
    E = np.zeros((7, 2))
    ms, L = car.sprung_mass, car.wheelbase
    share_f, share_r = car.cg_to_rear / L, car.cg_to_front / L
    # turning: roll moment on the springs, the links' part as tyre-load transfer (left wheel lifted)
    E[2, 0] = ms * (car.cg_height - car.roll_axis_height)
    for idx, share, hrc, mu, t in (((3, 4), share_f, car.roll_centre_front, car.unsprung_mass_front, car.track_front),
                                   ((5, 6), share_r, car.roll_centre_rear, car.unsprung_mass_rear, car.track_rear)):
        m_link = (ms * share * hrc + 2 * mu * car.wheel_radius) / t
        E[idx[0], 0], E[idx[1], 0] = m_link, -m_link
    # braking (a_x < 0): pitch moment nose-down on the springs, the links' part onto the front tyres
    E[1, 1] = -ms * (car.cg_height - car.pitch_centre_height)
    m_u = 2 * (car.unsprung_mass_front + car.unsprung_mass_rear)
    link = (ms * car.pitch_centre_height + m_u * car.wheel_radius) / (2 * L)
    E[3:5, 1] = link
    E[5:7, 1] = -link
    return E


OUTPUTS = ("heave", "pitch", "roll", "heave_acc", "pitch_acc", "roll_acc", "seat_acc",
           *(f"deflection_{c}" for c in CORNERS), *(f"v_rel_{c}" for c in CORNERS),
           *(f"tyre_load_{c}" for c in CORNERS), *(f"body_velocity_{c}" for c in CORNERS))
"""Outputs of :func:`state_space` — m, rad, m/s², rad/s², m/s² at the seat (vertical), m, m/s, N (dynamic
tyre load ``k_t(z_r - z_u)``, compression positive), m/s (body vertical velocity over each corner)."""


@dataclass(frozen=True)
class FullCarModel:
    """``ẋ = A x + B_u F + B_w w``, ``y = C x + D_u F + D_w w`` with ``x = [q, q̇]`` (14), the actuator
    forces ``F`` (4, N) and the disturbances ``w = [z_r,FL..RR (m), a_y, a_x (m/s²)]`` (6)."""

    A: np.ndarray
    B_u: np.ndarray
    B_w: np.ndarray
    C: np.ndarray
    D_u: np.ndarray
    D_w: np.ndarray
    car: FullCar
    outputs: tuple[str, ...] = OUTPUTS

    def index(self, name: str) -> int:
        """Row of output ``name``."""
        if name not in self.outputs:
            raise ValueError(f"output must be one of {', '.join(self.outputs)}; got {name!r}")
        return self.outputs.index(name)


def state_space(car: FullCar = DEFAULT_CAR) -> FullCarModel:
    """The plant (springs, bars, tyres, no damper) as a :class:`FullCarModel`; SI units throughout."""
    if not isinstance(car, FullCar):
        raise ValueError("car must be a FullCar")
    M = mass_matrix(car)
    Mi = np.diag(1.0 / np.diag(M))
    K = stiffness_matrix(car)
    P = deflection_map(car)
    R = np.vstack([np.zeros((3, 4)), car.tyre_stiffness * np.eye(4)])
    E = manoeuvre_loads(car)
    Z7 = np.zeros((7, 7))
    A = np.block([[Z7, np.eye(7)], [-Mi @ K, Z7]])
    B_u = np.vstack([np.zeros((7, 4)), Mi @ P.T])
    B_w = np.vstack([np.zeros((7, 6)), Mi @ np.hstack([R, E])])
    T = geometry(car)
    seat = np.array([1.0, -car.seat_x, car.seat_y])
    n = len(OUTPUTS)
    C = np.zeros((n, 14))
    D_u = np.zeros((n, 4))
    D_w = np.zeros((n, 6))
    C[0:3, 0:3] = np.eye(3)
    C[3:6] = A[7:10]
    D_u[3:6] = B_u[7:10]
    D_w[3:6] = B_w[7:10]
    C[6] = seat @ A[7:10]
    D_u[6] = seat @ B_u[7:10]
    D_w[6] = seat @ B_w[7:10]
    C[7:11, 0:7] = P
    C[11:15, 7:14] = P
    C[15:19, 3:7] = -car.tyre_stiffness * np.eye(4)
    D_w[15:19, 0:4] = car.tyre_stiffness * np.eye(4)
    C[19:23, 7:10] = T
    return FullCarModel(A=A, B_u=B_u, B_w=B_w, C=C, D_u=D_u, D_w=D_w, car=car)


def natural_frequencies(car: FullCar = DEFAULT_CAR) -> np.ndarray:
    """Undamped natural frequencies of the plant (Hz, ascending): ``√eig(M⁻¹K)/2π``."""
    M = mass_matrix(car)
    Ms = np.diag(1.0 / np.sqrt(np.diag(M)))
    lam = np.linalg.eigvalsh(Ms @ stiffness_matrix(car) @ Ms)
    return np.sqrt(np.clip(lam, 0.0, None)) / (2 * math.pi)


def roll_gradient(car: FullCar = DEFAULT_CAR) -> float:
    """Steady body roll in a 1 g turn, rad (the static solution of ``K q = E [g, 0]``, tyres included)."""
    q = np.linalg.solve(stiffness_matrix(car), manoeuvre_loads(car)[:, 0] * G)
    return float(q[2])


def parameter_rows(car: FullCar = DEFAULT_CAR) -> list[dict]:
    """The parameter table for the chapter: name, value, unit, source, basis (the source and basis are those
    of the default car; a changed value is marked ``changed``)."""
    rows = []
    for name, (value, unit, source, basis) in PARAMETERS.items():
        v = getattr(car, name)
        rows.append({"parameter": name, "value": v, "unit": unit, "source": source,
                     "basis": basis if math.isclose(v, value, rel_tol=1e-12) else "changed"})
    return rows
