"""The design table of ``python -m suspension design``: its fields, its rows and what they must satisfy."""

import json

from suspension.machine import design_topology as dt
from suspension.report import design


def test_design_rows_have_exactly_the_stated_fields_and_order_the_coolings_by_mass():
    rows = json.loads(design.main(as_json=True))
    assert [r["cooling"] for r in rows] == ["natural", "forced-air", "water", "prototype"]
    for r in rows:
        assert tuple(r) == design.ROW_FIELDS
        assert r["topology"] in dt.TOPOLOGIES
        assert r["outer_diameter_mm"] <= 150.0 + 1e-9 or r["cooling"] == "prototype"
        assert r["winding_temperature_C"] <= r["insulation_limit_C"]
    masses = {r["cooling"]: r["total_mass_kg"] for r in rows}
    assert masses["water"] < masses["forced-air"] < masses["natural"]
