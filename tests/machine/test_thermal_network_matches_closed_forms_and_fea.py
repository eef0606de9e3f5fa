"""Thermal network of the actuator: closed forms of the cylindrical shell, correlations against independent
textbook forms, energy balance, transients, and agreement with the axisymmetric heat-conduction FEA."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.special import j0, j1, y0, y1

from suspension.machine import thermal_materials as mat
from suspension.machine.sizing import COPPER_TEMPERATURE_COEFFICIENT, prototype
from suspension.machine.thermal import (
    COOLINGS,
    BatchGeometry,
    Cooling,
    ThermalGeometry,
    ThermalRunaway,
    assemble,
    copper_loss_at,
    geometry_from_design,
    iron_loss_bound,
    shell_resistances,
    steady_state,
    steady_state_many,
    time_constants,
    transient,
)
from suspension.machine.thermal_fea import compare, solve_conduction


def shell_exact(ri, ro, k, L, P, t_in=None, t_out=0.0):
    """Exact 1-D solution of -k (1/r)(r T')' = q in a shell (uniform q), T(ro) = t_out and T(ri) = t_in or adiabatic.

    Returns the volume-mean temperature and the heat leaving at the inner face.
    """
    q = P / (math.pi * (ro ** 2 - ri ** 2) * L)
    # T = -q r²/(4k) + C1 ln r + C2
    if t_in is None:
        C1 = q * ri ** 2 / (2 * k)            # T'(ri) = 0
    else:
        C1 = (t_in - t_out + q * (ri ** 2 - ro ** 2) / (4 * k)) / math.log(ri / ro)
    C2 = t_out + q * ro ** 2 / (4 * k) - C1 * math.log(ro)
    T = lambda r: -q * r ** 2 / (4 * k) + C1 * np.log(r) + C2  # noqa: E731
    x, w = np.polynomial.legendre.leggauss(40)
    r = 0.5 * (ro - ri) * x + 0.5 * (ro + ri)
    mean = float(np.sum(0.5 * (ro - ri) * w * T(r) * r) / (0.5 * (ro ** 2 - ri ** 2)))
    q_in = -k * 2 * math.pi * ri * L * (-q * ri / (2 * k) + C1 / ri)   # heat flowing inwards through ri
    return mean, q_in


@pytest.mark.parametrize("ri,ro", [(0.035, 0.049), (0.01, 0.05), (0.049, 0.055)])
def test_shell_t_equivalent_matches_closed_form(ri, ro):
    k, L, P = 1.3, 0.3, 250.0
    R1, R2, R3 = shell_resistances(ri, ro, k, L)
    # adiabatic inner face: the mean lies P (R3 + R1) above the outer face
    mean, _ = shell_exact(ri, ro, k, L, P)
    assert P * (R3 + R1) == pytest.approx(mean, rel=1e-9)
    # both faces held (inner 30 K above outer): solve the star network by hand
    mean2, q_in = shell_exact(ri, ro, k, L, P, t_in=30.0, t_out=0.0)
    # node j: (Tm - Tj)/R3 = (Tj - 30)/R2 + (Tj - 0)/R1 and Tm = Tj + P R3
    Tj = (P + 30.0 / R2) / (1 / R1 + 1 / R2)
    assert Tj + P * R3 == pytest.approx(mean2, rel=1e-9)
    assert (Tj - 30.0) / R2 == pytest.approx(-q_in, rel=1e-9, abs=1e-9)
    # no generation: the two halves add to the conduction resistance of a tube
    assert R1 + R2 == pytest.approx(math.log(ro / ri) / (2 * math.pi * k * L), rel=1e-12)


def test_solid_cylinder_mean_rise():
    R1, R2, R3 = shell_resistances(0.0, 0.03, 8.0, 0.2)
    assert R2 == math.inf
    assert R1 + R3 == pytest.approx(1 / (8 * math.pi * 8.0 * 0.2))   # mean rise P/(8πkL)


def test_winding_conductivity_bounds_and_limits():
    kc, kr = mat.COPPER.k, mat.RESIN.k
    for phi in (0.3, 0.5, 0.6, 0.7):
        k = mat.winding_conductivity(phi)
        # between the series (Reuss) and parallel (Voigt) bounds, and the dilute limit k_r (1 + 2φ)
        assert 1 / (phi / kc + (1 - phi) / kr) < k < phi * kc + (1 - phi) * kr
    assert mat.winding_conductivity(0.01) == pytest.approx(kr * (1 + 2 * 0.01), rel=1e-3)


def test_natural_convection_against_morgan_correlation():
    # horizontal cylinder: Morgan's power law (incropera2007 Table 9.1) for 1e4 < Ra < 1e7 is C = 0.48, n = 1/4
    D, Ts, Ta = 0.05, 80.0, 20.0
    h = mat.natural_convection(Ts, Ta, D, 0.5, "horizontal")
    f = mat.air(50.0)
    ra = mat.G * (Ts - Ta) * D ** 3 / (323.15 * f.nu * f.nu / f.pr)
    assert 1e4 < ra < 1e7
    h_morgan = 0.48 * ra ** 0.25 * f.k / D
    assert h == pytest.approx(h_morgan, rel=0.08)


def test_cross_flow_against_hilpert():
    # Hilpert (incropera2007 Table 7.2): 4000 < Re < 40000, C = 0.193, m = 0.618
    D, V = 0.11, 5.0
    f = mat.air(40.0)
    re = V * D / f.nu
    assert 4000 < re < 40000
    h_hilpert = 0.193 * re ** 0.618 * f.pr ** (1 / 3) * f.k / D
    assert mat.cross_flow(V, 40.0, D) == pytest.approx(h_hilpert, rel=0.15)


def test_gnielinski_against_dittus_boelter():
    w = mat.water(50.0)
    V, Dh = 1.5, 0.008
    re = V * Dh / w.nu
    h_db = 0.023 * re ** 0.8 * w.pr ** 0.4 * w.k / Dh
    assert mat.gnielinski(V, Dh, 50.0) == pytest.approx(h_db, rel=0.2)
    with pytest.raises(ValueError, match="Re"):
        mat.gnielinski(0.01, 0.001, 50.0)


def test_radiation_linearisation_is_exact_for_the_heat_flow():
    Ts, Ta, eps = 120.0, 30.0, 0.85
    h = mat.radiation(Ts, Ta, eps)
    assert h * (Ts - Ta) == pytest.approx(eps * mat.SIGMA * ((Ts + 273.15) ** 4 - (Ta + 273.15) ** 4), rel=1e-12)


@pytest.fixture(scope="module")
def proto_geometry():
    return geometry_from_design(prototype())


@pytest.mark.parametrize("cooling", COOLINGS)
def test_energy_balance_and_ordering(proto_geometry, cooling):
    s = steady_state(proto_geometry, cooling, copper_loss=200.0, ambient=40.0, loss_temperature=20.0, iron_loss=5.0)
    assert s.heat_to_side + s.heat_to_caps == pytest.approx(s.copper_loss + s.iron_loss, rel=1e-7)
    assert s.copper_loss == pytest.approx(copper_loss_at(200.0, s.winding, 20.0), rel=1e-12)
    T = s.temperatures
    sink = s.coefficients["sink"]
    # heat flows outwards: winding above armature above the surface above the sink; the loss-free mover
    # settles near the winding's inner face
    assert T["winding"] > T["armature"] > T["surface"] > sink
    assert T["hot spot"] > T["winding"]


def test_cooling_ranking(proto_geometry):
    w = {c: steady_state(proto_geometry, c, 200.0, 40.0).winding for c in COOLINGS}
    assert w["water"] < w["forced-air"] < w["natural"]


def test_copper_resistance_feedback(proto_geometry):
    s = steady_state(proto_geometry, "natural", 150.0, 40.0, loss_temperature=20.0)
    assert s.copper_loss > 150.0 * (1 + COPPER_TEMPERATURE_COEFFICIENT * 60)   # hot copper dissipates more


def _fixed_point_residual(geometry, state, cooling="natural"):
    """How far a steady state is from its own fixed point: the network solved once with the coefficients taken
    afresh at the state's own surface temperatures must return those temperatures (K)."""
    from suspension.machine.thermal import COOLING_PRESETS, solve_network, surface_coefficients, with_cooling

    g = with_cooling(geometry, COOLING_PRESETS[cooling])
    T = state.temperatures
    coeff = surface_coefficients(g, COOLING_PRESETS[cooling], T["surface"], T["end cap"], state.ambient)
    _, info, nodes, _ = solve_network(g, COOLING_PRESETS[cooling], 1.0, 20.0, state.ambient, state.iron_loss, coeff)
    loss_20 = state.copper_loss / (1 + COPPER_TEMPERATURE_COEFFICIENT * (T["winding"] - 20))
    _, info, nodes, _ = solve_network(g, COOLING_PRESETS[cooling], loss_20, 20.0, state.ambient, state.iron_loss,
                                      coeff)
    return max(abs(nodes[info["outer"]] - T["surface"]), abs(nodes[info["parts"]["end cap"]["mean"]] - T["end cap"]))


@pytest.mark.parametrize("loss", [300.0, 400.0, 500.0, 600.0])
def test_natural_convection_converges_to_its_fixed_point_at_high_loss(proto_geometry, loss):
    """The prototype with natural convection has a steady state at 300-600 W (at 20 °C): the runaway decision is
    taken on the fixed point, not on the first guess of the surface coefficients (ambient + 20 K), whose solution
    puts the winding above 700 °C at 400 W. The state found is a fixed point of the coefficients,
    its energy balances, and the winding gets hotter with the loss."""
    s = steady_state(proto_geometry, "natural", loss, 40.0, loss_temperature=20.0)
    assert _fixed_point_residual(proto_geometry, s) < 1e-3
    assert s.heat_to_side + s.heat_to_caps == pytest.approx(s.copper_loss, rel=1e-7)
    assert s.copper_loss == pytest.approx(copper_loss_at(loss, s.winding, 20.0), rel=1e-9)
    lower = steady_state(proto_geometry, "natural", loss - 50.0, 40.0, loss_temperature=20.0)
    assert s.winding > lower.winding + 10.0
    # an independent fixed-point computation of the review of chapter 6 (started at 250 °C): 187.6 °C at 300 W,
    # 238, 288 and 338 °C at 400, 500 and 600 W
    assert s.winding == pytest.approx({300.0: 187.6, 400.0: 238.0, 500.0: 288.0, 600.0: 338.0}[loss], abs=1.5)


def test_runaway_when_the_copper_loss_outgrows_the_best_possible_conduction(proto_geometry):
    """10 kW (at 20 °C) in the water-cooled prototype: the loss grows by α P = 39 W/K, more than the network can
    conduct from the winding even with ideal surfaces (coefficients of 1e7 W/(m² K) everywhere, so only the
    internal conduction is left): no temperature can balance it."""
    from suspension.machine.thermal import COOLING_PRESETS, solve_network, with_cooling

    water = COOLING_PRESETS["water"]
    g = with_cooling(proto_geometry, water)
    ideal = {"side": 1e7, "side_radiation": 0.0, "cap": 1e7, "cap_radiation": 0.0, "sink": 50.0}
    _, info, nodes, _ = solve_network(g, water, 0.0, 20.0, 40.0, 1.0, ideal)
    Gm = solve_network(g, water, 0.0, 20.0, 40.0, 0.0, ideal)[3]
    e = np.zeros(len(Gm))
    w = info["parts"]["winding"]["mean"]
    e[w] = 1.0
    best = 2 / np.linalg.solve(Gm, e)[w]                  # W/K from the winding (whole actuator, half model × 2)
    growth = 1e4 * COPPER_TEMPERATURE_COEFFICIENT
    assert growth > best
    with pytest.raises(ThermalRunaway, match="no steady state"):
        steady_state(proto_geometry, "water", 1e4, 40.0, loss_temperature=20.0)


@pytest.mark.parametrize("cooling", COOLINGS)
def test_network_agrees_with_fea(proto_geometry, cooling):
    s = steady_state(proto_geometry, cooling, 250.0, 40.0, loss_temperature=20.0, iron_loss=5.0)
    r = compare(proto_geometry, s, cooling, loss_temperature=20.0, h=0.004)
    assert abs(r["winding_rise_error"]) < 0.05
    assert abs(r["armature_rise_error"]) < 0.05
    # the fin estimate of the hot spot is within 5 % of the FEA's hot-spot rise
    sink = s.coefficients["sink"]
    ratio = (s.temperatures["hot spot"] - sink) / (r["fea_hot_spot"] - sink)
    assert 0.95 < ratio < 1.05


def test_fea_closed_form_of_a_radial_shell():
    """With adiabatic ends the FEA is a 1-D radial problem with temperature-dependent generation:
    T = A J0(βr) + B Y0(βr) - q0/q1 in the winding (β² = q1/k), resistances in series outside it."""
    g = ThermalGeometry(mover_radius=0.03, clearance=0.001, bore_radius=0.045, armature_radius=0.052,
                        active_length=0.4, mover_length=0.4, end_length=0.0)
    s = steady_state(g, Cooling("forced-air"), 300.0, 40.0)
    h_side = s.coefficients["side"] + s.coefficients["side_radiation"]
    s0 = type(s)(**{**s.__dict__, "coefficients": {**s.coefficients, "cap": 0.0, "cap_radiation": 0.0}})
    fea = solve_conduction(g, s0, "forced-air", loss_temperature=20.0, copper_loss=300.0, h=0.002)
    a = COPPER_TEMPERATURE_COEFFICIENT
    L, k = g.active_length, g.winding_conductivity
    vw = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2) * L
    qref = 300.0 / vw
    q0, q1 = qref * (1 - 20 * a), qref * a
    beta = math.sqrt(q1 / k)
    # outside the winding, per unit length: liner, armature, surface in series to the sink
    R = (math.log(g.bore_radius / g.winding_outer) / (2 * math.pi * g.liner_material.k)
         + math.log(g.armature_radius / g.bore_radius) / (2 * math.pi * g.lamination.k)
         + 1 / (h_side * 2 * math.pi * g.armature_radius))
    ri, ro = g.winding_inner, g.winding_outer
    # T'(ri) = 0; -k 2π ro T'(ro) = (T(ro) - sink)/R
    M = np.array([[-beta * j1(beta * ri), -beta * y1(beta * ri)],
                  [-k * 2 * math.pi * ro * (-beta * j1(beta * ro)) - j0(beta * ro) / R,
                   -k * 2 * math.pi * ro * (-beta * y1(beta * ro)) - y0(beta * ro) / R]])
    rhs = np.array([0.0, (-q0 / q1 - s.coefficients["sink"]) / R])
    A, B = np.linalg.solve(M, rhs)
    x, w = np.polynomial.legendre.leggauss(40)
    r = 0.5 * (ro - ri) * x + 0.5 * (ro + ri)
    T = A * j0(beta * r) + B * y0(beta * r) - q0 / q1
    exact_mean = np.sum(w * T * r) / np.sum(w * r)
    assert fea.winding == pytest.approx(exact_mean, abs=0.02)
    assert fea.hot_spot == pytest.approx(A * j0(beta * ri) + B * y0(beta * ri) - q0 / q1, abs=0.05)


