"""The ``vehicle`` command: every full-car scenario with every controller (``python -m suspension vehicle
[--json] [--car FILE.toml]``).

Rows hold exactly :data:`~suspension.system.full_car_eval.ROW_FIELDS`: ``scenario`` (road | turn | brake |
bump), ``controller``, ``speed_kmh``, ``a_w_seat`` (ISO 2631-1 seat value, m/s²), ``heave_rms_mm``,
``pitch_rms_deg``, ``roll_rms_deg``, ``pitch_peak_deg``, ``roll_peak_deg``, ``tyre_load_rms_N``,
``travel_peak_mm`` and ``force_peak_N`` (each the worst corner), ``battery_power_W`` (mean over the four
corners, negative = returned) and ``within_limits``.

The car file
    A TOML file of top-level ``name = number`` pairs; each name is a field of
    :class:`suspension.vehicle.full_car.FullCar` (SI units), any left out keeps the default car's value::

        sprung_mass = 1400.0      # kg
        cg_height = 0.60          # m
        bar_front = 40000.0       # N·m/rad

    The names: ``sprung_mass``, ``unsprung_mass_front``, ``unsprung_mass_rear`` (kg), ``spring_front``,
    ``spring_rear``, ``tyre_stiffness`` (N/m), ``damping``, ``skyhook_gain`` (N·s/m), ``wheelbase``,
    ``track_front``, ``track_rear``, ``cg_to_front``, ``cg_height`` (m), ``pitch_inertia``, ``roll_inertia``
    (kg·m²), ``bar_front``, ``bar_rear`` (N·m/rad), ``roll_centre_front``, ``roll_centre_rear`` (m),
    ``anti_pitch`` (0–1), ``wheel_radius``, ``seat_x``, ``seat_y`` (m). An unknown name, a value that is not a
    number or one out of range raises a ``ValueError`` naming the key, before any computation.

"""

from __future__ import annotations

import json
import tomllib
from dataclasses import fields

from ..system.full_car_control import CONTROLLERS
from ..system.full_car_eval import ROW_FIELDS, SCENARIO_NAMES, scenario_row
from ..vehicle.full_car import DEFAULT_CAR, FullCar
from . import tables


def load_car(path: str) -> FullCar:
    """The :class:`FullCar` of a TOML file (see the module docstring); ``ValueError`` naming a bad key."""
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except OSError as err:
        raise ValueError(f"car file {path!r} cannot be read: {err.strerror}") from None
    except tomllib.TOMLDecodeError as err:
        raise ValueError(f"car file {path!r} is not valid TOML: {err}") from None
    return car_from_mapping(data)


def car_from_mapping(data: dict) -> FullCar:
    """A :class:`FullCar` from ``{name: number}``; unknown names and non-numbers raise naming the key."""
    known = {f.name for f in fields(FullCar)}
    changes = {}
    for key, value in data.items():
        if key not in known:
            raise ValueError(f"unknown car key {key!r}; known: {', '.join(sorted(known))}")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"car key {key!r} must be a number, got {value!r}")
        changes[key] = float(value)
    return DEFAULT_CAR.with_(**changes)


def rows(car: FullCar = DEFAULT_CAR, scenarios=SCENARIO_NAMES, controllers=CONTROLLERS) -> list[dict]:
    """:func:`~suspension.system.full_car_eval.scenario_row` for every scenario × controller."""
    return [scenario_row(s, c, car) for s in scenarios for c in controllers]


def value(table: list[dict], scenario: str, controller: str, field: str) -> float:
    """One field of the row of ``scenario`` × ``controller`` in rows of :func:`rows` (units as the field's name)."""
    found = [r[field] for r in table if r["scenario"] == scenario and r["controller"] == controller]
    if len(found) != 1:
        raise ValueError(f"scenario × controller must name one row, found {len(found)} for {scenario!r} × {controller!r}")
    return float(found[0])


def comfort_gain(table: list[dict], scenario: str, controller: str) -> float:
    """How much ``controller`` lowers the seat's ``a_w_seat`` against the passive car in ``scenario``, %."""
    return 100.0 * (1.0 - value(table, scenario, controller, "a_w_seat") / value(table, scenario, "passive", "a_w_seat"))


def format_table(table: list[dict], columns=ROW_FIELDS) -> str:
    """Rows as fixed-width text columns, numbers right-aligned (:func:`suspension.report.tables.format_table`)."""
    return tables.format_table(table, [tables.Column(c, fmt=str, align=">") for c in columns], rule="")


def add_arguments(parser) -> None:
    """The command's option besides ``--json``: ``--car FILE.toml`` (names as :class:`FullCar`'s fields)."""
    parser.add_argument("--car", dest="car_file", metavar="FILE.toml",
                        help="car parameters named as suspension.vehicle.full_car.FullCar's fields")


def main(as_json: bool = False, car_file: str | None = None) -> str:
    """The command's output: JSON rows, or a titled table."""
    car = DEFAULT_CAR if car_file is None else load_car(car_file)
    table = rows(car)
    if as_json:
        return json.dumps(table, indent=1, ensure_ascii=False)
    return ("Full car: scenarios × controllers (prototype actuator and IGBT drive at each corner; a_w_seat: "
            "ISO 2631-1 seat value, m/s²; battery power: four corners, negative = regenerated)\n" + format_table(table))
