"""Each notebook, opened in JupyterLab in a real headless Chromium: run all cells; no
error output; every widget rendered; moving a slider changes the figure.

How fast a panel answers is measured, not asserted: for every panel with sliders the
test drags the first slider ``MOVES`` times and takes, in the page's own clock, the
time from the last pointer event before the panel's new figure loaded in the DOM (the
first ``load`` of its ``<img>``) to that load: the release for a slider that sends its
value when let go, the move for one that sends it while dragged (continuous update).
It reads the split the panel printed for that move
(solve, redraw, draw, encode; :func:`brakelab.widgets.panel.timing_note`). The figures
go to ``benchmarks/results/browser_sliders.json``, which ``benchmarks/run.py`` shows
against the target (issue 14: 100 ms).

The notebooks are copies in a temporary workspace (see the ``lab`` fixture); the list is
whatever ``notebooks/*.ipynb`` holds, so a new chapter is tested without touching this
file.
"""

from __future__ import annotations

import json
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
#: where the measured latencies go (read by benchmarks/run.py; not tracked)
RESULTS = ROOT / "benchmarks" / "results" / "browser_sliders.json"

# in-page clock: the last pointerup, and each load of a new figure inside the widget
JS_WATCH = """
const root = arguments[0];
window.__bl = {inputs: [], loads: []};
if (!window.__blUp) {
  window.__blUp = true;
  for (const ev of ['pointerdown', 'pointermove', 'pointerup']) {
    document.addEventListener(ev, () => { window.__bl.inputs.push(performance.now()); },
                              true);
  }
}
root.querySelectorAll('img').forEach(img => {
  if (img.__blWatched) return;
  img.__blWatched = true;
  img.addEventListener('load', () => { window.__bl.loads.push(performance.now()); });
});
return true;
"""
JS_READ = "return window.__bl;"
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

# page-side helpers; ``window.jupyterapp`` is exposed by the ``lab`` fixture
JS_NOTEBOOK = """
const app = window.jupyterapp;
if (!app) return null;
const w = app.shell.currentWidget;
return (w && w.content && w.content.model && w.sessionContext) ? w.context.path : null;
"""

JS_RUN_ALL = """
const done = arguments[arguments.length - 1];
const app = window.jupyterapp, w = app.shell.currentWidget;
w.sessionContext.ready.then(() => app.commands.execute('notebook:run-all-cells'))
  .then(() => done('ok'), e => done('error: ' + e));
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
return {status: kernel ? kernel.status : 'none', cells: cells};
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
                bad.append(f"cell {c['index']} ({c['source']!r}): {o.get('ename')}: "
                           f"{o.get('evalue')}")
            elif o.get("output_type") == "stream" and o.get("name") == "stderr":
                text = "".join(o.get("text", ""))
                bad.append(f"cell {c['index']} ({c['source']!r}) wrote to stderr: {text[:300]}")
    return bad


def _record(nb: str, i: int, latencies: list, splits: list) -> None:
    """Merge one panel's figures into :data:`RESULTS` (median over the moves)."""
    data = json.loads(RESULTS.read_text()) if RESULTS.is_file() else {}
    split = {k: statistics.median(s[k] for s in splits if k in s)
             for k in ("solve", "redraw", "draw", "encode") if any(k in s for s in splits)}
    data.setdefault("panels", {})[f"{nb}::widget{i}"] = {
        "latency": statistics.median(latencies), "latencies": latencies, "split": split,
        "measured": time.strftime("%Y-%m-%d %H:%M:%S")}
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def _widget_outputs(state) -> int:
    return sum("application/vnd.jupyter.widget-view+json" in o.get("data", {})
               for c in state["cells"] for o in c["outputs"])


@pytest.fixture(scope="module")
def lab_page(chromium, lab):
    chromium.get(lab.url("lab"))
    _wait(lambda: chromium.execute_script("return !!window.jupyterapp && "
                                          "!!document.querySelector('#jp-main-dock-panel')"),
          120, what="JupyterLab to load")
    drain_logs(chromium)
    return chromium


