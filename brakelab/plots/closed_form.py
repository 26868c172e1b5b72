"""Figures of paper B's closed-form relations (Eqs. 3-8, 12, 13).

Each function draws on a given matplotlib Axes (or makes a figure) from numbers; the
formulas come from :mod:`brakelab.numeric.closed_form`.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from brakelab.numeric import closed_form as cf

LIFT, LOWER = "tab:blue", "tab:red"


def _ax(ax):
    if ax is None:
        _, ax = plt.subplots(figsize=(5.2, 3.6), layout="constrained")
    return ax


def braking_time_vs_load(J, omega, T_B, T_R=None, ax=None, T_R_max=None):
    """Braking time t_B against the load torque T_R, lifting and lowering (Eq. 3).

    Lowering, the time grows without bound as T_R approaches T_B; past it the
    brake cannot hold the load (shaded).
    """
    ax = _ax(ax)
    T_R_max = T_R_max or 1.5 * T_B
    tr = np.linspace(0.0, T_R_max, 400)
    up = cf.braking_time(J, omega, T_B, tr, "lifting")
    down = cf.braking_time(J, omega, T_B, tr, "lowering", stop_required=False)
    down = np.where(np.isfinite(down), down, np.nan)
    ax.plot(tr, up, color=LIFT, label="lifting, $T_B + T_R$")
    ax.plot(tr, down, color=LOWER, label="lowering, $T_B - T_R$")
    ax.axvspan(T_B, T_R_max, color="0.85", label="lowering: no stop ($T_R \\geq T_B$)")
    if T_R is not None and 0 <= T_R <= T_R_max:
        ax.plot([T_R], [cf.braking_time(J, omega, T_B, T_R, "lifting")], "o", color=LIFT)
        if T_R < T_B:
            ax.plot([T_R], [cf.braking_time(J, omega, T_B, T_R, "lowering")], "o", color=LOWER)
    top = 6 * cf.braking_time(J, omega, T_B, 0.0)
    ax.set(
        xlabel="load torque $T_R$ [N·m]",
        ylabel="braking time $t_B$ [s]",
        ylim=(0, top),
        xlim=(0, T_R_max),
        title="Eq. (3): $t_B = J\\omega/(T_B \\pm T_R)$",
    )
    ax.legend(fontsize=8, loc="upper left")
    return ax


def disc_vs_drum_time(J_1, J_drum, J_disc, ax=None, J_max=None):
    """Disc- vs drum-brake braking time ratio t_B2/t_B1 against the hoist inertia (Eq. 12)."""
    ax = _ax(ax)
    J_max = J_max or max(3 * J_1, 2.0)
    j = np.linspace(max(J_drum - J_disc, 1e-3) * 1.05, J_max, 300)
    ratio = cf.disc_braking_time_from_drum(1.0, j, J_drum, J_disc)
    ax.plot(j, ratio, color="tab:green")
    ax.plot(
        [J_1], [cf.disc_braking_time_from_drum(1.0, J_1, J_drum, J_disc)], "o", color="tab:green"
    )
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set(
        xlabel="reduced inertia with the drum brake $J_1$ [kg·m²]",
        ylabel="$t_{B2}/t_{B1}$ [-]",
        ylim=(0, 1.05),
        title="Eq. (12): $t_{B2}/t_{B1} = 1 - (J_{drum}-J_{disc})/J_1$",
    )
    return ax


def normal_force_ratio(R_d, R_o, R_i, k_f=1.0, ax=None):
    """N_2/N_1 against the equivalent friction radius R_e (Eq. 13), the pad radii marked."""
    ax = _ax(ax)
    re = np.linspace(0.3 * R_d, 1.2 * R_d, 300)
    ax.plot(re * 1e3, cf.normal_force_ratio(R_d, re), color="tab:purple")
    for law, mk, lab in (
        ("wear", "o", "uniform wear, Eq. (7)"),
        ("pressure", "s", "uniform pressure (correct Eq. 8)"),
        ("eq8-printed", "x", "Eq. (8) as printed"),
    ):
        r = cf.equivalent_radius(cf.friction_radius(R_o, R_i, law), k_f)
        ax.plot([r * 1e3], [cf.normal_force_ratio(R_d, r)], mk, color="k", label=lab)
    ax.axvspan(R_i * 1e3, R_o * 1e3, color="0.9", label="on the pad")
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set(
        xlabel="equivalent friction radius $R_e$ [mm]",
        ylabel="$N_2/N_1$ [-]",
        title="Eq. (13): $N_2 = N_1 R_d / R_e$",
    )
    ax.legend(fontsize=8)
    return ax


def normal_forces_vs_mu(T_B, R_d, R_o, R_i, k_f=1.0, z=2, mu=None, ax=None):
    """Normal force on one shoe (Eq. 4) and one pad (Eq. 5) against the friction coefficient."""
    ax = _ax(ax)
    m = np.linspace(0.25, 0.6, 200)
    r_e = cf.equivalent_radius(cf.friction_radius(R_o, R_i, "wear"), k_f)
    ax.plot(m, cf.drum_normal_force(T_B, m, 2 * R_d) / 1e3, label="drum, one shoe $N_1$")
    ax.plot(m, cf.disc_normal_force(T_B, m, r_e, z) / 1e3, label="disc, one pad $N_2$")
    if mu is not None:
        ax.axvline(mu, color="0.5", lw=0.8, ls="--")
    ax.set(
        xlabel="friction coefficient $\\mu$ [-]",
        ylabel="normal force [kN]",
        title=f"Eqs. (4), (5) at $T_B$ = {T_B:.0f} N·m",
    )
    ax.legend(fontsize=8)
    return ax


def friction_radius_laws(R_o, ax=None):
    """R_ave/R_o against R_i/R_o: uniform wear, uniform pressure, and the printed Eq. (8)."""
    ax = _ax(ax)
    x = np.linspace(0.05, 0.95, 200)
    for law, lab, ls in (
        ("wear", "uniform wear, Eq. (7)", "-"),
        ("pressure", "uniform pressure, derived", "-"),
        ("eq8-printed", "Eq. (8) as printed", "--"),
    ):
        ax.plot(x, cf.friction_radius(R_o, x * R_o, law) / R_o, ls, label=lab)
    ax.fill_between(x, x, 1, color="0.92", label="on the pad $R_i \\leq R \\leq R_o$")
    ax.set(
        xlabel="$R_i/R_o$ [-]",
        ylabel="$R_{ave}/R_o$ [-]",
        title="Average friction radius of an annular pad",
    )
    ax.legend(fontsize=8)
    return ax


#: the slider panel's ranges [SI] (the explorer passes its sliders' ranges): J [kg m^2],
#: omega [1/s], T_B and T_R [N m], the pad radii R [m]
RANGES = {
    "J": (0.3, 15.0),
    "omega": (10.0, 160.0),
    "T_B": (100.0, 1000.0),
    "T_R": (0.0, 800.0),
    "R": (0.04, 0.2),
}


class Overview:
    """The four closed-form panels of the slider panel, made once and updated in place.

    :meth:`figure` draws them for one parameter set; :meth:`update` puts another set's
    numbers into the same artists (``set_data``, patches moved), so a kept figure
    (:class:`brakelab.plots.kept.KeptFigure`) redraws only the curves. The axes span
    what the sliders can reach (``ranges``), so they stay while a slider moves and the
    curves move in them: Eq. (3) over the T_R range, its braking time on a log scale
    over the times the J, omega, T_B and T_R ranges give; Eq. (12) over the J range
    (log scale); Eq. (13) over the pad radii's range; Eqs. (4)-(5) over the μ range,
    the force axis held while the curves fill it (:func:`brakelab.plots.kept.hold_limits`;
    it rescales when T_B or the pad moves far). ``v`` holds ``J, omega, T_B, T_R, mu,
    R_o, R_i`` [SI] and ``fixed`` ``R_d, J_drum, J_disc, k_f`` [SI].
    """

    def __init__(self, fixed: dict, ranges: dict | None = None):
        self.fixed = dict(fixed)
        self.ranges = {**RANGES, **(ranges or {})}
        self.a: dict = {}

    # -- numbers -------------------------------------------------------------------
    def time_limits(self) -> tuple:
        """Eq. (3)'s axes: the T_R range [N m]; the braking times [s] from the shortest
        (J and omega least, T_B + T_R most) to the longest lifting stop (J and omega
        most, T_B least, T_R = 0), widened to whole decades."""
        r = self.ranges
        lo = r["J"][0] * r["omega"][0] / (r["T_B"][1] + r["T_R"][1])
        hi = r["J"][1] * r["omega"][1] / r["T_B"][0]
        return r["T_R"], (10.0 ** np.floor(np.log10(lo)), 10.0 ** np.ceil(np.log10(hi)))

    @staticmethod
    def time_curves(v, T_R_max, n=300):
        """T_R [N m] and t_B [s] lifting and lowering (Eq. 3; NaN where no stop), and
        the points at the slider's T_R ((x, y) lists, empty where there is none)."""
        tr = np.linspace(0.0, T_R_max, n)
        near = v["T_B"] * (1.0 - np.geomspace(1e-4, 0.05, 30))  # up the asymptote
        tr = np.union1d(tr, near[near <= T_R_max])
        up = cf.braking_time(v["J"], v["omega"], v["T_B"], tr, "lifting")
        down = cf.braking_time(v["J"], v["omega"], v["T_B"], tr, "lowering", stop_required=False)
        down = np.where(np.isfinite(down) & (down > 0), down, np.nan)
        T_R = v["T_R"]
        p_up = (
            ([T_R], [cf.braking_time(v["J"], v["omega"], v["T_B"], T_R, "lifting")])
            if 0 <= T_R <= T_R_max
            else ([], [])
        )
        p_down = (
            ([T_R], [cf.braking_time(v["J"], v["omega"], v["T_B"], T_R, "lowering")])
            if 0 <= T_R < v["T_B"]
            else ([], [])
        )
        return tr, up, down, p_up, p_down

    def ratio_curve(self, v, n=200):
        """J_1 [kg m^2] over the J range, t_B2/t_B1 (Eq. 12), and the point at the slider."""
        f, (j0, j1) = self.fixed, self.ranges["J"]
        j = np.geomspace(max(j0, 1.05 * (f["J_drum"] - f["J_disc"])), j1, n)
        r = cf.disc_braking_time_from_drum(1.0, j, f["J_drum"], f["J_disc"])
        p = cf.disc_braking_time_from_drum(1.0, v["J"], f["J_drum"], f["J_disc"])
        return j, r, ([v["J"]], [p])

    LAWS = (
        ("wear", "o", "uniform wear, Eq. (7)"),
        ("pressure", "s", "uniform pressure (correct Eq. 8)"),
        ("eq8-printed", "x", "Eq. (8) as printed"),
    )

    def radius_points(self, v) -> list:
        """(R_e [mm], N_2/N_1) of each friction-radius law for the slider's pad."""
        f = self.fixed
        out = []
        for law, _, _ in self.LAWS:
            r = cf.equivalent_radius(cf.friction_radius(v["R_o"], v["R_i"], law), f["k_f"])
            out.append(([r * 1e3], [cf.normal_force_ratio(f["R_d"], r)]))
        return out

    def force_curves(self, v, n=200):
        """μ [-] and the normal force on one shoe (Eq. 4) and one pad (Eq. 5) [kN]."""
        f = self.fixed
        m = np.linspace(0.25, 0.6, n)
        r_e = cf.equivalent_radius(cf.friction_radius(v["R_o"], v["R_i"], "wear"), f["k_f"])
        return (
            m,
            cf.drum_normal_force(v["T_B"], m, 2 * f["R_d"]) / 1e3,
            cf.disc_normal_force(v["T_B"], m, r_e, 2) / 1e3,
        )

    @staticmethod
    def force_limits(n1, n2) -> tuple:
        """The force axis [kN] as the curves ask: from 0 to 8 % above the larger."""
        return 0.0, 1.08 * max(float(np.max(n1)), float(np.max(n2)))

    # -- drawing ----------------------------------------------------------------------
    def figure(self, v):
        """The 2 x 2 figure for ``v`` (see the class)."""
        fig, axs = plt.subplots(2, 2, figsize=(10, 7), layout="constrained")
        a, f, rng = self.a, self.fixed, self.ranges
        # Eq. (3)
        ax = a["time"] = axs[0, 0]
        (x0, x1), ylim = self.time_limits()
        tr, up, down, p_up, p_down = self.time_curves(v, x1)
        (a["up"],) = ax.plot(tr, up, color=LIFT, label="lifting, $T_B + T_R$")
        (a["down"],) = ax.plot(tr, down, color=LOWER, label="lowering, $T_B - T_R$")
        a["nostop"] = ax.axvspan(
            v["T_B"], max(x1, v["T_B"]), color="0.85", label="lowering: no stop ($T_R \\geq T_B$)"
        )
        (a["p_up"],) = ax.plot(*p_up, "o", color=LIFT)
        (a["p_down"],) = ax.plot(*p_down, "o", color=LOWER)
        ax.set(
            xlabel="load torque $T_R$ [N·m]",
            ylabel="braking time $t_B$ [s]",
            yscale="log",
            xlim=(x0, x1),
            ylim=ylim,
            title="Eq. (3): $t_B = J\\omega/(T_B \\pm T_R)$",
        )
        ax.yaxis.set_major_formatter(_plain)
        ax.grid(which="major", alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        # Eq. (12)
        ax = a["ratio"] = axs[0, 1]
        j, r, p = self.ratio_curve(v)
        ax.plot(j, r, color="tab:green")
        (a["p_ratio"],) = ax.plot(*p, "o", color="tab:green")
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set(
            xscale="log",
            xlim=rng["J"],
            ylim=(0, 1.05),
            xlabel="reduced inertia with the drum brake $J_1$ [kg·m²]",
            ylabel="$t_{B2}/t_{B1}$ [-]",
            title="Eq. (12): $t_{B2}/t_{B1} = 1 - (J_{drum}-J_{disc})/J_1$",
        )
        ax.set_xticks([t for t in (0.3, 0.5, 1, 2, 5, 10, 15) if rng["J"][0] <= t <= rng["J"][1]])
        ax.xaxis.set_major_formatter(_plain)
        ax.xaxis.set_minor_formatter("")
        ax.grid(which="major", alpha=0.3)
        # Eq. (13)
        ax = a["nratio"] = axs[1, 0]
        re = np.linspace(*rng["R"], 200)
        ratio = cf.normal_force_ratio(f["R_d"], re)
        (a["eq13"],) = ax.plot(re * 1e3, ratio, color="tab:purple")
        a["p_laws"] = [
            ax.plot(*pt, mk, color="k", label=lab)[0]
            for pt, (_, mk, lab) in zip(self.radius_points(v), self.LAWS, strict=True)
        ]
        a["pad"] = ax.axvspan(v["R_i"] * 1e3, v["R_o"] * 1e3, color="0.9", label="on the pad")
        a["eq13_one"] = ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set(
            xlim=(rng["R"][0] * 1e3, rng["R"][1] * 1e3),
            ylim=(0.0, 1.05 * float(ratio.max())),
            xlabel="equivalent friction radius $R_e$ [mm]",
            ylabel="$N_2/N_1$ [-]",
            title="Eq. (13): $N_2 = N_1 R_d / R_e$",
        )
        ax.legend(fontsize=8, loc="lower left")
        # Eqs. (4), (5)
        ax = a["forces"] = axs[1, 1]
        m, n1, n2 = self.force_curves(v)
        (a["n1"],) = ax.plot(m, n1, label="drum, one shoe $N_1$")
        (a["n2"],) = ax.plot(m, n2, label="disc, one pad $N_2$")
        a["mu"] = ax.axvline(v["mu"], color="0.5", lw=0.8, ls="--")
        ax.set(
            xlim=(m[0], m[-1]),
            ylim=self.force_limits(n1, n2),
            xlabel="friction coefficient $\\mu$ [-]",
            ylabel="normal force [kN]",
            title="Eqs. (4), (5): normal force for the braking torque $T_B$",
        )
        ax.legend(fontsize=8, loc="upper right")
        # what update() moves, and what lies over a moving patch: kept figures draw these
        # every frame over a background of the rest
        for k in (
            "up",
            "down",
            "nostop",
            "p_up",
            "p_down",
            "p_ratio",
            "pad",
            "eq13",
            "eq13_one",
            "n1",
            "n2",
            "mu",
        ):
            a[k].set_animated(True)
        for line in a["p_laws"]:
            line.set_animated(True)
        return fig

    def update(self, v) -> None:
        """Put the numbers for ``v`` into the artists of :meth:`figure`."""
        from brakelab.plots.kept import hold_limits

        a = self.a
        x1 = a["time"].get_xlim()[1]
        tr, up, down, p_up, p_down = self.time_curves(v, x1)
        a["up"].set_data(tr, up)
        a["down"].set_data(tr, down)
        a["nostop"].set_x(v["T_B"])
        a["nostop"].set_width(max(x1 - v["T_B"], 0.0))
        a["p_up"].set_data(*p_up)
        a["p_down"].set_data(*p_down)
        _, _, p = self.ratio_curve(v, n=2)
        a["p_ratio"].set_data(*p)
        for line, pt in zip(a["p_laws"], self.radius_points(v), strict=True):
            line.set_data(*pt)
        a["pad"].set_x(v["R_i"] * 1e3)
        a["pad"].set_width((v["R_o"] - v["R_i"]) * 1e3)
        m, n1, n2 = self.force_curves(v)
        a["n1"].set_data(m, n1)
        a["n2"].set_data(m, n2)
        a["mu"].set_xdata([v["mu"], v["mu"]])
        ax = a["forces"]
        held = hold_limits(ax.get_ylim(), self.force_limits(n1, n2))
        if tuple(held) != tuple(ax.get_ylim()):  # setting equal limits marks them stale
            ax.set_ylim(*held)


def _plain(x, _pos=None) -> str:
    """A tick label as the number itself (0.001, 0.5, 10), not a power of ten."""
    return f"{x:g}"


def overview(J, omega, T_B, T_R, mu, R_o, R_i, R_d, J_drum, J_disc, k_f=1.0, ranges=None):
    """The four closed-form panels the slider panel shows, for one parameter set
    (:class:`Overview`; SI units; ``ranges`` as :data:`RANGES`)."""
    fixed = dict(R_d=R_d, J_drum=J_drum, J_disc=J_disc, k_f=k_f)
    return Overview(fixed, ranges).figure(
        dict(J=J, omega=omega, T_B=T_B, T_R=T_R, mu=mu, R_o=R_o, R_i=R_i)
    )
