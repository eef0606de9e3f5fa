"""The ``vehicle`` command's rows and car file, and the whole-car chapter's views."""

from __future__ import annotations

import json

import matplotlib
import pytest

matplotlib.use("Agg")

from suspension.report import full_car as rv
from suspension.system.full_car_control import CONTROLLERS
from suspension.system.full_car_eval import ROW_FIELDS, SCENARIO_NAMES, scenario_row
from suspension.views.full_car_plots import plot_comparison, render_scenario

ISSUE_FIELDS = ("scenario", "controller", "speed_kmh", "a_w_seat", "heave_rms_mm", "pitch_rms_deg", "roll_rms_deg",
                "pitch_peak_deg", "roll_peak_deg", "tyre_load_rms_N", "travel_peak_mm", "force_peak_N",
                "battery_power_W", "within_limits")


def test_json_rows_cover_every_scenario_and_controller_with_exactly_the_issue_fields():
    rows = json.loads(rv.main(as_json=True))
    assert [tuple(r) for r in rows] == [ISSUE_FIELDS] * len(rows) and ROW_FIELDS == ISSUE_FIELDS
    assert {(r["scenario"], r["controller"]) for r in rows} == {(s, c) for s in SCENARIO_NAMES for c in CONTROLLERS}
    for r in rows:
        assert r["a_w_seat"] > 0 and r["force_peak_N"] >= 0 and isinstance(r["within_limits"], bool)


def test_compensation_reduces_roll_in_the_turn_and_pitch_under_braking():
    turn = {c: scenario_row("turn", c) for c in ("passive", "modal+ff")}
    brake = {c: scenario_row("brake", c) for c in ("passive", "modal+ff")}
    assert turn["modal+ff"]["roll_peak_deg"] < 0.1 * turn["passive"]["roll_peak_deg"]
    assert brake["modal+ff"]["pitch_peak_deg"] < 0.1 * brake["passive"]["pitch_peak_deg"]
    # holding the body level costs copper: far more battery power than the passive car's
    assert turn["modal+ff"]["battery_power_W"] > 100 * abs(turn["passive"]["battery_power_W"])


def test_car_file_sets_parameters_and_bad_keys_are_named(tmp_path):
    good = tmp_path / "car.toml"
    good.write_text("sprung_mass = 1400.0\ncg_height = 0.6\n")
    car = rv.load_car(str(good))
    assert car.sprung_mass == 1400.0 and car.cg_height == 0.6
    for text, key in (("masse = 1.0\n", "masse"), ('cg_height = "high"\n', "cg_height"), ("anti_pitch = 2.0\n", "anti_pitch")):
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(ValueError, match=key):
            rv.main(car_file=str(bad))
    with pytest.raises(ValueError, match="cannot be read"):
        rv.load_car(str(tmp_path / "missing.toml"))


def test_text_table_has_a_header_and_one_line_per_row():
    rows = [scenario_row("brake", c) for c in ("passive", "skyhook")]
    lines = rv.format_table(rows).splitlines()
    assert lines[0].split() == list(ROW_FIELDS) and len(lines) == 3


def test_scenario_view_names_every_curve_and_shows_the_numbers():
    fig, html = render_scenario("turn", "modal+ff")
    for ax in fig.axes:
        labels = [line.get_label() for line in ax.get_lines()]
        assert labels and all(not lab.startswith("_") for lab in labels)
        assert len(ax.get_legend().get_texts()) == len(labels)
    assert "passive" in html and "battery" in html
    ax = plot_comparison([scenario_row("brake", c) for c in ("passive", "skyhook")])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["passive", "skyhook"]


def test_a_saturating_road_is_integrated_in_time_with_the_forces_clipped():
    """Class D at 130 km/h asks the skyhook drives for more than their bus voltage: the road scenario switches
    to time integration, reports the clipping and leaves the limits."""
    from suspension.system.full_car_eval import evaluate

    m = evaluate("road", "skyhook", road_class="D", speed_kmh=130.0)
    assert m["method"] == "time integration" and 0 < m["clipped"] < 1 and not m["within_limits"]
    assert "voltage" in m["limits"]


def test_comfort_gain_is_the_relative_drop_of_the_seat_value_against_passive():
    table = [{"scenario": "road", "controller": "passive", "a_w_seat": 0.8},
             {"scenario": "road", "controller": "skyhook", "a_w_seat": 0.6}]
    assert rv.comfort_gain(table, "road", "skyhook") == pytest.approx(25.0)
    assert rv.comfort_gain(table, "road", "passive") == 0.0
    with pytest.raises(ValueError, match="scenario × controller"):
        rv.value(table, "turn", "skyhook", "a_w_seat")
