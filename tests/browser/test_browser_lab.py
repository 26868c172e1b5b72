"""Each notebook, opened in JupyterLab in a real headless Chromium: run all cells; no
error output; every widget rendered; moving a slider changes the figure.

How fast a panel answers is measured, not asserted: for every panel with sliders the
test drags the first slider ``MOVES`` times and takes, in the page's own clock, the
time from the pointer event that set the value the kernel drew (the release for a
slider that sends its value when let go, the move for one that sends it while dragged)
to the first ``load`` of the panel's new figure in the DOM; with the kernel's messages
(their dates in the kernel's clock) it splits that time into stages (:data:`STAGES`,
:func:`move_latency`). It reads the split the panel printed for that move (solve,
redraw, draw, encode; :func:`brakelab.widgets.panel.timing_note`). The figures go to
``benchmarks/results/browser_sliders.json``, which ``benchmarks/run.py`` shows against
the target (issue 14: 100 ms).

The notebooks are copies in a temporary workspace (see the ``lab`` fixture); the list is
whatever ``notebooks/*.ipynb`` holds, so a new chapter is tested without touching this
file.
"""

from __future__ import annotations

import json
import os
import re
import statistics
import time

import pytest

from tests.browser.browser_util import NOTEBOOKS, ROOT, drain_logs

#: how long to wait for a figure to change at all after a slider is released (a
#: functional timeout, far above any speed of interest: the speed is measured)
REDRAW_TIMEOUT = 30.0
RUN_ALL_TIMEOUT = 900
#: slider moves measured per panel (each to a value not shown before), and how far [px]
MOVES = 5
STEP_PX = 18
#: how long after a move's first new figure its last part and the panel's message are
#: waited for [s] (a panel may send its figure in parts; the kernel is idle well before)
SETTLE = 0.4
#: where the measured latencies go (read by benchmarks/run.py; not tracked)
RESULTS = ROOT / "benchmarks" / "results" / "browser_sliders.json"

# in-page clock: every pointer event, the kernel's messages (the widget's value sent; the
# kernel busy with it, in the kernel's clock; the new figure's bytes, sent and received)
# and, for each <img> inside the widget, its new ``src`` and its ``load``
JS_WATCH = """
const root = arguments[0];
window.__bl = {inputs: [], sends: [], busy: [], images: [], srcs: [], loads: []};
if (!window.__blUp) {
  window.__blUp = true;
  for (const ev of ['pointerdown', 'pointermove', 'pointerup']) {
    document.addEventListener(ev, () => { window.__bl.inputs.push(performance.now()); },
                              true);
  }
}
const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
// the kernel's clock (a message's date) in the page's: by the wall clock now (the page's
// time origin drifts from it over a long session)
const page = iso => Date.parse(iso) - Date.now() + performance.now();
if (kernel && !kernel.__blHooked) {
  // anyMessage: a message sent, or received as soon as it is read off the socket
  kernel.__blHooked = true;
  kernel.anyMessage.connect((_, a) => {
    const bl = window.__bl, now = performance.now(), m = a.msg, t = m.header.msg_type;
    if (a.direction === 'send') {
      if (t === 'comm_msg') bl.sends.push(now);
    } else if (t === 'status' && m.content.execution_state === 'busy' && m.parent_header
               && m.parent_header.msg_type === 'comm_msg') {
      bl.busy.push(page(m.header.date));
    } else if (t === 'comm_msg' && m.buffers && m.buffers.length) {
      bl.images.push([page(m.header.date), now]);
    }
  });
}
root.querySelectorAll('img').forEach(img => {
  if (img.__blWatched) return;
  img.__blWatched = true;
  img.addEventListener('load', () => { window.__bl.loads.push(performance.now()); });
  new MutationObserver(() => { window.__bl.srcs.push(performance.now()); })
    .observe(img, {attributes: true, attributeFilter: ['src']});
});
return true;
"""
#: the stages of one move, in order (they add up to the latency): the pointer event that
#: set the value to the kernel starting on it, the kernel's work until it sent the
#: figure, the figure's way to the page, the widget putting it into the ``<img>``, and
#: the browser decoding and loading it
STAGES = ("to_kernel", "kernel", "from_kernel", "widget", "decode")
#: the kernel's clock (a message's date, ms) and the page's agree to about this [ms]
CLOCK_SLACK = 2.0
JS_READ = "return window.__bl;"
# each figure of a panel: the pixels sent (natural size) and the pixels it is shown at
JS_IMAGES = """
return Array.from(arguments[0].querySelectorAll('img')).map(i => {
  const r = i.getBoundingClientRect();
  return [i.naturalWidth, i.naturalHeight, Math.round(r.width), Math.round(r.height)]; });
"""
# the measured moves solve: the kernel's results cache is switched off (an earlier run
# with the same cache folder would have kept the same slider values' results)
JS_NO_RESULTS_CACHE = """
const done = arguments[arguments.length - 1];
const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
const f = k.requestExecute({code: "import os; os.environ['BRAKELAB_RESULTS'] = 'off'",
                            silent: true, store_history: false});
f.done.then(() => done('ok'), e => done('error: ' + e));
"""
TIMING = re.compile(r"\((solve [^)]*ms)\)")
#: every shown label of a widget whose text is wider than its box (cut with an ellipsis;
#: ipywidgets' labels do not wrap): its text and the two widths [px]
JS_CUT_LABELS = """
return Array.from(arguments[0].querySelectorAll('.widget-label'))
  .filter(e => e.offsetParent !== null && e.scrollWidth > e.clientWidth)
  .map(e => [e.textContent, e.scrollWidth, e.clientWidth]);
"""

