"""Responses of the quarter-car models to road inputs (SI units).

* :func:`frequency_response` — ``H(j2πf)`` from road displacement to any output.
* :func:`steady_state` — the exact periodic steady state under a sum of sines
  (phasors: each component is ``|H| a sin(ωt + φ + ∠H)``).
* :func:`from_rest` — the exact response starting at rest,
  ``x(t) = x_ss(t) + e^{At}(x_0 - x_ss(0))``; the free motion is propagated modally,
  ``e^{Aτ} = V e^{Λτ} V^{-1}``, on any (uniform or not) time grid, with a batched matrix
  exponential where the eigenvectors are ill-conditioned.
* :func:`simulate` — time integration of eqs (1)–(2) with the (non-linear)
  friction force ``F_f``, for the hydraulic suspension.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from .._validate import time_array
from .quarter_car import OUTPUTS, QuarterCar, StateSpace, state_space
from .road import Road, as_sum


@dataclass(frozen=True)
class Response:
    """Time histories of one simulation.

    Attributes
    ----------
    t : ndarray
        Times, s.
    road : ndarray
        Road displacement ``z_r(t)``, m.
    outputs : dict of ndarray
        Every output of :data:`suspension.vehicle.quarter_car.OUTPUTS`, SI units.
    kind : str
        The suspension simulated.
    """

    t: np.ndarray
    road: np.ndarray
    outputs: dict[str, np.ndarray] = field(repr=False)
    kind: str = ""

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "power":
            return self.power
        if name not in self.outputs:
            raise ValueError(f"unknown output {name!r}; known: {', '.join(self.outputs)} and 'power'")
        return self.outputs[name]

    @property
    def power(self) -> np.ndarray:
        """Mechanical power the element delivers, ``F_A (ż_s - ż_u)``, W.

        Positive: the actuator drives the masses (motor); negative: it absorbs
        energy from them (generator/damper).
        """
        return self.outputs["force"] * self.outputs["v_rel"]

    def window(self, start: float, stop: float) -> Response:
        """The part with ``start <= t <= stop`` (s)."""
        m = (self.t >= start - 1e-12) & (self.t <= stop + 1e-12)
        if not np.any(m):
            raise ValueError(f"window [{start}, {stop}] s holds no sample of t in [{self.t[0]}, {self.t[-1]}] s")
        return Response(self.t[m], self.road[m], {k: v[m] for k, v in self.outputs.items()}, self.kind)


MAX_SAMPLES = 2_000_000
"""Largest number of time samples one response may hold (each costs ~120 bytes of outputs)."""
MAX_WORK = 50_000_000
"""Largest (samples × road components) product one steady-state synthesis may cost."""
_CHUNK = 2_000_000  # complex numbers per block of the phasor synthesis (32 MB)


def _check_ss(ss: StateSpace) -> StateSpace:
    if not isinstance(ss, StateSpace):
        raise ValueError("ss must be a StateSpace (see suspension.vehicle.quarter_car.state_space)")
    return ss


def check_samples(n: int, what: str = "t") -> int:
    """Raise ``ValueError`` if a run of ``n`` samples exceeds :data:`MAX_SAMPLES`."""
    if n > MAX_SAMPLES:
        raise ValueError(f"{what} would hold {n:,} samples, more than the limit of {MAX_SAMPLES:,}: "
                         "shorten the run, lower the highest road frequency or sample more coarsely")
    return n


def _times(t) -> np.ndarray:
    t = time_array("t", t)
    check_samples(t.size)
    return t


def _resolvent(A: np.ndarray, b: np.ndarray, omega: np.ndarray, what: str = "frequencies") -> np.ndarray:
    """``(jωI - A)^{-1} b`` for each ``ω`` (rad/s), shape ``(len(ω), n)``; ``ValueError`` on a pole."""
    n = A.shape[0]
    M = 1j * omega[:, None, None] * np.eye(n)[None] - A[None]
    try:
        with np.errstate(all="ignore"):
            x = np.linalg.solve(M, np.broadcast_to(b, (omega.size, n))[..., None])[..., 0]
    except np.linalg.LinAlgError:
        x = np.full((omega.size, n), np.nan, dtype=complex)
    lam = np.linalg.eigvals(A)
    gap = np.min(np.abs(1j * omega[:, None] - lam[None, :]), axis=1)
    x[gap <= 1e-10 * np.maximum(1.0, np.abs(omega))] = np.nan   # on (or within rounding of) a pole
    if not np.all(np.isfinite(x)):
        bad = omega[~np.all(np.isfinite(x), axis=1)] / (2 * math.pi)
        raise ValueError(f"{what} include {bad[0]:.6g} Hz, a pole of the undamped model (resonance without "
                         "damping: no finite steady state); add damping or move the frequency")
    return x


def frequency_response(ss: StateSpace, frequencies: np.ndarray, output: str = "a_s",
                       input: str = "z_r") -> np.ndarray:
    """Complex frequency response ``Y/U`` at ``frequencies`` (Hz).

    Parameters
    ----------
    ss : StateSpace
        Linear model from :func:`suspension.vehicle.quarter_car.state_space`.
    frequencies : array_like
        Frequencies, Hz, >= 0.
    output : str
        Output name (see :data:`~suspension.vehicle.quarter_car.OUTPUTS`).
    input : {"z_r", "F"}
        Road displacement (m) or extra force (N).

    Returns
    -------
    ndarray of complex
        ``C (jωI - A)^{-1} B + D`` for each frequency, in output units per input unit.
    """
    _check_ss(ss)
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError("frequencies must be finite and non-negative")
    if input not in ss.inputs:
        raise ValueError(f"input must be one of {ss.inputs}, got {input!r}")
    j = ss.inputs.index(input)
    i = ss.output_index(output)
    x = _resolvent(ss.A, ss.B[:, j], 2 * math.pi * f)
    return x @ ss.C[i] + ss.D[i, j]


def state_phasors(ss: StateSpace, road: Road) -> tuple[np.ndarray, np.ndarray]:
    """Angular frequencies (rad/s) and complex state phasors ``X_k`` of the steady state.

    ``x_ss(t) = Σ_k Im(X_k e^{jω_k t})`` with ``X_k = a_k e^{jφ_k} (jω_k I - A)^{-1} B_r``;
    shape ``(K,)`` and ``(K, 4)``.
    """
    comps = as_sum(road).components
    omega = np.array([c.omega for c in comps])
    coef = np.array([c.amplitude * np.exp(1j * c.phase) for c in comps])
    return omega, coef[:, None] * _resolvent(ss.A, ss.B[:, 0], omega, "road frequencies")


def _synthesise(omega: np.ndarray, X: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``Σ_k Im(X_k e^{jω_k t})`` at times ``t``, blockwise so that memory stays bounded."""
    if t.size * omega.size > MAX_WORK:
        raise ValueError(f"the steady state of {omega.size} road components at {t.size:,} times costs "
                         f"{t.size * omega.size:,} phasor terms, more than the limit of {MAX_WORK:,}: "
                         "use fewer components or fewer times (random roads: suspension.vehicle.ride)")
    out = np.empty((t.size, X.shape[1]))
    step = max(1, _CHUNK // max(1, omega.size))
    for a in range(0, t.size, step):
        tt = t[a:a + step]
        out[a:a + step] = np.imag(np.exp(1j * np.outer(tt, omega)) @ X)
    return out


def _steady_states(ss: StateSpace, road: Road, t: np.ndarray) -> np.ndarray:
    """Steady-state state trajectory, shape (len(t), 4)."""
    omega, X = state_phasors(ss, road)
    return _synthesise(omega, X, t)


def _outputs(ss: StateSpace, x: np.ndarray, zr: np.ndarray, f_extra: np.ndarray | None = None) -> dict[str, np.ndarray]:
    u = np.column_stack([zr, np.zeros_like(zr) if f_extra is None else f_extra])
    with np.errstate(all="ignore"):
        y = x @ ss.C.T + u @ ss.D.T
    if not np.all(np.isfinite(y)):
        raise ValueError("the response overflowed: parameters or road are outside any physical range "
                         "(check masses, stiffnesses and amplitudes)")
    return {name: y[:, k] for k, name in enumerate(ss.outputs)}


def steady_state(ss: StateSpace, road: Road, t: np.ndarray) -> Response:
    """Exact periodic steady state under ``road`` at times ``t`` (s), by phasors."""
    _check_ss(ss)
    t = _times(t)
    x = _steady_states(ss, road, t)
    zr = as_sum(road).displacement(t)
    return Response(t, zr, _outputs(ss, x, zr), ss.kind)


def free_response(A: np.ndarray, tau: np.ndarray, d: np.ndarray) -> np.ndarray:
    """``e^{A τ_k} d`` for every ``τ_k >= 0`` (s), shape ``(len(τ), n)``: the free motion from state ``d``.

    Modal propagation ``V e^{Λτ} V^{-1} d`` (one eigen-decomposition, then one vectorised
    exponential per sample and mode); if the eigenvectors are ill-conditioned (a defective or
    nearly defective ``A``, e.g. critical damping) a batched matrix exponential is used instead.
    Either way no step-by-step recursion is involved, so grids need not be uniform.
    """
    tau = np.asarray(tau, dtype=float)
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) < 1e6:
        c = np.linalg.solve(V, d.astype(complex))
        with np.errstate(all="ignore"):
            x = (np.exp(np.outer(tau, lam)) * c[None]) @ V.T
        if np.all(np.isfinite(x)):
            return x.real
    out = np.empty((tau.size, A.shape[0]))
    step = 20_000
    for a in range(0, tau.size, step):
        out[a:a + step] = expm(A[None] * tau[a:a + step, None, None]) @ d
    return out


