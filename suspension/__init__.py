"""Electromagnetic active suspensions: models, sizing and control code of the handbook.

Reproduces and extends Martins, Esteves, Marques, Pina da Silva, "Permanent-Magnets
Linear Actuators Applicability in Automobile Active Suspensions", IEEE Trans. Veh.
Technol. 55(1), 2006. All quantities are SI unless a name says otherwise.
"""

from .vehicle.quarter_car import TABLE_I, QuarterCar, StateSpace, modes, state_space, uncoupled_frequencies
from .vehicle.requirements import ActuatorRequirements, actuator_requirements, paper_run, requirements_for
from .vehicle.response import Response, frequency_response, from_rest, respond, simulate, steady_state
from .vehicle.road import Sine, SumOfSines, table_ii_road, table_iii_road

__all__ = [
    "TABLE_I", "QuarterCar", "StateSpace", "modes", "state_space", "uncoupled_frequencies",
    "Response", "frequency_response", "from_rest", "respond", "simulate", "steady_state",
    "Sine", "SumOfSines", "table_ii_road", "table_iii_road",
    "ActuatorRequirements", "actuator_requirements", "paper_run", "requirements_for",
]
__version__ = "0.1.0"
