"""The reproduction report as the book shows it, in a real headless Chromium: a page a
reader scans. The counts by basis x status come first, no table is wider than the page,
no formula went through Markdown emphasis, every formula is typeset math, every figure
has its caption, named by its claim."""

from __future__ import annotations

import re

import pytest

JS_REPORT_FACTS = """
const main = document.querySelector('main') || document.body;
const tables = Array.from(main.querySelectorAll('table')).map((t, i) => ({
  i: i, width: t.scrollWidth, room: t.parentElement.clientWidth,
  head: Array.from(t.querySelectorAll('thead th')).map(h => h.textContent.trim())}));
// emphasis that holds formula characters: a '*' or '_' pair read as Markdown emphasis
const ems = Array.from(main.querySelectorAll('em, strong')).map(e => e.textContent)
  .filter(t => !/^[AB]\\.[^\\s:()]+( \\([a-z]\\))?: /.test(t))     // a caption, named by its claim
  .filter(t => !/^quantitative predictions: /.test(t))           // the headline, bold on purpose
  .filter(t => /[=\\/()^]|\\w\\s*[+]\\s*\\w/.test(t));
const first = main.querySelector('table');
const firstTop = first ? first.getBoundingClientRect().top + window.scrollY : 1e9;
const imgs = Array.from(main.querySelectorAll('img')).map(i => {
  let p = i.closest('p') || i; let n = p.nextElementSibling;
  return n ? n.textContent.slice(0, 40) : ''; });
return {tables: tables, ems: ems, firstTop: firstTop, firstHead: first ?
        Array.from(first.querySelectorAll('th')).map(h => h.textContent.trim()) : [],
        captions: imgs, math: main.querySelectorAll('.math').length,
        mjx: main.querySelectorAll('mjx-container').length,
        merror: main.querySelectorAll('mjx-merror').length,
        view: window.innerHeight};
"""


@pytest.mark.browser
@pytest.mark.slow
def test_report_page_scans(chromium, book, screenshots):
    from tests.browser.test_browser_book import JS_MATHJAX_DONE

    page = book / "_generated" / "reproduction" / "report.html"
    assert page.is_file(), page
    d = chromium
    d.get(page.as_uri())
    d.execute_async_script(JS_MATHJAX_DONE)
    f = d.execute_script(JS_REPORT_FACTS)
    d.save_screenshot(str(screenshots / "book-report.png"))
    # the verdicts, part by part, are the first table, in the first screen
    assert f["firstHead"][:2] == ["part", "verdict"], f["firstHead"]
    assert f["firstTop"] < f["view"], f["firstTop"]
    wide = [t for t in f["tables"] if t["width"] > t["room"] + 1]
    assert not wide, f"tables wider than the page: {wide[:3]}"
    claims = [t for t in f["tables"] if t["head"][:1] == ["status, basis"]]
    assert len(claims) == 2  # one per paper, status and basis first
    assert not f["ems"], f"formulas read as emphasis: {f['ems'][:3]}"
    assert f["math"] > 0 and f["mjx"] >= f["math"]  # sympy's LaTeX, typeset
    assert f["merror"] == 0  # and valid TeX
    # each caption named by its claim ("B.fig10: ..."), not by a running number
    assert f["captions"] and all(
        re.match(r"[AB]\.[^\s:()]+( \([a-z]\))?: ", c) for c in f["captions"]
    ), f["captions"][:3]
