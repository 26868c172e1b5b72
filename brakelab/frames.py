"""Precomputed frames: sliders that move a figure in the static book, with no kernel.

A :class:`FrameSet` is a figure function ``figure(**params) -> matplotlib Figure`` and
one or more :class:`Slider` s, each a short list of values (keep it to ~15). At book
build time :func:`write_frames` draws one small PNG per point of the slider grid and a
``manifest.json``; the ``frames`` directive (:mod:`brakelab.book`) puts the figure and
an ``<input type=range>`` per slider on the page, and ``book/_static/frames.js`` swaps
the picture when a slider moves — offline, from local files only.

Adding a figure is one registry entry::

    register(FrameSet(
        "B-kd-gap", "K_d against the gap", chapter="B_multibody_drum",
        figure=lambda gap_mm: my_plots.kd_vs_gap(gap_mm),
        sliders=[Slider("gap_mm", "gap [mm]", [0.3, 0.5, 0.7, 0.9, 1.1, 1.3])]))

Frames are cached (``$BRAKELAB_CACHE/frames``, keyed by the set, its slider values and
a hash of brakelab's source), so a rebuild redraws only what changed.
"""

from __future__ import annotations

import fnmatch
import functools
import hashlib
import itertools
import json
import os
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from brakelab.progress import track

#: every frame set, by name; the built-in ones (bottom of this module) join on :func:`registry`
REGISTRY: dict[str, FrameSet] = {}
DPI = 80
_BUILTIN_DONE = False


@dataclass
class Slider:
    """One slider of a frame set: a parameter of the figure function and its values.

    ``fmt`` formats a value for the label next to the slider; ``start`` is the index
    of the value shown first (default: the middle one).
    """

    name: str
    label: str
    values: Sequence[float]
    fmt: str = "{:g}"
    start: int | None = None

    def __post_init__(self):
        self.values = [float(v) for v in self.values]
        if not 2 <= len(self.values) <= 40:
            raise ValueError(f"slider {self.name}: 2 to 40 values, got {len(self.values)}")
        if self.start is None:
            self.start = len(self.values) // 2


@dataclass
class FrameSet:
    """A figure function and its sliders (see the module docstring)."""

    name: str
    title: str
    figure: Callable[..., object]
    sliders: list[Slider]
    chapter: str = ""
    caption: str = ""
    fixed: dict = field(default_factory=dict)

    def grid(self):
        """Every ``(index tuple, params)`` of the slider grid."""
        for idx in itertools.product(*(range(len(s.values)) for s in self.sliders)):
            yield idx, {s.name: s.values[i] for s, i in zip(self.sliders, idx, strict=True)}

    @property
    def size(self) -> int:
        n = 1
        for s in self.sliders:
            n *= len(s.values)
        return n


def register(fs: FrameSet) -> FrameSet:
    """Add a frame set to :data:`REGISTRY` (a later entry of the same name replaces it)."""
    REGISTRY[fs.name] = fs
    return fs


def registry() -> dict[str, FrameSet]:
    """All frame sets: the built-in ones (below) and any :func:`register` ed since."""
    if not _BUILTIN_DONE:
        _register_builtin()
    return REGISTRY


def select(pattern: str) -> list[FrameSet]:
    """The frame sets whose name matches ``pattern`` (a glob: ``B-closed-*``)."""
    return [fs for n, fs in sorted(registry().items()) if fnmatch.fnmatchcase(n, pattern)]


def frame_file(idx) -> str:
    """The file name of the frame at slider indices ``idx``: ``"3-0.png"``."""
    return "-".join(str(i) for i in idx) + ".png"


def _source_hash() -> str:
    """brakelab's whole source and its data files (a frame set's figure may call anything):
    :func:`brakelab.fingerprint.key`."""
    from brakelab import fingerprint
    from brakelab.data import data_dir

    return fingerprint.key(modules=tuple(fingerprint.package().files), data=(data_dir(),))[:16]


def _cache_root() -> Path | None:
    from brakelab.cache import cache_dir

    d = cache_dir()
    return None if d is None else d / "frames"


