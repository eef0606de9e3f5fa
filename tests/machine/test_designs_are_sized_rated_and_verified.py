"""Design optimisation: the analytical field models against independent solutions and the FEA, the
optimiser's constraints and determinism, the FEA verification on a process pool and on Dask, the stored study."""

import math

import numpy as np
import pytest

from suspension.machine import design as dz
from suspension.machine import design_topology as dt
from suspension.machine.fea import PolePitchModel, SteelCurve
from suspension.machine.magnets import MU0

IDEAL = SteelCurve(saturation=50.0, initial_permeability=1e5)   # near-infinitely permeable, linear steel


def test_green_function_against_finite_differences():
    """One harmonic of A_φ for a radial ring, by second-order finite differences (an independent method):
    A'' + A'/r - (1/r² + k²) A = -μ0 J on [r_i, r_s] with ∂(rA)/∂r = 0 on both iron faces."""
    from scipy.sparse import diags
    from scipy.sparse.linalg import spsolve

    ri, r1, rs, k = 0.02, 0.03, 0.045, math.pi / 0.05
    jv = 1e6    # A/m² in the ring
    n = 6000
    r = np.linspace(ri, rs, n + 1)
    h = r[1] - r[0]
    lower = 1 / h ** 2 - 1 / (2 * h * r)
    upper = 1 / h ** 2 + 1 / (2 * h * r)
    main = -2 / h ** 2 - 1 / r ** 2 - k ** 2
    src = np.where((r > ri) & (r < r1), jv, np.where(np.isclose(r, r1), jv / 2, 0.0))
    rhs = -MU0 * src
    # ghost nodes from A + r A' = 0: A_{-1} = A_1 + 2h A_0/r_0, A_{n+1} = A_{n-1} - 2h A_n/r_n
    main = main.copy()
    up = upper[:-1].copy()
    lo = lower[1:].copy()
    main[0] += lower[0] * 2 * h / r[0]
    up[0] += lower[0]
    main[-1] -= upper[-1] * 2 * h / r[-1]
    lo[-1] += upper[-1]
    M = diags([lo, main, up], [-1, 0, 1], format="csc")
    A_fd = spsolve(M, rhs)
    probe = np.array([0.021, 0.028, 0.035, 0.044])
    A = dt._harmonic_potential(k, probe, ri, rs, (ri, r1), volume=jv, surface=0.0)[0]
    np.testing.assert_allclose(A, np.interp(probe, r, A_fd), rtol=2e-3)


def test_halbach_axial_segments_strengthen_the_outer_field():
    args = (0.0274, 0.0334, 0.0344, 0.0444, 0.0444, 0.0471, 0.5, 1.2)
    halbach = dt.ring_magnetics("halbach", *args).force_per_ampere_turn
    a, b = dt.magnetisation_harmonics("halbach", 0.5, 1.2)
    assert np.all(b[:1] < 0)      # axial segments point towards the outward pole at z = 0
    # the same rings without their axial segments and without back iron are weaker
    radial_only = dt._harmonic_potential(math.pi / 0.0471, np.array([0.039]), 0.0, 0.0444, (0.0274, 0.0334),
                                         volume=-a[0] * math.pi / 0.0471, surface=0.0)[0, 0]
    with_axial = dt._harmonic_potential(math.pi / 0.0471, np.array([0.039]), 0.0, 0.0444, (0.0274, 0.0334),
                                        volume=-a[0] * math.pi / 0.0471, surface=b[0])[0, 0]
    assert abs(with_axial) > 1.5 * abs(radial_only)
    assert halbach > 0


