"""FEA verification of designs and their demagnetisation margin (SI units, °C).

The lightest front designs are re-solved by the nonlinear axisymmetric FEA
(:func:`~suspension.machine.fea.pitch.solve` for the axial and radial movers, :mod:`..fea.halbach` for the
quasi-Halbach one) at their hot-magnet temperature, the force averaged over commutated positions; a design more
than :data:`~.parameters.FEA_TOLERANCE` off is corrected (its ampere-turns scaled and its temperatures
recomputed) and re-verified, and its demagnetisation margin is computed at twice its current. :func:`verify`
runs the sweep on a local process pool, or on a Dask cluster given a scheduler address.
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np

from ..._extras import require
from ..._validate import positive
from ..fea import MAGNET as MAGNET_REGION
from ..fea import HalbachPitch, PolePitchModel, commutated_force, force_vs_position, solve, solve_halbach
from ..magnets import MU0, grade
from .evaluate import reevaluate
from .parameters import CLEARANCE, FEA_H, FEA_TOLERANCE, Design


def _fea_model(d: Design, ampere_turns: float):
    """The FEA model of one pitch of a design: :class:`~suspension.machine.fea.PolePitchModel` (axial, radial) or
    :class:`~suspension.machine.fea.HalbachPitch` (quasi-Halbach), magnets at the design's temperature."""
    t_mag = min(d.magnet_temperature, getattr(grade(d.magnet), "valid_max", 200.0))
    if d.topology == "axial":
        return PolePitchModel("axial", d1=2 * d.mover_radius, d2=2 * d.bore_radius, d3=2 * d.armature_radius,
                              hp=d.pole_length, hm=d.magnet_length, clearance=CLEARANCE, magnet=d.magnet,
                              magnet_temperature=t_mag, ampere_turns_a=ampere_turns)
    if d.topology == "radial":
        return PolePitchModel("radial", d1=2 * d.mover_radius, d2=2 * d.bore_radius, d3=2 * d.armature_radius,
                              pitch=d.pitch, rod_diameter=2 * d.rod_radius, clearance=CLEARANCE, magnet=d.magnet,
                              magnet_temperature=t_mag, ampere_turns_a=ampere_turns)
    return HalbachPitch(rod_radius=d.rod_radius, mover_radius=d.mover_radius, bore_radius=d.bore_radius,
                        armature_radius=d.armature_radius, pitch=d.pitch, alpha=d.alpha, clearance=CLEARANCE,
                        magnet=d.magnet, magnet_temperature=t_mag, ampere_turns_a=ampere_turns)


def fea_force(d: Design, positions: int = 4, h: float = FEA_H) -> float:
    """Nonlinear-FEA force of the whole design at its ampere-turns and hot-magnet temperature, N.

    The mean over ``positions`` commutated positions spaced ``τ/(2·positions)`` (the ripple repeats every
    ``τ/2``) times the number of poles (quasi-Halbach movers by :mod:`.fea.halbach`).
    """
    model = _fea_model(d, d.ampere_turns)
    if d.topology == "halbach":
        return float(d.poles * commutated_force(model, d.ampere_turns, positions, h))
    x = np.arange(positions) * d.pitch / (2 * positions)
    return float(d.poles * np.mean(force_vs_position(model, x, d.ampere_turns, h=h)))


def verify_one(d: Design, demag: bool = True) -> Design:
    """FEA-verify one design; correct it (scale its ampere-turns, recompute its temperatures) if off by > 5 %.

    With ``demag`` the demagnetisation margin (:func:`demag_margin`) of the final design is added.
    """
    f = fea_force(d)
    ratio = f / d.force
    nd, corrected = d, False
    if abs(ratio - 1) > FEA_TOLERANCE:
        scale, corrected = d.force_scale, True
        for _ in range(3):
            scale /= ratio
            nd = reevaluate(d, force_scale=scale)
            f = fea_force(nd)
            ratio = f / nd.force
            if abs(ratio - 1) <= FEA_TOLERANCE:
                break
    nd = replace(nd, fea_force=f, fea_ratio=ratio, corrected=corrected)
    if demag:
        nd = replace(nd, demag_margin=demag_margin(nd))
    return nd