# page-side helpers; ``window.jupyterapp`` is exposed by the ``lab`` fixture
#: (trusted code cells, code cells) of the open notebook, as JupyterLab holds them
JS_TRUSTED = """
const m = window.jupyterapp.shell.currentWidget.content.model;
let code = 0, trusted = 0;
for (let i = 0; i < m.cells.length; i++) {
  const c = m.cells.get(i);
  if (c.type === 'code') { code++; if (c.trusted) trusted++; }
}
return [trusted, code];
"""

JS_NOTEBOOK = """
const app = window.jupyterapp;
if (!app) return null;
const w = app.shell.currentWidget;
return (w && w.content && w.content.model && w.sessionContext) ? w.context.path : null;
"""

#: starts Run All once the kernel is ready and answers then; the test waits for the cells
#: itself (RUN_ALL_TIMEOUT), not the driver's script timeout: a cold cache's first Run All
#: (derivations, machine code) may take minutes
JS_RUN_ALL = """
const done = arguments[arguments.length - 1];
const app = window.jupyterapp, w = app.shell.currentWidget;
window.__runAll = 'running';
w.sessionContext.ready.then(() => {
  app.commands.execute('notebook:run-all-cells')
    .then(() => { window.__runAll = 'ok'; }, e => { window.__runAll = 'error: ' + e; });
  done('ok');
}, e => done('error: ' + e));
"""

JS_STATE = """
const w = window.jupyterapp.shell.currentWidget;
const kernel = w.sessionContext.session && w.sessionContext.session.kernel;
const cells = [];
const model = w.content.model;
for (let i = 0; i < model.cells.length; i++) {
  const c = model.cells.get(i);
  if (c.type !== 'code') continue;
  const outs = [];
  for (let j = 0; j < c.outputs.length; j++) outs.push(c.outputs.get(j).toJSON());
  cells.push({index: i, count: c.executionCount, outputs: outs,
              source: c.sharedModel.getSource().slice(0, 80)});
}
return {status: kernel ? kernel.status : 'none', cells: cells, runAll: window.__runAll};
"""

JS_WIDGET_VIEWS = """
const panel = window.jupyterapp.shell.currentWidget.node;
return Array.from(panel.querySelectorAll('.jp-OutputArea-output'))
  .filter(e => e.querySelector(':scope > .jupyter-widgets'));
"""