def test_transient_limits(proto_geometry):
    P = 250.0
    st = steady_state(proto_geometry, "forced-air", P, 40.0)
    t = np.concatenate([[0.0, 1.0, 2.0], np.geomspace(10, 2e5, 60)])
    tr = transient(proto_geometry, "forced-air", t, P, 40.0)
    # very late: the steady state
    assert tr.temperatures["winding"][-1] == pytest.approx(st.winding, abs=0.05)
    # very early all the loss goes into the winding's heat capacity
    g = proto_geometry
    c_w = mat.winding_volumetric_heat(g.fill_factor) * math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2) * g.active_length
    slope = (tr.temperatures["winding"][1] - 40.0) / 1.0
    assert slope == pytest.approx(copper_loss_at(P, 40.0, 20.0) / c_w, rel=0.02)
    tau = time_constants(proto_geometry, "forced-air", P, 40.0)
    assert np.all(tau > 0)
    # the slowest constant lies between the winding-only and the whole-machine time constants
    G_total = st.copper_loss / (st.winding - 40.0)
    assert c_w / G_total < tau[0] < 3e5


def test_iron_loss_bound_scales():
    assert iron_loss_bound(5.0, 1.0, 0.05, 1.5) == pytest.approx(5.0 * 2.5 * 10 / 50)
    assert iron_loss_bound(5.0, 0.0, 0.05) == 0.0


