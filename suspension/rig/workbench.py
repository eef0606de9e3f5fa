"""The drum workbench of Section V: the actuator as a generator into resistors, the rig
simulation, and measured data in and Figs 17–19 out (SI units).

With each phase closed on a resistor ``R_L`` (no electronics), the phase current is
``i = -e/(R + R_L)`` when the inductance is negligible, and with two phases in quadrature

    F = KΦ (i_A sin θ + i_B cos θ) = -KΦ² v (sin²θ + cos²θ) / (R + R_L) = -c v,

a damper ``c = KΦ²/(R + R_L)`` whatever the position. The inductance turns ``c`` into
``KΦ²/(R + R_L + jωL)``: a little less damping and a small spring, once ``ωL`` is not
small against ``R + R_L``.
"""

from __future__ import annotations

import csv
import functools
import io
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from .._validate import choice, non_negative, positive
from ..drive.converter import TwoPhaseActuator
from ..machine.fea import solve, table_v_model
from ..machine.sizing import copper_resistivity, prototype
from ..vehicle.quarter_car import TABLE_I, QuarterCar, state_space
from ..vehicle.response import from_rest
from ..vehicle.road import Road, as_sum, drum_road

E12 = (1.0, 1.2, 1.5, 1.8, 2.2, 2.7, 3.3, 3.9, 4.7, 5.6, 6.8, 8.2)
"""The E12 series of preferred resistor values (per decade)."""


def generator_damping(force_constant: float, phase_resistance: float, load_resistance: float) -> float:
    """``c = KΦ² / (R + R_L)``, N·s/m, for two quadrature phases each closed on ``R_L`` (Ω)."""
    k = positive("force_constant", force_constant)
    return k * k / (positive("phase_resistance", phase_resistance) + non_negative("load_resistance", load_resistance))


def load_for_damping(force_constant: float, phase_resistance: float, damping: float) -> float:
    """The load resistance (Ω) giving ``damping`` (N·s/m); ``ValueError`` if even a short circuit is not enough."""
    c = positive("damping", damping)
    r = positive("force_constant", force_constant) ** 2 / c - positive("phase_resistance", phase_resistance)
    if r < 0:
        raise ValueError(f"damping {c} N·s/m exceeds the short-circuit damping "
                         f"{force_constant ** 2 / phase_resistance:.0f} N·s/m of this actuator")
    return r


def nearest_preferred(value: float, series: tuple[float, ...] = E12) -> float:
    """The preferred value (E12 by default) nearest to ``value`` in ratio."""
    v = positive("value", value)
    decade = 10.0 ** math.floor(math.log10(v))
    cands = [s * decade * m for s in series for m in (0.1, 1.0, 10.0)]
    return min(cands, key=lambda c: abs(math.log(c / v)))


def generator_impedance_damping(force_constant: float, total_resistance: float, inductance: float,
                                frequency: float) -> tuple[float, float]:
    """Damping (N·s/m) and stiffness (N/m) of the generator at ``frequency`` (Hz) with inductance.

    ``F/v = -KΦ²/(R + jωL)`` gives ``c = KΦ² R/(R² + ω²L²)`` and ``k = KΦ² ω² L/(R² + ω²L²)``
    (valid for motions small against a pole pitch, where θ hardly changes).
    """
    k = positive("force_constant", force_constant) ** 2
    R, L = positive("total_resistance", total_resistance), non_negative("inductance", inductance)
    w = 2 * math.pi * non_negative("frequency", frequency)
    den = R * R + (w * L) ** 2
    return k * R / den, k * w * w * L / den


def lab_winding_resistance(phase_resistance: float, temperature: float = 20.0, design_temperature: float = 75.0) -> float:
    """Phase resistance (Ω) of a winding rated ``phase_resistance`` at ``design_temperature`` (°C) when it
    is at ``temperature`` (°C), as in a short lab test: ``R ρ(T)/ρ(T_design)`` (annealed copper, IEC 60028)."""
    return (positive("phase_resistance", phase_resistance) * copper_resistivity(temperature)
            / copper_resistivity(design_temperature))


def phase_inductance_fea(design=None, h: float = 0.003) -> float:
    """Self inductance of one phase (H) from the FEA of a pole pitch with the magnets removed.

    One coil of phase A carries 1 A·turn (its neighbours of the same phase, a pitch away, carry
    the opposite current through the anti-periodic condition); ``L = n_coils N² λ_1``, with
    ``λ_1`` the mean linkage of one turn per A·turn. The result is cached per design and mesh size.
    """
    d = prototype() if design is None else design
    return _phase_inductance_cached(d, positive("h", h))