JS_STDERR = """
const panel = window.jupyterapp.shell.currentWidget.node;
const sel = '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]';
return Array.from(panel.querySelectorAll(sel)).map(e => e.innerText);
"""

JS_WIDGET_ERRORS = """
const panel = window.jupyterapp.shell.currentWidget.node;
return Array.from(panel.querySelectorAll('.jp-OutputArea-output'))
  .map(e => e.innerText).filter(t => t.includes('Error displaying widget'));
"""

JS_SIGNATURE = """
const root = arguments[0], parts = [];
const hash = t => { let h = 2166136261; for (let k = 0; k < t.length; k++) {
  h ^= t.charCodeAt(k); h = Math.imul(h, 16777619); }
  return (h >>> 0).toString(16) + ':' + t.length; };
root.querySelectorAll('img').forEach(i => parts.push('img ' + hash(i.src)));
root.querySelectorAll('svg').forEach(s => {
  if (s.getBoundingClientRect().width > 100) parts.push('svg ' + hash(s.outerHTML)); });
root.querySelectorAll('canvas').forEach(c => {
  try { parts.push('canvas ' + hash(c.toDataURL())); } catch (e) {} });
return parts.join('|');
"""


def _wait(fn, timeout, step=0.25, what="condition"):
    t0 = time.monotonic()
    while True:
        v = fn()
        if v:
            return v
        if time.monotonic() - t0 > timeout:
            pytest.fail(f"timed out after {timeout:.0f} s waiting for {what}", pytrace=False)
        time.sleep(step)


def _errors(state) -> list[str]:
    bad = []
    for c in state["cells"]:
        for o in c["outputs"]:
            if o.get("output_type") == "error":
                bad.append(
                    f"cell {c['index']} ({c['source']!r}): {o.get('ename')}: {o.get('evalue')}"
                )
            elif o.get("output_type") == "stream" and o.get("name") == "stderr":
                text = "".join(o.get("text", ""))
                bad.append(f"cell {c['index']} ({c['source']!r}) wrote to stderr: {text[:300]}")
    return bad


def _last(times, until):
    before = [t for t in times if t <= until]
    return max(before) if before else None


def move_latency(w: dict):
    """(latency [s], stages {name: s} or None) of one move from the page's records
    (``JS_WATCH``): from the pointer event behind the value the kernel drew last to the
    last load of a new figure (or of its last part) in the DOM. The stages
    (:data:`STAGES`) follow that figure back: its ``src`` set, its bytes received and
    sent (the kernel's date), the kernel going busy on the value, the value sent, the
    pointer event before. Without every link the latency runs from the last pointer
    event before the load.

    >>> w = {"inputs": [0.0, 10.0], "sends": [11.0], "busy": [13.0],
    ...      "images": [[40.0, 42.0]], "srcs": [44.0], "loads": [50.0]}
    >>> lat, st = move_latency(w)
    >>> round(lat, 4), {k: round(v, 4) for k, v in st.items()}
    (0.04, {'to_kernel': 0.003, 'kernel': 0.027, 'from_kernel': 0.002, 'widget': 0.002, \
'decode': 0.006})
    """
    load = w["loads"][-1]
    src = _last(w["srcs"], load)
    img = max(
        (m for m in w["images"] if m[1] <= (src if src is not None else load)),
        default=None,
        key=lambda m: m[1],
    )
    busy = _last(w["busy"], img[0] + CLOCK_SLACK) if img else None
    send = _last(w["sends"], busy + CLOCK_SLACK) if busy is not None else None
    start = _last(w["inputs"], send) if send is not None else None
    if start is None or src is None:
        return (load - _last(w["inputs"], load)) / 1000.0, None
    stages = dict(
        zip(
            STAGES,
            (busy - start, img[0] - busy, img[1] - img[0], src - img[1], load - src),
            strict=True,
        )
    )
    return (load - start) / 1000.0, {k: v / 1000.0 for k, v in stages.items()}


