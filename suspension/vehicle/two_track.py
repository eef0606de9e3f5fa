"""Road inputs of the full car: two parallel ISO 8608 tracks, the wheelbase delay, a one-sided bump and the
turning and braking manoeuvres (SI units: m, s, Hz, m/s²).

Two tracks
    The left track is an ISO 8608 profile (:func:`suspension.vehicle.road.iso8608_road`), ``a_k sin(ω_k t + φ_k)``.
    The right track has the same PSD and, line by line, the coherence ``ρ(n)`` with the left:
    ``Z_R = a (ρ e^{jφ} + √(1-ρ²) e^{jψ})`` with independent phases ``ψ``, so that the expected cross-spectrum is
    ``ρ G_d``. The default coherence is that of an *isotropic* road (Dodds and Robson 1973): a surface whose
    two-dimensional spectrum depends only on the wavenumber's magnitude. For ``G_d ∝ n⁻²`` (waviness 2) the
    two-dimensional spectrum is ``∝ (n² + m²)^{-3/2}`` and integrating it across the tracks separated by ``B``
    gives, in closed form,

    .. math::

        \\rho(n) = 2\\pi n B\\, K_1(2\\pi n B),

    ``K_1`` the modified Bessel function of the second kind (``ρ → 1`` for long waves, ``→ 0`` for short ones).
    A constant ``ρ`` (0 = independent tracks, 1 = identical) may be given instead.

Wheelbase delay
    The rear wheels meet the front profile ``τ = L/V`` later: exactly ``Z_rear = Z_front e^{-jωL/V}`` per line.

Manoeuvres
    :func:`manoeuvre_inputs` builds the disturbance samples ``w = [z_r (4), a_y, a_x]`` of the three
    deterministic scenarios: ``bump`` (a 1 − cos bump under the left wheels only), ``turn`` (a lateral
    acceleration step) and ``brake`` (a longitudinal deceleration step); see
    :mod:`suspension.vehicle.full_car` for how ``a_y`` and ``a_x`` load the car.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import k1

from .._validate import choice, finite, non_negative, positive
from .full_car import FullCar, G
from .road import RandomRoad, iso8608_road


def isotropic_coherence(n: np.ndarray, separation: float) -> np.ndarray:
    """``ρ(n) = x K_1(x)``, ``x = 2π n B``: coherence of two tracks ``B`` (m) apart on an isotropic road of
    waviness 2, at spatial frequencies ``n`` (cycles/m); dimensionless, 1 at ``n = 0``."""
    B = positive("separation", separation)
    n = np.asarray(n, dtype=float)
    if np.any(~np.isfinite(n)) or np.any(n < 0):
        raise ValueError("spatial frequencies n must be finite and non-negative")
    x = 2 * math.pi * n * B
    with np.errstate(all="ignore"):
        out = np.where(x > 0, x * k1(np.where(x > 0, x, 1.0)), 1.0)
    return np.where(x > 700, 0.0, out)


@dataclass(frozen=True)
class TwoTrackRoad:
    """Two ISO 8608 tracks at the speed of ``left`` (m/s), with line coherence ``coherence`` and the rear
    wheels delayed by ``wheelbase/speed`` when ``delay`` is true. ``right_phase`` holds the independent
    phases ``ψ`` (rad)."""

    left: RandomRoad
    coherence: np.ndarray
    right_phase: np.ndarray
    model: str
    delay: bool = True

    @property
    def speed(self) -> float:
        """m/s."""
        return self.left.speed

    @property
    def frequencies(self) -> np.ndarray:
        """Temporal frequencies of the lines, Hz."""
        return self.left.frequencies

    def _mix(self, car: FullCar) -> tuple[np.ndarray, np.ndarray]:
        """Per-corner coefficients ``(α, β)`` (4 × lines) with ``Z_i = a (α_i e^{jφ} + β_i e^{jψ})``."""
        rho = self.coherence
        s = np.sqrt(np.clip(1.0 - rho ** 2, 0.0, None))
        lag = (np.exp(-2j * math.pi * self.frequencies * car.wheelbase / self.speed) if self.delay
               else np.ones(self.frequencies.size))
        one = np.ones_like(rho)
        alpha = np.array([one, rho, lag, rho * lag], dtype=complex)
        beta = np.array([0 * one, s, 0 * one, s * lag], dtype=complex)
        return alpha, beta

    def corner_phasors(self, car: FullCar) -> np.ndarray:
        """Road phasors ``Z_i`` (4 × lines, m) at FL, FR, RL, RR: ``z_r,i(t) = Σ Im(Z_i e^{jωt})``."""
        if not isinstance(car, FullCar):
            raise ValueError("car must be a FullCar")
        alpha, beta = self._mix(car)
        a = self.left.amplitude
        return a * (alpha * np.exp(1j * self.left.phase) + beta * np.exp(1j * self.right_phase))

    def spectral_matrix(self, car: FullCar) -> np.ndarray:
        """Expected ``E[Z_i Z_j*]`` per line (lines × 4 × 4, m²): ``a²(α αᴴ + β βᴴ)``."""
        alpha, beta = self._mix(car)
        a2 = self.left.amplitude ** 2
        return a2[:, None, None] * (np.einsum("il,jl->lij", alpha, alpha.conj())
                                    + np.einsum("il,jl->lij", beta, beta.conj()))


def two_track_road(road_class: str = "C", speed: float = 20.0, car: FullCar | None = None,
                   coherence: str | float = "isotropic", delay: bool = True, count: int = 400,
                   seed: int = 8608) -> TwoTrackRoad:
    """Two tracks of ISO 8608 class ``road_class`` at ``speed`` (m/s) for ``car`` (its mean track is the track
    separation ``B``), with ``coherence`` ``"isotropic"`` or a constant in [0, 1], the rear delay on or off,
    ``count`` lines and ``seed`` (the right track's phases use ``seed + 1``)."""
    car = FullCar() if car is None else car
    if not isinstance(car, FullCar):
        raise ValueError("car must be a FullCar")
    left = iso8608_road(road_class, speed, count=count, seed=seed)
    if isinstance(coherence, str):
        choice("coherence", coherence, ("isotropic",))
        rho = isotropic_coherence(left.n, (car.track_front + car.track_rear) / 2)
        model = "isotropic (Dodds and Robson 1973)"
    else:
        c = finite("coherence", coherence)
        if not 0.0 <= c <= 1.0:
            raise ValueError(f"coherence must be 'isotropic' or lie in [0, 1], got {coherence!r}")
        rho = np.full(left.n.size, c)
        model = f"constant {c:g}"
    psi = np.random.default_rng(seed + 1).uniform(0.0, 2 * math.pi, left.n.size)
    return TwoTrackRoad(left=left, coherence=rho, right_phase=psi, model=model, delay=bool(delay))


@dataclass(frozen=True)
class Manoeuvre:
    """A deterministic scenario: ``kind`` (``bump``, ``turn``, ``brake``), its size and timing (SI units).

    Parameters
    ----------
    kind : str
    speed : float
        m/s (sets the bump's duration and the rear wheels' delay).
    level : float
        Bump height (m), or the acceleration in g (turn: lateral, to the left; brake: deceleration).
    length : float
        Bump length along the road, m (unused otherwise).
    start : float
        Time the front wheels reach the bump, or of the acceleration step, s.
    duration : float
        Simulated time, s.
    """

    kind: str
    speed: float
    level: float
    length: float = 0.6
    start: float = 0.2
    duration: float = 3.0

    def __post_init__(self) -> None:
        choice("kind", self.kind, ("bump", "turn", "brake"))
        object.__setattr__(self, "speed", positive("speed", self.speed))
        object.__setattr__(self, "level", non_negative("level", self.level))
        object.__setattr__(self, "length", positive("length", self.length))
        object.__setattr__(self, "start", non_negative("start", self.start))
        object.__setattr__(self, "duration", positive("duration", self.duration))
        if self.duration > 60 or self.start >= self.duration:
            raise ValueError("duration must be at most 60 s and after start")
        if self.kind != "bump" and self.level > 1.5:
            raise ValueError(f"level must be at most 1.5 g for a {self.kind}, got {self.level!r}")
        if self.kind == "bump" and self.level > 0.3:
            raise ValueError(f"level (bump height) must be at most 0.3 m, got {self.level!r}")


SCENARIOS = {
    "bump": Manoeuvre("bump", 36 / 3.6, 0.03, 0.6),
    "turn": Manoeuvre("turn", 72 / 3.6, 0.5),
    "brake": Manoeuvre("brake", 72 / 3.6, 0.8),
}
"""Default manoeuvres (design choices) — a 30 mm × 0.6 m bump under the left wheels at 36 km/h, a 0.5 g
left turn and a 0.8 g stop from 72 km/h (each from rest, over 3 s)."""


def bump_profile(x: np.ndarray, height: float, length: float) -> np.ndarray:
    """``h (1 - cos(2π x/ℓ))/2`` for ``0 ≤ x ≤ ℓ``, zero elsewhere (m)."""
    x = np.asarray(x, dtype=float)
    inside = (x >= 0) & (x <= length)
    return np.where(inside, 0.5 * height * (1 - np.cos(2 * math.pi * x / length)), 0.0)


def manoeuvre_inputs(m: Manoeuvre, car: FullCar, t: np.ndarray) -> np.ndarray:
    """Disturbance samples ``w`` (len(t) × 6): road heights FL, FR, RL, RR (m), ``a_y`` and ``a_x`` (m/s²)."""
    if not isinstance(m, Manoeuvre):
        raise ValueError("m must be a Manoeuvre")
    if not isinstance(car, FullCar):
        raise ValueError("car must be a FullCar")
    t = np.asarray(t, dtype=float)
    w = np.zeros((t.size, 6))
    on = (t >= m.start).astype(float)
    if m.kind == "bump":
        x = m.speed * (t - m.start)
        w[:, 0] = bump_profile(x, m.level, m.length)
        w[:, 2] = bump_profile(x - car.wheelbase, m.level, m.length)
    elif m.kind == "turn":
        w[:, 4] = m.level * G * on
    else:
        w[:, 5] = -m.level * G * on
    return w