@pytest.mark.parametrize("kw", [dict(copper_loss=-1.0), dict(copper_loss=float("nan")), dict(ambient=500.0),
                                dict(cooling="oil"), dict(iron_loss=-2.0)])
def test_bad_input(proto_geometry, kw):
    args = dict(geometry=proto_geometry, cooling="natural", copper_loss=100.0, ambient=40.0)
    args.update(kw)
    with pytest.raises(ValueError):
        steady_state(**args)


def test_bad_geometry_and_cooling():
    with pytest.raises(ValueError, match="radii"):
        ThermalGeometry(mover_radius=0.05, clearance=0.001, bore_radius=0.04, armature_radius=0.06,
                        active_length=0.4, mover_length=0.3)
    with pytest.raises(ValueError, match="fill_factor"):
        ThermalGeometry(mover_radius=0.03, clearance=0.001, bore_radius=0.045, armature_radius=0.06,
                        active_length=0.4, mover_length=0.3, fill_factor=1.2)
    with pytest.raises(ValueError, match="coverage"):
        Cooling("water", coverage=0.0)
    with pytest.raises(ValueError, match="limit"):
        transient(geometry_from_design(prototype()), "natural", np.linspace(0, 1, 30000), 10.0)


# ------------------------------------------------------------------ the one builder over N designs

