"""Compiled (numba) event loop of the closed loop of paper Fig. 5, with the commutation angle exact.

The state ``y`` holds the loop's state ``x = [z_s, z_u, ż_s, ż_u, i_A, i_B, w…]`` (see
:mod:`suspension.system.closed_loop`), the DC link (battery-branch current ``i_bat`` (A) and
capacitor voltage ``v_C`` (V)) and running integrals (quadratures, SI units) of the energies:

====  ==========================================================================
 q    integrand
====  ==========================================================================
 0    ``u_A i_A + u_B i_B``: power on the DC side of both bridges (lossless), W
 1    ``i_A² + i_B²``, A² (copper loss = ``R`` × this)
 2    ``F (ż_s − ż_u)``: mechanical power into the actuator's mover, W
 3–4  ``|i|`` and ``i²`` summed over phases whose current flows through the transistors (``u i ≥ 0``)
 5–6  the same through the diodes (``u i < 0``)
 7–8  ``max(U i_bat, 0)`` and ``max(−U i_bat, 0)``: battery drawn and regenerated, W
 9    ``(i_bat − i_dc)²``: capacitor current squared, A²
 10   ``i_bat²``, A² (battery-resistance loss = ``R_b`` × this)
 11   conduction loss of the semiconductors in the loop, W (0 for lossless bridges)
====  ==========================================================================

With device data (``dev = [v0, r_on, vf0, rf]``, V and Ω) each phase loses the drop of the two
semiconductors in its path, ``v_pair = 2 (v0 + r_on |i|)`` through the transistors (``u i ≥ 0``) or
``2 (vf0 + rf |i|)`` through the diodes, always against the current. The threshold part is rounded
off as ``v0 tanh(i/I_KNEE)`` with ``I_KNEE`` = 0.1 A, like the knee of a real on-state curve, so the
RK4 steps never see a jump when a current passes through zero.

Between two switchings the bridge voltages are constant and the loop is a smooth ODE (the angle
``θ = π(z_s − z_u)/τ + π/2`` varies continuously with the state; nothing is held). It is
integrated by the classical fourth-order Runge–Kutta method with steps of at most ``h_max``; each
band crossing ``sgn(u)(i − i*) = Δi`` is bracketed in the step where it occurs and located by a
bracketed Newton iteration on the Runge–Kutta solution of the partial step, to 1e-14 s. Output
samples fall on step ends, so every sample is an integration point.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

NQ = 12
"""Number of quadratures carried in the state (see the table above)."""
I_KNEE = 0.1
"""Current below which the on-state threshold voltage is rounded off, A."""


@njit(cache=True, error_model="numpy")
def _drop(i, u, dev):
    """Voltage of the two semiconductors in a phase's path, signed with the current, V."""
    if dev[0] == 0.0 and dev[1] == 0.0 and dev[2] == 0.0 and dev[3] == 0.0:
        return 0.0
    sm = math.tanh(i / I_KNEE)
    if u * i >= 0.0:
        return 2.0 * (dev[0] * sm + dev[1] * i)
    return 2.0 * (dev[2] * sm + dev[3] * i)