@pytest.mark.parametrize("rod,r1,rs,tau", [(0.0274, 0.0334, 0.0444, 0.0471), (0.02, 0.03, 0.045, 0.06)])
def test_ring_model_against_fea(rod, r1, rs, tau):
    """Radial rings with ideal iron: analytical force (commutated, position-averaged) and flux against the FEA."""
    from suspension.machine.fea import force_vs_position

    m = PolePitchModel("radial", d1=2 * r1, d2=2 * rs, d3=2 * rs + 0.02, pitch=tau, rod_diameter=2 * rod, magnet="N35",
                       armature_steel=IDEAL, pole_steel=IDEAL)
    x = np.arange(4) * tau / 8
    f = force_vs_position(m, x, 1000.0, h=0.003).mean() / 1000.0
    a = dt.ring_magnetics("radial", rod, r1, r1 + 0.001, rs, rs, tau, 1.0, 1.195)
    # the FEA's magnets have μ_r = 1.05, the analytical ones 1: a few per cent apart
    assert a.force_per_ampere_turn == pytest.approx(f, rel=0.05)
    from suspension.machine.fea import solve

    s = solve(m, 0.003)
    assert a.pole_flux == pytest.approx(s.flux_per_pole(rs - 1e-5), rel=0.05)


@pytest.mark.parametrize("ri,r1,rs,tau,alpha", [(0.0274, 0.0334, 0.0444, 0.0471, 0.5), (0.01, 0.03, 0.042, 0.05, 0.6)])
def test_halbach_fea_against_the_bessel_solution(ri, r1, rs, tau, alpha):
    """The quasi-Halbach FEA (machine.fea.halbach) and the analytical field agree with near-ideal iron (μ_r 1.05 vs 1)."""
    from suspension.machine.fea import HalbachPitch, commutated_force

    m = HalbachPitch(ri, r1, rs, rs + 0.01, tau, alpha, magnet="N35", armature_steel=IDEAL)
    f = commutated_force(m, 1000.0, positions=4, h=0.003) / 1000.0
    a = dt.ring_magnetics("halbach", ri, r1, r1 + 0.001, rs, rs, tau, alpha, 1.195).force_per_ampere_turn
    assert f == pytest.approx(a, rel=0.04)


def test_halbach_fea_segments_matter():
    """Reversing the axial segments in the FEA (by mirroring the pitch) must weaken the force a lot."""
    from dataclasses import replace

    from suspension.machine.fea import HalbachPitch, commutated_force

    m = HalbachPitch(0.0274, 0.0334, 0.0444, 0.0544, 0.0471, 0.5, magnet="N35", armature_steel=IDEAL)
    strong = commutated_force(m, 1000.0, positions=2, h=0.004)
    weak = commutated_force(replace(m, alpha=0.999), 1000.0, positions=2, h=0.004)   # radial rings, no back iron
    assert strong > 1.5 * weak


def test_axial_circuit_within_its_stated_accuracy():
    """The magnetic circuit neglects leakage: within 12 % of the nonlinear FEA on the prototype's pitch."""
    from suspension.machine.fea import force_vs_position
    from suspension.machine.sizing import prototype

    p = prototype()
    m = PolePitchModel("axial", d1=p.d1, d2=p.d2, d3=p.d3, hp=p.hp, hm=p.hm, magnet="N35")
    f = force_vs_position(m, np.arange(4) * p.pole_pitch / 8, 1000.0, h=0.004).mean() / 1000.0
    a = dt.axial_magnetics(p.d1 / 2, p.d2 / 2, p.d1 / 2 + 0.001, p.d2 / 2, p.hm, p.hp, 1.195)
    assert a.force_per_ampere_turn == pytest.approx(f, rel=0.12)


