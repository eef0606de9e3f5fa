"""What the finite-element model says beyond Table V (SI units: m, T, A·turns, N, °C, H).

Each function answers one question a reviewer of the magnetic design asks, from the pole-pitch FEA of
:mod:`.pitch`:

* :func:`gap_fundamental`, :func:`coil_harmonic`, :func:`harmonic_force` — the peak ``B̂_1`` of the
  fundamental of the radial gap field, so that eq. (21) can be written ``F = k_w N I π d_m B̂_1``
  (``k_w = sin(π/4)/(π/4)``), and what the higher harmonics add;
* :func:`radial_sensitivity` — how the radial design's force depends on the ring thickness we chose;
* :func:`force_ripple` — the commutated force over a pitch, its peak-to-peak ripple and its period;
* :func:`magnet_volume_comparison` — radial against axial per pole, per magnet volume and per magnet mass;
* :func:`demagnetization_sweep` — the demagnetized magnet volume against temperature and current, in
  the computed field with the non-linear magnet model;
* :func:`force_constant_ratio` — how much ``K_Φ`` drops when the magnets warm up;
* :func:`phase_inductance` — the incremental phase inductance *with* the magnets (saturated poles).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..._extras import require
from ..._validate import finite, non_negative, positive
from ..magnets import MU0, grade
from ..sizing import WINDING_FACTOR, ActuatorDesign, prototype, table_v_design
from .actuator import COARSE_H, CONVERGED_H, force_vs_position, radial_design, table_v_model
from .demag import demagnetization
from .materials import LAMINATION, SteelCurve
from .pitch import PolePitchModel, Solution, solve


def gap_fundamental(solution: Solution, radius: float | None = None, n: int = 720) -> float:
    """Peak ``B̂_1`` (T) of the fundamental ``cos(π z/τ)`` of ``B_r`` along the pitch at ``radius`` (default mid-coil).

    ``B̂_1 = (2/τ) ∫ B_r(z) cos(πz/τ) dz`` over one pitch (midpoint rule, ``n`` points).
    """
    m = solution.model
    rr = (m.d1 / 2 + m.clearance + m.d2 / 2) / 2 if radius is None else positive("radius", radius)
    z = (np.arange(n) + 0.5) / n * m.tau - m.tau / 2
    br = solution.flux_density_at(np.full_like(z, rr), z)[0]
    return float(2.0 * np.mean(br * np.cos(np.pi * z / m.tau)))


def coil_harmonic(solution: Solution, order: int = 1, n: int = 720, radial_points: int = 12) -> float:
    """Peak ``B̂_k`` (T) of harmonic ``cos(kπz/τ)`` of ``B_r``, averaged over the coil's radial depth with weight ``r``.

    Gauss–Legendre in r (``radial_points``), midpoint rule in z (``n``); ``order`` odd (the field is
    anti-periodic over a pitch).
    """
    k = int(order)
    if k < 1 or k % 2 == 0:
        raise ValueError(f"order must be an odd whole number >= 1, got {order!r}")
    m = solution.model
    r1, r2 = m.d1 / 2 + m.clearance, m.d2 / 2
    x, w = np.polynomial.legendre.leggauss(int(radial_points))
    rr = 0.5 * (r1 + r2) + 0.5 * (r2 - r1) * x
    z = (np.arange(n) + 0.5) / n * m.tau - m.tau / 2
    R, Z = np.repeat(rr, z.size), np.tile(z, rr.size)
    br = solution.flux_density_at(R, Z)[0].reshape(rr.size, z.size)
    bk = 2.0 * np.mean(br * np.cos(k * np.pi * z / m.tau), axis=1)
    return float(np.sum(w * rr * bk) / np.sum(w * rr))


def harmonic_factor(order: int) -> float:
    """``k_n = sin(nπ/4)/(nπ/4)``: the mean of ``cos(nπz/τ)`` over a coil spanning ``|z| < τ/4``."""
    x = int(order) * math.pi / 4
    return math.sin(x) / x


def coil_averaged_field(solution: Solution) -> float:
    """``k_w B̂_1`` (T) with ``B̂_1`` averaged over the coil depth: the field of eq. (21) that the sizing's
    ``gap_flux_density`` stands for (0.500 T for the Table V design, which the fitted 0.50 T matches)."""
    return WINDING_FACTOR * coil_harmonic(solution, 1)


def harmonic_force(solution: Solution, orders=(1, 3, 5, 7, 9, 11)) -> dict[int, float]:
    """Force per pole (N) carried by each harmonic of the gap field with coil A alone at the pole:
    ``N I_A π (r_1 + r_2) k_n B̂_n`` (``r_1 + r_2`` twice the r-weighted mean radius of the coil)."""
    m = solution.model
    r1, r2 = m.d1 / 2 + m.clearance, m.d2 / 2
    return {int(k): m.ampere_turns_a * math.pi * (r1 + r2) * harmonic_factor(k) * coil_harmonic(solution, k)
            for k in orders}


def radial_sensitivity(thicknesses=(0.004, 0.005, 0.006, 0.007, 0.008), h: float = COARSE_H,
                       ampere_turns: float = 1025.0) -> list[dict[str, float]]:
    """Force per pole (N) of the radial design against the ring thickness (m), gap fixed at 11 mm."""
    d = table_v_design()
    rows = []
    for t in np.atleast_1d(np.asarray(thicknesses, dtype=float)):
        g = radial_design(d, ring_thickness=float(positive("thickness", t)))
        model = PolePitchModel("radial", d1=g["d1"], d2=g["d2"], d3=g["d3"], pitch=g["pitch"],
                               rod_diameter=g["rod_diameter"], ampere_turns_a=ampere_turns)
        rows.append({"ring_mm": 1e3 * float(t), "force_N": solve(model, h).lorentz_force()})
    return rows


def force_ripple(model: PolePitchModel, ampere_turns: float, points: int = 17, h: float = COARSE_H) -> dict:
    """Commutated force over one pitch and its ripple.

    The coils carry ``NI cos θ`` and ``-NI sin θ`` with ``θ = π x/τ`` (Fig. 15), ``x`` over one pitch
    (``points`` positions, endpoint excluded). Returns positions (m), forces (N), mean (N), peak-to-peak
    (N), ``relative`` = peak-to-peak over ``|mean|`` (``None`` when the mean is below 1 % of the largest
    force — the ratio then means nothing) and ``period`` (m), the spatial period of the largest
    harmonic of the force (τ/2 is four times the electrical frequency, since the electrical period is 2τ).
    """
    npts = int(positive("points", points))
    if npts < 4 or npts > 200:
        raise ValueError(f"points must be between 4 and 200, got {points!r}")
    at = finite("ampere_turns", ampere_turns)
    x = np.arange(npts) / npts * model.tau
    f = force_vs_position(model, x, at, h=h)
    mean = float(f.mean())
    pp = float(f.max() - f.min())
    spectrum = np.abs(np.fft.rfft(f - mean))
    k = int(np.argmax(spectrum[1:]) + 1) if spectrum.size > 1 else 1
    rel = pp / abs(mean) if abs(mean) >= 0.01 * max(np.abs(f).max(), 1e-300) and mean != 0 else None
    return {"positions": x, "forces": f, "mean": mean, "peak_to_peak": pp, "relative": rel,
            "period": model.tau / k}


def magnet_volume_comparison(h: float = CONVERGED_H) -> list[dict[str, float]]:
    """Radial against axial (Table V currents): force per pole, magnet volume per pole, force per cm³ and per kg."""
    rows = []
    for conf in ("axial", "radial"):
        m = table_v_model(conf)
        f = solve(m, h).lorentz_force()
        if conf == "axial":
            vol = math.pi / 4 * m.d1 ** 2 * m.hm
        else:
            vol = math.pi / 4 * (m.d1 ** 2 - m.rod_diameter ** 2) * m.tau
        mass = vol * grade(m.magnet).density
        rows.append({"configuration": conf, "force_N": f, "magnet_cm3": 1e6 * vol, "N_per_cm3": f / (1e6 * vol),
                     "magnet_kg": mass, "N_per_kg": f / mass})
    return rows


def demagnetization_sweep(temperatures=(20.0, 60.0, 80.0, 100.0, 120.0), ampere_turns=(0.0, 1226.0, 2452.0),
                          magnet: str = "N35", h: float = COARSE_H, magnet_model: str = "nonlinear") -> list[dict]:
    """Demagnetized magnet volume of the axial Table V pitch against temperature (°C) and current (A·turns).

    The current flows in one coil of the pitch, centred either on the pole or on a magnet (the two
    positions where the armature field on the magnets' edges is largest); the worse of the two is kept.
    (Reversing the current was never worse for the Table V pitch at 20–80 °C, so it is not solved.)
    Each row gives the knee and onset fields and the volume fractions beyond them (%).
    """
    rows = []
    for T in np.atleast_1d(np.asarray(temperatures, dtype=float)):
        for at in np.atleast_1d(np.asarray(ampere_turns, dtype=float)):
            worst = None
            for sign in (1.0,):
                for shift_sign in ((0.0,) if at == 0 else (0.0, 0.5)):  # coil centred on the pole / on a magnet
                    model = replace(table_v_model("axial", magnet=magnet, temperature=float(T)),
                                    ampere_turns_a=sign * float(at), magnet_model=magnet_model)
                    if shift_sign:
                        model = replace(model, shift=model.tau / 2)
                    dm = demagnetization(solve(model, h))
                    if worst is None or dm.fraction_beyond_onset > worst.fraction_beyond_onset or (
                            dm.fraction_beyond_onset == worst.fraction_beyond_onset and dm.min_field < worst.min_field):
                        worst = dm
            rows.append({"temperature_C": float(T), "ampere_turns": float(at), "knee_kA_m": worst.knee_field / 1e3,
                         "onset_kA_m": worst.onset_field / 1e3, "min_H_kA_m": worst.min_field / 1e3,
                         "beyond_onset_pct": 100 * worst.fraction_beyond_onset,
                         "beyond_knee_pct": 100 * worst.fraction_beyond_knee})
    return rows


def force_constant_ratio(temperature: float, magnet: str = "N35", h: float = COARSE_H) -> float:
    """FEA force (hence ``K_Φ``) at a magnet temperature (°C) over the force at 20 °C, Table V current."""
    T = finite("temperature", temperature)
    cold = solve(table_v_model("axial", magnet=magnet), h).lorentz_force()
    hot = solve(table_v_model("axial", magnet=magnet, temperature=T), h).lorentz_force()
    return hot / cold


def phase_inductance(design: ActuatorDesign | None = None, current: float | None = None, h: float = 0.003,
                     magnets: bool = True, delta: float = 50.0) -> float:
    """Incremental self inductance of one phase (H), from the FEA of a pitch of ``design``.

    ``L = (n_coils/2) N² dλ₁/d(NI)`` with ``λ₁`` the mean flux linkage of one turn of coil A, by a central
    difference of ``± delta`` A·turns about the phase current ``current`` (A amplitude; default the rated
    current) with the magnets present (``magnets=True``, saturating the poles) or removed.
    """
    d = prototype() if design is None else design
    i0 = d.rated_current if current is None else non_negative("current", current)
    dlt = positive("delta", delta)
    base = replace(table_v_model("axial", design=d), magnets=magnets, ampere_turns_b=0.0)
    lam = [solve(replace(base, ampere_turns_a=d.turns * i0 + s * dlt), h).coil_a_linkage_per_turn() for s in (-1, 1)]
    return (d.coils // 2) * d.turns ** 2 * (lam[1] - lam[0]) / (2 * dlt)


def skin_depth(resistivity: float, relative_permeability: float, frequency: float) -> float:
    """Skin depth ``δ = √(2ρ/(ω μ0 μ_r))`` (m) of a conductor of resistivity ``ρ`` (Ω·m) at ``frequency`` (Hz)."""
    rho, mu, f = (positive("resistivity", resistivity), positive("relative_permeability", relative_permeability),
                  positive("frequency", frequency))
    return math.sqrt(2 * rho / (2 * math.pi * f * MU0 * mu))


NDFEB_RESISTIVITY = 1.5e-6
"""Sintered NdFeB, Ω·m (typical datasheet 1.4–1.6 µΩ·m)."""
STEEL_RESISTIVITY = 2.0e-7
"""Low-carbon steel, Ω·m."""


def eddy_current_estimates(design: ActuatorDesign | None = None, switching_frequency: float = 5000.0,
                           pole_permeability: float = 500.0) -> list[dict[str, float]]:
    """Skin depths (mm) in the mover's solid parts at the electrical frequency of the peak speed and at the
    converter's switching frequency, beside the part's size (mm): where ``δ`` exceeds the size, eddy
    currents are negligible for the force (magnetostatics holds)."""
    d = prototype() if design is None else design
    f_el = d.peak_speed / (2 * d.pole_pitch)       # electrical period 2τ
    rows = []
    for part, rho, mu, size in (("NdFeB magnet", NDFEB_RESISTIVITY, 1.05, d.hm),
                                ("solid steel pole", STEEL_RESISTIVITY, pole_permeability, d.hp)):
        for label, f in (("electrical frequency at peak speed", f_el), ("switching frequency", switching_frequency)):
            rows.append({"part": part, "frequency": label, "f_Hz": f, "skin_depth_mm": 1e3 * skin_depth(rho, mu, f),
                         "part_mm": 1e3 * size})
    return rows


def armature_permeability_sensitivity(factors=(1.0, 0.1, 0.02), h: float = COARSE_H) -> list[dict[str, float]]:
    """Force per pole (N) when the armature's initial permeability is divided by ``1/factor``: a bound on what
    a laminated (anisotropic, stacking-factor) or slotted armature modelled as isotropic steel leaves out."""
    base = table_v_model("axial")
    out = []
    for k in factors:
        curve = SteelCurve(saturation=LAMINATION.saturation,
                           initial_permeability=max(1.0, LAMINATION.initial_permeability * positive("factor", k)),
                           name=f"{LAMINATION.name} ×{k:g}")
        out.append({"mu_initial": curve.initial_permeability,
                    "force_N": solve(replace(base, armature_steel=curve), h).lorentz_force()})
    return out


def iron_free_stack_check(h: float = 0.003, points: int = 300, seed: int = 1) -> dict[str, float]:
    """The actuator ``solve`` without iron (μ_r = 1 magnets, coils energised) against magpylib's analytical
    field of an 80-magnet stack: the largest field error at random points 2 mm or more outside the magnets
    (fraction of the largest field) and the coil force from the FEA and from magpylib's field (N)."""
    magpy = require("magpylib", extra="design")

    g = replace(grade("N35"), recoil_permeability=1.0)
    m = PolePitchModel("axial", d1=0.060, d2=0.086, d3=0.098, hp=0.0137, hm=0.0311, clearance=0.0013, magnet=g,
                       iron=False, outer_air=0.25, ampere_turns_a=1500.0, ampere_turns_b=-400.0)
    stack = magpy.Collection(*[magpy.magnet.Cylinder(polarization=(0, 0, -(-1) ** k * g.remanence),
                                                     dimension=(m.d1, m.hm), position=(0, 0, (k + 0.5) * m.tau))
                               for k in range(-40, 40)])
    s = solve(m, h)
    s0 = solve(replace(m, ampere_turns_a=0.0, ampere_turns_b=0.0), h)
    rng = np.random.default_rng(seed)
    r = rng.uniform(m.d1 / 2 + 0.002, m.d3 / 2, points)
    z = rng.uniform(-m.tau / 2, m.tau / 2, points)
    B = stack.getB(np.c_[r, np.zeros_like(r), z])
    br, bz = s0.flux_density_at(r, z)
    err = float(np.max(np.hypot(B[:, 0] - br, B[:, 2] - bz)) / np.hypot(B[:, 0], B[:, 2]).max())
    force = magpylib_coil_force(m, stack)
    return {"field_error": err, "force_fea_N": s.lorentz_force(), "force_magpylib_N": force,
            "force_maxwell_N": s.maxwell_force()}


def magpylib_coil_force(model: PolePitchModel, source, n: int = 24) -> float:
    """Force on the mover (N) from the field of a magpylib ``source``: ``Σ_coils J ∫ B_r 2πr dr dz`` over the
    pitch's coils (Gauss–Legendre, ``n × n`` points per coil): coil A on ``|z| < τ/4``, coil B on
    ``τ/4 < |z| < τ/2`` (current reversed for ``z < 0``: it is the coil centred on ``-τ/2``)."""
    x, wq = np.polynomial.legendre.leggauss(int(n))
    r1, r2, tau = model.d1 / 2 + model.clearance, model.d2 / 2, model.tau
    force = 0.0
    for z0, z1, at in ((-tau / 4, tau / 4, model.ampere_turns_a), (tau / 4, tau / 2, model.ampere_turns_b),
                       (-tau / 2, -tau / 4, -model.ampere_turns_b)):
        rr = 0.5 * (r1 + r2) + 0.5 * (r2 - r1) * x
        zz = 0.5 * (z0 + z1) + 0.5 * (z1 - z0) * x
        Rg, Zg = np.meshgrid(rr, zz, indexing="ij")
        W = np.outer(wq, wq) * 0.25 * (r2 - r1) * (z1 - z0)
        brq = source.getB(np.c_[Rg.ravel(), np.zeros(Rg.size), Zg.ravel()])[:, 0].reshape(Rg.shape)
        force += at / model.coil_area * np.sum(W * brq * 2 * np.pi * Rg)
    return float(force)


def magnetic_circuit_check(solution: Solution) -> dict[str, float]:
    """The FEA beside the magnetic circuit of eqs (9)–(12), axial pitch (SI units).

    ``magnet_face_flux``: flux through one magnet face (the plane ``z = h_p/2``, ``2π r A`` at ``r = d1/2``),
    Wb; ``pole_wall_mean``/``pole_wall_peak``: mean and largest ``|B_r|`` over the pole's cylindrical wall
    ``r = d1/2``, ``|z| < h_p/2``, T.
    """
    m = solution.model
    if m.configuration != "axial":
        raise ValueError("configuration must be 'axial' for the magnetic-circuit check")
    r1 = m.d1 / 2
    face = 2 * np.pi * r1 * float(solution.potential_at(np.array([r1]), np.array([m.hp / 2]))[0])
    z = (np.arange(400) + 0.5) / 400 * m.hp - m.hp / 2
    br = np.abs(solution.flux_density_at(np.full_like(z, r1 - 1e-6), z)[0])
    return {"magnet_face_flux": abs(face), "pole_wall_mean": float(br.mean()), "pole_wall_peak": float(br.max())}


def radial_pull_stiffness(design: ActuatorDesign | None = None, h: float = COARSE_H) -> float:
    """Negative radial stiffness (N/m) of an eccentric mover: a lumped estimate of the unbalanced magnetic pull.

    With a gap ``g(φ) = g - e cos φ`` and a magnet-driven density ``B ∝ 1/g``, the magnetic pressure
    ``B²/(2μ0)`` gives a net radial force ``F = K e`` with ``K = B̄² π r L/(μ0 g)``: ``B̄`` the FEA's mean
    ``|B|`` next to the magnets (T), ``r = d1/2``, ``L`` the mover length under the armature (poles × τ) and ``g``
    the magnetic gap (coils and clearance). It overstates ``K`` somewhat (the magnet length adds to the
    reluctance in series), so it bounds the side load the bearings carry per unit of eccentricity.
    """
    d = prototype() if design is None else design
    s = solve(table_v_model("axial", design=d, ampere_turns=0.0), h)
    m = s.model
    b = s.mean_flux_density(m.d1 / 2 + m.clearance / 2)
    return b ** 2 * math.pi * (d.d1 / 2) * d.poles * d.pole_pitch / (MU0 * d.air_gap)
