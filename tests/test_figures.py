"""Every figure of both papers is in its chapter, once, with a caption; no stored notebook
output refers to a remote URL.

Each figure cell of a committed notebook carries the tag ``figure:ID`` (ID a target of
kind ``curve``, ``figure`` or ``drawing`` named ``*.figN``) and shows one picture and one
caption naming that figure (``brakelab.plots.show.figure``)."""

import json
import re
from pathlib import Path

import pytest

from brakelab.targets import targets

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
FIGURE_ID = re.compile(r"^[AB]\.fig\d+[a-z]?$")

#: which chapter shows which of the papers' figures (Fig. 12 compares the drum and the disc
#: brake, so both multibody chapters show it)
CHAPTERS = {
    "A_differential_brake": {
        "A.fig1",
        "A.fig2",
        "A.fig3",
        "A.fig4a",
        "A.fig4b",
        "A.fig5a",
        "A.fig5b",
        "A.fig6a",
        "A.fig6b",
    },
    "B_closed_form": {"B.fig2"},
    "B_multibody_drum": {
        "B.fig1",
        "B.fig3",
        "B.fig5",
        "B.fig6",
        "B.fig7",
        "B.fig8",
        "B.fig9",
        "B.fig10",
        "B.fig11",
        "B.fig12",
        "B.fig15",
    },
    "B_multibody_disc": {"B.fig4", "B.fig12", "B.fig13", "B.fig14"},
}


def _cells(name):
    nb = json.loads((NOTEBOOKS / f"{name}.ipynb").read_text(encoding="utf-8"))
    return nb["cells"]


def _figure_tags(cell):
    return [
        t.split(":", 1)[1]
        for t in cell.get("metadata", {}).get("tags", [])
        if t.startswith("figure:")
    ]


def test_the_chapters_cover_every_figure_target():
    ids = {
        t
        for t, v in targets().items()
        if FIGURE_ID.match(t) and v.kind in ("curve", "figure", "drawing")
    }
    assert len(ids) == 9 + 15  # paper A: Figs. 1-3, 4a-6b; paper B: Figs. 1-15
    shown = set().union(*CHAPTERS.values())
    assert ids == shown, (sorted(ids - shown), sorted(shown - ids))
    drawings = {t for t, v in targets().items() if v.kind == "drawing"}
    assert drawings == {
        "A.fig1",
        "A.fig2",
        "A.fig3",
        "B.fig2",
        "B.fig3",
        "B.fig4",
        "B.fig5",
        "B.fig6",
    }


@pytest.mark.parametrize("name", sorted(CHAPTERS))
def test_each_figure_once_in_its_chapter(name):
    tagged = [t for c in _cells(name) for t in _figure_tags(c)]
    assert sorted(tagged) == sorted(CHAPTERS[name]), name  # every one, none twice


@pytest.mark.parametrize("name", sorted(CHAPTERS))
def test_figure_cells_show_one_picture_and_its_caption(name):
    for c in _cells(name):
        for tid in _figure_tags(c):
            outs = c.get("outputs", [])
            pics = [o for o in outs if "image/png" in o.get("data", {})]
            caps = [
                "".join(o["data"]["text/markdown"])
                for o in outs
                if "text/markdown" in o.get("data", {})
            ]
            assert len(pics) == 1, (name, tid, len(pics))
            assert len(caps) == 1, (name, tid)
            fig_no = tid.split(".fig", 1)[1]
            assert caps[0].startswith(f"**Fig. {fig_no} (paper {tid[0]}).**"), caps[0][:60]
            assert "The paper" in caps[0] and "**notice**" in caps[0].lower(), (tid, caps[0][:80])
            assert not [o for o in outs if o.get("output_type") == "error"]


def test_no_picture_is_shown_twice_in_a_cell():
    # an expression returning a Figure at the end of a cell shows it a second time
    for name in CHAPTERS:
        for c in _cells(name):
            pngs = [
                "".join(o["data"]["image/png"])
                for o in c.get("outputs", [])
                if "image/png" in o.get("data", {})
            ]
            assert len(pngs) == len(set(pngs)), (name, c["source"][:80])


REMOTE = re.compile(r"""(https?://|(?<![:\w])//(cdn|[\w-]+\.[\w.-]+/))""", re.I)


def test_remote_pattern_finds_what_it_must():
    assert REMOTE.search('<link href="https://cdnjs.cloudflare.com/x.css">')
    assert REMOTE.search('<link href="//cdn.example.org/fa.css">')
    assert not REMOTE.search("a/b // comment; 3 // 2")


@pytest.mark.parametrize("path", sorted(NOTEBOOKS.glob("*.ipynb")), ids=lambda p: p.stem)
def test_no_output_refers_to_a_remote_url(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for c in nb["cells"]:
        for o in c.get("outputs", []):
            for mime, v in o.get("data", {}).items():
                if mime.startswith("image/"):
                    continue  # base64 pictures
                text = "".join(v) if isinstance(v, list) else json.dumps(v)
                m = REMOTE.search(text)
                assert not m, (path.name, mime, text[max(0, m.start() - 60) : m.end() + 40])
            text = "".join(o.get("text", ""))
            assert not REMOTE.search(text), (path.name, text[:120])


def test_chapter_a_renders_the_mass_and_stiffness_matrices():
    # sp.Eq(Symbol, Matrix) evaluates to False: the chapter once printed "False False"
    cell = next(
        c for c in _cells("A_differential_brake") if "S.mass_stiffness()" in "".join(c["source"])
    )
    latex = [
        "".join(o["data"]["text/latex"])
        for o in cell["outputs"]
        if "text/latex" in o.get("data", {})
    ]
    assert any("M = " in s and "matrix" in s for s in latex)
    assert any("K = " in s and "C_{T}" in s for s in latex)
    shown = [
        "".join(o.get("data", {}).get("text/plain", "")) + "".join(o.get("text", ""))
        for o in cell["outputs"]
    ]
    assert not any(s.strip() == "False" for s in shown) and "False" not in " ".join(latex)


def test_animation_is_stored_offline():
    cell = next(c for c in _cells("B_multibody_drum") if "html_player" in "".join(c["source"]))
    html = "".join(cell["outputs"][0]["data"]["text/html"])
    assert html.count("data:image/png;base64,") > 10 and "<link" not in html