def test_evaluate_constraints_and_physics():
    x = (0.03, 0.012, 0.05, 8, 0.66, 0.0)
    d = dz.evaluate("axial", "forced-air", x)
    # the force is met by the ampere-turns of the analytical model
    assert d.poles * d.ampere_turns * d.force_per_ampere_turn == pytest.approx(dz.FORCE, rel=1e-9)
    # copper loss: P = (coils/2) ρ(T) 2π r_m (NI)² / (k_f A) at the winding temperature
    area = (d.winding_outer - d.winding_inner) * d.pitch / 2
    rho = 1.724e-8 * (1 + 3.93e-3 * (d.winding_temperature - 20))
    rm = 0.5 * (d.winding_inner + d.winding_outer)
    assert d.copper_loss == pytest.approx(d.coils / 2 * rho * 2 * math.pi * rm * d.ampere_turns ** 2 / (0.6 * area), rel=1e-3)
    # doubling the force quadruples the loss (at equal temperatures the ratio is 4; hotter copper adds more)
    d2 = dz.evaluate("axial", "water", x, force=2 * dz.FORCE)
    d1 = dz.evaluate("axial", "water", x)
    assert d2.copper_loss / d1.copper_loss > 4.0
    # a design wider than the envelope is flagged
    wide = dz.evaluate("axial", "natural", (0.06, 0.03, 0.05, 8, 0.66, 0.0))
    assert wide.outer_diameter > dz.MAX_DIAMETER and not wide.feasible
    assert wide.constraints[0] > 0
    # better cooling, same geometry: cooler winding
    w = {c: dz.evaluate("axial", c, x).winding_temperature for c in ("natural", "forced-air", "water")}
    assert w["water"] < w["forced-air"] < w["natural"]


def test_masses_against_hand_count():
    x = (0.03, 0.012, 0.05, 8, 0.6, 0.0)
    d = dz.evaluate("axial", "natural", x)
    r1, hm = 0.03, 0.03
    from suspension.machine.magnets import grade

    moving = 8 * math.pi * r1 ** 2 * (hm * grade(dz.MAGNET).density + 0.02 * 7850)   # steel at 7850 kg/m³
    assert d.moving_mass == pytest.approx(moving, rel=1e-9)
    assert d.total_mass == pytest.approx(d.fixed_mass + d.moving_mass)


@pytest.fixture(scope="module")
def small_front():
    return dz.optimise("axial", "forced-air", pop_size=16, generations=8, seed=3)


def test_front_respects_constraints_and_is_deterministic(small_front):
    assert small_front.designs
    lo, hi = dz.BOUNDS["axial"]
    for d in small_front.designs:
        assert max(d.constraints) <= 0
        assert d.outer_diameter <= dz.MAX_DIAMETER and d.length <= dz.MAX_LENGTH
        assert d.hot_spot <= d.insulation_limit and d.magnet_temperature <= d.magnet_limit
        assert all(l <= v <= h for l, v, h in zip(lo, d.x, hi))
    masses = [d.total_mass for d in small_front.designs]
    assert masses == sorted(masses)
    # non-dominated: along the front, mass up means copper loss down
    loss = [d.copper_loss for d in small_front.designs]
    assert all(b <= a + 1e-9 for a, b in zip(loss, loss[1:]))
    again = dz.optimise("axial", "forced-air", pop_size=16, generations=8, seed=3)
    assert [d.x for d in again.designs] == [d.x for d in small_front.designs]


def test_continuous_rating_hits_a_limit(small_front):
    d = small_front.lightest
    r = dz.continuous_rating(d)
    g = r.constraints[dz.THERMAL_CONSTRAINTS]
    assert max(g) == pytest.approx(0.0, abs=2e-3)
    assert r.force >= d.force * 0.999        # a feasible design is rated at least at its duty
    water = dz.continuous_rating(dz.reevaluate(d, cooling="water"))
    assert water.force > r.force


@pytest.fixture(scope="module")
def cheap_design():
    return dz.evaluate("axial", "water", (0.028, 0.008, 0.04, 8, 0.65, 0.0))


def test_fea_verification_corrects(cheap_design):
    v = dz.verify_one(cheap_design)
    assert v.fea_force is not None
    assert abs(v.fea_force / v.force - 1) <= dz.FEA_TOLERANCE
    if v.corrected:
        assert v.force_scale != 1.0


def test_process_pool_and_dask_give_the_serial_result(cheap_design):
    from distributed import LocalCluster

    other = dz.evaluate("radial", "water", (0.03, 0.01, 0.05, 6, 0.3, 1.0))
    serial = [dz.verify_one(d) for d in (cheap_design, other)]
    pooled = dz.verify([cheap_design, other], workers=2)
    assert [d.fea_force for d in pooled] == pytest.approx([d.fea_force for d in serial], rel=1e-9)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        on_dask = dz.verify([cheap_design], scheduler=cluster.scheduler_address)
    assert on_dask[0].fea_force == pytest.approx(serial[0].fea_force, rel=1e-9)