def _three_geometries():
    base = geometry_from_design(prototype())
    return [base, replace(base, mover_radius=0.9 * base.mover_radius, active_length=1.1 * base.active_length),
            replace(base, armature_radius=1.05 * base.armature_radius, mover_length=0.8 * base.mover_length)]


def test_network_of_n_designs_stacks_the_networks_of_one():
    """``assemble`` over three designs gives, design by design, the matrices and capacities it gives each design
    alone (the per-design path is its case N = 1), and the stacked networks conduct and store what each part does
    by hand: no internal leak (rows sum to zero) and the heat capacities of the parts."""
    gs = _three_geometries()
    many = assemble(BatchGeometry.of(gs))
    G = many.conductance()
    for k, g in enumerate(gs):
        one = assemble(BatchGeometry.of([g]))
        assert one.names == many.names
        np.testing.assert_allclose(G[k], one.conductance()[0], rtol=1e-13, atol=1e-12)
        np.testing.assert_allclose(many.capacity[k], one.capacity[0], rtol=1e-13)
        np.testing.assert_allclose(G[k].sum(axis=1), 0.0, atol=1e-9 * np.abs(G[k]).max())
        ro, hl = g.outer_radius, g.active_length / 2
        winding = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2) * hl * mat.winding_volumetric_heat(g.fill_factor)
        armature = math.pi * (g.armature_radius ** 2 - g.bore_radius ** 2) * hl * g.lamination.volumetric_heat
        mover = math.pi * g.mover_radius ** 2 * g.mover_length / 2 * g.mover_heat
        cap = math.pi * ro ** 2 * g.end_length * g.cap.volumetric_heat
        assert many.capacity[k].sum() == pytest.approx(winding + armature + mover + cap, rel=1e-12)
        assert many.side_area[k] == pytest.approx(2 * math.pi * ro * hl, rel=1e-15)


