"""Peaks on random roads as statistics: percentiles over many realisations, with their scatter.

A peak read from one generated road (one 141 m period with the default 400 lines) is one draw of a
random variable. Here each realisation is a long ISO 8608 road (``count`` lines, period
``count / n_max`` m, independent random phases per seed); on each the chosen percentile of
``|y(t)|`` is read from one exact period (inverse FFT), and the spread of that percentile over the
realisations is reported (median and 5–95 % range). SI units throughout.
"""

from __future__ import annotations

import numpy as np

from .._validate import positive
from .quarter_car import TABLE_I, QuarterCar
from .ride import phasors, synthesize
from .road import iso8608_road

QUANTITIES = ("force", "v_rel", "deflection")
"""Outputs whose peaks are sampled — actuator force (N), relative velocity (m/s), deflection (m)."""


def peak_statistics(road_class: str = "C", speed: float = 20.0, kind: str = "electromagnetic",
                    params: QuarterCar = TABLE_I, realisations: int = 20, count: int = 2000,
                    percentile: float = 99.9, seed: int = 8608) -> dict[str, dict[str, float]]:
    """Percentile peaks of force, relative velocity and stroke on ``realisations`` independent roads.

    Parameters
    ----------
    road_class : str
        ISO 8608 class "A"–"H".
    speed : float
        Vehicle speed, m/s.
    kind : str
        Suspension (see :func:`suspension.vehicle.quarter_car.state_space`).
    params : QuarterCar
        Quarter-car parameters.
    realisations : int
        Independent roads (seeds ``seed … seed + realisations - 1``), 2–200.
    count : int
        Lines per road; each road is ``count / 2.83`` m long (2000 lines: 707 m).
    percentile : float
        Percentile of ``|y|`` (for the stroke: the range between the ``100 - p`` and ``p``
        percentiles of the deflection), in (50, 100].

    Returns
    -------
    dict
        ``{quantity: {"median", "p5", "p95", "min", "max"}}`` for ``force`` (N), ``v_rel`` (m/s) and
        ``stroke`` (m), plus ``"distance"`` ``{"per_realisation", "total"}`` (m).
    """

    V = positive("speed", speed)
    p = positive("percentile", percentile)
    if not 50 < p <= 100:
        raise ValueError(f"percentile must lie in (50, 100], got {percentile!r}")
    if isinstance(realisations, bool) or not isinstance(realisations, (int, np.integer)) or not 2 <= realisations <= 200:
        raise ValueError(f"realisations must be an integer in 2..200, got {realisations!r}")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or not 10 <= count <= 20_000:
        raise ValueError(f"count must be an integer in 10..20000, got {count!r}")
    draws = {"force": [], "v_rel": [], "stroke": []}
    length = 0.0
    for k in range(realisations):
        road = iso8608_road(road_class, V, count=count, seed=seed + k)
        length = 1.0 / (road.n[1] - road.n[0])
        ph = phasors(params, kind, road, QUANTITIES)
        series = {q: synthesize(road, Y)[1] for q, Y in ph.items()}
        draws["force"].append(np.percentile(np.abs(series["force"]), p))
        draws["v_rel"].append(np.percentile(np.abs(series["v_rel"]), p))
        d = series["deflection"]
        draws["stroke"].append(np.percentile(d, p) - np.percentile(d, 100 - p))
    out = {q: {"median": float(np.median(v)), "p5": float(np.percentile(v, 5)), "p95": float(np.percentile(v, 95)),
               "min": float(np.min(v)), "max": float(np.max(v))} for q, v in draws.items()}
    out["distance"] = {"per_realisation": length, "total": length * realisations}
    return out


def coverage_speeds(limits: dict[str, float], road_class: str = "C", speeds_kmh=tuple(range(30, 135, 10)),
                    stats: list | None = None, **kw) -> dict[str, dict[str, float]]:
    """Highest speed (km/h) at which each percentile peak stays within ``limits``, by the median
    and by the 95 % and 5 % points of the scatter over realisations.

    ``limits`` maps ``"force"`` (N), ``"v_rel"`` (m/s) and/or ``"stroke"`` (m) to a limit. Between
    grid speeds the crossing is interpolated linearly. ``"<key>_beyond"`` is 1 if the limit holds at
    every swept speed (the top speed is then reported), -1 if it fails already at the lowest, else 0.
    ``stats`` may pass the :func:`peak_statistics` results already computed at ``speeds_kmh``.
    """
    speeds = np.asarray(speeds_kmh, dtype=float)
    if speeds.ndim != 1 or speeds.size < 2 or np.any(~np.isfinite(speeds)) or np.any(speeds <= 0) or np.any(np.diff(speeds) <= 0):
        raise ValueError("speeds_kmh must be at least two increasing positive speeds")
    bad = set(limits) - {"force", "v_rel", "stroke"}
    if bad or not limits:
        raise ValueError(f"limits must map some of 'force', 'v_rel', 'stroke' to limits, got {sorted(limits)}")
    if stats is None:
        stats = [peak_statistics(road_class, v / 3.6, **kw) for v in speeds]
    elif len(stats) != speeds.size:
        raise ValueError(f"stats must hold one peak_statistics result per speed ({speeds.size}), got {len(stats)}")
    out = {}
    for q, lim in limits.items():
        lim = positive(f"limits[{q!r}]", lim)
        row = {}
        for key in ("median", "p95", "p5"):
            y = np.array([s[q][key] for s in stats])
            above = np.flatnonzero(y > lim)
            if above.size == 0:
                row[key], row[f"{key}_beyond"] = float(speeds[-1]), 1.0
            elif above[0] == 0:
                row[key], row[f"{key}_beyond"] = float(speeds[0]), -1.0
            else:
                i = above[0]
                row[key] = float(speeds[i - 1] + (lim - y[i - 1]) * (speeds[i] - speeds[i - 1]) / (y[i] - y[i - 1]))
                row[f"{key}_beyond"] = 0.0
        out[q] = row
    out["_stats"] = {"speeds_kmh": speeds.tolist(),
                     **{f"{q}_{k}": [s[q][k] for s in stats] for q in limits for k in ("median", "p5", "p95")},
                     "distance_per_realisation": stats[0]["distance"]["per_realisation"],
                     "distance_total": stats[0]["distance"]["total"]}
    return out
