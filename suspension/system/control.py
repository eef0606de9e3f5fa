"""Control strategies compared on comfort, road holding, travel and the electrical energy bill
(SI units inside; the report rows use mm, N, W, km/h as their names say).

The paper drives its actuator with one law, skyhook with ``C`` = 3000 N·s/m (paper eq. (6)), and
reports no energy. This module puts the field's usual laws on the same quarter car (Table I) with
the real actuator and drive of the earlier chapters:

* the laws — :mod:`suspension.system.control_laws` (passive, skyhook, groundhook, hybrid),
  :mod:`suspension.system.control_lqr` (LQR), :mod:`suspension.system.control_hinf` (H∞);
* the actuator — force reference through the current loop (first-order lag at the drive's
  bandwidth), limits of the sized prototype: rated (RMS) force, stroke and bus voltage;
* the metrics — exact for these linear loops: phasors of every output over the ISO 8608 road's
  lines, RMS by Parseval, one period synthesised by inverse FFT for peaks and for the drive's
  power (:mod:`suspension.system.control_energy`);
* ISO 2631-1 ``W_k``-weighted RMS body acceleration ``a_w``;
* beyond the drive's voltage limit the loop is not linear any more:
  :mod:`suspension.system.control_saturation` integrates it in time with the voltage-limited force;
* the MathWorks H∞ benchmark is reproduced in :mod:`suspension.system.control_benchmark`.

The mean *mechanical* power on a white-velocity road is the same for every law
(:func:`road_power`); the electrical bill differs only by the copper and semiconductor losses.

``python -m suspension control [--json]`` prints the rows of :mod:`suspension.report.control`.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .._validate import choice, positive
from ..vehicle.comfort import weighting_gain
from ..vehicle.quarter_car import TABLE_I, QuarterCar
from ..vehicle.ride import synthesize
from ..vehicle.road import ISO8608_CLASSES, ISO8608_N0, RandomRoad, iso8608_road
from .control_energy import Drive, drive_power
from .control_laws import Controller, closed_loop, frequency_responses, groundhook, hybrid, is_stable, passive, skyhook
from .control_lqr import LQRWeights, levelled_lqr, lqr

CONTROLLERS = ("passive", "skyhook", "groundhook", "hybrid", "lqr", "hinf")
"""Names accepted by :func:`controller`."""

def controller(name: str, params: QuarterCar = TABLE_I, drive: Drive | None = None, **options) -> Controller:
    """A controller by name (:data:`CONTROLLERS`) with its default (or given) gains.

    Options: ``gain`` (N·s/m) for skyhook, groundhook, hybrid; ``alpha`` for hybrid; ``weights``
    (:class:`~suspension.system.control_lqr.LQRWeights`) and ``levelling`` for lqr (default ``True``: the travel
    weight raised until 100 kg sags at most half the stroke, :func:`~suspension.system.control_lqr.levelled_lqr`;
    ``False``: the weights as given); ``beta`` for hinf (designed at the drive's current-loop bandwidth).
    """
    choice("controller", name, CONTROLLERS)
    allowed = {"passive": set(), "skyhook": {"gain"}, "groundhook": {"gain"}, "hybrid": {"gain", "alpha"},
               "lqr": {"weights", "levelling"}, "hinf": {"beta"}}[name]
    extra = set(options) - allowed
    if extra:
        raise ValueError(f"options for {name} are {sorted(allowed) or 'none'}; got {sorted(extra)}")
    if name == "passive":
        return passive(params)
    if name == "skyhook":
        return skyhook(params, options.get("gain"))
    if name == "groundhook":
        return groundhook(params, options.get("gain", 3000.0))
    if name == "hybrid":
        return hybrid(params, options.get("gain", 3000.0), options.get("alpha", 0.5))
    if name == "lqr":
        w = options.get("weights", LQRWeights())
        return levelled_lqr(params, w) if options.get("levelling", True) else lqr(params, w)
    from .control_hinf import hinf

    drive = default_drive() if drive is None else drive
    return hinf(params, float(options.get("beta", 0.5)), drive.bandwidth)


@lru_cache(maxsize=4)
def default_drive(device: str = "igbt") -> Drive:
    """The prototype's drive (:meth:`Drive.from_design`) with ``device``."""
    return Drive.from_design(device=device)


def _rms(Y: np.ndarray) -> float:
    return float(math.sqrt(np.sum(np.abs(Y) ** 2) / 2))


def evaluate(ctrl: Controller, road: RandomRoad, params: QuarterCar = TABLE_I, drive: Drive | None = None,
             regeneration: bool = True, ideal_actuator: bool = False) -> dict:
    """Comfort, road holding, travel, force and energy of one controller on one random road.

    Parameters
    ----------
    ctrl : Controller
        The law (see :func:`controller`).
    road : RandomRoad
        An ISO 8608 road at its speed (:func:`suspension.vehicle.road.iso8608_road`).
    params : QuarterCar
        kg, N/m, N·s/m.
    drive : Drive
        Actuator, converter and limits (default: the prototype's, IGBT bridges).
    regeneration : bool
        Whether returned power charges the battery.
    ideal_actuator : bool
        Skip the current-loop lag (``F = F*``).

    Returns
    -------
    dict
        ``a_w`` (m/s², ISO 2631-1 W_k), ``a_rms`` (m/s²), ``travel_rms``/``stroke`` (m, RMS and
        peak-to-peak deflection), ``tyre_load_rms`` (N), ``force_rms``/``force_peak`` (N),
        ``velocity_peak`` (m/s), the powers of :func:`~suspension.system.control_energy.drive_power` (W)
        under ``power``, ``stable`` and ``within_limits`` (bool) with ``limits`` naming any violated.
    """
    if not isinstance(ctrl, Controller):
        raise ValueError("ctrl must be a Controller (see suspension.system.control.controller)")
    if not isinstance(road, RandomRoad):
        raise ValueError("road must be a RandomRoad (see suspension.vehicle.road.iso8608_road)")
    drive = default_drive() if drive is None else drive
    if not isinstance(drive, Drive):
        raise ValueError("drive must be a Drive")
    ss = closed_loop(params, ctrl, None if ideal_actuator else drive.bandwidth)
    if not is_stable(ss):
        raise ValueError(f"the {ctrl.name} loop is unstable on this quarter car with this actuator")
    f = road.frequencies
    base = road.amplitude * np.exp(1j * road.phase)
    H = frequency_responses(ss, f, ("a_s", "deflection", "tyre_load", "force", "v_rel"))
    Y = {k: base * v for k, v in H.items()}
    t, F = synthesize(road, Y["force"])
    _, v = synthesize(road, Y["v_rel"])
    _, x = synthesize(road, Y["deflection"])
    power = drive_power(drive, t, F, v, x, regeneration)
    out = {"a_w": _rms(Y["a_s"] * weighting_gain(f, "Wk")), "a_rms": _rms(Y["a_s"]),
           "travel_rms": _rms(Y["deflection"]), "stroke": float(np.ptp(x)),
           "tyre_load_rms": _rms(Y["tyre_load"]), "force_rms": _rms(Y["force"]),
           "force_peak": float(np.abs(F).max()), "velocity_peak": float(np.abs(v).max()),
           "power": power, "stable": True}
    broken = []
    if out["force_rms"] > drive.rated_force:
        broken.append(f"RMS force {out['force_rms']:.0f} N > rated {drive.rated_force:.0f} N")
    if out["stroke"] > drive.stroke:
        broken.append(f"stroke {1e3 * out['stroke']:.0f} mm > {1e3 * drive.stroke:.0f} mm")
    if power["voltage_ratio"] > 1.0:
        broken.append(f"phase voltage {power['voltage_ratio']:.2f} × the usable {drive.bus_voltage:.0f} V bus")
    out["within_limits"] = not broken
    out["limits"] = "; ".join(broken)
    return out


PARETO_SKYHOOK_GAINS = (0.0, 500.0, 1000.0, 2000.0, 3000.0, 4500.0, 6000.0, 9000.0)
"""Skyhook gains ``C`` (N·s/m) of the Pareto sweep (``C`` = 0 is the passive law; 3000 is the paper's)."""
PARETO_TYRE_SCALES = (600.0, 800.0, 1000.0, 1200.0, 1500.0)
"""Tyre-load scales (N) of the LQR family of the Pareto sweep (weight ``q_w = 1/scale²``)."""
PARETO_FORCE_SCALES = (250.0, 500.0, 1000.0, 2000.0)
"""Force scales (N) of the LQR family of the Pareto sweep (weight ``r = 1/scale²``)."""


def road_power(road_class: str, speed_kmh: float, params: QuarterCar = TABLE_I) -> float:
    """Mean power a white-velocity ISO 8608 road (waviness 2) feeds into any quarter car, W.

    The road velocity has the one-sided PSD ``G_v = (2π n0)² G_d(n0) V`` (m²/s² per Hz, flat); the tyre
    force's impulse response to road velocity starts at ``k_t``, so ``E[F_t ż_r] = k_t G_v / 4`` whatever
    the suspension. In steady state the actuator (the only dissipating element of paper eqs (4)–(5))
    must absorb exactly this mean power: the *mechanical* energy bill is the same for every controller.
    """
    choice("road_class", road_class, ISO8608_CLASSES)

    V = positive("speed_kmh", speed_kmh) / 3.6
    return params.tyre_stiffness * (2 * math.pi * ISO8608_N0) ** 2 * ISO8608_CLASSES[road_class] * V / 4


def pareto(road_class: str = "C", speed_kmh: float = 72.0, drive: Drive | None = None,
           skyhook_gains=PARETO_SKYHOOK_GAINS, tyre_scales=PARETO_TYRE_SCALES, force_scales=PARETO_FORCE_SCALES,
           max_tyre_load: float | None = None) -> list[dict]:
    """Comfort against the energy bill at no worse road holding, for two families of designs on one road.

    Skyhook with gains ``skyhook_gains`` (N·s/m), and LQR over ``tyre_scales`` × ``force_scales`` (N;
    weights ``1/scale²``, comfort and travel weights at their defaults). Each row: ``family``, ``setting``,
    ``a_w`` (m/s²), ``electrical_power_W``, ``tyre_load_rms_N``, ``travel_rms_mm``, ``force_rms_N``,
    ``within_limits``, ``eligible`` (within limits and tyre load ≤ ``max_tyre_load``, N, default 5 % above
    the passive car's on this road: road holding about as good as the passive car's)
    and ``on_front``: eligible and no other eligible design has both a lower
    (or equal) ``a_w`` and a lower (or equal) bill, one of them strictly.
    """
    choice("road_class", road_class, ISO8608_CLASSES)
    v = positive("speed_kmh", speed_kmh)
    drive = default_drive() if drive is None else drive
    road = iso8608_road(road_class, v / 3.6)
    gains = tuple(float(g) for g in skyhook_gains)
    ts = tuple(positive("tyre scale", s) for s in tyre_scales)
    fs = tuple(positive("force scale", s) for s in force_scales)
    if len(gains) + len(ts) * len(fs) > 200:
        raise ValueError("at most 200 designs in one Pareto sweep")
    designs = [("skyhook", f"C = {g:.0f} N·s/m", skyhook(TABLE_I, g)) for g in gains]
    designs += [("lqr", f"tyre {s:.0f} N, force {f:.0f} N", lqr(TABLE_I, LQRWeights(tyre=1 / s ** 2, force=1 / f ** 2)))
                for s in ts for f in fs]
    limit = (evaluate(passive(TABLE_I), road, TABLE_I, drive)["tyre_load_rms"] * 1.05
             if max_tyre_load is None else positive("max_tyre_load", max_tyre_load))
    rows = []
    for fam, setting, ctrl in designs:
        m = evaluate(ctrl, road, TABLE_I, drive)
        rows.append({"family": fam, "setting": setting, "a_w": m["a_w"], "electrical_power_W": m["power"]["battery"],
                     "tyre_load_rms_N": m["tyre_load_rms"], "travel_rms_mm": 1e3 * m["travel_rms"],
                     "force_rms_N": m["force_rms"], "within_limits": m["within_limits"],
                     "eligible": bool(m["within_limits"] and m["tyre_load_rms"] <= limit)})
    ok = [r for r in rows if r["eligible"]]
    for r in rows:
        r["on_front"] = r["eligible"] and not any(
            o["a_w"] <= r["a_w"] and o["electrical_power_W"] <= r["electrical_power_W"]
            and (o["a_w"] < r["a_w"] or o["electrical_power_W"] < r["electrical_power_W"]) for o in ok)
    return rows


def skyhook_cost(rows: list[dict], paper_gain: float = 3000.0) -> dict:
    """What the paper's skyhook (``C`` = ``paper_gain``) costs against the best design of a :func:`pareto` sweep.

    Returns the skyhook's ``a_w`` (m/s²) and bill (W); ``same_power``: the design within limits with the
    lowest ``a_w`` at a bill no higher than the skyhook's; ``same_comfort``: the one with the lowest bill
    at an ``a_w`` no higher than the skyhook's (each a row of ``rows``, or ``None``); both among the
    ``eligible`` designs (road holding about as good as the passive car's).
    """
    sky = [r for r in rows if r["family"] == "skyhook" and r["setting"] == f"C = {paper_gain:.0f} N·s/m"]
    if not sky:
        raise ValueError(f"rows hold no skyhook design with C = {paper_gain:.0f} N·s/m")
    s = sky[0]
    ok = [r for r in rows if r["eligible"]]
    cheaper = [r for r in ok if r["electrical_power_W"] <= s["electrical_power_W"]]
    better = [r for r in ok if r["a_w"] <= s["a_w"]]
    return {"skyhook": s, "same_power": min(cheaper, key=lambda r: r["a_w"]) if cheaper else None,
            "same_comfort": min(better, key=lambda r: r["electrical_power_W"]) if better else None}


def spectra(ctrl: Controller, road: RandomRoad, params: QuarterCar = TABLE_I, drive: Drive | None = None) -> dict:
    """Amplitude of each road line's response, for plotting: ``f`` (Hz), ``a_w`` (W_k-weighted body
    acceleration, m/s²), ``tyre_load`` (N), ``deflection`` (m), ``force`` (N), each ``|Y_k|`` per line."""
    if not isinstance(ctrl, Controller):
        raise ValueError("ctrl must be a Controller")
    if not isinstance(road, RandomRoad):
        raise ValueError("road must be a RandomRoad")
    drive = default_drive() if drive is None else drive
    ss = closed_loop(params, ctrl, drive.bandwidth)
    f = road.frequencies
    H = frequency_responses(ss, f, ("a_s", "tyre_load", "deflection", "force"))
    a = road.amplitude
    return {"f": f, "a_w": a * np.abs(H["a_s"]) * weighting_gain(f, "Wk"), "tyre_load": a * np.abs(H["tyre_load"]),
            "deflection": a * np.abs(H["deflection"]), "force": a * np.abs(H["force"])}
