"""Ride comfort, road holding and actuator requirements on ISO 8608 random roads (SI units).

A :class:`~suspension.vehicle.road.RandomRoad` is a sum of sines on a uniform frequency grid, so every
linear response is known exactly: RMS values follow from the phasors by Parseval, and one full
period of any output is synthesised exactly at its sample times by an inverse FFT (peaks and
the non-linear power ``F v`` come from that series).
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import choice, positive
from .comfort import exposure_time, weighting_gain
from .quarter_car import KINDS, TABLE_I, QuarterCar, state_space
from .response import frequency_response
from .road import TABLE_III_CASES, RandomRoad, iso8608_road

G = 9.81


def check_road(road) -> RandomRoad:
    """``road`` if it is a :class:`~suspension.vehicle.road.RandomRoad`, else ``ValueError`` naming ``road``."""
    if not isinstance(road, RandomRoad):
        raise ValueError(f"road must be a RandomRoad (see suspension.vehicle.road.iso8608_road), got {type(road).__name__}")
    return road


def phasors(params: QuarterCar, kind: str, road: RandomRoad, outputs: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Complex amplitude ``Y_k`` of each output on each line of a random road (the output's unit: m, m/s,
    m/s², N), ``y(t) = Σ Im(Y_k e^{j ω_k t})``: the road line ``a_k e^{j φ_k}`` (m) times the exact
    frequency response of the ``kind`` quarter car (paper eqs (1)-(8)) at the line's frequency.

    ``outputs`` are names of :data:`~suspension.vehicle.quarter_car.OUTPUTS`; returns ``{output: Y}``.
    """
    check_road(road)
    ss = state_space(params, kind)
    f = road.frequencies
    base = road.amplitude * np.exp(1j * road.phase)
    return {o: base * frequency_response(ss, f, o) for o in outputs}


