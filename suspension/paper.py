"""The paper's published numbers, as data, for side-by-side comparison.

Martins, Esteves, Marques, Pina da Silva, "Permanent-Magnets Linear Actuators
Applicability in Automobile Active Suspensions", IEEE Trans. Veh. Technol.
55(1), 86–94, 2006. Units are those printed in the paper's tables.
"""

from __future__ import annotations

# quantity -> (unit as printed, scale from SI to that unit)
UNITS = {
    "max_stroke": ("mm", 1e3),
    "max_velocity": ("m/s", 1.0),
    "peak_force": ("N", 1.0),
    "rms_force": ("N", 1.0),
    "peak_power": ("W", 1.0),
    "rms_power": ("W", 1.0),
}

TABLE_II = {
    "max_stroke": 50.0,
    "max_velocity": 0.28,
    "peak_force": 450.0,
    "rms_force": 295.0,
    "peak_power": 65.0,
    "rms_power": 37.0,
}
"""Table II: 1.2 Hz, 1-in (25.4 mm) sine road."""

TABLE_III = {
    1: {"comfort_time_h": 4.0, "max_stroke": 32.0, "peak_force": 350.0, "rms_force": 186.0, "rms_power": 21.0},
    2: {"comfort_time_h": 1.0, "max_stroke": 80.0, "peak_force": 900.0, "rms_force": 451.0, "rms_power": 139.0},
    3: {"comfort_time_h": 1.0 / 60.0, "max_stroke": 160.0, "peak_force": 2000.0, "rms_force": 1041.0, "rms_power": 615.0},
}
"""Table III: 1.2 Hz + 9 Hz roads, reduced-comfort exposure time (h) and actuator figures."""

TABLE_IV = {
    "stroke_mm": 160.0,
    "steady_state_force_N": 1000.0,
    "peak_velocity_m_s": 1.2,
    "rms_power_W": 615.0,
    "max_diameter_mm": 150.0,
    "max_length_mm": 600.0,
}
"""Table IV: actuator design parameters."""

TEXT_RMS_FORCE_N = 1050.0
"""Section III quotes 1050 N RMS in steady state, where Table IV says 1000 N."""

TABLE_VI = {
    "diameter_mm": 110.0,
    "length_mm": 600.0,
    "stroke_mm": 180.0,
    "fixed_part_mass_kg": 19.0,
    "moving_part_mass_kg": 9.0,
    "poles": 7,
    "coils": 20,
    "phases": 2,
}
"""Table VI: the prototype."""
