"""Tensions inside paper B: two printed statements that cannot both hold, checked.

Each entry of ``data/paper_B/tensions.toml`` quotes its two statements; this module
computes the check from the papers' printed values (``data/targets.toml``) and, where it
needs them, the braking-impulse identity E2 (:mod:`brakelab.numeric.engagement`) with
the brake's own data. :func:`tensions` returns ``[{"id", "kind", "claims", "quotes",
"check"}]``; :func:`lines` renders them for the report.
"""

from __future__ import annotations

from brakelab.data import load
from brakelab.report.targets import paper_value


def _fig14_vs_fig12(t) -> str:
    F3 = paper_value("B.fig14.F_case3")
    FB = paper_value("B.table5.F_B.model3d")
    kd = paper_value("B.fig12.Kd_case2")
    return (
        f"By the identity ({t['identity']}): the paper's {F3:g} N against 2 F_B = "
        f"{2 * FB:.1f} N of its own Table 5 (3-D) is a K_d of {F3 / (2 * FB):.4f}, no "
        f"overshoot, where Fig. 12 case 2 with the same inputs prints {kd:g}, a peak of "
        f"{kd * 2 * FB:.0f} N. The two statements cannot both hold."
    )


def _table3_vs_table4(t) -> str:
    from brakelab.numeric import drum_brake as DR

    p3, p4 = DR.case("table3"), DR.case("table4")
    c3 = DR.required_contact(
        p3, paper_value("B.table3.T_B.model3d"), paper_value("B.table3.t_B.model3d"), 0.5e-3
    )["release"]
    c4 = DR.required_contact(
        p4, paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d"), 0.5e-2
    )["release"]
    s3, s4 = DR.static_state(p3)["F_s0"], DR.static_state(p4)["F_s0"]
    return (
        f"Read as {t['reading']}: the braking-impulse identity E2 (any lever mass or "
        f"contact law) asks Table 3 for the first contact {min(c3):.4f}-{max(c3):.4f} s "
        f"after the release and Table 4 for {min(c4):.4f}-{max(c4):.4f} s (each +- half "
        f"its last printed digit). Both at the same gap lambda = 0.75 mm, and the levers "
        f"fly on the spring alone before the contact; Table 3's spring preload is the "
        f"lower ({s3:.0f} N against {s4:.0f} N), so its contact cannot come earlier. A "
        "tension, not an erratum: counted otherwise (the load torque from the contact "
        "only) the two come close."
    )


def _eq14_vs_eq18(t) -> str:
    return f"{t['identity']}."


_CHECKS = {
    "fig14_case3_vs_fig12_case2": _fig14_vs_fig12,
    "table3_vs_table4_first_contact": _table3_vs_table4,
    "eq14_vs_eq18_step_arguments": _eq14_vs_eq18,
}


def tensions() -> list[dict]:
    """Every tension of ``data/paper_B/tensions.toml`` with its computed check."""
    out = []
    for t in load("paper_B/tensions.toml")["tension"]:
        if len(t["quotes"]) != 2 or t["kind"] not in ("erratum", "tension"):
            raise ValueError(f"tension {t['id']}: two quotes and kind erratum or tension")
        out.append(
            {
                "id": t["id"],
                "kind": t["kind"],
                "claims": list(t["claims"]),
                "quotes": list(t["quotes"]),
                "check": _CHECKS[t["id"]](t),
            }
        )
    return out


def lines(items: list[dict], esc=str) -> list[str]:
    """The tensions as Markdown: kind, the claims, the check, the two statements quoted."""
    out = []
    for t in items:
        out += [f"- **{t['kind']}** ({esc(', '.join(t['claims']))}): {esc(t['check'])}", ""]
        for q in t["quotes"]:  # each statement its own quote
            out += [f"  > {esc(q)}", ""]
    return out
