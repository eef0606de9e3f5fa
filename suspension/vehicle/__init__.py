"""The vehicle side: quarter-car models (paper eqs 1-8), roads, exact responses, actuator requirements
(Tables II-IV), ISO 2631 comfort and ISO 8608 random-road ride metrics, tyre contact and sensed skyhook."""

from .comfort import boundary, exposure_time, mtvv, rms, vdv, weighted_rms_spectral, weighting_gain
from .contact import lift_off, simulate_unilateral
from .quarter_car import (
                          TABLE_I,
                          QuarterCar,
                          StateSpace,
                          force_law,
                          invariant_point,
                          modes,
                          state_space,
                          uncoupled_frequencies,
                          with_moving_mass,
)
from .requirements import (
                          ActuatorRequirements,
                          actuator_requirements,
                          alternative_readings,
                          design_envelope,
                          paper_run,
                          requirements_for,
                          steady_state_requirements,
                          window_identifiability,
)
from .response import Response, frequency_response, from_rest, respond, simulate, steady_state
from .ride import requirement_sweep, ride_metrics, table_iii_exposures
from .road import (
                          ISO8608_CLASSES,
                          RandomRoad,
                          Sine,
                          SumOfSines,
                          drum_road,
                          iso8608_psd,
                          iso8608_road,
                          table_ii_road,
                          table_iii_road,
)
from .road_statistics import coverage_speeds, peak_statistics
from .sensing import IDEAL, SkyhookSensing, sensed_ride_metrics, sensed_state_space

__all__ = [
    "TABLE_I", "QuarterCar", "StateSpace", "force_law", "invariant_point", "modes", "state_space",
    "uncoupled_frequencies", "with_moving_mass",
    "ISO8608_CLASSES", "RandomRoad", "Sine", "SumOfSines", "drum_road", "iso8608_psd", "iso8608_road",
    "table_ii_road", "table_iii_road",
    "Response", "frequency_response", "from_rest", "respond", "simulate", "steady_state",
    "ActuatorRequirements", "actuator_requirements", "alternative_readings", "design_envelope", "paper_run",
    "requirements_for", "steady_state_requirements", "window_identifiability",
    "boundary", "exposure_time", "mtvv", "rms", "vdv", "weighted_rms_spectral", "weighting_gain",
    "ride_metrics", "requirement_sweep", "table_iii_exposures",
    "lift_off", "simulate_unilateral", "coverage_speeds", "peak_statistics",
    "IDEAL", "SkyhookSensing", "sensed_ride_metrics", "sensed_state_space",
]
