"""The full car's scenarios evaluated: comfort at the driver's seat, attitude, corners and the battery (SI units
inside; the rows use mm, deg, N, W, km/h as their names say).

* ``road`` — two ISO 8608 tracks (:mod:`suspension.vehicle.two_track`), solved exactly line by line in the
  frequency domain (RMS by Parseval, one period synthesised by inverse FFT for peaks and the drives' power).
  If any corner's drive would need more than its bus voltage, the loop is integrated in time over the road
  period with the reference clipped to the drive's force range (:func:`simulate`), from the linear loop's
  exact periodic state;
* ``bump``, ``turn``, ``brake`` — from rest, by exact discretisation (zero-order hold of the actuator
  references and the inputs, matrix exponential) with the same clipping at every step.

The force range at a relative speed comes from :func:`suspension.system.control_saturation.force_range`; the
energy bill of each corner from :func:`corner_power`, the one place that maps a corner's force, speed and
deflection to its drive's powers (today :func:`suspension.system.control_energy.drive_power` for the
prototype's actuator, ``K_Φ``, ``R`` and ``L`` from :meth:`~suspension.system.control_energy.Drive.from_design`).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.linalg import expm

from .._validate import choice, positive
from ..vehicle.comfort import weighting_gain
from ..vehicle.comfort_rotational import seat_value, we_gain, weighted_rms_samples
from ..vehicle.full_car import CORNERS, DEFAULT_CAR, FullCar, deflection_map
from ..vehicle.ride import synthesize
from ..vehicle.two_track import SCENARIOS, Manoeuvre, TwoTrackRoad, manoeuvre_inputs, two_track_road
from .control_energy import Drive, drive_power
from .control_saturation import force_range
from .full_car_control import CONTROLLERS, CarLoop, close_loop, frequency_response, full_car_controller, is_stable

SCENARIO_NAMES = ("road", "turn", "brake", "bump")
ROW_FIELDS = ("scenario", "controller", "speed_kmh", "a_w_seat", "heave_rms_mm", "pitch_rms_deg", "roll_rms_deg",
              "pitch_peak_deg", "roll_peak_deg", "tyre_load_rms_N", "travel_peak_mm", "force_peak_N",
              "battery_power_W", "within_limits")
"""Fields of every row of :func:`scenario_row` (the ``vehicle`` command)."""

ROAD_CLASS = "C"
ROAD_SPEED_KMH = 72.0
"""Default random road — ISO 8608 class C at 72 km/h (as chapter 7's comparison)."""
SIM_RATE = 1000.0
"""Sample rate of the manoeuvre simulations, Hz."""


@lru_cache(maxsize=4)
def default_drive(device: str = "igbt") -> Drive:
    """The prototype's actuator and drive at every corner (:meth:`Drive.from_design`)."""
    return Drive.from_design(device=device)


def corner_power(drive: Drive, t: np.ndarray, force: np.ndarray, v_rel: np.ndarray, deflection: np.ndarray,
                 periodic: bool = True, regeneration: bool = True) -> dict[str, float]:
    """Mean powers (W) of one corner's actuator and drive (see :func:`~suspension.system.control_energy.drive_power`).

    ``periodic`` signals cover one period; a transient (from rest) is made periodic by appending its mirror
    image in time, which leaves every sample-wise mean unchanged and keeps the current continuous at the
    joins (its voltage check is then conservative: the inductive voltage appears with both signs).
    """
    if not periodic:
        t = np.concatenate([t, t[-1] + (t[1] - t[0]) + (t - t[0])])
        force, v_rel, deflection = (np.concatenate([a, a[::-1]]) for a in (force, v_rel, deflection))
    return drive_power(drive, t, force, v_rel, deflection, regeneration)


def _rms_lines(Y: np.ndarray) -> float:
    return float(math.sqrt(np.sum(np.abs(Y) ** 2) / 2))


def _discrete(loop: CarLoop, drive: Drive, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """ZOH matrices of ``Ẋ = A_s X + B_r r + B_w w`` (``r`` the clipped references): ``(Φ, Γ_r, Γ_w)``."""
    p = loop.plant
    w = drive.bandwidth
    A = np.block([[p.A, p.B_u], [np.zeros((4, 14)), -w * np.eye(4)]])
    B = np.block([[np.zeros((14, 4)), p.B_w], [w * np.eye(4), np.zeros((4, 6))]])
    n, m = A.shape[0], B.shape[1]
    big = np.zeros((n + m, n + m))
    big[:n, :n], big[:n, n:] = A * dt, B * dt
    E = expm(big)
    return E[:n, :n], E[:n, n:n + 4], E[:n, n + 4:]


def simulate(loop: CarLoop, drive: Drive, t: np.ndarray, w: np.ndarray, x0: np.ndarray | None = None,
             saturate: bool = True) -> dict:
    """Integrate the loop with the actuators' lag over uniform times ``t`` (s) and inputs ``w`` (len(t) × 6),
    each corner's reference clipped to the drive's force range at its relative speed (``saturate``).

    Returns every output of ``loop`` as an array, plus ``clipped`` (share of samples where any reference was
    clipped).
    """
    if loop.bandwidth is None:
        raise ValueError("loop must include the actuators' lag (bandwidth) to be simulated")
    t = np.asarray(t, dtype=float)
    dt = float(t[1] - t[0])
    Phi, Gr, Gw = _discrete(loop, drive, dt)
    ctrl = loop.controller
    Gx, Gin = ctrl.G_x, np.hstack([ctrl.G_r, ctrl.G_a])
    Prel = np.hstack([np.zeros((4, 7)), deflection_map(loop.plant.car)])
    X = np.zeros(18) if x0 is None else np.array(x0, dtype=float)
    drive_w = w @ Gw.T
    ref_w = w @ Gin.T
    states = np.empty((t.size, 18))
    # first pass linear (two products a step); where a reference leaves the drive's range, carry on from there
    # clipping every step
    A_lin = Phi + Gr @ np.hstack([Gx, np.zeros((4, 4))])
    B_lin = drive_w + ref_w @ Gr.T
    for k in range(t.size):
        states[k] = X
        X = A_lin @ X + B_lin[k]
    first = t.size
    if saturate:
        ref = states[:, :14] @ Gx.T + ref_w
        lo, hi = force_range(states[:, :14] @ Prel.T, drive)
        bad = np.flatnonzero(np.any((ref < lo) | (ref > hi), axis=1))
        first = int(bad[0]) if bad.size else t.size
    clipped = 0
    if first < t.size:
        X = states[first].copy()
        for k in range(first, t.size):
            states[k] = X
            x = X[:14]
            ref = Gx @ x + ref_w[k]
            lo, hi = force_range(Prel @ x, drive)
            r = np.minimum(np.maximum(ref, lo), hi)
            clipped += bool(np.any(r != ref))
            X = Phi @ X + Gr @ r + drive_w[k]
    Y = states @ loop.C.T + w @ loop.D.T
    out = {name: Y[:, i] for i, name in enumerate(loop.outputs)}
    out["t"] = t
    out["clipped"] = clipped / t.size
    return out


def _limits(drive: Drive, force_rms: np.ndarray, stroke: np.ndarray, voltage_ratio: float, clipped: float) -> str:
    broken = []
    if np.max(force_rms) > drive.rated_force:
        broken.append(f"RMS force {np.max(force_rms):.0f} N > rated {drive.rated_force:.0f} N")
    if np.max(stroke) > drive.stroke:
        broken.append(f"stroke {1e3 * np.max(stroke):.0f} mm > {1e3 * drive.stroke:.0f} mm")
    if clipped > 0:
        broken.append(f"force clipped at the drive's voltage limit in {100 * clipped:.1f} % of the samples")
    if voltage_ratio > 1.0:
        broken.append(f"phase voltage {voltage_ratio:.2f} × the usable {drive.bus_voltage:.0f} V bus")
    return "; ".join(broken)


def _sample_metrics(out: dict, drive: Drive, periodic: bool) -> dict:
    """Metrics from simulated samples (manoeuvres, or a saturated road period)."""
    t = out["t"]
    fs = 1.0 / (t[1] - t[0])
    F = np.array([out[f"force_{c}"] for c in CORNERS])
    v = np.array([out[f"v_rel_{c}"] for c in CORNERS])
    d = np.array([out[f"deflection_{c}"] for c in CORNERS])
    Ft = np.array([out[f"tyre_load_{c}"] for c in CORNERS])
    powers = [corner_power(drive, t, F[i], v[i], d[i], periodic) for i in range(4)]
    az = weighted_rms_samples(out["seat_acc"], fs, lambda f: weighting_gain(f, "Wk"))
    ar = weighted_rms_samples(out["roll_acc"], fs, we_gain)
    ap = weighted_rms_samples(out["pitch_acc"], fs, we_gain)

    def rms(x):
        return np.sqrt(np.mean(np.asarray(x) ** 2, axis=-1))

    return {"a_w_seat": seat_value(az, ar, ap), "a_wz": az, "a_w_roll": ar, "a_w_pitch": ap,
            "heave_rms": float(rms(out["heave"])), "pitch_rms": float(rms(out["pitch"])),
            "roll_rms": float(rms(out["roll"])), "pitch_peak": float(np.abs(out["pitch"]).max()),
            "roll_peak": float(np.abs(out["roll"]).max()), "tyre_load_rms": rms(Ft), "travel_peak": np.abs(d).max(axis=1),
            "stroke": np.ptp(d, axis=1), "force_rms": rms(F), "force_peak": np.abs(F).max(axis=1),
            "powers": powers,
            "peak_power": float(np.max(np.sum(F * v + drive.resistance * (F / drive.force_constant) ** 2, axis=0))),
            "clipped": out["clipped"], "voltage_ratio": max(p["voltage_ratio"] for p in powers)}


def periodic_inputs(loop: CarLoop, road: TwoTrackRoad, W: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One road period for :func:`simulate`: times ``t`` (s), inputs ``w`` (len(t) × 6) from the phasors ``W``
    (6 × lines) and the linear loop's exact periodic state at ``t = 0``, ``x(0) = Σ Im((jω - A)⁻¹ B W_k)``."""
    t = synthesize(road.left, W[0])[0]
    w = np.zeros((t.size, 6))
    for i in range(6):
        w[:, i] = synthesize(road.left, W[i])[1]
    n = loop.A.shape[0]
    s = 2j * math.pi * road.frequencies
    Xk = np.linalg.solve(s[:, None, None] * np.eye(n)[None] - loop.A[None], (loop.B @ W).T[..., None])[..., 0]
    return t, w, np.imag(Xk.sum(axis=0))


def evaluate_road(name: str, road: TwoTrackRoad, car: FullCar = DEFAULT_CAR, drive: Drive | None = None) -> dict:
    """Controller ``name`` on a two-track random road: exact phasors, or time integration if a drive saturates.

    Returns a dict of metrics (SI units: m/s², m, rad, N, W) with per-corner arrays ``tyre_load_rms``,
    ``travel_peak``, ``stroke``, ``force_rms``, ``force_peak``, the corners' ``powers`` (dicts of
    :func:`corner_power`), ``peak_power`` (largest instantaneous ``Σ (F v + R I²)``, W), ``method``
    (``"phasors"`` or ``"time integration"``), ``within_limits`` and ``limits``.
    """
    drive = default_drive() if drive is None else drive
    if not isinstance(road, TwoTrackRoad):
        raise ValueError("road must be a TwoTrackRoad (see suspension.vehicle.two_track.two_track_road)")
    loop = close_loop(car, full_car_controller(name, car), drive.bandwidth)
    if not is_stable(loop):
        raise ValueError(f"the {name} loop is unstable on this car with this actuator")
    f = road.frequencies
    W = np.zeros((6, f.size), dtype=complex)
    W[:4] = road.corner_phasors(car)
    outs = ("heave", "pitch", "roll", "seat_acc", "roll_acc", "pitch_acc",
            *(f"{k}_{c}" for k in ("force", "v_rel", "deflection", "tyre_load") for c in CORNERS))
    H = frequency_response(loop, f, outs)
    Y = {o: np.einsum("lj,jl->l", H[i], W) for i, o in enumerate(outs)}
    series = {o: synthesize(road.left, Y[o])[1] for o in outs
              if not o.startswith("tyre") and o not in ("seat_acc", "roll_acc", "pitch_acc")}
    t = synthesize(road.left, Y["heave"])[0]
    powers = [corner_power(drive, t, series[f"force_{c}"], series[f"v_rel_{c}"], series[f"deflection_{c}"])
              for c in CORNERS]
    ratio = max(p["voltage_ratio"] for p in powers)
    if ratio > 1.0:
        t, w, x0 = periodic_inputs(loop, road, W)
        out = simulate(loop, drive, t, w, x0=x0)
        m = _sample_metrics(out, drive, periodic=True)
        m["method"] = "time integration"
        m["samples"] = out
    else:
        F = np.array([series[f"force_{c}"] for c in CORNERS])
        v = np.array([series[f"v_rel_{c}"] for c in CORNERS])
        d = np.array([series[f"deflection_{c}"] for c in CORNERS])
        az = _rms_lines(Y["seat_acc"] * weighting_gain(f, "Wk"))
        ar, ap = _rms_lines(Y["roll_acc"] * we_gain(f)), _rms_lines(Y["pitch_acc"] * we_gain(f))
        m = {"a_w_seat": seat_value(az, ar, ap), "a_wz": az, "a_w_roll": ar, "a_w_pitch": ap,
             "heave_rms": _rms_lines(Y["heave"]), "pitch_rms": _rms_lines(Y["pitch"]), "roll_rms": _rms_lines(Y["roll"]),
             "pitch_peak": float(np.abs(series["pitch"]).max()), "roll_peak": float(np.abs(series["roll"]).max()),
             "tyre_load_rms": np.array([_rms_lines(Y[f"tyre_load_{c}"]) for c in CORNERS]),
             "travel_peak": np.abs(d).max(axis=1), "stroke": np.ptp(d, axis=1),
             "force_rms": np.array([_rms_lines(Y[f"force_{c}"]) for c in CORNERS]), "force_peak": np.abs(F).max(axis=1),
             "powers": powers,
            "peak_power": float(np.max(np.sum(F * v + drive.resistance * (F / drive.force_constant) ** 2, axis=0))),
             "clipped": 0.0, "voltage_ratio": ratio, "method": "phasors", "samples": {"t": t, **series}}
    return _finish(m, drive)


def _finish(m: dict, drive: Drive) -> dict:
    m["battery_power"] = float(sum(p["battery"] for p in m["powers"]))
    m["mechanical_power"] = float(sum(p["mechanical"] for p in m["powers"]))
    m["limits"] = _limits(drive, m["force_rms"], m["stroke"], m["voltage_ratio"], m["clipped"])
    m["within_limits"] = not m["limits"]
    return m


def evaluate_manoeuvre(name: str, manoeuvre: Manoeuvre, car: FullCar = DEFAULT_CAR, drive: Drive | None = None,
                       rate: float = SIM_RATE) -> dict:
    """Controller ``name`` through a :class:`~suspension.vehicle.two_track.Manoeuvre` from rest, by exact
    discretisation with the drives' force limits (``rate`` samples per second, 200–20 000 Hz). Returns the
    metrics of :func:`evaluate_road` (over the simulated window) and the samples under ``samples``."""
    drive = default_drive() if drive is None else drive
    fs = positive("rate", rate)
    if not 200 <= fs <= 20_000:
        raise ValueError(f"rate must lie between 200 and 20 000 Hz, got {rate!r}")
    loop = close_loop(car, full_car_controller(name, car), drive.bandwidth)
    if not is_stable(loop):
        raise ValueError(f"the {name} loop is unstable on this car with this actuator")
    t = np.arange(int(round(manoeuvre.duration * fs))) / fs
    out = simulate(loop, drive, t, manoeuvre_inputs(manoeuvre, car, t))
    m = _sample_metrics(out, drive, periodic=False)
    m["method"] = "time integration"
    m["samples"] = out
    return _finish(m, drive)


@lru_cache(maxsize=128)
def evaluate(scenario: str, name: str, car: FullCar = DEFAULT_CAR, drive: Drive | None = None,
             road_class: str = ROAD_CLASS, speed_kmh: float = ROAD_SPEED_KMH) -> dict:
    """Scenario ``scenario`` (:data:`SCENARIO_NAMES`) with controller ``name``
    (:data:`~suspension.system.full_car_control.CONTROLLERS`); the road scenario on ISO 8608 ``road_class``
    at ``speed_kmh`` (km/h), the others at their
    :data:`~suspension.vehicle.two_track.SCENARIOS` settings. Adds ``speed_kmh`` to the metrics. Results are
    cached (the chapter's table and explorer share them): treat the returned dict as read-only."""
    choice("scenario", scenario, SCENARIO_NAMES)
    choice("controller", name, CONTROLLERS)
    if scenario == "road":
        v = positive("speed_kmh", speed_kmh)
        m = evaluate_road(name, two_track_road(road_class, v / 3.6, car), car, drive)
        m["speed_kmh"] = float(v)
    else:
        man = SCENARIOS[scenario]
        m = evaluate_manoeuvre(name, man, car, drive)
        m["speed_kmh"] = man.speed * 3.6
    return m


def scenario_row(scenario: str, name: str, car: FullCar = DEFAULT_CAR, drive: Drive | None = None) -> dict:
    """One row with exactly :data:`ROW_FIELDS` (worst corner for tyre load, travel and force; four corners'
    mean battery power, negative = returned)."""
    m = evaluate(scenario, name, car, drive)
    return {"scenario": scenario, "controller": name, "speed_kmh": round(m["speed_kmh"], 1),
            "a_w_seat": round(m["a_w_seat"], 4), "heave_rms_mm": round(1e3 * m["heave_rms"], 3),
            "pitch_rms_deg": round(math.degrees(m["pitch_rms"]), 4), "roll_rms_deg": round(math.degrees(m["roll_rms"]), 4),
            "pitch_peak_deg": round(math.degrees(m["pitch_peak"]), 4), "roll_peak_deg": round(math.degrees(m["roll_peak"]), 4),
            "tyre_load_rms_N": round(float(np.max(m["tyre_load_rms"])), 1),
            "travel_peak_mm": round(1e3 * float(np.max(m["travel_peak"])), 2),
            "force_peak_N": round(float(np.max(m["force_peak"])), 1),
            "battery_power_W": round(m["battery_power"], 2), "within_limits": bool(m["within_limits"])}
