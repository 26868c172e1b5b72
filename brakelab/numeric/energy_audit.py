"""An energy audit of the drum models that can catch a wrong force.

The audits the models carry (``energy_residual`` of :mod:`brakelab.numeric.drum_brake`
and :mod:`brakelab.numeric.drum_brake_mbs`) integrate a power built from the same
expressions as the generalized forces of their equations of motion: they check the
integrator, not the physics. This audit is written apart from the models' derivations,
in the fixed frame: each body's position and velocity from its own kinematics (points
of a lever turning about its pivot, the shoes' translations, the drum's rotation), each
force as a vector at its point, the power as force . velocity. It checks

    E(t) - E(0) = W(t),   E = kinetic energy of every body + potential of gravity,
    spring, bushings and contacts,   dW/dt = power of the contact damping, the friction
    (on the shoe and on the drum), the reaction torque T_R and the release force,

along the model's own trajectory: ``W`` is integrated as one more state beside the
model's right-hand side, so its quadrature is the integrator's. A force the equations
of motion have wrong (a sign slip in a spring moment, a contact moment left out) makes
the trajectory disagree with the energies and powers computed here; ``inject`` adds
such a wrong generalized force to a model's accelerations to show that it does
(tests/test_energy_audit.py).

Bodies and forces (paper B, sec. 3; the geometry of :mod:`brakelab.symbolic.drum_brake`):
lever ``i`` turns by its closing angle ``theta_i`` about its pivot, a point of it at
``(a, b)`` (inward from the pivot, up) when released is at
``(a cos theta + b sin theta, -a sin theta + b cos theta)``; the shoe pin is at
``(d_f, h_s)``, the lever top (spring rod, release force) at ``(0, H)``; lever 1 (the
magnet's) on the left, its inward direction ``+x``, lever 2 on the right, ``-x``. The
drum's surface under a direction ``psi`` is displaced outward by the run-out and the
ovality. Eq. (17) contact: ``N = k p**n + STEP(p, 0, 0, p_max, d_max) dp/dt``, never
pulling: ``k p**n`` has the potential ``k p**(n+1) / (n+1)``, the rest is dissipated.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from brakelab.errors import SolverError

#: inward horizontal direction of each side (lever 1 left, lever 2 right)
E_IN = (np.array([1.0, 0.0]), np.array([-1.0, 0.0]))
#: angle of each shoe's centre line in the fixed frame
PSI = (math.pi, 0.0)
#: direction (+1 up, -1 down) in which the drum surface moves past each shoe for
#: omega > 0 and the sense of rotation s_w = +1 (counter-clockwise: down at the left)
SURFACE = (-1.0, 1.0)


def _step(x, x0, h0, x1, h1):
    """The cubic STEP of Eq. (14) / (18) (ADAMS)."""
    if x <= x0:
        return h0
    if x >= x1:
        return h1
    z = (x - x0) / (x1 - x0)
    return h0 + (h1 - h0) * z * z * (3 - 2 * z)


def contact(p, pdot, k, n, d_max, p_max):
    """Eq. (17) as a force and its elastic part: ``(N, k p**n, potential)`` [N, N, J]."""
    if p <= 0:
        return 0.0, 0.0, 0.0
    el = k * p**n
    N = max(0.0, el + _step(p, 0.0, 0.0, p_max, d_max) * pdot)
    return N, el, k * p ** (n + 1) / (n + 1)


def lever_point(a, b, th, Om, side):
    """Displacement from the released position and velocity [m, m/s] (fixed frame) of the
    point ``(a, b)`` (inward, up from the pivot) of the lever on ``side`` (0, 1)."""
    c, s = math.cos(th), math.sin(th)
    inward, up = a * c + b * s, -a * s + b * c
    e = E_IN[side]
    pos = e * (inward - a) + np.array([0.0, up - b])
    vel = e * (Om * up) + np.array([0.0, -Om * inward])
    return pos, vel


def surface(phi, omega, psi, p):
    """Outward displacement of the drum surface at direction ``psi`` and its rate."""
    er, ov, pe, po = p["runout"], p["ovality"], p["phi_e"], p["phi_o"]
    d = er * math.cos(phi + pe - psi) + ov * math.cos(psi - phi - po) ** 2
    dd = (
        -er * math.sin(phi + pe - psi)
        + 2 * ov * math.cos(psi - phi - po) * math.sin(psi - phi - po)
    ) * omega
    return d, dd


def friction(N, omega, p, stick: bool):
    """Coulomb friction on a contact carrying ``N``: ``mu N`` while the drum slides
    (``stick``), else regularised ``mu N v / sqrt(v**2 + v_eps**2)``, ``v = omega R_d``."""
    if stick:
        return p["mu"] * N * (1.0 if omega > 0 else 0.0)
    v = omega * p["R_d"]
    return p["mu"] * N * v / math.sqrt(v * v + p["v_eps"] ** 2)


class TwoLever:
    """The bodies and forces of the two-lever model (``drum-brake``).

    Bodies: the drum (``J``), each lever as a slender rod (``m_L``, ``L_L``), its shoe a
    point mass ``m_sh`` at the pin, on lever 1 the magnet (``m_M`` at ``(0, h_M)``, its
    own inertia ``I_M``). State ``(phi, theta_1, theta_2, omega, Omega_1, Omega_2)``.
    """

    nq = 3

    def __init__(self, p, F_s0: float, t_r: float, sense: float):
        self.p, self.F_s0, self.t_r, self.s_w = p, F_s0, t_r, sense
        self.m_M = p["m_M"] if p["actuator"] == "magnet" else 0.0
        self.stick = False

    def _bodies(self, y):
        """(kinetic energy, gravity potential, pin displacements, pin velocities, tops)."""
        p = self.p
        g, hs, df = p["g"], p["h_s"], p["d_f"]
        T = 0.5 * p["J"] * y[3] ** 2
        V = 0.0
        pins, tops = [], []
        for i in range(2):
            th, Om = y[1 + i], y[4 + i]
            rod_c, rod_v = lever_point(0.0, p["L_L"] / 2, th, Om, i)
            T += 0.5 * (p["m_L"] * p["L_L"] ** 2 / 12) * Om**2 + 0.5 * p["m_L"] * rod_v @ rod_v
            V += p["m_L"] * g * rod_c[1]
            pin, pin_v = lever_point(df, hs, th, Om, i)
            T += 0.5 * p["m_sh"] * pin_v @ pin_v
            V += p["m_sh"] * g * pin[1]
            if i == 0 and self.m_M > 0:
                mc, mv = lever_point(0.0, p["h_M"], th, Om, i)
                T += 0.5 * self.m_M * mv @ mv + 0.5 * p["I_M"] * Om**2
                V += self.m_M * g * mc[1]
            pins.append((pin, pin_v))
            tops.append(lever_point(0.0, p["H"], th, Om, i))
        return T, V, pins, tops

    def _contacts(self, t, y, pins):
        """Each contact: (normal force, elastic force, potential, penetration rate,
        friction force, index of the shoe, the surface's tangential direction, psi)."""
        p = self.p
        out = []
        for i in range(2):
            pin, pin_v = pins[i]
            d, dd = surface(y[0], y[3], PSI[i], p)
            pen = pin @ E_IN[i] - p["gap"] + d
            rate = pin_v @ E_IN[i] + dd
            N, el, Vc = contact(pen, rate, p["k"], p["n"], p["d_max"], p["p_max"])
            out.append(
                (
                    N,
                    el,
                    Vc,
                    rate,
                    friction(N, y[3], p, self.stick),
                    i,
                    np.array([0.0, self.s_w * SURFACE[i]]),
                )
            )
        return out

    def normal_forces(self, t, y) -> list:
        """Each shoe's ``(N [N], psi [rad], shoe)`` at the state ``y``."""
        pins = self._bodies(y)[2]
        return [(c[0], PSI[c[5]], c[5]) for c in self._contacts(t, y, pins)]

    def _release(self, t):
        return self.F_s0 * (1.0 - _step(t, 0.0, 0.0, self.t_r, 1.0))

    def energy_power(self, t, y):
        """``(E, P)``: the energy [J] (kinetic + potential) and the power [W] of the
        forces without a potential, at the state ``y``."""
        p = self.p
        T, V, pins, tops = self._bodies(y)
        closing = sum(tops[i][0] @ E_IN[i] for i in range(2))  # the spring's shortening
        closing_rate = sum(tops[i][1] @ E_IN[i] for i in range(2))
        V += -self.F_s0 * closing + 0.5 * p["k_s"] * closing**2
        P = -p["T_R"] * y[3] - self._release(t) * closing_rate  # F_b pushes the tops out
        for N, el, Vc, rate, Ff, i, tan in self._contacts(t, y, pins):
            V += Vc
            P += -(N - el) * rate  # contact damping (and the clipping)
            P += Ff * (tan @ pins[i][1])  # friction on the shoe, along the surface's motion
            P += -Ff * p["R_d"] * y[3]  # its reaction on the drum
        return T + V, P

    def mass_matrix(self, y) -> np.ndarray:
        """The generalized mass matrix of this audit's kinetic energy at ``y`` (the
        kinetic energy is quadratic in the speeds: polarization, exact)."""
        n = self.nq
        y = np.array(y, float)

        def T(u):
            z = y.copy()
            z[n : 2 * n] = u
            return self._bodies(z)[0]

        e = np.eye(n)
        M = np.empty((n, n))
        for a in range(n):
            for b in range(n):
                M[a, b] = T(e[a] + e[b]) - T(e[a]) - T(e[b])
        return M


def audit_two_lever(
    p, t_end: float = 0.3, inject=None, method: str = "LSODA", rtol: float = 1e-8
) -> dict:
    """The audit of the two-lever model along its trajectory for parameters ``p``.

    ``inject(t, y) -> dQ`` (optional): a generalized force [N*m per coordinate, 3] added
    to the model's equations of motion (through this audit's mass matrix): a wrong force
    the audit should catch. Returns ``residual`` (the largest ``|E - E(0) - W|`` over the
    run relative to ``scale``, 1/2 J omega0**2 + |T_R phi| + the spring's released
    energy ``F_s0**2 / (2 k_s)``), its time, ``t``, ``E``, ``W``.
    """
    from brakelab.numeric import drum_brake as D

    st = D.static_state(p)
    rhs, jac, _ = D._rhs_factory(p, st["F_s0"])
    A = TwoLever(p, st["F_s0"], D.rise(p), D.sense(p))
    return _audit(
        A,
        rhs,
        8,
        np.array([0.0, 0.0, 0.0, p["omega"], 0.0, 0.0, 0.0, 0.0]),
        t_end,
        inject,
        method,
        rtol,
        p,
        st["F_s0"],
    )


def _audit(A, rhs, n_model, y0, t_end, inject, method, rtol, p, F_s0) -> dict:
    nq = A.nq
    # an injected generalized force acts through the mass matrix of the released state
    # (the levers turn by a few mrad: it changes by less than 1e-5 over a run)
    M0 = A.mass_matrix(y0[: 2 * nq]) if inject is not None else None

    def f(t, z):
        y = z[:n_model]
        dy = np.array(rhs(t, y), float)
        if inject is not None:
            dy[nq : 2 * nq] += np.linalg.solve(M0, inject(t, y[: 2 * nq]))
        return np.append(dy, A.energy_power(t, y[: 2 * nq])[1])

    z0 = np.append(y0, 0.0)
    with np.errstate(invalid="ignore", over="ignore"):
        sol = solve_ivp(
            f,
            (0.0, t_end),
            z0,
            method=method,
            rtol=rtol,
            atol=np.append(np.full(n_model, 1e-12), 1e-9),
            max_step=1e-3,
        )
    if sol.status < 0:
        raise SolverError(f"energy audit: integration failed: {sol.message}")
    E = np.array(
        [A.energy_power(tt, zz[: 2 * nq])[0] for tt, zz in zip(sol.t, sol.y.T, strict=True)]
    )
    W = sol.y[-1]
    scale = 0.5 * p["J"] * p["omega"] ** 2 + abs(p["T_R"] * sol.y[0, -1]) + F_s0**2 / (2 * p["k_s"])
    r = np.abs(E - E[0] - W) / scale
    k = int(np.argmax(r))
    return dict(
        residual=float(r[k]), t_worst=float(sol.t[k]), t=sol.t, E=E, W=W, scale=float(scale)
    )


class Multibody(TwoLever):
    """The bodies and forces of the multibody drum (``drum-brake-mbs``).

    Bodies: the drum; each lever a slender rod (``m_L``, ``L_L``), lever 1 with the
    magnet; each shoe a point mass ``m_sh`` translating by ``(x_i, y_i)`` (inward, up)
    on its bushing (stiffness ``k_b`` to the lever's pin), or at the pin without
    bushings; the armature, ``m_a`` moving with the closing of the lever tops. The lining
    touches the drum at ``n_c`` points, the midpoints of ``n_c`` equal arcs of the wrap,
    each an Eq. (17) contact with ``k / n_c``, ``d_max / n_c`` along the drum's radius.
    The release force is the magnet's pull on the armature or the balancing force at the
    lever tops (both ``F_s0 (1 - STEP(t, 0, 0, t_r, 1))``).
    """

    def __init__(self, p, F_s0: float, t_r: float, sense: float, k_b: float):
        super().__init__(p, F_s0, t_r, sense)
        self.bushings = p["bushings"] == "on"
        self.armature = p["release"] == "armature"
        self.stick = p["stop"] == "stick"
        self.k_b = k_b
        n = int(p["n_c"])
        self.nq = 7 if self.bushings else 3
        self.points = [
            (PSI[i] + p["wrap"] * ((2 * j + 1) / (2 * n) - 0.5), i)
            for i in range(2)
            for j in range(n)
        ]
        self.n_c = n

    def _shoes(self, y, pins):
        """Each shoe's displacement and velocity."""
        if not self.bushings:
            return pins
        nq = self.nq
        return [
            (
                E_IN[i] * y[3 + 2 * i] + np.array([0.0, y[4 + 2 * i]]),
                E_IN[i] * y[nq + 3 + 2 * i] + np.array([0.0, y[nq + 4 + 2 * i]]),
            )
            for i in range(2)
        ]

    def _state(self, y):
        """(kinetic energy, potential, shoes, closing, closing rate) of the state ``y``."""
        p, nq = self.p, self.nq
        g, hs, df = p["g"], p["h_s"], p["d_f"]
        w = y[nq]
        T = 0.5 * p["J"] * w**2
        V = 0.0
        pins, tops = [], []
        for i in range(2):
            th, Om = y[1 + i], y[nq + 1 + i]
            rod_c, rod_v = lever_point(0.0, p["L_L"] / 2, th, Om, i)
            T += 0.5 * (p["m_L"] * p["L_L"] ** 2 / 12) * Om**2 + 0.5 * p["m_L"] * rod_v @ rod_v
            V += p["m_L"] * g * rod_c[1]
            if i == 0 and self.m_M > 0:
                mc, mv = lever_point(0.0, p["h_M"], th, Om, i)
                T += 0.5 * self.m_M * mv @ mv + 0.5 * p["I_M"] * Om**2
                V += self.m_M * g * mc[1]
            pins.append(lever_point(df, hs, th, Om, i))
            tops.append(lever_point(0.0, p["H"], th, Om, i))
        shoes = self._shoes(y, pins)
        for i in range(2):
            T += 0.5 * p["m_sh"] * shoes[i][1] @ shoes[i][1]
            V += p["m_sh"] * g * shoes[i][0][1]
            if self.bushings:
                d = shoes[i][0] - pins[i][0]
                V += 0.5 * self.k_b * d @ d
        c = sum(tops[i][0] @ E_IN[i] for i in range(2))
        cd = sum(tops[i][1] @ E_IN[i] for i in range(2))
        if self.armature:
            T += 0.5 * p["m_a"] * cd**2
        V += -self.F_s0 * c + 0.5 * p["k_s"] * c**2
        return T, V, shoes, c, cd

    def _bodies(self, y):
        return self._state(y)[:1] + (None, None, None)

    def normal_forces(self, t, y) -> list:
        """Each contact point's ``(N [N], psi [rad], shoe)`` at the state ``y``."""
        p, nq = self.p, self.nq
        shoes = self._state(y)[2]
        out = []
        for psi, i in self.points:
            n_in = -np.array([math.cos(psi), math.sin(psi)])
            d, dd = surface(y[0], y[nq], psi, p)
            N = contact(
                n_in @ shoes[i][0] - p["gap"] + d,
                n_in @ shoes[i][1] + dd,
                p["k"] / self.n_c,
                p["n"],
                p["d_max"] / self.n_c,
                p["p_max"],
            )[0]
            out.append((N, psi, i))
        return out

    def energy_power(self, t, y):
        p, nq = self.p, self.nq
        T, V, shoes, c, cd = self._state(y)
        phi, w = y[0], y[nq]
        P = -p["T_R"] * w - self._release(t) * cd
        for psi, i in self.points:
            n_in = -np.array([math.cos(psi), math.sin(psi)])
            tan = np.array([-math.sin(psi), math.cos(psi)])
            d, dd = surface(phi, w, psi, p)
            pen = n_in @ shoes[i][0] - p["gap"] + d
            rate = n_in @ shoes[i][1] + dd
            N, el, Vc = contact(
                pen, rate, p["k"] / self.n_c, p["n"], p["d_max"] / self.n_c, p["p_max"]
            )
            Ff = friction(N, w, p, self.stick)
            V += Vc
            P += -(N - el) * rate + self.s_w * Ff * (tan @ shoes[i][1]) - Ff * p["R_d"] * w
        return T + V, P


def audit_multibody(
    p, t_end: float = 0.1, inject=None, method: str = "LSODA", rtol: float = 1e-8
) -> dict:
    """The audit of the multibody drum along its trajectory (as :func:`audit_two_lever`;
    the state ``q, u`` of :mod:`brakelab.numeric.drum_brake_mbs`, ``inject(t, y) -> dQ``
    over its ``q``)."""
    from brakelab.errors import ParameterError
    from brakelab.numeric import drum_brake as D2
    from brakelab.numeric import drum_brake_mbs as M
    from brakelab.numeric.brake_common import scipy_rhs_jac

    if p["release"] == "piston":
        raise ParameterError(
            "release", "piston", "", "armature or step (the audit has no piston law)"
        )
    var = M.variant(p)
    G = M._generated(var)
    nq = G["nq"]
    st = M.static_state(p)
    vals = M._values(p, st["F_s0"], p["stop"] == "stick", G["params"])
    extra = (*vals, *M._contact(p))
    rhs, _ = scipy_rhs_jac(G["rhs"], None, nq, extra)
    y0 = np.concatenate([M._initial_state(p, st["F_s0"], G, vals), [0.0]])
    A = Multibody(p, st["F_s0"], D2.rise(p), D2.sense(p), M.bushing_stiffness(p))
    return _audit(A, rhs, 2 * nq + 1, y0, t_end, inject, method, rtol, p, st["F_s0"])
