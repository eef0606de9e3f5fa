"""Continuous rating: the largest RMS force a design's geometry carries with its cooling (N, °C).

:func:`continuous_rating` finds the force at which the first thermal limit of the network is reached;
:func:`fea_thermal_rating` checks that rating with the axisymmetric heat-conduction FEA
(:mod:`suspension.machine.thermal_fea`) and re-rates the design with the FEA's magnet and hot-spot temperatures
where they bind; :func:`prototype_rated` is the prototype at its rating, FEA-corrected in force.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from scipy.optimize import brentq

from ..._validate import positive
from ..thermal import Cooling, steady_state
from ..thermal_fea import solve_conduction
from .evaluate import prototype_design, reevaluate, thermal_geometry
from .parameters import AMBIENT, THERMAL_CONSTRAINTS, Design, ranked_constraints
from .verify import fea_force, verify_one


def continuous_rating(d: Design, ambient: float = AMBIENT, f_max: float = 5000.0, cooling: str | Cooling | None = None,
                      hot_spot_offset: float = 0.0, magnet_offset: float = 0.0) -> Design:
    """The largest continuous (RMS) force of a design's geometry with its cooling, N, and the design at it.

    The force at which the first of the thermal limits is reached — the mean winding temperature by resistance
    within the IEC 60034-1 rise of the class (:attr:`~.parameters.Design.winding_limit`), the hot spot within
    the class temperature, the magnets within their grade's maximum — by Brent's method on the force; the FEA
    correction of the design (``force_scale``) is kept. ``cooling`` replaces the design's own (a
    :class:`~suspension.machine.thermal.Cooling` with other parameters, e.g. its emissivity; the returned design
    then names only its kind). ``hot_spot_offset`` and ``magnet_offset`` (K) are added to the network's hot-spot
    and magnet temperatures before they are compared with their limits (the FEA's correction,
    :func:`fea_thermal_rating`); the returned design reports the network's own temperatures.
    """
    changes = {} if cooling is None else {"cooling": cooling}
    shift = (0.0, hot_spot_offset / 100, magnet_offset / 100)

    def margin(f: float) -> float:
        g = ranked_constraints(reevaluate(d, force=f, ambient=ambient, **changes))[THERMAL_CONSTRAINTS]
        return max(v + s for v, s in zip(g, shift))

    if margin(1.0) > 0:
        return reevaluate(d, force=1.0, ambient=ambient, **changes)
    if margin(f_max) < 0:
        f = f_max
    else:
        f = brentq(margin, 1.0, f_max, xtol=0.05)
    return reevaluate(d, force=f, ambient=ambient, **changes)


@dataclass(frozen=True)
class FeaRating:
    """A continuous rating checked by the heat-conduction FEA (N, °C, K).

    ``network`` is the design at the network's rating (:func:`continuous_rating`); ``fea_magnet`` and
    ``fea_hot_spot`` are the FEA's mover mean and winding maximum at that rating, with the network's losses and
    surface coefficients; ``magnet_offset`` and ``hot_spot_offset`` are the FEA minus the network there (the last
    iterate's); ``rated`` is the design at the force where the first limit is reached with those offsets, i.e.
    with the FEA's temperatures, and ``fea_at_rated`` the FEA's (magnet, hot spot) at that force.
    """

    network: Design
    fea_magnet: float
    fea_hot_spot: float
    magnet_offset: float
    hot_spot_offset: float
    rated: Design
    fea_at_rated: tuple


def _fea_temperatures(d: Design, cooling: str | Cooling, ambient: float, h: float) -> tuple[float, float, float, float]:
    """(FEA magnet, FEA hot spot, network magnet, network hot spot) of a design at its duty, °C."""
    if d.copper_loss_20 is None:
        raise ValueError("the design carries no copper loss at 20 °C: evaluate it again (reevaluate)")
    geo = thermal_geometry(d)
    state = steady_state(geo, cooling, d.copper_loss_20, ambient, 20.0, d.iron_loss)
    field = solve_conduction(geo, state, cooling, loss_temperature=20.0, h=h)
    return field.means["mover"], field.hot_spot, state.magnet, state.temperatures["hot spot"]


def fea_thermal_rating(d: Design, ambient: float = AMBIENT, cooling: str | Cooling | None = None, h: float = 0.004,
                       passes: int = 2) -> FeaRating:
    """The continuous rating of a design with its magnet and hot-spot temperatures taken from the FEA.

    The network lumps the mover and reads its mean; the FEA resolves it (and the winding's hottest point) in
    ``(r, z)`` with the same losses and surface coefficients. The FEA-minus-network offsets at the rating are
    added to the network's temperatures and the design re-rated (:func:`continuous_rating`), ``passes`` times
    (the offsets change little with the force). ``h`` is the FEA's element size, m.
    """
    cool = d.cooling if cooling is None else cooling
    passes = int(positive("passes", passes))
    network = continuous_rating(d, ambient, cooling=cooling)
    fm, fh, nm, nh = _fea_temperatures(network, cool, ambient, h)
    first = (fm, fh)
    rated = network
    for _ in range(passes):
        rated = continuous_rating(d, ambient, cooling=cooling, hot_spot_offset=fh - nh, magnet_offset=fm - nm)
        fm, fh, nm, nh = _fea_temperatures(rated, cool, ambient, h)
    return FeaRating(network=network, fea_magnet=first[0], fea_hot_spot=first[1], magnet_offset=fm - nm,
                     hot_spot_offset=fh - nh, rated=rated, fea_at_rated=(fm, fh))


def prototype_rated(cooling: str = "natural", ambient: float = AMBIENT, magnet: str | None = None,
                    fea: bool = True) -> Design:
    """The prototype at its continuous rating with ``cooling``: rated, FEA-corrected at that current, re-rated."""
    r = continuous_rating(prototype_design(cooling, ambient=ambient, magnet=magnet), ambient)
    if not fea:
        return r
    v = verify_one(r, demag=False)
    r = continuous_rating(v, ambient)
    return replace(r, fea_force=fea_force(r), fea_ratio=None, corrected=v.corrected)
