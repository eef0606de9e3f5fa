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
"""Table II — 1.2 Hz, 1-in (25.4 mm) sine road."""

TABLE_III = {
    1: {"comfort_time_h": 4.0, "max_stroke": 32.0, "peak_force": 350.0, "rms_force": 186.0, "rms_power": 21.0},
    2: {"comfort_time_h": 1.0, "max_stroke": 80.0, "peak_force": 900.0, "rms_force": 451.0, "rms_power": 139.0},
    3: {"comfort_time_h": 1.0 / 60.0, "max_stroke": 160.0, "peak_force": 2000.0, "rms_force": 1041.0, "rms_power": 615.0},
}
"""Table III — 1.2 Hz + 9 Hz roads, reduced-comfort exposure time (h) and actuator figures."""

TABLE_IV = {
    "stroke_mm": 160.0,
    "steady_state_force_N": 1000.0,
    "peak_velocity_m_s": 1.2,
    "rms_power_W": 615.0,
    "max_diameter_mm": 150.0,
    "max_length_mm": 600.0,
}
"""Table IV — actuator design parameters."""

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
"""Table VI — the prototype."""

TABLE_V = {
    "radial": {"diameter": 100.0, "air_gap": 11.0, "flux_density_pole": 0.47, "flux_density_armature": 0.29,
               "one_pole_flux": 3.04, "fixed_mass_per_coil": 0.95, "moving_mass_per_pole": 0.9,
               "ampere_turns": 1025.0, "force_per_pole": 88.0},
    "axial": {"diameter": 100.0, "air_gap": 13.0, "flux_density_pole": 0.68, "flux_density_armature": 0.41,
              "one_pole_flux": 4.15, "fixed_mass_per_coil": 0.85, "moving_mass_per_pole": 1.25,
              "ampere_turns": 1226.0, "force_per_pole": 148.0},
}
"""Table V (finite-element analysis, 100 mm actuator) — mm, T, mWb, kg, A·turns, N."""

EQ25 = {"supply_voltage": 50.0, "band": 0.5, "inductance": 5e-3, "switching_frequency": 5000.0}
"""Section IV-A — U = 50 V, Δi = 0.5 A, L = 5 mH give at most 5 kHz."""

EXPERIMENT = {"drum_frequency": 3.28, "drum_amplitude": 8e-3, "equivalent_damping": 1350.0}
"""Section V — the drum input (Hz, m) and the generator-mode damping (N·s/m)."""