@functools.lru_cache(maxsize=8)
def _phase_inductance_cached(d, h: float) -> float:
    from dataclasses import replace

    model = replace(table_v_model("axial", design=d), magnets=False, ampere_turns_a=100.0)
    lam = solve(model, h).coil_a_linkage_per_turn() / 100.0
    return (d.coils // 2) * d.turns ** 2 * lam


@dataclass(frozen=True)
class RigResult:
    """A workbench run (SI units): force is the actuator (or damper) force on the sprung mass."""

    t: np.ndarray
    road: np.ndarray
    z_s: np.ndarray
    z_u: np.ndarray
    a_s: np.ndarray
    force: np.ndarray
    v_rel: np.ndarray
    mode: str
    load_power: np.ndarray | None = None
    copper_power: np.ndarray | None = None

    def steady(self, settle: float = 2.0) -> RigResult:
        """The run after ``settle`` seconds."""
        m = self.t >= settle
        pick = lambda x: None if x is None else x[m]  # noqa: E731
        return RigResult(self.t[m], self.road[m], self.z_s[m], self.z_u[m], self.a_s[m], self.force[m], self.v_rel[m],
                         self.mode, pick(self.load_power), pick(self.copper_power))


MODES = ("generator", "skyhook", "passive")
MAX_RIG_SAMPLES = 2_000_000
"""Largest number of output samples of one rig run."""


def simulate_rig(mode: str = "generator", road: Road | None = None, duration: float = 4.0, params: QuarterCar = TABLE_I,
                 actuator: TwoPhaseActuator | None = None, load_resistance: float = 0.39, inductance: float | None = None,
                 damping: float = 1350.0, sample_rate: float = 2000.0, method: str = "compiled") -> RigResult:
    """The quarter car on the drum from rest.

    ``"generator"``: the actuator with each phase on ``load_resistance`` (Ω), phase ``inductance``
    (H; default: the FEA value of the prototype), integrated in time (θ follows the deflection):
    ``method="compiled"`` (default) by the fixed-step RK4 of :mod:`suspension.rig.rig_kernel`
    (steps of at most 25 µs), ``method="lsoda"`` by scipy's LSODA at rtol 1e-9 (the reference).
    ``"skyhook"``: the ideal active force law (6) with ``params``' ``b_s`` and ``C`` (exact).
    ``"passive"``: a conventional damper of ``damping`` N·s/m (exact).
    ``sample_rate`` is the output sampling, Hz (at most :data:`MAX_RIG_SAMPLES` samples).
    """
    choice("mode", mode, MODES)
    choice("method", method, ("compiled", "lsoda"))
    road = drum_road() if road is None else road
    duration = positive("duration", duration)
    sample_rate = positive("sample_rate", sample_rate)
    if duration * sample_rate > MAX_RIG_SAMPLES:
        raise ValueError(f"duration × sample_rate = {duration * sample_rate:.3g} samples exceeds the limit of "
                         f"{MAX_RIG_SAMPLES}: lower sample_rate or shorten duration")
    t = np.arange(0.0, duration + 0.5 / sample_rate, 1.0 / sample_rate)
    if mode in ("skyhook", "passive"):
        p = params if mode == "skyhook" else params.with_(damping=non_negative("damping", damping), skyhook_gain=0.0)
        kind = "electromagnetic" if mode == "skyhook" else "passive"
        r = from_rest(state_space(p, kind), road, t)
        return RigResult(t, r.road, r["z_s"], r["z_u"], r["a_s"], r["force"], r["v_rel"], mode)
    act = TwoPhaseActuator.from_design() if actuator is None else actuator
    L = phase_inductance_fea() if inductance is None else non_negative("inductance", inductance)
    RL = non_negative("load_resistance", load_resistance)
    Rt = act.resistance + RL
    k, tau = act.force_constant, act.pole_pitch
    plant = state_space(params, "plant")  # eqs (4)–(5) with the actuator force as an input
    rd = as_sum(road)

    def forces(x):
        th = math.pi * (x[0] - x[1]) / tau + math.pi / 2
        s, c = math.sin(th), math.cos(th)
        v = x[2] - x[3]
        if L == 0:
            ia, ib = -k * v * s / Rt, -k * v * c / Rt
        else:
            ia, ib = x[4], x[5]
        return k * (ia * s + ib * c), ia, ib, s, c, v

    def rhs(tt, x):
        F, ia, ib, s, c, v = forces(x)
        dx = plant.A @ x[:4] + plant.B @ np.array([float(rd.displacement(tt)), F])
        if L > 0:
            return np.r_[dx, (-Rt * ia - k * v * s) / L, (-Rt * ib - k * v * c) / L]
        return dx

    n = 6 if L > 0 else 4
    if method == "compiled":
        from .rig_kernel import rig_kernel

        fmax = max(c.frequency for c in rd.components)
        dt = t[1] - t[0] if t.size > 1 else duration
        h_max = min(25e-6, 0.01 / max(fmax, 1e-9), (L / Rt if L > 0 else 1.0) / 10)
        substeps = max(1, int(math.ceil(dt / h_max)))
        if substeps * t.size > 50 * MAX_RIG_SAMPLES:
            raise ValueError(f"{substeps * t.size:.3g} integration steps exceed the limit of {50 * MAX_RIG_SAMPLES}: "
                             "the road or the electrical time constant L/(R + R_L) is too fast for this duration")
        amp = np.array([c.amplitude for c in rd.components], dtype=float)
        om = np.array([c.omega for c in rd.components], dtype=float)
        ph = np.array([c.phase for c in rd.components], dtype=float)
        X = rig_kernel(np.ascontiguousarray(plant.A, dtype=float), np.ascontiguousarray(plant.B, dtype=float),
                       amp, om, ph, k, tau, Rt, float(L), t, substeps)
    else:
        sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(n), t_eval=t, method="LSODA", rtol=1e-9, atol=1e-12,
                        max_step=0.1 / max(c.frequency for c in rd.components))
        if not sol.success:
            raise ValueError(f"the rig integration failed: {sol.message}")
        X = sol.y.T
    th = math.pi * (X[:, 0] - X[:, 1]) / tau + math.pi / 2
    s_, c_ = np.sin(th), np.cos(th)
    v = X[:, 2] - X[:, 3]
    if L > 0:
        ia, ib = X[:, 4], X[:, 5]
    else:
        ia, ib = -k * v * s_ / Rt, -k * v * c_ / Rt
    F = k * (ia * s_ + ib * c_)
    i2 = ia * ia + ib * ib
    k_a = plant.output_index("a_s")
    a_s = X[:, :4] @ plant.C[k_a] + np.column_stack([rd.displacement(t), F]) @ plant.D[k_a]
    return RigResult(t, rd.displacement(t), X[:, 0], X[:, 1], a_s, F, X[:, 2] - X[:, 3], mode,
                     load_power=RL * i2, copper_power=act.resistance * i2)


