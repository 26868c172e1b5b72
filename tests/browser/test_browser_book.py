"""The static book, opened from disk (file://) in a real headless Chromium, page by page:
no console error, no request to any host, every formula typeset by the bundled MathJax
(no raw ``$$`` or ``\\(`` left), every image loaded. One screenshot per chapter is kept
in ``build/screenshots/``. The precomputed sliders of the interactive page move their
figures with no kernel and no network.
"""

from __future__ import annotations

import time
from urllib.parse import urlparse

import pytest

from tests.browser.browser_util import drain_logs

#: schemes a page of the offline book may load from; anything else is a request to a host
LOCAL_SCHEMES = {"file", "data", "blob", "about"}

JS_MATHJAX_DONE = """
const done = arguments[arguments.length - 1];
const wait = (n) => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    MathJax.startup.promise.then(() => done('typeset'), e => done('error: ' + e));
  } else if (!document.querySelector('.math')) { done('no math');
  } else if (n > 200) { done('MathJax never started');
  } else { setTimeout(() => wait(n + 1), 50); }
};
wait(0);
"""

JS_PAGE_FACTS = """
const maths = Array.from(document.querySelectorAll('.math'));
const untypeset = maths.filter(m => !m.querySelector('mjx-container'))
                       .map(m => m.textContent.trim().slice(0, 80));
const body = document.querySelector('main') || document.body;
const clone = body.cloneNode(true);
clone.querySelectorAll('pre, code, script, style, textarea, .highlight, mjx-container')
     .forEach(e => e.remove());
const text = clone.textContent;
const raw = ['$$', '\\\\(', '\\\\[', '\\\\begin{'].filter(t => text.includes(t));
const imgs = Array.from(document.images).map(i => ({src: i.currentSrc || i.src,
  ok: i.complete && i.naturalWidth > 0}));
return {maths: maths.length, mjx: document.querySelectorAll('mjx-container').length,
        untypeset: untypeset, raw: raw, imgs: imgs,
        title: document.title};
"""


def _pages(book):
    """Every page of the book (``_static/`` holds theme macro files, not pages)."""
    return sorted(
        (
            p
            for p in book.rglob("*.html")
            if p.relative_to(book).parts[0] not in ("_static", "_sources")
        ),
        key=lambda p: str(p.relative_to(book)),
    )


def _load_images(d):
    """Scroll every image into view (a lazy one loads only then) and wait for it."""
    d.execute_async_script("""
    const done = arguments[arguments.length - 1];
    const imgs = Array.from(document.images);
    imgs.forEach(i => { if (!i.complete) i.scrollIntoView(); });
    Promise.all(imgs.map(i => i.complete ? 0 : new Promise(r => {
      i.addEventListener('load', r); i.addEventListener('error', r); })))
      .then(() => done(true));
    setTimeout(() => done(false), 15000);
    """)


@pytest.mark.browser
@pytest.mark.slow
def test_every_page_offline_no_console_error_math_and_images(chromium, book, screenshots):
    d = chromium
    pages = _pages(book)
    assert len(pages) >= 4, f"the book has only {len(pages)} page(s)"
    problems = []
    t0 = time.monotonic()
    for page in pages:
        rel = page.relative_to(book).as_posix()
        drain_logs(d)
        d.get(page.as_uri())
        mj = d.execute_async_script(JS_MATHJAX_DONE)
        _load_images(d)
        facts = d.execute_script(JS_PAGE_FACTS)
        console, urls = drain_logs(d)
        errs = [e["message"] for e in console if e["level"] == "SEVERE"]
        if errs:
            problems.append(f"{rel}: console error(s): {errs[:3]}")
        remote = [u for u in urls if urlparse(u).scheme not in LOCAL_SCHEMES]
        if remote:
            problems.append(f"{rel}: requests to a host: {remote[:5]}")
        if mj.startswith("error") or mj == "MathJax never started":
            problems.append(f"{rel}: MathJax: {mj}")
        if facts["untypeset"]:
            problems.append(
                f"{rel}: {len(facts['untypeset'])} formula(s) not typeset, e.g. "
                f"{facts['untypeset'][:2]}"
            )
        if facts["raw"]:
            problems.append(f"{rel}: raw TeX delimiters left in the text: {facts['raw']}")
        bad = [i["src"][-80:] for i in facts["imgs"] if not i["ok"]]
        if bad:
            problems.append(f"{rel}: image(s) not loaded: {bad[:3]}")
        if rel.startswith("_generated/chapters/") or rel in ("index.html", "interactive.html"):
            d.save_screenshot(str(screenshots / f"book-{page.stem}.png"))
    print(f"\n{len(pages)} book pages checked in {time.monotonic() - t0:.1f} s")
    assert not problems, "the static book, opened offline:\n" + "\n".join(problems)


@pytest.mark.browser
@pytest.mark.slow
def test_precomputed_sliders_move_the_figures_offline(chromium, book, screenshots):
    from selenium.webdriver.common.keys import Keys

    d = chromium
    page = book / "interactive.html"
    assert page.is_file(), "the book has no interactive page (book/interactive.md)"
    drain_logs(d)
    d.get(page.as_uri())
    sets = d.find_elements("css selector", ".bl-frames")
    assert sets, "the interactive page holds no frame set (.bl-frames)"
    for k, fs in enumerate(sets):
        name = fs.get_attribute("data-name")
        img = fs.find_element("css selector", "img.bl-frame")
        ranges = fs.find_elements("css selector", "input[type=range]")
        assert ranges, f"frame set {name} has no slider"
        for r in ranges:
            d.execute_script("arguments[0].scrollIntoView({block: 'center'})", r)
            before = img.get_attribute("src")
            start = r.get_attribute("value")
            # a reader presses the right arrow key on the slider (or Home if at the end)
            r.click()
            r.send_keys(Keys.END if start != r.get_attribute("max") else Keys.HOME)
            t0 = time.monotonic()
            while img.get_attribute("src") == before:
                if time.monotonic() - t0 > 1.0:
                    pytest.fail(
                        f"frame set {name}: moving slider "
                        f"{r.get_attribute('name')} did not change the figure",
                        pytrace=False,
                    )
                time.sleep(0.02)
            ok = d.execute_async_script(
                """
              const [i, done] = [arguments[0], arguments[arguments.length - 1]];
              const check = () => i.complete ? done(i.naturalWidth > 0) : setTimeout(check, 20);
              check();""",
                img,
            )
            assert ok, f"frame set {name}: frame {img.get_attribute('src')} did not load"
            shown = fs.find_element("css selector", f"output[for='{r.get_attribute('id')}']")
            assert shown.text.strip(), f"frame set {name}: the slider's value is not shown"
        if k == 0:
            d.save_screenshot(str(screenshots / "book-interactive-moved.png"))
    console, urls = drain_logs(d)
    assert not [e for e in console if e["level"] == "SEVERE"], console
    remote = [u for u in urls if urlparse(u).scheme not in LOCAL_SCHEMES]
    assert not remote, f"the sliders asked a host for something: {remote[:5]}"
