"""The laboratory rig of paper section V: the drum road's spectrum, the actuator as a generator into
load resistors, the simulated drum test and reading or writing measured CSV data."""

from .spectrum import Peak, amplitude_spectrum, spectral_peaks
from .workbench import (
                        RigResult,
                        drum_comparison,
                        generator_damping,
                        lab_winding_resistance,
                        load_for_damping,
                        nearest_preferred,
                        read_measurement,
                        simulate_rig,
                        write_measurement,
)

__all__ = [
    "Peak", "amplitude_spectrum", "spectral_peaks",
    "RigResult", "drum_comparison", "generator_damping", "lab_winding_resistance", "load_for_damping",
    "nearest_preferred", "read_measurement", "simulate_rig", "write_measurement",
]