def test_batched_steady_state_equals_the_per_design_one_over_mixed_designs():
    gs = _three_geometries()
    st = steady_state_many(BatchGeometry.of(gs), "forced-air", [150.0, 200.0, 250.0], 40.0, 20.0, [2.0, 3.0, 4.0])
    for k, g in enumerate(gs):
        ref = steady_state(g, "forced-air", 150.0 + 50.0 * k, 40.0, 20.0, 2.0 + k)
        assert st.winding[k] == pytest.approx(ref.winding, rel=1e-9)
        assert st.hot_spot[k] == pytest.approx(ref.temperatures["hot spot"], rel=1e-9)
        assert st.magnet[k] == pytest.approx(ref.magnet, rel=1e-9)


def test_network_without_end_caps_balances_its_energy():
    """With no end caps the winding's, armature's and housing's end faces exchange with the air themselves."""
    g = ThermalGeometry(mover_radius=0.02, clearance=0.001, bore_radius=0.035, armature_radius=0.05,
                        active_length=0.2, mover_length=0.15, end_length=0.0, rod_radius=0.005)
    net = assemble(BatchGeometry.of([g]))
    assert net.cap is None and len(net.cap_faces) == 2
    s = steady_state(g, "natural", 80.0, 40.0, iron_loss=2.0)
    assert s.heat_to_caps > 0
    assert s.heat_to_side + s.heat_to_caps == pytest.approx(s.copper_loss + s.iron_loss, rel=1e-9)


def test_batch_geometry_checks():
    g = geometry_from_design(prototype())
    with pytest.raises(ValueError, match="end_length"):
        BatchGeometry.of([g, replace(g, end_length=0.01)])
    with pytest.raises(ValueError, match="solid mover"):
        BatchGeometry.of([g, replace(g, rod_radius=0.002)])