def synthesize(road: RandomRoad, Y: np.ndarray, oversample: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """One period of ``y(t) = Σ Im(Y_k e^{j ω_k t})`` sampled exactly, by inverse FFT. Returns ``(t, y)``.

    ``oversample`` (integer 2–64) samples per period of the fastest line, rounded up to a power of two.
    """
    check_road(road)
    if isinstance(oversample, bool) or not isinstance(oversample, (int, np.integer)) or not 2 <= oversample <= 64:
        raise ValueError(f"oversample must be an integer in 2..64, got {oversample!r}")
    Y = np.asarray(Y, dtype=complex)
    if Y.shape != road.n.shape or not np.all(np.isfinite(Y)):
        raise ValueError(f"Y must hold {road.n.size} finite phasors, one per road line")
    k = np.rint(road.n / (road.n[1] - road.n[0])).astype(int)
    M = int(2 ** math.ceil(math.log2(max(8, int(oversample) * (k.max() + 1)))))
    Z = np.zeros(M, dtype=complex)
    Z[k] = Y
    y = np.imag(np.fft.ifft(Z) * M)
    return np.arange(M) * road.period / M, y


def ride_metrics(params: QuarterCar = TABLE_I, kind: str = "electromagnetic", road: RandomRoad | None = None) -> dict[str, float]:
    """Comfort, road holding and actuator figures of one suspension on one random road.

    Returns ``a_w`` (W_k-weighted RMS body acceleration, m/s²), ``travel_rms`` (m), ``stroke`` (peak-to-peak
    deflection, m), ``tyre_load_rms`` (N) and its ratio to the static wheel load, the actuator's
    ``rms_force``/``peak_force`` (N), ``max_velocity`` (m/s), ``rms_power``/``peak_power`` (W).
    """
    road = iso8608_road() if road is None else check_road(road)
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    ph = phasors(params, kind, road, ("a_s", "deflection", "tyre_load", "force", "v_rel"))
    f = road.frequencies
    rms = lambda Y: float(math.sqrt(np.sum(np.abs(Y) ** 2) / 2))  # noqa: E731
    series = {o: synthesize(road, Y)[1] for o, Y in ph.items() if o in ("deflection", "force", "v_rel")}
    p = series["force"] * series["v_rel"]
    static = (params.sprung_mass + params.unsprung_mass) * G
    return {"a_w": rms(ph["a_s"] * weighting_gain(f, "Wk")), "a_rms": rms(ph["a_s"]),
            "travel_rms": rms(ph["deflection"]), "stroke": float(np.ptp(series["deflection"])),
            "tyre_load_rms": rms(ph["tyre_load"]), "tyre_load_ratio": rms(ph["tyre_load"]) / static,
            "rms_force": rms(ph["force"]), "peak_force": float(np.abs(series["force"]).max()),
            "max_velocity": float(np.abs(series["v_rel"]).max()),
            "rms_power": float(math.sqrt(np.mean(p * p))), "peak_power": float(np.abs(p).max())}


def requirement_sweep(classes=("A", "B", "C", "D"), speeds_kmh=(30, 50, 70, 90, 110, 130),
                      kinds=("passive", "hydraulic", "electromagnetic"), params: QuarterCar = TABLE_I,
                      count: int = 400, seed: int = 8608, progress: bool = False):
    """:func:`ride_metrics` over road classes, speeds (km/h) and suspensions, as a DataFrame.

    ``progress`` shows a tqdm bar (off by default: a bar must never be saved in a notebook's outputs).
    """
    import pandas as pd

    classes, speeds_kmh, kinds = tuple(classes), tuple(speeds_kmh), tuple(kinds)
    for k in kinds:
        choice("kinds", k, KINDS[:3])
    jobs = [(c, v, k) for c in classes for v in speeds_kmh for k in kinds]
    if not jobs or len(jobs) > 2000:
        raise ValueError(f"the sweep must hold 1 to 2000 (class, speed, suspension) jobs, got {len(jobs)}")
    it = jobs
    if progress:
        from tqdm.auto import tqdm

        it = tqdm(jobs, desc="random roads", leave=False)
    rows = []
    for c, v, k in it:
        road = iso8608_road(c, positive("speed", v) / 3.6, count=count, seed=seed)
        rows.append({"class": c, "speed (km/h)": v, "suspension": k, **ride_metrics(params, k, road)})
    return pd.DataFrame(rows)


def carpet(skyhook_gains: np.ndarray, dampings: np.ndarray, road: RandomRoad | None = None,
           params: QuarterCar = TABLE_I) -> dict[str, np.ndarray]:
    """``a_w`` and tyre-load ratio of the electromagnetic suspension over a grid of ``C`` × ``b_s`` (N·s/m), exact."""
    road = iso8608_road() if road is None else check_road(road)
    skyhook_gains = np.atleast_1d(np.asarray(skyhook_gains, dtype=float))
    dampings = np.atleast_1d(np.asarray(dampings, dtype=float))
    if skyhook_gains.size * dampings.size > 10_000 or skyhook_gains.size == 0 or dampings.size == 0:
        raise ValueError("the grid of skyhook_gains × dampings must hold 1 to 10 000 points")
    f = road.frequencies
    wk = weighting_gain(f, "Wk")
    A = np.zeros((len(skyhook_gains), len(dampings)))
    T = np.zeros_like(A)
    static = (params.sprung_mass + params.unsprung_mass) * G
    for i, c in enumerate(skyhook_gains):
        for j, b in enumerate(dampings):
            ph = phasors(params.with_(skyhook_gain=float(c), damping=float(b)), "electromagnetic", road, ("a_s", "tyre_load"))
            A[i, j] = math.sqrt(np.sum(np.abs(ph["a_s"] * wk) ** 2) / 2)
            T[i, j] = math.sqrt(np.sum(np.abs(ph["tyre_load"]) ** 2) / 2) / static
    return {"C": np.asarray(skyhook_gains, float), "b_s": np.asarray(dampings, float), "a_w": A, "tyre_load_ratio": T}


def table_iii_exposures(kind: str = "reduced-comfort", level: float = 1.0, params: QuarterCar = TABLE_I,
                        frequencies: tuple[float, ...] | None = None):
    """Allowed exposure (h) for the three Table III roads: each sine's steady-state body acceleration
    (RMS, phasors) judged band by band against ISO 2631 (1985); ``frequencies`` restricts the
    judgement to some of the components (e.g. ``(1.2,)``)."""

    ss = state_space(params, "electromagnetic")
    out = {}
    for case, comps in TABLE_III_CASES.items():
        acc = [(f, a * abs(frequency_response(ss, [f], "a_s")[0]) / math.sqrt(2)) for a, f in comps
               if frequencies is None or f in frequencies]
        out[case] = (acc, exposure_time(acc, kind, level))
    return out
