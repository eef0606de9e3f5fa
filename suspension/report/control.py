"""The control chapter's report: one row per controller, ISO 8608 road class and speed (mm, N, W, km/h as
the field names say), as a table or JSON (``python -m suspension control [--json]``).

Every number is computed by :func:`suspension.system.control.evaluate` (exact phasors over the road's lines,
the drive's energy bill of :mod:`suspension.system.control_energy`).
"""

from __future__ import annotations

import json

from .._validate import choice, positive
from ..system.control import CONTROLLERS, controller, default_drive, evaluate
from ..system.control_energy import Drive
from ..vehicle.quarter_car import TABLE_I, QuarterCar
from ..vehicle.road import ISO8608_CLASSES, iso8608_road

CLASSES = ("A", "B", "C", "D")
SPEEDS_KMH = (30, 50, 72, 90, 110, 130)

ROW_FIELDS = ("controller", "road", "speed_kmh", "a_w", "travel_rms_mm", "tyre_load_rms_N", "force_rms_N",
              "force_peak_N", "electrical_power_W", "within_limits")


def row(name: str, road_class: str, speed_kmh: float, params: QuarterCar = TABLE_I, drive: Drive | None = None,
        count: int = 400, seed: int = 8608, **options) -> dict:
    """One report row (:data:`ROW_FIELDS`) for controller ``name`` on ISO 8608 class ``road_class`` at
    ``speed_kmh`` (km/h); extra keys give the power breakdown (W) and the violated limits."""
    choice("road_class", road_class, ISO8608_CLASSES)
    v = positive("speed_kmh", speed_kmh)
    if v > 300:
        raise ValueError(f"speed_kmh must be at most 300 km/h, got {speed_kmh!r}")
    drive = default_drive() if drive is None else drive
    road = iso8608_road(road_class, v / 3.6, count=count, seed=seed)
    m = evaluate(controller(name, params, drive, **options), road, params, drive)
    p = m["power"]
    return {"controller": name, "road": road_class, "speed_kmh": float(v), "a_w": round(m["a_w"], 4),
            "travel_rms_mm": round(1e3 * m["travel_rms"], 3), "tyre_load_rms_N": round(m["tyre_load_rms"], 2),
            "force_rms_N": round(m["force_rms"], 2), "force_peak_N": round(m["force_peak"], 2),
            "electrical_power_W": round(p["battery"], 3), "within_limits": bool(m["within_limits"]),
            "stroke_mm": round(1e3 * m["stroke"], 2), "mechanical_power_W": round(p["mechanical"], 3),
            "copper_loss_W": round(p["copper"], 3), "converter_loss_W": round(p["conduction"] + p["switching"], 3),
            "limits": m["limits"]}


def table_rows(controllers=CONTROLLERS, classes=CLASSES, speeds_kmh=SPEEDS_KMH, params: QuarterCar = TABLE_I,
               drive: Drive | None = None) -> list[dict]:
    """:func:`row` for every controller × road class × speed (at most 2000 rows)."""
    controllers, classes, speeds_kmh = tuple(controllers), tuple(classes), tuple(speeds_kmh)
    n = len(controllers) * len(classes) * len(speeds_kmh)
    if not 1 <= n <= 2000:
        raise ValueError(f"the table must hold 1 to 2000 rows, got {n}")
    return [row(c, k, v, params, drive) for k in classes for v in speeds_kmh for c in controllers]


def frame(rows: list[dict], fields=ROW_FIELDS):
    """Rows as a pandas DataFrame with the given columns."""
    import pandas as pd

    return pd.DataFrame(rows)[list(fields)]


def main(as_json: bool = False) -> str:
    """The ``control`` command: every controller on classes A–D at 30–130 km/h (prototype drive, IGBT)."""
    rows = table_rows()
    if as_json:
        return json.dumps([{k: r[k] for k in ROW_FIELDS} for r in rows], indent=1, ensure_ascii=False)
    df = frame(rows)
    return ("Controllers on ISO 8608 roads, Table I quarter car, prototype actuator and IGBT drive "
            "(a_w: ISO 2631-1 W_k, m/s²; electrical power: mean from the battery, negative = regenerated)\n"
            + df.to_string(index=False))


def comparison(road_class: str = "C", speed_kmh: float = 72.0, drive: Drive | None = None):
    """Every controller on one road, as a DataFrame indexed by controller: the report fields, the stroke
    and the power breakdown (W), and ``a_w`` and the electrical power relative to the passive car."""
    import pandas as pd

    rows = [row(c, road_class, speed_kmh, drive=drive) for c in CONTROLLERS]
    df = pd.DataFrame(rows).set_index("controller")
    df["a_w vs passive (%)"] = 100 * (df["a_w"] / df.loc["passive", "a_w"] - 1)
    return df