@njit(cache=True, error_model="numpy")
def _rhs(y, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, dy):
    th = math.pi * (y[0] - y[1]) / tau + 0.5 * math.pi
    s = math.sin(th)
    c = math.cos(th)
    for r in range(n):  # the sparse A0 (CSR: A0 = (data, indices, indptr))
        acc = 0.0
        for jj in range(A0p[r], A0p[r + 1]):
            acc += A0d[jj] * y[A0i[jj]]
        dy[r] = acc
    ia = y[4]
    ib = y[5]
    F = k * (s * ia + c * ib)
    for r in range(4):
        dy[r] += f_in[r] * F
    vr = y[2] - y[3]
    da = _drop(ia, ua, dev)
    db = _drop(ib, ub, dev)
    dy[4] += (ua - k * s * vr - da) / L
    dy[5] += (ub - k * c * vr - db) / L
    # DC link: battery EMF U behind R_b and L_b, capacitor C, bridges draw i_dc
    idc = (ua * ia + ub * ib) / U
    ibat = y[n]
    vc = y[n + 1]
    dy[n] = (U - vc - Rb * ibat) / Lb
    dy[n + 1] = (ibat - idc) / C
    q = n + 2
    dy[q + 0] = ua * ia + ub * ib
    dy[q + 1] = ia * ia + ib * ib
    dy[q + 2] = F * vr
    aT = 0.0
    qT = 0.0
    aD = 0.0
    qD = 0.0
    if ua * ia >= 0.0:
        aT += abs(ia)
        qT += ia * ia
    else:
        aD += abs(ia)
        qD += ia * ia
    if ub * ib >= 0.0:
        aT += abs(ib)
        qT += ib * ib
    else:
        aD += abs(ib)
        qD += ib * ib
    dy[q + 3] = aT
    dy[q + 4] = qT
    dy[q + 5] = aD
    dy[q + 6] = qD
    pb = U * ibat
    dy[q + 7] = pb if pb > 0.0 else 0.0
    dy[q + 8] = -pb if pb < 0.0 else 0.0
    ic = ibat - idc
    dy[q + 9] = ic * ic
    dy[q + 10] = ibat * ibat
    dy[q + 11] = da * ia + db * ib


@njit(cache=True, error_model="numpy")
def _rk4(y, h, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, out, k1, k2, k3, k4, tmp):
    m = y.size
    _rhs(y, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, k1)
    for j in range(m):
        tmp[j] = y[j] + 0.5 * h * k1[j]
    _rhs(tmp, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, k2)
    for j in range(m):
        tmp[j] = y[j] + 0.5 * h * k2[j]
    _rhs(tmp, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, k3)
    for j in range(m):
        tmp[j] = y[j] + h * k3[j]
    _rhs(tmp, ua, ub, A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, k4)
    for j in range(m):
        out[j] = y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True, error_model="numpy")
def _band(y, ph, u, g, k, tau, di):
    """``sgn(u)(i − i*) − Δi`` of phase ``ph`` (A): it reaches 0 when the current leaves the band."""
    th = math.pi * (y[0] - y[1]) / tau + 0.5 * math.pi
    fref = g[0] * y[0] + g[1] * y[1] + g[2] * y[2] + g[3] * y[3]
    trig = math.sin(th) if ph == 0 else math.cos(th)
    e = y[4 + ph] - fref / k * trig
    return (e if u > 0 else -e) - di


@njit(cache=True, error_model="numpy")
def _band_rate(y, dy, ph, u, g, k, tau):
    """Time derivative of :func:`_band` along the solution, A/s."""
    th = math.pi * (y[0] - y[1]) / tau + 0.5 * math.pi
    thd = math.pi * (dy[0] - dy[1]) / tau
    fref = g[0] * y[0] + g[1] * y[1] + g[2] * y[2] + g[3] * y[3]
    frd = g[0] * dy[0] + g[1] * dy[1] + g[2] * dy[2] + g[3] * dy[3]
    if ph == 0:
        de = dy[4] - (frd * math.sin(th) + fref * math.cos(th) * thd) / k
    else:
        de = dy[5] - (frd * math.cos(th) - fref * math.sin(th) * thd) / k
    return de if u > 0 else -de


