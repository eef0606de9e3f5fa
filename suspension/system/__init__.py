"""The system layer: what composes the domains below it (vehicle, machine, drive) into a working corner:
the control laws and their evaluation on random roads, the energy bill of the drive, the closed loop of
paper Fig. 5 (LVDT → hysteresis H-bridges → actuator → quarter car) and the actuator's thermal duty.
It sits above vehicle, machine, drive and rig and below report and views, and imports only downward.
Import the modules directly, e.g. ``from suspension.system import control``."""
