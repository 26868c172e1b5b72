"""``brakelab lab`` in a real browser: JupyterLab does not ask about (or show) news.

JupyterLab 4 asks "Would you like to get notified about official Jupyter news?" on a
first start unless its announcements plugin is off; ``brakelab lab`` turns it off
(``brakelab/lab_settings``). The ``lab`` fixture starts the server as ``brakelab lab``
does.
"""

from __future__ import annotations

import json

QUESTION = "Would you like to get notified about official Jupyter news?"

JS_AFTER_RESTORE = """
const done = arguments[arguments.length - 1];
const wait = () => {
  const app = window.jupyterapp;
  if (!app) { setTimeout(wait, 200); return; }
  // the announcements plugin asks once the app is restored; give it time to do so
  app.restored.then(() => setTimeout(() => done(document.body.innerText), 4000));
};
wait();
"""


def test_no_news_question(chromium, lab):
    chromium.get(lab.url("lab"))
    text = chromium.execute_async_script(JS_AFTER_RESTORE)
    assert QUESTION not in text
    config = json.loads(
        chromium.execute_script("return document.getElementById('jupyter-config-data').textContent")
    )
    assert "@jupyterlab/apputils-extension:announcements" in config["disabledExtensions"]
    toasts = chromium.execute_script(
        "return Array.from(document.querySelectorAll('.Toastify__toast')).map(e => e.innerText)"
    )
    assert not any("news" in t.lower() for t in toasts), toasts