def from_rest(ss: StateSpace, road: Road, t: np.ndarray, x0: np.ndarray | None = None) -> Response:
    """Exact response from the state ``x0`` (default: rest) at ``t[0]`` (s).

    Superposes the phasor steady state and the free response:
    ``x(t) = x_ss(t) + e^{A(t-t_0)} (x_0 - x_ss(t_0))``. No ODE tolerance is involved; the free
    response is propagated modally (:func:`free_response`) on any time grid.

    Parameters
    ----------
    ss : StateSpace
        Linear model.
    road : Sine or SumOfSines
        Road input (m).
    t : array_like
        Non-decreasing times, s; the start state is taken at ``t[0]``.
    x0 : array_like, optional
        Initial state ``[z_s, z_u, ż_s, ż_u]`` (m, m/s); default zeros.
    """
    _check_ss(ss)
    t = _times(t)
    x0 = np.zeros(ss.A.shape[0]) if x0 is None else np.asarray(x0, dtype=float)
    if x0.shape != (ss.A.shape[0],) or not np.all(np.isfinite(x0)):
        raise ValueError("x0 must be 4 finite numbers [z_s, z_u, v_s, v_u]")
    xss = _steady_states(ss, road, t)
    x = xss + free_response(ss.A, t - t[0], x0 - xss[0])
    zr = as_sum(road).displacement(t)
    return Response(t, zr, _outputs(ss, x, zr), ss.kind)