# ------------------------------------------------------------------ measured data

COLUMNS = ("time", "road", "acceleration", "force")
"""Columns of a workbench file — time (s), road/drum displacement (m), sprung-mass acceleration (m/s²), actuator force (N)."""


MAX_FILE_BYTES = 256 * 2**20
"""Largest measurement file :func:`read_measurement` reads, bytes."""


def _decode(path: Path, raw: bytes) -> str:
    """Text of a measurement file: UTF-8 (with or without the byte-order mark Excel writes) or UTF-16
    with a byte-order mark; anything else raises ``ValueError`` naming the file and line."""
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return raw.decode("utf-16")
        except UnicodeDecodeError as err:
            line = raw[:err.start].decode("utf-16", errors="replace").count("\n") + 1
            raise ValueError(f"{path}, line {line}: not valid UTF-16 text ({err.reason})") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = raw[:err.start].count(b"\n") + 1
        col = err.start - (raw.rfind(b"\n", 0, err.start) + 1) + 1
        raise ValueError(f"{path}, line {line}, column {col}: byte 0x{raw[err.start]:02x} is not UTF-8 text; "
                         "save the file as UTF-8 (or UTF-16 with a byte-order mark)") from None


def read_measurement(path: str | Path, columns: tuple[str, ...] = COLUMNS, min_rows: int = 16) -> dict[str, np.ndarray]:
    """Read a workbench CSV file into arrays, checking it thoroughly.

    Lines starting with ``#`` are comments; the first other line is the header, which must name
    every column of ``columns`` once (in any order; others are ignored). Every row must have as many
    fields as the header, every value must be a finite number, and time must increase strictly.
    The file is UTF-8 (a leading byte-order mark, as Excel writes, is accepted) or UTF-16 with a
    byte-order mark, at most :data:`MAX_FILE_BYTES` bytes.
    Errors raise ``ValueError`` naming the file, the line and the problem.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    columns : tuple of str
        Required columns; the first is the time (s).
    min_rows : int
        Fewest data rows accepted (>= 2).
    """
    if isinstance(path, (bytes, bytearray)) or not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"path must be a file path (str or os.PathLike), got {path!r}")
    if (not isinstance(columns, (tuple, list)) or not columns
            or not all(isinstance(c, str) and c.strip() for c in columns) or len(set(columns)) != len(columns)):
        raise ValueError(f"columns must be a non-empty sequence of distinct names, got {columns!r}")
    if isinstance(min_rows, bool) or not isinstance(min_rows, (int, np.integer)) or min_rows < 2:
        raise ValueError(f"min_rows must be an integer >= 2, got {min_rows!r}")
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise ValueError(f"{path}: {size} bytes exceeds the limit of {MAX_FILE_BYTES} bytes; split the record")
    text = _decode(path, path.read_bytes())
    if "\x00" in text:
        line = text[:text.index("\x00")].count("\n") + 1
        raise ValueError(f"{path}, line {line}: contains a NUL character (a binary file, or UTF-16 without a byte-order mark?)")
    rows = []
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        for r in reader:
            if r and not r[0].lstrip().startswith("#"):
                rows.append((reader.line_num, r))
    except csv.Error as err:
        raise ValueError(f"{path}, line {reader.line_num}: {err}") from None
    if not rows:
        raise ValueError(f"{path}: the file is empty")
    header_line, header = rows[0]
    header = [h.strip() for h in header]
    dup = sorted({h for h in header if header.count(h) > 1 and h in columns})
    if dup:
        raise ValueError(f"{path}, line {header_line}: the header names column(s) {', '.join(dup)} more than once")
    missing = [c for c in columns if c not in header]
    if missing:
        raise ValueError(f"{path}, line {header_line}: header lacks column(s) {', '.join(missing)}; found {', '.join(header)}")
    idx = {c: header.index(c) for c in columns}
    data = {c: [] for c in columns}
    lines = []
    for n, r in rows[1:]:
        if len(r) != len(header):
            raise ValueError(f"{path}, line {n}: {len(r)} fields where the header has {len(header)}")
        for c, j in idx.items():
            try:
                v = float(r[j])
            except ValueError:
                raise ValueError(f"{path}, line {n}: column {c!r} is not a number: {r[j][:40]!r}") from None
            if not math.isfinite(v):
                raise ValueError(f"{path}, line {n}: column {c!r} is not finite: {r[j][:40]!r}")
            data[c].append(v)
        lines.append(n)
    out = {c: np.array(v) for c, v in data.items()}
    if out[columns[0]].size < min_rows:
        raise ValueError(f"{path}: {out[columns[0]].size} data rows; at least {min_rows} are needed")
    bad = np.flatnonzero(np.diff(out[columns[0]]) <= 0)
    if bad.size:
        raise ValueError(f"{path}, line {lines[bad[0] + 1]}: time does not increase after data row {bad[0] + 1}")
    return out


