"""The drive: the two-phase actuator as an electrical load, the IGBT H-bridges with hysteresis current
control (paper eqs 24-27, Fig. 14), the semiconductors' losses, the DC link, the voltage budget and the current-loop bandwidth."""

from .budget import (
                        current_bandwidth_hz,
                        current_loop_bandwidth_rad_s,
                        ripple_body_acceleration,
                        ripple_force_amplitude,
                        voltage_budget,
)
from .converter import (
                        DriveResult,
                        HysteresisBridge,
                        TwoPhaseActuator,
                        max_switching_frequency,
                        simulate_drive,
                        simulate_fixed_step,
                        switching_frequency,
)
from .losses import DEVICES, Device, bridge_loss, conduction_loss, switching_loss, voltage_drop

__all__ = [
    "DriveResult", "HysteresisBridge", "TwoPhaseActuator", "max_switching_frequency",
    "simulate_drive", "simulate_fixed_step", "switching_frequency",
    "DEVICES", "Device", "bridge_loss", "conduction_loss", "switching_loss", "voltage_drop",
    "current_bandwidth_hz", "current_loop_bandwidth_rad_s", "ripple_body_acceleration", "ripple_force_amplitude",
    "voltage_budget",
]
