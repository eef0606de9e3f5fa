"""Refinement to the constraint boundary and FEA correction (:mod:`suspension.machine.design.refine`).

Specifications: with an FEA that reads a fixed fraction of the analytical force, the correction converges to the
inverse of that fraction and the final design is on its constraint boundary at that correction (heavier than the
uncorrected one, since each newton then needs more ampere-turns); with a demagnetisation margin that falls as the
magnets warm, the refinement caps the magnet temperature where that margin crosses zero and keeps the design whose
margin is non-negative and within the band, heavier than the uncapped one; a margin that never binds leaves the
design as it is; bad input is refused before any work.
"""

from __future__ import annotations

import pytest

from suspension.machine import design as dz
from suspension.machine.design import refine as rf

SHORT = 0.95
"""The stand-in FEA's force as a fraction of the analytical force at the same ampere-turns."""


def _short_fea(d: dz.Design) -> float:
    """Force (N) of a field SHORT times the analytical one: ``SHORT · n · N I · F'/(N I)`` without the correction."""
    return SHORT * d.poles * d.ampere_turns * d.force_per_ampere_turn * d.force_scale


def test_correction_converges_to_the_fea_ratio_on_the_boundary(monkeypatch):
    monkeypatch.setattr(rf, "fea_force", _short_fea)
    r = rf.refine_cooling("water", topologies=("axial",), n=512, demag=False)
    assert r.design.force_scale == pytest.approx(1 / SHORT, rel=1e-9)
    assert abs(r.design.fea_force / 1000.0 - 1) <= dz.FORCE_TOLERANCE
    assert len(r.rounds) == 2 and r.rounds[0].fea_force == pytest.approx(SHORT * 1000.0, rel=1e-9)
    assert r.design.feasible and -1e-3 <= r.margin <= 0
    assert r.design.total_mass > r.rounds[0].total_mass
    assert r.design.corrected and r.design.fea_ratio == pytest.approx(1.0, abs=dz.FORCE_TOLERANCE)


SLOPE = 8.0
"""kA/m per K: the stand-in demagnetisation margin's rise as the magnets cool (the knee's slope, about)."""


def _uncapped():
    return rf.refine_cooling("water", topologies=("axial",), n=512, demag=False)


@pytest.fixture(scope="module")
def uncapped():
    mp = pytest.MonkeyPatch()
    mp.setattr(rf, "fea_force", _short_fea)
    try:
        yield _uncapped()
    finally:
        mp.undo()


def test_demagnetisation_limit_caps_the_magnet_temperature_where_the_margin_crosses_zero(monkeypatch, uncapped):
    t_knee = uncapped.design.magnet_temperature - 15.0
    monkeypatch.setattr(rf, "fea_force", _short_fea)
    monkeypatch.setattr(rf, "demag_margin", lambda d: SLOPE * (t_knee - d.magnet_temperature))
    r = rf.refine_cooling("water", topologies=("axial",), n=512)
    d = r.design
    assert 0 <= d.demag_margin <= rf.DEMAG_BAND
    assert d.magnet_temperature <= t_knee and r.magnet_cap is not None and r.magnet_cap <= t_knee + 1e-9
    assert d.feasible and abs(d.fea_force / 1000.0 - 1) <= dz.FORCE_TOLERANCE
    assert d.total_mass > uncapped.design.total_mass
    assert r.demag_steps and r.demag_steps[0]["demag_margin"] < 0


def test_a_margin_that_never_binds_leaves_the_design_uncapped(monkeypatch, uncapped):
    monkeypatch.setattr(rf, "fea_force", _short_fea)
    monkeypatch.setattr(rf, "demag_margin", lambda d: 100.0)
    r = rf.refine_cooling("water", topologies=("axial",), n=512)
    assert r.magnet_cap is None and not r.demag_steps
    assert r.design.total_mass == pytest.approx(uncapped.design.total_mass, rel=1e-12)
    assert r.design.demag_margin == 100.0


@pytest.mark.parametrize("kw, name", [({"cooling": "oil"}, "cooling"), ({"topologies": ("linear",)}, "topologies"),
                                      ({"tolerance": 0.0}, "tolerance"), ({"max_rounds": 0}, "max_rounds")])
def test_bad_input(kw, name):
    args = {"cooling": "water", **kw}
    with pytest.raises(ValueError, match=name):
        rf.refine_cooling(**args)
