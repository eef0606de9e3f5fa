"""Tables of the closed loop of paper Fig. 5 (chapter 3): the drive against the ideal actuator, and the
drive's energy on the paper's roads, roads in columns and readable rows with their units."""

from __future__ import annotations

import pandas as pd

from ..system.loop_energy import drive_energy

LABELS = {
    "rms_force_drive_N": "RMS force, drive (N)", "rms_force_ideal_N": "RMS force, ideal (N)",
    "force_tracking_rms_N": "force error, RMS (N)", "force_tracking_max_N": "force error, largest (N)",
    "rms_body_acc_drive": "RMS body acceleration, drive (m/s²)", "rms_body_acc_ideal": "RMS body acceleration, ideal (m/s²)",
    "stroke_drive_mm": "stroke, drive (mm)", "stroke_ideal_mm": "stroke, ideal (mm)",
    "max_device_frequency_Hz": "largest device frequency (Hz)",
    "battery_net_J": "DC side, net (J)", "battery_drawn_J": "DC side, drawn per interval (J)",
    "battery_regenerated_J": "DC side, returned per interval (J)", "copper_loss_J": "copper loss (J)",
    "mechanical_J": "mechanical, into the mover (J)", "battery_cell_drawn_J": "battery drawn (J)",
    "battery_cell_regenerated_J": "battery charged (J)", "battery_cell_net_J": "battery net (J)",
}


def comparison_frame(comparisons: dict[str, dict[str, float]]) -> pd.DataFrame:
    """:func:`suspension.system.closed_loop.compare_on_roads`' result as a table: roads in columns, readable rows."""
    return pd.DataFrame(comparisons).rename(index=LABELS)


def energy_frame(roads: dict, duration: float = 1.5, **kw) -> pd.DataFrame:
    """:func:`suspension.system.loop_energy.drive_energy` on each road: roads in columns."""
    return pd.DataFrame({name: drive_energy(rd, duration, **kw) for name, rd in roads.items()})
