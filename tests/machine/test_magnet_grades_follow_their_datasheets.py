"""Magnet catalogue, temperature dependence and working points."""


import numpy as np
import pytest

from suspension.machine.magnets import (
    MU0,
    SQUARENESS,
    catalogue,
    grade,
    intrinsic_polarization,
    knee_width,
    max_safe_temperature,
    working_point,
)


def test_catalogue_covers_the_families():
    cat = catalogue()
    for name in ["N35", "N42", "N52", "N42H", "N42SH", "N38UH", "N35EH", "NdFeB-bonded", "SmCo5", "Sm2Co17", "Y30"]:
        assert name in cat
    for g in cat.values():
        assert 0.3 < g.remanence < 1.5 and g.coercivity_j >= g.coercivity_b * 0.95 and g.source


def test_unknown_grade_lists_known_ones():
    with pytest.raises(ValueError, match="unknown magnet grade 'N99'.*N35"):
        grade("N99")


def test_temperature_coefficients():
    g = grade("N42")
    assert g.remanence_at(120) == pytest.approx(g.remanence * (1 + g.alpha_br * 100))
    assert g.coercivity_j_at(120) < g.coercivity_j
    ferrite = grade("Y30")
    assert ferrite.coercivity_j_at(-20) < ferrite.coercivity_j  # ferrite is weaker when cold
    with pytest.raises(ValueError, match="temperature"):
        g.remanence_at(float("nan"))
    with pytest.raises(ValueError, match="absolute zero"):
        g.remanence_at(-300)
    with pytest.raises(ValueError, match="temperature must be within"):
        g.remanence_at(900)  # the linear coefficient would give a negative remanence


def test_working_point_closed_form():
    g = grade("N42")
    pc = 2.0
    wp = working_point(g, pc)
    # intersection of B = Br + mu0 mu_r H with B = -mu0 pc H
    H = -g.remanence / (MU0 * (g.recoil_permeability + pc))
    assert wp.field == pytest.approx(H)
    assert wp.flux_density == pytest.approx(-MU0 * pc * H)
    assert wp.safe


def test_demagnetization_with_heat_and_current():
    assert working_point("N35", 1.2, 20, 3e5).safe
    assert not working_point("N35", 1.2, 120, 3e5).safe
    assert working_point("N35SH", 1.2, 120, 3e5).safe
    t = max_safe_temperature("N35", 1.2, 3e5)
    assert 20 < t < 120
    assert working_point("N35", 1.2, t - 0.1, 3e5).safe and not working_point("N35", 1.2, t + 0.1, 3e5).safe


def test_intrinsic_curve_passes_through_the_datasheet_points():
    for name, T in (("N35", 20.0), ("N35", 80.0), ("N42SH", 120.0), ("SmCo5", 200.0)):
        g = grade(name)
        jr, hcj = g.remanence_at(T), g.coercivity_j_at(T)
        hk = -SQUARENESS * hcj
        J = intrinsic_polarization(g, np.array([0.0, hk, -hcj]), T)
        assert J[0] == pytest.approx(jr, rel=1e-6)
        assert J[1] == pytest.approx(0.9 * jr, rel=1e-9)   # the knee: J fell to 0.9 J_r
        assert abs(J[2]) < 1e-9                              # J = 0 at H_cJ
        H = np.linspace(-3 * hcj, 0, 2000)                   # B(H) strictly increasing: the solver can invert it
        assert np.all(np.diff(MU0 * H + intrinsic_polarization(g, H, T)) > 0)
        assert knee_width(g, T) > 0


def test_catalogue_sources_and_ferrite_values():
    y30, y35 = grade("Y30"), grade("Y35")
    assert "SJ/T 10410" in y30.source and "IEC" not in y30.source
    assert 190e3 <= y30.coercivity_b <= 210e3 and 199e3 <= y30.coercivity_j <= 220e3
    assert 175e3 <= y35.coercivity_b <= 195e3 and 180e3 <= y35.coercivity_j <= 200e3
    assert grade("N35").beta_hcj == pytest.approx(-0.0075)
    assert len({g.source for g in catalogue().values()}) >= 5


def test_working_point_rejects_non_grades():
    with pytest.raises(ValueError, match="unknown magnet grade"):
        working_point(42, 1.0)


@pytest.mark.parametrize("kw, name", [(dict(permeance_coefficient=0), "permeance_coefficient"),
                                      (dict(permeance_coefficient=1, opposing_field=-1), "opposing_field")])
def test_working_point_bad_input(kw, name):
    with pytest.raises(ValueError, match=name):
        working_point("N35", **kw)
