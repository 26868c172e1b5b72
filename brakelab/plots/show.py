"""Show a figure of the papers in a notebook: the picture once, then its caption.

``figure(ID, fig, caption)`` displays ``fig`` (PNG) and a Markdown caption headed by the
target ID, and closes the figure so the inline backend does not show it a second time.
The notebooks tag each such cell ``figure:ID`` (tests/test_figures.py counts them).
"""

from __future__ import annotations

DPI = 90  # the stored notebooks carry every picture: enough to read, small on disk


def figure(tid: str, fig, caption: str) -> None:
    """Display ``fig`` and ``caption`` (Markdown) for the target ``tid`` (e.g. ``B.fig7``)."""
    import matplotlib.pyplot as plt
    from IPython.display import Image, Markdown, display

    from brakelab.plots.render import savefig_bytes

    png = savefig_bytes(fig, "png", dpi=DPI, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    display(Image(data=png, format="png"))
    display(Markdown(f"**{_title(tid)}** {caption}"))


def _title(tid: str) -> str:
    """``"B.fig12"`` -> ``"Fig. 12 (paper B)."``; ``"A.fig4a"`` -> ``"Fig. 4a (paper A)."``."""
    paper, rest = tid.split(".", 1)
    return f"Fig. {rest.removeprefix('fig')} (paper {paper})."