@njit(cache=True, error_model="numpy")
def loop_kernel(y0, A0d, A0i, A0p, f_in, g, k, L, tau, U, di, Rb, Lb, C, dev, ts, h_max, max_events):
    """Run the loop; returns ``(status, Y, UA, UB, sw_t, sw_i, n_sw, ivl_e, n_ivl)``.

    ``status`` is 0 on success, 1 when more than ``max_events`` switchings per phase occurred.
    ``Y[j]`` is the state at ``ts[j]`` (``ts[0] = 0``, increasing); ``UA, UB`` the bridge voltages in effect from then;
    ``sw_t[ph, :n_sw[ph]]`` the switching instants (s) and ``sw_i`` the phase current then (A);
    ``ivl_e[:n_ivl]`` the DC-side energy of each interval between switchings (J).
    """
    n = A0p.size - 1
    m = y0.size
    q = n + 2
    n_samples = ts.size
    Y = np.empty((n_samples, m))
    UA = np.empty(n_samples)
    UB = np.empty(n_samples)
    sw_t = np.empty((2, max_events))
    sw_i = np.empty((2, max_events))
    n_sw = np.zeros(2, dtype=np.int64)
    ivl_e = np.empty(2 * max_events + 1)
    n_ivl = 0
    y = y0.copy()
    y1 = np.empty(m)
    yt = np.empty(m)
    dy = np.empty(m)
    k1 = np.empty(m)
    k2 = np.empty(m)
    k3 = np.empty(m)
    k4 = np.empty(m)
    tmp = np.empty(m)
    u = np.array([U, U])
    Y[0] = y
    UA[0] = u[0]
    UB[0] = u[1]
    ks = 1
    t = 0.0
    e_start = y[q]
    while ks < n_samples:
        # start-of-interval decisions (initial state, or a band already left)
        for ph in range(2):
            if _band(y, ph, u[ph], g, k, tau, di) > 0.0:
                u[ph] = -u[ph]
        if ks == 1 and t == 0.0:
            UA[0] = u[0]
            UB[0] = u[1]
        t_next = ts[ks]
        hs = t_next - t
        if hs > h_max:
            hs = h_max
        _rk4(y, hs, u[0], u[1], A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, y1, k1, k2, k3, k4, tmp)
        best = hs
        hit = -1
        for ph in range(2):
            b1 = _band(y1, ph, u[ph], g, k, tau, di)
            if b1 >= 0.0:
                # bracketed Newton on the partial step
                a = 0.0
                b = hs
                fa = _band(y, ph, u[ph], g, k, tau, di)
                fb = b1
                x = a - fa * (b - a) / (fb - fa)
                for _ in range(60):
                    _rk4(y, x, u[0], u[1], A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, yt, k1, k2, k3, k4, tmp)
                    fx = _band(yt, ph, u[ph], g, k, tau, di)
                    if fx >= 0.0:
                        b = x
                        fb = fx
                    else:
                        a = x
                        fa = fx
                    if abs(fx) < 1e-12 or b - a < 1e-15:
                        break
                    _rhs(yt, u[0], u[1], A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, dy)
                    r = _band_rate(yt, dy, ph, u[ph], g, k, tau)
                    xn = x - fx / r if r != 0.0 else 0.5 * (a + b)
                    if not (a < xn < b):
                        xn = 0.5 * (a + b)
                    x = xn
                if fx < 0.0:  # the crossing is at (or just after) x: take the bracket end
                    x = b
                if x < best:
                    best = x
                    hit = ph
        if hit >= 0:
            _rk4(y, best, u[0], u[1], A0d, A0i, A0p, f_in, g, k, L, tau, U, Rb, Lb, C, dev, n, y1, k1, k2, k3, k4, tmp)
            t += best
            for j in range(m):
                y[j] = y1[j]
            ivl_e[n_ivl] = y[q] - e_start
            n_ivl += 1
            e_start = y[q]
            for ph in range(2):
                if ph == hit or _band(y, ph, u[ph], g, k, tau, di) >= 0.0:
                    if n_sw[ph] >= max_events:
                        return 1, Y, UA, UB, sw_t, sw_i, n_sw, ivl_e, n_ivl
                    sw_t[ph, n_sw[ph]] = t
                    sw_i[ph, n_sw[ph]] = y[4 + ph]
                    n_sw[ph] += 1
                    u[ph] = -u[ph]
            if t >= t_next:  # an event exactly on a sample
                Y[ks] = y
                UA[ks] = u[0]
                UB[ks] = u[1]
                ks += 1
        else:
            for j in range(m):
                y[j] = y1[j]
            if hs == t_next - t:
                t = t_next
                Y[ks] = y
                UA[ks] = u[0]
                UB[ks] = u[1]
                ks += 1
            else:
                t += hs
    ivl_e[n_ivl] = y[q] - e_start
    n_ivl += 1
    return 0, Y, UA, UB, sw_t, sw_i, n_sw, ivl_e, n_ivl