@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_and_widgets_respond(lab_page, lab, nb, screenshots):
    from selenium.webdriver.common.action_chains import ActionChains

    d = lab_page
    assert (lab.root / nb.name).is_file(), f"{nb.name} was not copied into the workspace"
    d.get(lab.url(f"lab/tree/{nb.name}", ) + "&reset")
    _wait(lambda: d.execute_script(JS_NOTEBOOK) == nb.name, 120,
          what=f"{nb.name} to open in JupyterLab")
    t0 = time.monotonic()
    r = d.execute_async_script(JS_RUN_ALL)
    assert r == "ok", f"{nb.name}: run all cells failed: {r}"

    def finished():
        s = d.execute_script(JS_STATE)
        return s if s["status"] == "idle" and all(c["count"] for c in s["cells"]) else None

    state = _wait(finished, RUN_ALL_TIMEOUT, step=1.0, what=f"{nb.name} to run all cells")
    run_time = time.monotonic() - t0
    errors = _errors(state) + [f"rendered error/stderr: {t[:300]}"
                                for t in d.execute_script(JS_STDERR)]
    assert not errors, f"{nb.name}: error output in JupyterLab:\n" + "\n".join(errors)

    # every widget the kernel displayed is rendered in the page (not "Error displaying
    # widget", not an empty box)
    n_models = _widget_outputs(state)
    views = []

    def rendered():
        nonlocal views
        views = d.execute_script(JS_WIDGET_VIEWS)
        return len(views) >= n_models

    _wait(rendered, 30, what=f"the {n_models} widget(s) of {nb.name} to render "
          f"(rendered: {len(views)})")
    broken = d.execute_script(JS_WIDGET_ERRORS)
    assert not broken, f"{nb.name}: widgets not displayed: {broken}"
    moved = 0
    assert d.execute_async_script(JS_NO_RESULTS_CACHE) == "ok"
    for i, v in enumerate(views):
        d.execute_script("arguments[0].scrollIntoView({block: 'center'})", v)
        text = v.text
        assert "Error displaying widget" not in text, f"{nb.name}: widget {i}: {text[:300]}"
        size = v.size
        assert size["width"] > 50 and size["height"] > 20, \
            f"{nb.name}: widget {i} is not drawn (size {size})"
        handles = v.find_elements("css selector", ".widget-slider .noUi-handle")
        if not handles:
            continue
        assert "<Figure size" not in text, (
            f"{nb.name}: widget {i} shows a matplotlib figure as text ('<Figure size ...>'), "
            "not as an image: the kernel's inline backend was switched off (a "
            "matplotlib.use(...) call in an imported module?)")
        before = d.execute_script(JS_SIGNATURE, v)
        assert before, f"{nb.name}: widget {i} has sliders but shows no figure: {text[:300]}"
        latencies, splits = [], []
        for _ in range(MOVES):
            # a student drags the first slider's handle to the right and lets go
            d.execute_script(JS_WATCH, v)
            handle = v.find_elements("css selector", ".widget-slider .noUi-handle")[0]
            ActionChains(d).click_and_hold(handle).move_by_offset(STEP_PX, 0).release().perform()
            t_release = time.monotonic()
            while d.execute_script(JS_SIGNATURE, v) == before:
                if time.monotonic() - t_release > REDRAW_TIMEOUT:
                    d.save_screenshot(str(screenshots / f"lab-{nb.stem}-widget{i}-stuck.png"))
                    s = d.execute_script(JS_STATE)
                    pytest.fail(f"{nb.name}: widget {i}: the figure did not change within "
                                f"{REDRAW_TIMEOUT:.0f} s of moving its first slider (kernel "
                                f"{s['status']}; errors: {_errors(s) or 'none'})",
                                pytrace=False)
                time.sleep(0.01)
            before = d.execute_script(JS_SIGNATURE, v)
            w = _wait(lambda: (lambda b: b if b["inputs"] and b["loads"] else None)(
                d.execute_script(JS_READ)), 10, step=0.01, what="the new figure's load event")
            first = w["loads"][0]
            before_load = [t for t in w["inputs"] if t < first]
            assert before_load, f"{nb.name}: widget {i}: a new figure without a slider move"
            latencies.append((first - max(before_load)) / 1000.0)
            time.sleep(0.3)   # the panel's message arrives after the figure
            m = TIMING.search(v.text)
            if m:
                splits.append({k: float(x) / 1000.0 for k, x in
                               re.findall(r"(solve|redraw|draw|encode) (\d+) ms", m.group(1))})
        moved += 1
        _record(nb.name, i, latencies, splits)
        print(f"{nb.name}: widget {i}: slider -> figure in the DOM, median "
              f"{1000 * statistics.median(latencies):.0f} ms over {len(latencies)} moves "
              f"({', '.join(f'{1000 * x:.0f}' for x in latencies)} ms)")
    d.save_screenshot(str(screenshots / f"lab-{nb.stem}.png"))
    s = d.execute_script(JS_STATE)
    late = _errors(s) + d.execute_script(JS_STDERR)
    assert not late, f"{nb.name}: error after moving sliders:\n" + "\n".join(late)
    console, _ = drain_logs(d)
    severe = [e["message"] for e in console if e["level"] == "SEVERE"
              and "Error displaying widget" in e["message"]]
    assert not severe, f"{nb.name}: widget errors in the console: {severe}"
    print(f"{nb.name}: ran all cells in {run_time:.1f} s; {len(views)} widget view(s), "
          f"{moved} figure(s) moved by a slider")
    for sess in lab.api("api/sessions"):
        lab.api(f"api/sessions/{sess['id']}", "DELETE")