def write_measurement(path: str | Path, data: dict[str, np.ndarray], comment: str = "") -> None:
    """Write arrays in the format of :func:`read_measurement`."""
    path = Path(path)
    cols = list(data)
    n = len(data[cols[0]])
    with path.open("w", newline="", encoding="utf-8") as fh:
        for line in comment.splitlines():
            fh.write(f"# {line}\n")
        w = csv.writer(fh)
        w.writerow(cols)
        for j in range(n):
            w.writerow([f"{data[c][j]:.6g}" for c in cols])


def synthetic_measurement(seed: int = 2006, duration: float = 3.0, sample_rate: float = 500.0,
                          noise: tuple[float, float, float] = (5e-5, 0.05, 5.0)) -> dict[str, np.ndarray]:
    """A simulated generator-mode experiment with measurement noise (fixed seed), as a lab would record it.

    ``noise`` holds the standard deviations of road (m), acceleration (m/s²) and force (N).
    """
    rig = simulate_rig("generator", duration=duration + 2.0, sample_rate=sample_rate).steady(2.0)
    rng = np.random.default_rng(seed)
    t = rig.t - rig.t[0]
    return {"time": t, "road": rig.road + rng.normal(0, noise[0], t.size),
            "acceleration": rig.a_s + rng.normal(0, noise[1], t.size), "force": rig.force + rng.normal(0, noise[2], t.size)}


EXAMPLE_FILE = Path(__file__).parents[1] / "data" / "workbench_example.csv"
"""The shipped example file, written by ``write_measurement(EXAMPLE_FILE, synthetic_measurement())``."""



def drum_comparison(load_resistance: float = 0.39, frequency: float = 3.28, amplitude: float = 0.008,
                    duration: float = 4.0, inductance: float | None = None) -> dict[str, RigResult]:
    """The three rig configurations of the experiments chapter on the drum, from rest over ``duration`` s:
    the generator on ``load_resistance`` (Ω) per phase with the FEA ``inductance`` (H, default), a passive
    damper of the same ``KΦ²/(R + R_L)``, and the skyhook law (6). ``frequency`` (Hz) and ``amplitude`` (m)
    set the drum's fundamental (its harmonics scale with it, :func:`suspension.vehicle.road.drum_road`)."""
    act = TwoPhaseActuator.from_design()
    road = drum_road(frequency, amplitude)
    L = phase_inductance_fea() if inductance is None else non_negative("inductance", inductance)
    c = generator_damping(act.force_constant, act.resistance, load_resistance)
    return {f"generator ({load_resistance:g} Ω per phase)": simulate_rig("generator", road, duration,
                                                                      load_resistance=load_resistance, inductance=L),
            f"passive damper {c:.0f} N·s/m": simulate_rig("passive", road, duration, damping=c),
            "skyhook active": simulate_rig("skyhook", road, duration)}