def test_cached_study_is_reproduced():
    """The stored light study is what the package computes: recompute one front and compare."""
    study = dz.load_study(recompute=False)
    key = ("axial", "water")
    fresh = dz.optimise(*key, **dz.LIGHT, seed=study["seed"])
    stored = study["fronts"][key]
    assert [round(d.total_mass, 6) for d in fresh.designs] == [round(d.total_mass, 6) for d in stored.designs]


@pytest.mark.parametrize("call", [
    lambda: dz.evaluate("coaxial", "natural", (0.03, 0.01, 0.05, 8, 0.6, 0.0)),
    lambda: dz.evaluate("axial", "oil", (0.03, 0.01, 0.05, 8, 0.6, 0.0)),
    lambda: dz.evaluate("axial", "natural", (0.03, 0.01, 0.05, 8, 0.6, 0.0), force=-5),
    lambda: dz.optimise("axial", "natural", pop_size=0),
    lambda: dz.optimise("axial", "natural", pop_size=1000, generations=1000),
    lambda: dt.ring_magnetics("radial", 0.04, 0.03, 0.031, 0.04, 0.041, 0.05, 1.0, 1.2),
    lambda: dt.ring_magnetics("radial", 0.01, 0.03, 0.031, 0.04, 0.041, 0.05, 1.5, 1.2),
])
def test_bad_input(call):
    with pytest.raises(ValueError):
        call()


@pytest.mark.parametrize("kw", [dict(), dict(cooling="water", road_class="D", ambient=70.0, speed_kmh=200.0,
                                              current_density=20.0, magnet="N35EH"),
                                dict(cooling="forced-air", road_class="A", ambient=-20.0, speed_kmh=10.0,
                                     current_density=0.5)])
def test_duty_view_never_shows_nan(kw):
    import matplotlib.pyplot as plt

    from suspension.views.cooling_widgets import render_duty

    fig, html = render_duty(**kw)
    plt.close(fig)
    assert "nan" not in html.lower() and "inf" not in html.lower()
    assert '<table class="hb-table">' in html   # the book's result table: a card per row on a phone


def test_duty_view_refuses_bad_input_with_a_message():
    import ipywidgets as w

    from suspension.views.controls import find_sliders
    from suspension.views.cooling_widgets import duty_explorer

    view = duty_explorer()
    sliders = find_sliders(view)
    assert len(sliders) == 3
    for s in sliders:                     # every extreme of every slider draws without a traceback
        for v in (s.min, s.max):
            s.value = v
    out = [x for x in view.children if isinstance(x, w.Output)][0]
    assert not any("Traceback" in str(o) for o in out.outputs)
    from suspension.system.thermal_duty import force_at_current_density, road_duty
    with pytest.raises(ValueError, match="road_class"):
        road_duty("E", 50.0)
    with pytest.raises(ValueError, match="current_density"):
        force_at_current_density(dz.prototype_design(), 1e9)


