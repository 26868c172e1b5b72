"""A drawing of the TKT-300 (drum, levers, shoes, spring) at any instant of a run,
and an animation of the closing and the impact (matplotlib only, nothing fetched).

Displacements of millimetres on a 300 mm drum are invisible at scale: the lever
rotations and the gap are drawn magnified by ``exaggerate`` (stated on the figure).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation  # noqa: E402


def _geometry(p, th1, th2, phi, exaggerate):
    R, hs, H = p["R_d"], p["h_s"], p["H"]
    xp = R + 0.03  # pivots just outside the shoes (drawing only)
    out = []
    for s, th in ((-1, th1), (1, th2)):
        a = exaggerate * th
        piv = np.array([s * xp, -hs])
        top = piv + H * np.array([-s * math.sin(a), math.cos(a)])
        pin = piv + hs * np.array([-s * math.sin(a), math.cos(a)])
        out.append((piv, pin, top))
    return out


def _shoe_shifts(run, i, pins, exaggerate):
    """Horizontal shift of each shoe's arc from its released place [m, drawn]: the pin's
    (two-lever model: the shoe is fused to its lever), or the shoe's own inward
    displacement ``x_sh`` (multibody model: the shoe on its bushing)."""
    names = tuple(getattr(run, "q_names", ()))
    out = []
    for k, (pin, s) in enumerate(zip(pins, (-1, 1), strict=True)):
        name = f"x_sh{k + 1}"
        if name in names:
            out.append(-s * exaggerate * float(run.y[names.index(name), i]))
        else:
            out.append(pin[0] - s * (run.params["R_d"] + 0.03))
    return out


def draw(run, i=-1, ax=None, exaggerate=40.0):
    """Draw the brake at sample ``i`` of ``run`` (a
    :class:`~brakelab.numeric.drum_brake.DrumRun` or a multibody
    :class:`~brakelab.numeric.drum_brake_mbs.MBSRun`: the first three states of both are
    the drum angle and the lever angles)."""
    p = run.params
    if ax is None:
        fig, ax = plt.subplots(figsize=(4.6, 5.4), layout="constrained")
    ax.clear()
    phi, th1, th2 = run.y[0, i], run.y[1, i], run.y[2, i]
    R = p["R_d"]
    lam = p["gap"] * exaggerate
    tt = np.linspace(0, 2 * np.pi, 200)
    e, o = p["runout"] * exaggerate, p["ovality"] * exaggerate
    r = R + o * np.cos(tt - phi - p["phi_o"]) ** 2
    cx, cy = e * math.cos(phi + p["phi_e"]), e * math.sin(phi + p["phi_e"])
    ax.fill(cx + r * np.cos(tt), cy + r * np.sin(tt), color="0.85", ec="k", lw=1)
    ax.plot([cx, cx + R * math.cos(phi)], [cy, cy + R * math.sin(phi)], "k-", lw=1)
    geo = _geometry(p, th1, th2, phi, exaggerate)
    shifts = _shoe_shifts(run, i, [g[1] for g in geo], exaggerate)
    for k, ((piv, _pin, top), s) in enumerate(zip(geo, (-1, 1), strict=False)):
        ax.plot(
            *zip(piv, top, strict=False), color="C0" if k else "C3", lw=4, solid_capstyle="round"
        )
        ax.plot(*piv, "ks")
        # shoe: an arc of the wrap angle, at the gap from the drum, moved with the pin
        half = p["wrap"] / 2
        ang = np.linspace(-half, half, 30) + (math.pi if s < 0 else 0.0)
        du = shifts[k]
        rr = R + lam
        ax.plot(rr * np.cos(ang) + du, rr * np.sin(ang), color="C1", lw=6)
        if k == 0 and p["actuator"] == "magnet" and p["m_M"] > 0:
            ax.add_patch(
                plt.Rectangle(
                    (piv[0] - 0.12, piv[1] + p["h_M"] - 0.05), 0.1, 0.1, color="C3", alpha=0.6
                )
            )
    (_, _, t1), (_, _, t2) = geo
    ax.plot([t1[0], t2[0]], [t1[1], t2[1]], "k:", lw=1.5)
    zz = np.linspace(0, 1, 60)
    ax.plot(t1[0] + (t2[0] - t1[0]) * zz, t1[1] + 0.012 * np.sin(2 * np.pi * 8 * zz), "g-", lw=1)
    ax.set_aspect("equal")
    ax.set_xlim(-0.35, 0.35)
    ax.set_ylim(-p["h_s"] - 0.05, p["H"] - p["h_s"] + 0.05)
    ax.set_title(
        f"t = {run.t[i]:.3f} s, N = {run.N[0, i]:.0f} / {run.N[1, i]:.0f} N\n"
        f"(gap and lever motion x{exaggerate:g}; red: lever with the electromagnet)",
        fontsize=8,
    )
    ax.axis("off")
    return ax.figure


def animate(run, frames=60, t_max=None, exaggerate=40.0):
    """A FuncAnimation of the closing and the impact (use ``.to_jshtml()`` in a notebook)."""
    t_max = t_max or min(run.t[-1], 0.2)
    ts = np.linspace(0, t_max, frames)
    idx = np.searchsorted(run.t, ts).clip(0, len(run.t) - 1)
    fig, ax = plt.subplots(figsize=(4.6, 5.4), layout="constrained")

    def update(k):
        draw(run, idx[k], ax=ax, exaggerate=exaggerate)
        return ()

    return FuncAnimation(fig, update, frames=frames, interval=80, blit=False)


def html_player(run, frames=40, t_max=None, exaggerate=40.0, interval_ms=120, dpi=70) -> str:
    """The closing as a self-contained HTML player: ``frames`` PNGs of :func:`draw` embedded
    as data URIs, a range slider and play/pause buttons (plain text, a few lines of inline
    script). Nothing is loaded from anywhere: no stylesheet, font or script link. Without
    script (an untrusted notebook) the first frame shows."""
    import base64
    import json
    import uuid

    t_max = t_max or min(run.t[-1], 0.2)
    ts = np.linspace(0, t_max, frames)
    idx = np.searchsorted(run.t, ts).clip(0, len(run.t) - 1)
    from brakelab.plots.render import savefig_bytes

    uris = []
    for i in idx:  # a new figure a frame: each frame's picture depends on its sample alone
        fig, ax = plt.subplots(figsize=(4.6, 5.4), layout="constrained")  # (kept on disk)
        draw(run, int(i), ax=ax, exaggerate=exaggerate)
        png = savefig_bytes(fig, "png", dpi=dpi, metadata={"Software": None})
        plt.close(fig)
        uris.append("data:image/png;base64," + base64.b64encode(png).decode())
    uid = "bl" + uuid.uuid5(uuid.NAMESPACE_OID, f"{t_max}-{frames}-{len(run.t)}").hex[:10]
    labels = [f"t = {t:.3f} s" for t in run.t[idx]]
    return f"""<div id="{uid}" style="display:inline-block;text-align:center">
<img src="{uris[0]}" alt="TKT-300 closing, frame 0" style="display:block">
<button type="button" data-act="play">&#9654; play</button>
<button type="button" data-act="pause">&#10074;&#10074; pause</button>
<input type="range" min="0" max="{frames - 1}" value="0" step="1" style="width:60%">
<span>{labels[0]}</span>
</div>
<script>
(function() {{
  var root = document.getElementById("{uid}"); if (!root) return;
  var F = {json.dumps(uris)}, L = {json.dumps(labels)};
  var img = root.querySelector("img"), s = root.querySelector("input"),
      out = root.querySelector("span"), timer = null;
  function show(k) {{ img.src = F[k]; s.value = k; out.textContent = L[k]; }}
  s.addEventListener("input", function() {{ show(+s.value); }});
  root.querySelector('[data-act="play"]').onclick = function() {{
    if (timer) return;
    timer = setInterval(function() {{ show((+s.value + 1) % F.length); }}, {interval_ms});
  }};
  root.querySelector('[data-act="pause"]').onclick = function() {{
    clearInterval(timer); timer = null;
  }};
}})();
</script>"""