def verify(designs, scheduler: str | None = None, workers: int = 2) -> list[Design]:
    """FEA-verify designs in parallel: a local process pool, or a Dask cluster at ``scheduler`` ("tcp://host:port")."""
    designs = list(designs)
    if scheduler is not None:
        Client = require("distributed", extra="design").Client

        with Client(scheduler) as client:
            futures = client.map(verify_one, designs, pure=False)
            return client.gather(futures)
    workers = int(positive("workers", workers))
    if workers == 1 or len(designs) <= 1:
        return [verify_one(d) for d in designs]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(verify_one, designs))


DEMAG_QUANTILE = 0.01
"""Volume fraction of the magnets allowed below the reported margin (mesh-scale corner fields are not a verdict)."""


def demag_field(d: Design, peak_factor: float = 2.0, h: float = FEA_H) -> dict:
    """Margin to the knee in the magnets at the hot-magnet temperature, by FEA (A/m, volume fractions).

    The coils carry ``peak_factor`` times the design ampere-turns (paper Table III case 3: 2 kN peak for a
    1 kN RMS duty) in both senses; in each magnet element the field along the magnetisation,
    ``H∥ = (B·m̂ - B_r(T))/(μ0 μ_r)``, is compared with the knee ``H_k(T) = -0.9 H_cJ(T)``. Returns the margin
    exceeded by all but :data:`DEMAG_QUANTILE` of the magnet volume (``margin``), the worst element's margin
    (``worst``) and the volume fraction past the knee (``demagnetised_fraction``).
    """
    out = {"margin": math.inf, "worst": math.inf, "demagnetised_fraction": 0.0}
    for sign in (1.0, -1.0):
        model = _fea_model(d, sign * peak_factor * d.ampere_turns)
        g = grade(model.magnet)
        if d.topology == "halbach":
            h_par, vol = solve_halbach(model, h).magnet_field()
            margin = h_par - g.knee_field_at(model.magnet_temperature)
        else:
            s = solve(model, h)
            mask = s.regions == MAGNET_REGION
            pts = s.mesh.p[:, s.mesh.t[:, mask]]
            c = pts.mean(axis=1)
            area = 0.5 * np.abs((pts[0, 1] - pts[0, 0]) * (pts[1, 2] - pts[1, 0])
                                - (pts[0, 2] - pts[0, 0]) * (pts[1, 1] - pts[1, 0]))
            vol = 2 * np.pi * c[0] * area
            br, bz = s.flux_density_at(c[0], c[1])
            along = bz * -np.sign(c[1]) if model.configuration == "axial" else br
            margin = (along - g.remanence_at(model.magnet_temperature)) / (MU0 * g.recoil_permeability) \
                - g.knee_field_at(model.magnet_temperature)
        order = np.argsort(margin)
        cum = np.cumsum(vol[order]) / vol.sum()
        q = float(margin[order][np.searchsorted(cum, DEMAG_QUANTILE)])
        out["margin"] = min(out["margin"], q)
        out["worst"] = min(out["worst"], float(margin.min()))
        out["demagnetised_fraction"] = max(out["demagnetised_fraction"], float(vol[margin < 0].sum() / vol.sum()))
    return out


def demag_margin(d: Design, peak_factor: float = 2.0, h: float = FEA_H) -> float:
    """:func:`demag_field`'s ``margin`` in kA/m (positive: at most 1 % of the magnet volume is closer to the knee)."""
    return demag_field(d, peak_factor, h)["margin"] / 1e3



def pitch_solution(d: Design, h: float = FEA_H):
    """The solved FEA pitch of a design at its ampere-turns and hot-magnet temperature (coil A on the pole)."""
    model = _fea_model(d, d.ampere_turns)
    if d.topology == "halbach":
        return solve_halbach(model, h)
    return solve(model, h)