def _record(nb: str, i: int, latencies: list, splits: list, stages: list, images: list) -> None:
    """Merge one panel's figures into :data:`RESULTS` (median over the moves)."""
    data = json.loads(RESULTS.read_text()) if RESULTS.is_file() else {}
    split = {
        k: statistics.median(s[k] for s in splits if k in s)
        for k in ("solve", "redraw", "draw", "encode")
        if any(k in s for s in splits)
    }
    staged = {k: statistics.median(s[k] for s in stages) for k in STAGES} if stages else {}
    data.setdefault("panels", {})[f"{nb}::widget{i}"] = {
        "latency": statistics.median(latencies),
        "latencies": latencies,
        "split": split,
        "stages": staged,
        "stages_each": stages,
        "images": images,
        "load_1min": os.getloadavg()[0],
        "measured": time.strftime("%Y-%m-%d %H:%M:%S"),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def _widget_outputs(state) -> int:
    return sum(
        "application/vnd.jupyter.widget-view+json" in o.get("data", {})
        for c in state["cells"]
        for o in c["outputs"]
    )


@pytest.fixture(scope="module")
def lab_page(chromium, lab):
    chromium.get(lab.url("lab"))
    _wait(
        lambda: chromium.execute_script(
            "return !!window.jupyterapp && !!document.querySelector('#jp-main-dock-panel')"
        ),
        120,
        what="JupyterLab to load",
    )
    drain_logs(chromium)
    return chromium


@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_and_widgets_respond(lab_page, lab, nb, screenshots):
    from selenium.webdriver.common.action_chains import ActionChains

    d = lab_page
    assert (lab.root / nb.name).is_file(), f"{nb.name} was not copied into the workspace"
    d.get(
        lab.url(
            f"lab/tree/{nb.name}",
        )
        + "&reset"
    )
    _wait(
        lambda: d.execute_script(JS_NOTEBOOK) == nb.name,
        120,
        what=f"{nb.name} to open in JupyterLab",
    )
    # brakelab lab signed the workspace's copy: its stored HTML and scripts (the drum
    # chapter's animation) run before any cell is re-run
    trusted, code = d.execute_script(JS_TRUSTED)
    assert code and trusted == code, f"{nb.name}: {trusted} of {code} code cells trusted"
    t0 = time.monotonic()
    r = d.execute_async_script(JS_RUN_ALL)
    assert r == "ok", f"{nb.name}: run all cells failed: {r}"

    def finished():
        s = d.execute_script(JS_STATE)
        assert not s["runAll"].startswith("error"), f"{nb.name}: run all cells: {s['runAll']}"
        return (
            s
            if s["runAll"] == "ok" and s["status"] == "idle" and all(c["count"] for c in s["cells"])
            else None
        )

    state = _wait(finished, RUN_ALL_TIMEOUT, step=1.0, what=f"{nb.name} to run all cells")
    run_time = time.monotonic() - t0
    errors = _errors(state) + [
        f"rendered error/stderr: {t[:300]}" for t in d.execute_script(JS_STDERR)
    ]
    assert not errors, f"{nb.name}: error output in JupyterLab:\n" + "\n".join(errors)

    # every widget the kernel displayed is rendered in the page (not "Error displaying
    # widget", not an empty box)
    n_models = _widget_outputs(state)
    views = []

    def rendered():
        nonlocal views
        views = d.execute_script(JS_WIDGET_VIEWS)
        return len(views) >= n_models

    _wait(
        rendered,
        30,
        what=f"the {n_models} widget(s) of {nb.name} to render (rendered: {len(views)})",
    )
    broken = d.execute_script(JS_WIDGET_ERRORS)
    assert not broken, f"{nb.name}: widgets not displayed: {broken}"
    moved = 0
    assert d.execute_async_script(JS_NO_RESULTS_CACHE) == "ok"
    for i, v in enumerate(views):
        d.execute_script("arguments[0].scrollIntoView({block: 'center'})", v)
        text = v.text
        assert "Error displaying widget" not in text, f"{nb.name}: widget {i}: {text[:300]}"
        size = v.size
        assert size["width"] > 50 and size["height"] > 20, (
            f"{nb.name}: widget {i} is not drawn (size {size})"
        )
        cut = d.execute_script(JS_CUT_LABELS, v)
        assert not cut, f"{nb.name}: widget {i}: labels cut (text, needed px, shown px): {cut}"
        handles = v.find_elements("css selector", ".widget-slider .noUi-handle")
        if not handles:
            continue
        assert "<Figure size" not in text, (
            f"{nb.name}: widget {i} shows a matplotlib figure as text ('<Figure size ...>'), "
            "not as an image: the kernel's inline backend was switched off (a "
            "matplotlib.use(...) call in an imported module?)"
        )
        before = d.execute_script(JS_SIGNATURE, v)
        assert before, f"{nb.name}: widget {i} has sliders but shows no figure: {text[:300]}"
        latencies, splits, stages = [], [], []
        for k in range(MOVES):
            # a student drags the first slider's handle and lets go: to the right, then
            # back to the left, so a slider that starts near its end still moves (the
            # sliders start at the paper's values, some at the top of their range)
            d.execute_script(JS_WATCH, v)
            handle = v.find_elements("css selector", ".widget-slider .noUi-handle")[0]
            dx = STEP_PX if k % 2 == 0 else -STEP_PX
            ActionChains(d).click_and_hold(handle).move_by_offset(dx, 0).release().perform()
            t_release = time.monotonic()
            while d.execute_script(JS_SIGNATURE, v) == before:
                if time.monotonic() - t_release > REDRAW_TIMEOUT:
                    d.save_screenshot(str(screenshots / f"lab-{nb.stem}-widget{i}-stuck.png"))
                    s = d.execute_script(JS_STATE)
                    pytest.fail(
                        f"{nb.name}: widget {i}: the figure did not change within "
                        f"{REDRAW_TIMEOUT:.0f} s of moving its first slider (kernel "
                        f"{s['status']}; errors: {_errors(s) or 'none'})",
                        pytrace=False,
                    )
                time.sleep(0.01)
            _wait(
                lambda: d.execute_script(JS_READ)["loads"],
                10,
                step=0.01,
                what="the new figure's load event",
            )
            time.sleep(SETTLE)
            w = d.execute_script(JS_READ)
            before = d.execute_script(JS_SIGNATURE, v)
            assert any(t < w["loads"][0] for t in w["inputs"]), (
                f"{nb.name}: widget {i}: a new figure without a slider move"
            )
            latency, staged = move_latency(w)
            latencies.append(latency)
            if staged:
                stages.append(staged)
            m = TIMING.search(d.execute_script("return arguments[0].textContent", v))
            if m:
                splits.append(
                    {
                        k: float(x) / 1000.0
                        for k, x in re.findall(r"(solve|redraw|draw|encode) (\d+) ms", m.group(1))
                    }
                )
        moved += 1
        _record(nb.name, i, latencies, splits, stages, d.execute_script(JS_IMAGES, v))
        print(
            f"{nb.name}: widget {i}: slider -> figure in the DOM, median "
            f"{1000 * statistics.median(latencies):.0f} ms over {len(latencies)} moves "
            f"({', '.join(f'{1000 * x:.0f}' for x in latencies)} ms)"
        )
    d.save_screenshot(str(screenshots / f"lab-{nb.stem}.png"))
    s = d.execute_script(JS_STATE)
    late = _errors(s) + d.execute_script(JS_STDERR)
    assert not late, f"{nb.name}: error after moving sliders:\n" + "\n".join(late)
    console, _ = drain_logs(d)
    severe = [
        e["message"]
        for e in console
        if e["level"] == "SEVERE" and "Error displaying widget" in e["message"]
    ]
    assert not severe, f"{nb.name}: widget errors in the console: {severe}"
    print(
        f"{nb.name}: ran all cells in {run_time:.1f} s; {len(views)} widget view(s), "
        f"{moved} figure(s) moved by a slider"
    )
    for sess in lab.api("api/sessions"):
        lab.api(f"api/sessions/{sess['id']}", "DELETE")