def _kept_frames(cached: Path, size: int) -> dict | None:
    """The manifest of the kept frame set ``cached`` if it is whole (a manifest that
    parses, ``size`` frame files that are not empty), else None: the set is drawn again
    and the broken copy removed."""
    try:
        manifest = json.loads((cached / "manifest.json").read_text())
        frames = [f for f in cached.iterdir() if f.name != "manifest.json"]
        if (
            isinstance(manifest, dict)
            and len(frames) == size
            and all(f.stat().st_size > 0 for f in frames)
        ):
            return manifest
    except (OSError, ValueError):
        pass
    shutil.rmtree(cached, ignore_errors=True)
    return None


def write_frames(fs: FrameSet, out: Path, log=lambda m: None) -> dict:
    """Draw every frame of ``fs`` into ``out/<name>/`` with its ``manifest.json``."""
    import matplotlib.pyplot as plt

    target = Path(out) / fs.name
    manifest = {
        "name": fs.name,
        "title": fs.title,
        "caption": fs.caption,
        "chapter": fs.chapter,
        "ext": "png",
        "sliders": [
            {
                "name": s.name,
                "label": s.label,
                "start": s.start,
                "values": s.values,
                "labels": [s.fmt.format(v) for v in s.values],
            }
            for s in fs.sliders
        ],
    }
    key = hashlib.sha256(
        json.dumps([manifest, fs.fixed, _source_hash(), DPI], sort_keys=True, default=str).encode()
    ).hexdigest()[:16]
    root = _cache_root()
    cached = root / f"{fs.name}-{key}" if root else None
    hit = _kept_frames(cached, fs.size) if cached is not None else None
    if hit is not None:
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(cached, target)
        return hit
    tmp = target.with_name(target.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    sizes = []
    for idx, params in track(fs.grid(), f"frames {fs.name}", total=fs.size, unit="frame"):
        fig = fs.figure(**fs.fixed, **params)
        try:
            fig.savefig(tmp / frame_file(idx), dpi=DPI, metadata={"Software": None})
            sizes.append(tuple(int(x) for x in fig.get_size_inches() * DPI))
        finally:
            plt.close(fig)
    manifest["width"], manifest["height"] = sizes[0]
    (tmp / "manifest.json").write_text(json.dumps(manifest, indent=1))
    if target.exists():
        shutil.rmtree(target)
    tmp.rename(target)
    if cached is not None:
        part = cached.with_name(f"{cached.name}.partial{os.getpid()}")
        try:
            shutil.copytree(target, part)  # complete before it gets its name
            if cached.exists():
                shutil.rmtree(cached)
            part.rename(cached)
        except OSError:  # a read-only or full cache only costs time; no partial copy left
            shutil.rmtree(part, ignore_errors=True)
    log(f"frames: {fs.name}: {fs.size} frame(s)")
    return manifest


def write_all(out: Path, pattern: str = "*", log=lambda m: None) -> list[dict]:
    """Write every registered frame set matching ``pattern`` into ``out``."""
    return [write_frames(fs, out, log) for fs in select(pattern)]


def html(manifest: dict, base: str) -> str:
    """The HTML of one frame set: the figure, a range input per slider, the value shown.

    ``base`` is the URL of the set's folder relative to the page (ends with ``/``).
    """
    from html import escape

    name = manifest["name"]
    sl = manifest["sliders"]
    start = [s["start"] for s in sl]
    first = base + frame_file(start)
    parts = [
        f'<figure class="bl-frames" data-name="{escape(name)}" '
        f'data-base="{escape(base)}" data-ext="{manifest["ext"]}">',
        f'<img class="bl-frame" src="{escape(first)}" alt="{escape(manifest["title"])}" '
        f'width="{manifest["width"]}" height="{manifest["height"]}">',
        '<div class="bl-sliders">',
    ]
    for k, s in enumerate(sl):
        sid = f"bl-{name}-{s['name']}"
        parts.append(
            f'<label class="bl-slider" for="{escape(sid)}"><span class="bl-label">'
            f"{escape(s['label'])}</span>"
            f'<input type="range" id="{escape(sid)}" name="{escape(s["name"])}" min="0" '
            f'max="{len(s["values"]) - 1}" step="1" value="{start[k]}" '
            f"data-labels='{escape(json.dumps(s['labels']), quote=True)}'>"
            f'<output for="{escape(sid)}">{escape(s["labels"][start[k]])}</output></label>'
        )
    parts.append("</div>")
    cap = manifest.get("caption") or ""
    parts.append(
        f"<figcaption><strong>{escape(manifest['title'])}.</strong> "
        f'{escape(cap)} <em class="bl-note">Precomputed: '
        f"{_count(sl)} frames, no kernel needed.</em></figcaption>"
    )
    parts.append("</figure>")
    return "\n".join(parts)


def _count(sl) -> int:
    n = 1
    for s in sl:
        n *= len(s["values"])
    return n


# --- the built-in frame sets ------------------------------------------------------------------
# One entry per figure; a chapter whose module does not exist yet is skipped (has()).
def has(module: str) -> bool:
    """True if ``module`` can be imported (a chapter whose code exists)."""
    import importlib.util

    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:
        return False


def _fig(w=6.4, h=3.8, ncols=1):
    import matplotlib.pyplot as plt

    return plt.subplots(1, ncols, figsize=(w, h), layout="constrained")


def _b_braking_time(J):
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.plots import closed_form as plots

    p = input_set("table3")
    fig, ax = _fig()
    plots.braking_time_vs_load(J, p["omega"], p["T_B"], p["T_R"], ax=ax)
    ax.set_ylim(0, 3.0)
    ax.set_title(f"Eq. (3) at $J$ = {J:g} kg·m², $T_B$ = {p['T_B']:.0f} N·m", fontsize=10)
    return fig


def _b_normal_forces(T_B):
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.plots import closed_form as plots

    p3, p5 = input_set("table3"), input_set("table5")
    fig, ax = _fig()
    plots.normal_forces_vs_mu(T_B, p3["R_d"], p5["R_o"], p5["R_i"], p5["k_f"], mu=p3["mu"], ax=ax)
    ax.set_ylim(0, 16)
    return fig


def _b_force_ratio(R_i_mm):
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.plots import closed_form as plots

    p3, p5 = input_set("table3"), input_set("table5")
    fig, ax = _fig()
    plots.normal_force_ratio(p3["R_d"], p5["R_o"], R_i_mm * 1e-3, p5["k_f"], ax=ax)
    ax.set_ylim(0.5, 3.5)
    ax.set_title(
        f"Eq. (13) for a pad from $R_i$ = {R_i_mm:g} mm to $R_o$ = {p5['R_o'] * 1e3:.0f} mm",
        fontsize=10,
    )
    return fig


_A_V0 = [10, 20, 30, 36, 40, 50, 60, 70, 80, 90, 100, 110, 120]  # km/h; 36 = paper A's


def _a_car(v0_kmh):
    """Paper A at one initial speed; the axes fit this frame (the time axis ends with the
    slower stop, the force axis at this run's largest link force), so 36 km/h fills the
    plot as 120 km/h does; the title says what moved."""
    from brakelab.plots import car as plots
    from brakelab.widgets.car import update

    std, dif = update({"v0": v0_kmh / 3.6})
    fig = plots.compare(std, dif)
    fig.set_size_inches(9, 5.4)
    runs = (std, dif)
    t_max = max(r.metrics.get("braking_time") or r.columns["t"][-1] for r in runs)
    axs = fig.axes
    for a in axs:
        a.set_xlim(0, 1.05 * t_max)
    f_max = max(max(abs(r.columns["F_C12"]).max(), abs(r.columns["F_C13"]).max()) for r in runs)
    for a in (axs[0], axs[1]):  # row-major: speeds on top, link forces below
        a.set_ylim(0, v0_kmh / 3.6 * 1.1)
    for a in (axs[2], axs[3]):
        a.set_ylim(-0.1 * f_max, 1.1 * f_max)
    fig.suptitle(
        f"Paper A, braking from $v_0$ = {v0_kmh:g} km/h: standard (left) and "
        "differential (right) brake; axes fit this speed",
        fontsize=11,
    )
    return fig


_B_GAPS = [0.3, 0.5, 0.7, 0.9, 1.1, 1.3]  # mm, paper B sec. 4.2: 0.3-1.3 mm
_B_MUS = [0.33, 0.38, 0.44, 0.5]  # paper B sec. 4.2: 0.33-0.5


@functools.cache
def _b_drum_run(gap_mm, mu, model="two-lever"):
    """The drum panel's scenario (:func:`brakelab.numeric.panels.drum_run`, the one the
    widget runs) at one frame's gap [mm] and mu."""
    from brakelab.numeric.panels import drum_run
    from brakelab.units import to_unit

    return drum_run(model, gap=to_unit(gap_mm, "mm", "m"), mu=mu)


def _b_drum_torque(gap_mm, mu, model="two-lever"):
    """The drum frame set's figure; ``model`` as the drum widget's (two-lever, multibody)."""
    from brakelab.plots.brake_common import torque_and_kd

    def run(g, m):
        return _b_drum_run(g, m, model)

    r = run(gap_mm, mu)
    start = (gap_mm, mu) == (_B_GAPS[0], _B_MUS[0])
    name = "TKT-300" if model == "two-lever" else "TKT-300 multibody"
    return torque_and_kd(
        r,
        None if start else run(_B_GAPS[0], _B_MUS[0]),
        _B_GAPS,
        {
            f"$K_d$ at $\\mu$ = {mu:g} (moves with μ)": [
                run(g, mu).metrics["Kd_max"] for g in _B_GAPS
            ]
        },
        gap_mm,
        r.metrics["Kd_max"],
        label=f"this frame: gap {gap_mm:g} mm, $\\mu$ = {mu:g}",
        ref_label=f"start of the sliders: gap {_B_GAPS[0]:g} mm, $\\mu$ = {_B_MUS[0]:g}",
        title=f"{name}: braking torque, gap {gap_mm:g} mm, $\\mu$ = {mu:g}",
        kd_title="$K_d$ against the gap (ring: this frame)",
        kd_label="$K_d$ (max over the shoes) [-]",
        t_max=max(run(g, min(_B_MUS)).t[-1] for g in _B_GAPS),
        T_top=max(run(g, max(_B_MUS)).T_B.max() for g in _B_GAPS),
        kd_top=max(run(g, m).metrics["Kd_max"] for g in _B_GAPS for m in _B_MUS),
    )


def _b_drum_mbs_torque(gap_mm, mu):
    return _b_drum_torque(gap_mm, mu, model="multibody")


_D_RUNOUTS = [0.0, 0.1, 0.25, 0.5]  # mm, paper B sec. 4.2: 0.25 mm studied
_D_GAPS = [0.3, 0.6, 0.9, 1.3]  # mm, paper B sec. 4.2: 0.3-1.3 mm


@functools.cache
def _b_disc_run(runout_mm, gap_mm):
    """The disc panel's scenario (:func:`brakelab.numeric.panels.disc_run`) at one frame."""
    from brakelab.numeric.panels import disc_run
    from brakelab.units import to_unit

    return disc_run(gap=to_unit(gap_mm, "mm", "m"), runout=to_unit(runout_mm, "mm", "m"))


def _b_disc_runout(runout_mm, gap_mm):
    from brakelab.plots.brake_common import torque_and_kd

    r = _b_disc_run(runout_mm, gap_mm)
    runs = {e: [_b_disc_run(e, g) for g in _D_GAPS] for e in _D_RUNOUTS}
    start = (runout_mm, gap_mm) == (0.0, _D_GAPS[0])
    return torque_and_kd(
        r,
        None if start else _b_disc_run(0.0, _D_GAPS[0]),
        _D_GAPS,
        {f"run-out {e:g} mm": [x.metrics["Kd_torque"] for x in rs] for e, rs in runs.items()},
        gap_mm,
        r.metrics["Kd_torque"],
        label=f"this frame: run-out {runout_mm:g} mm, gap {gap_mm:g} mm",
        ref_label=f"start of the sliders: round disc, gap {_D_GAPS[0]:g} mm",
        title=f"SIME 45K: braking torque, run-out {runout_mm:g} mm, gap {gap_mm:g} mm",
        kd_title="$K_d$ against the gap, 4 run-outs (ring: this frame)",
        kd_label="$K_d$ of the braking torque [-]",
        t_max=0.4,
        T_top=max(x.T_B.max() for rs in runs.values() for x in rs),
        kd_top=max(x.metrics["Kd_torque"] for rs in runs.values() for x in rs),
        same_note="run-out moves the friction radius,\nnot the pad forces (the lesson)",
    )


def _register_builtin() -> None:
    global _BUILTIN_DONE
    _BUILTIN_DONE = True
    if has("brakelab.plots.closed_form"):
        register(
            FrameSet(
                "B-closed-braking-time",
                "Braking time against the load torque",
                _b_braking_time,
                [Slider("J", "J [kg·m²]", [0.5, 1.0, 1.245, 2, 3, 4, 5, 6, 8, 10, 12], start=2)],
                chapter="B_closed_form",
                caption="Eq. (3), lifting and lowering, with ω and T_B of Table 3; move the "
                "reduced inertia J (1.245 kg·m² is the hoist of reference [2]).",
            )
        )
        register(
            FrameSet(
                "B-closed-normal-forces",
                "Normal force on one shoe and on one pad against μ",
                _b_normal_forces,
                [
                    Slider(
                        "T_B",
                        "T_B [N·m]",
                        [100, 200, 300, 373.14, 400, 500, 600, 700, 800, 900, 1000],
                        fmt="{:.0f}",
                        start=3,
                    )
                ],
                chapter="B_closed_form",
                caption="Eqs. (4) and (5) with the TKT-300 drum and the SIME 45K pad; move the "
                "braking torque T_B (373 N·m is Table 3's).",
            )
        )
        register(
            FrameSet(
                "B-closed-force-ratio",
                "N_2/N_1 against the equivalent friction radius",
                _b_force_ratio,
                [Slider("R_i_mm", "R_i [mm]", [40, 55, 70, 85, 100, 115, 130, 145], start=5)],
                chapter="B_closed_form",
                caption="Eq. (13) with the three friction-radius laws for the pad; move the "
                "pad's inner radius R_i (115 mm is the SIME 45K's).",
            )
        )
    if has("brakelab.widgets.car") and has("brakelab.plots.car"):
        register(
            FrameSet(
                "A-car-v0",
                "Speeds and link forces against time, over the initial speed",
                _a_car,
                [Slider("v0_kmh", "v₀ [km/h]", _A_V0, start=3)],
                chapter="A_differential_brake",
                caption="Paper A's three-mass model with the GAZ-3110 set: the standard "
                "(constant-force) brake against the differential brake; move the speed "
                "at which braking starts (36 km/h is the paper's). The axes fit each "
                "speed: read the numbers on the axes, not the heights, across frames.",
            )
        )
    if has("brakelab.numeric.panels") and has("brakelab.numeric.drum_brake"):
        register(
            FrameSet(
                "B-drum-gap-mu",
                "Drum-brake torque and K_d, over the gap and μ",
                _b_drum_torque,
                [
                    Slider("gap_mm", "gap [mm]", _B_GAPS, start=0),
                    Slider("mu", "μ [-]", _B_MUS, start=0),
                ],
                chapter="B_multibody_drum",
                caption="TKT-300, two-lever model (electromagnet, Fig. 12 case 3: lifting): the "
                "braking torque over time and the dynamic coefficient K_d against the shoe "
                "gap; "
                "move the gap and the friction coefficient (paper B, sec. 4.2 ranges).",
            )
        )
    if has("brakelab.numeric.panels") and has("brakelab.numeric.drum_brake_mbs"):
        register(
            FrameSet(
                "B-drum-mbs-gap-mu",
                "Multibody drum-brake torque and K_d, over the gap and μ",
                _b_drum_mbs_torque,
                [
                    Slider("gap_mm", "gap [mm]", _B_GAPS, start=0),
                    Slider("mu", "μ [-]", _B_MUS, start=0),
                ],
                chapter="B_multibody_drum",
                caption="TKT-300 with paper B's elements (shoe bushings, lining contact at 5 "
                "points, armature, Coulomb stop), the same inputs and figure as the "
                "two-lever frames: move the gap and the friction coefficient.",
            )
        )
    if has("brakelab.numeric.panels") and has("brakelab.numeric.disc_brake"):
        register(
            FrameSet(
                "B-disc-runout-gap",
                "Disc-brake torque and K_d, over the run-out and the gap",
                _b_disc_runout,
                [
                    Slider("runout_mm", "run-out [mm]", _D_RUNOUTS, start=0),
                    Slider("gap_mm", "gap [mm]", _D_GAPS, start=0),
                ],
                chapter="B_multibody_disc",
                caption="SIME 45K multibody model (Table 5 inputs, one caliper): the braking "
                "torque over time and K_d against the pad gap for four radial run-outs. "
                "The four K_d curves lie on each other: that is the lesson. Radial run-out "
                "moves the disc's friction radius, not the pad forces, so the disc brake "
                "does not feel it (the drum brake does, Fig. 10).",
            )
        )