def simulate(params: QuarterCar, kind: str, road: Road, t: np.ndarray,
             rtol: float = 1e-9, atol: float = 1e-12) -> Response:
    """Integrate the model in time with the friction ``F_f`` of eqs (1)–(2).

    ``F_f = friction_force · tanh(v_rel / friction_velocity)`` opposes the
    relative motion (it acts like ``-F_f`` in the extra-force input). With
    ``friction_force = 0`` this agrees with :func:`from_rest` to the tolerances.

    Parameters
    ----------
    params : QuarterCar
        Parameters, including the friction amplitude (N) and velocity scale (m/s).
    kind : str
        Suspension kind (friction is physical for the hydraulic one; it is applied to any).
    road : Sine or SumOfSines
        Road input.
    t : array_like
        Output times, s, starting at rest at ``t[0]``.
    rtol, atol : float
        Integrator tolerances (Radau, implicit: the friction law is stiff).
    """
    ss = state_space(params, kind)
    t = _times(t)
    road = as_sum(road)
    ff, v0 = params.friction_force, params.friction_velocity

    def friction(v_rel: np.ndarray) -> np.ndarray:
        return -ff * np.tanh(v_rel / v0)

    def rhs(tt: float, x: np.ndarray) -> np.ndarray:
        return ss.A @ x + ss.B[:, 0] * road.displacement(tt) + ss.B[:, 1] * friction(x[2] - x[3])

    def jac(tt: float, x: np.ndarray) -> np.ndarray:
        J = ss.A.copy()
        d = -ff / v0 / np.cosh((x[2] - x[3]) / v0) ** 2
        J[:, 2] += ss.B[:, 1] * d
        J[:, 3] -= ss.B[:, 1] * d
        return J

    if t[-1] > t[0]:
        sol = solve_ivp(rhs, (t[0], t[-1]), np.zeros(4), method="Radau", t_eval=t,
                        rtol=rtol, atol=atol, jac=jac)
        if not sol.success:
            raise ValueError(f"the time integration with friction failed ({sol.message}): check friction_force, "
                             "friction_velocity and the road (a very small friction_velocity makes the model stiff)")
        x = sol.y.T
    else:
        x = np.zeros((t.size, 4))
    zr = road.displacement(t)
    return Response(t, zr, _outputs(ss, x, zr, friction(x[:, 2] - x[:, 3])), kind)


def respond(params: QuarterCar, kind: str, road: Road, t: np.ndarray) -> Response:
    """Response from rest by the exact method, or by :func:`simulate` if friction is present."""
    if params.friction_force > 0 and kind != "electromagnetic":
        return simulate(params, kind, road, t)
    return from_rest(state_space(params, kind), road, t)


__all__ = ["Response", "frequency_response", "steady_state", "from_rest", "simulate", "respond", "OUTPUTS",
           "free_response", "state_phasors", "MAX_SAMPLES"]