def test_feasibility_is_exactly_the_stated_limits():
    """Random designs: ``feasible`` holds exactly when the reported numbers meet every stated limit."""
    rng = np.random.default_rng(11)
    seen_hot_only = 0
    for k in range(240):
        topology = dt.TOPOLOGIES[k % 3]
        cooling = ("natural", "forced-air", "water")[(k // 3) % 3]
        lo, hi = (np.array(b, dtype=float) for b in dz.BOUNDS[topology])
        d = dz.evaluate(topology, cooling, lo + rng.random(6) * (hi - lo))
        if d.runaway:
            assert not d.feasible and math.isinf(d.winding_temperature)
            assert all(math.isinf(g) for g in d.constraints[dz.THERMAL_CONSTRAINTS])
            continue
        ok = (d.outer_diameter <= dz.MAX_DIAMETER and d.length <= dz.MAX_LENGTH
              and d.winding_temperature <= d.insulation_limit - 10.0 and d.hot_spot <= d.insulation_limit
              and d.magnet_temperature <= d.magnet_limit and d.steel_flux_density <= dz.STEEL_LIMIT
              and (topology == "axial" or d.rod_radius >= (0.003 if topology == "radial" else 0.002)))
        assert d.feasible == ok, (topology, cooling, d.x)
        seen_hot_only += d.winding_temperature <= 145.0 and d.hot_spot > 155.0
    assert seen_hot_only > 0      # the sample exercises the hot-spot limit on its own


def test_rating_keeps_every_thermal_limit_from_the_reported_temperatures():
    """At the continuous rating the reported temperatures meet every limit and one of them is at its limit
    (forced air, N38UH: the hot spot binds before the mean winding temperature)."""
    r = dz.continuous_rating(dz.prototype_design("forced-air", magnet="N38UH"))
    assert r.hot_spot <= r.insulation_limit + 0.05
    assert r.winding_temperature <= r.insulation_limit - 10.0 + 0.05
    assert r.magnet_temperature <= r.magnet_limit + 0.05
    gaps = [r.insulation_limit - r.hot_spot, r.insulation_limit - 10.0 - r.winding_temperature,
            r.magnet_limit - r.magnet_temperature]
    assert min(gaps) == pytest.approx(0.0, abs=0.1)


def test_a_stale_study_says_so_with_the_command_that_re_records_it(monkeypatch):
    """A study stored for another model version is refused, never recomputed silently."""
    from suspension.machine.design import study as st

    monkeypatch.setattr(st, "_LOADED", {})
    monkeypatch.setattr(st, "MODEL_VERSION", "another-model-version")
    with pytest.raises(st.StaleStudy, match="another-model-version.*bench/design_bench.py --record"):
        st.load_study()
    monkeypatch.setattr(st, "STUDY_FILE", "no_such_study.json")
    with pytest.raises(st.StaleStudy, match="missing"):
        st.load_study()


@pytest.mark.parametrize("insulation,mean_limit,hot_limit", [("A", 100.0, 105.0), ("E", 115.0, 120.0),
                                                             ("B", 120.0, 130.0), ("F", 145.0, 155.0),
                                                             ("H", 165.0, 180.0)])
def test_mean_winding_limit_is_the_iec_60034_rise_of_each_class_over_40_C(insulation, mean_limit, hot_limit):
    """IEC 60034-1 by resistance: A 60 K, E 75 K, B 80 K, F 105 K, H 125 K over a 40 °C coolant; the hot spot
    keeps the class temperature of IEC 60085."""
    d = dz.evaluate("axial", "forced-air", (0.03, 0.012, 0.05, 8, 0.66, 0.0), insulation=insulation)
    assert d.winding_limit == mean_limit and d.insulation_limit == hot_limit
    assert d.constraints[2] == pytest.approx((d.winding_temperature - mean_limit) / 100, abs=1e-12)
    assert d.constraints[3] == pytest.approx((d.hot_spot - hot_limit) / 100, abs=1e-12)
    assert dz.reevaluate(d, force=900.0).winding_limit == mean_limit


def test_optimiser_takes_a_cooling_with_stated_parameters():
    """A :class:`Cooling` reaches every evaluation: the ideal jacket reproduces the named cooling's front, a jacket
    with a contact gap gives hotter designs of the same vector."""
    from suspension.machine.thermal import Cooling

    named = dz.optimise("axial", "water", pop_size=8, generations=3, seed=5)
    ideal = dz.optimise("axial", Cooling("water"), pop_size=8, generations=3, seed=5)
    assert ideal.cooling == "water" and [d.x for d in ideal.designs] == [d.x for d in named.designs]
    x = named.designs[0].x
    gap = dz.evaluate("axial", Cooling("water", contact_gap=2e-5), x)
    assert gap.winding_temperature > named.designs[0].winding_temperature + 1.0
