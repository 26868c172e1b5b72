"""A real headless Chromium (Debian's ``chromium`` + ``chromium-driver``, driven by
Selenium) and a real JupyterLab server, shared by the browser tests.

No browser is downloaded: the tests use the system's ``chromium`` and
``chromedriver`` (``apt-get install -y chromium chromium-driver``; ``.ci/run`` does it).
If either is missing the tests FAIL with that message — they never skip. Set
``BRAKELAB_CHROMIUM`` / ``BRAKELAB_CHROMEDRIVER`` to use other binaries.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest

from tests.browser.browser_util import drain_logs

ROOT = Path(__file__).resolve().parents[2]
INSTALL_HINT = (
    "install the system browser: apt-get update && apt-get install -y chromium "
    "chromium-driver (the browser tests never download a browser)"
)

# without the background-networking flags Chromium calls home, and a closed network
# refuses it; a fresh profile each session keeps runs independent
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    "--disable-default-apps",
    "--disable-extensions",
    "--window-size=1280,1000",
    "--hide-scrollbars",
    "--force-device-scale-factor=1",
]


def _binary(env: str, names: tuple[str, ...]) -> str:
    given = os.environ.get(env)
    if given:
        if not Path(given).is_file():
            pytest.fail(f"{env}={given} does not exist; {INSTALL_HINT}", pytrace=False)
        return given
    for n in names:
        found = shutil.which(n) or (f"/usr/bin/{n}" if Path(f"/usr/bin/{n}").is_file() else None)
        if found:
            return found
    pytest.fail(
        f"no {names[0]} found (looked for {', '.join(names)} on PATH); {INSTALL_HINT}",
        pytrace=False,
    )


@pytest.fixture(scope="session")
def chromium(tmp_path_factory):
    """One headless Chromium for the whole session (its startup is the slow part)."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        pytest.fail("selenium is not installed: pip install -e '.[test]'", pytrace=False)
    browser = _binary("BRAKELAB_CHROMIUM", ("chromium", "chromium-browser"))
    driver_bin = _binary("BRAKELAB_CHROMEDRIVER", ("chromedriver",))
    opts = webdriver.ChromeOptions()
    opts.binary_location = browser
    for f in CHROMIUM_FLAGS:
        opts.add_argument(f)
    opts.add_argument(f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}")
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    try:
        d = webdriver.Chrome(service=Service(driver_bin), options=opts)
    except Exception as e:  # noqa: BLE001 - any start failure is the same message
        pytest.fail(
            f"headless Chromium did not start ({browser}, {driver_bin}): "
            f"{str(e).splitlines()[0]}; {INSTALL_HINT}",
            pytrace=False,
        )
    d.set_script_timeout(120)
    d.set_page_load_timeout(120)
    d.get("about:blank")
    drain_logs(d)
    yield d
    d.quit()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Lab:
    """A running JupyterLab: ``url(path)``, ``api(path, method)``, its root folder."""

    def __init__(self, root: Path, port: int, token: str, proc, log: Path):
        self.root, self.port, self.token, self.proc, self.log = root, port, token, proc, log

    def url(self, path: str = "lab") -> str:
        sep = "&" if "?" in path else "?"
        return f"http://127.0.0.1:{self.port}/{path}{sep}token={self.token}"

    def api(self, path: str, method: str = "GET"):
        req = urllib.request.Request(
            f"http://127.0.0.1:{self.port}/{path}",
            method=method,
            headers={"Authorization": f"token {self.token}"},
        )
        with urllib.request.urlopen(req, timeout=30) as r:
            body = r.read()
        return json.loads(body) if body else None

    def log_tail(self, n: int = 3000) -> str:
        return self.log.read_text(errors="replace")[-n:]


@pytest.fixture(scope="session")
def lab(tmp_path_factory):
    """JupyterLab on 127.0.0.1 (free port, random token) in a temporary root holding copies
    of the notebooks — the repository's notebooks are never touched.

    The server is started the way ``brakelab lab`` starts it (``brakelab.classroom``), plus
    test-only settings: the app is exposed to the page (``window.jupyterapp``) so the test
    can run all cells and read the outputs' model, and cells are never virtualised (every
    output stays in the DOM).
    """
    from brakelab.classroom import lab_command, prepare_workspace

    base = tmp_path_factory.mktemp("lab")
    root = base / "workspace"
    prepare_workspace(root, ROOT / "notebooks")
    settings = base / "settings"
    tracker = settings / "@jupyterlab" / "notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text(json.dumps({"windowingMode": "none"}))
    port, token = _free_port(), secrets.token_hex(16)
    cmd = lab_command(root, port=port, token=token, open_browser=False)
    cmd += ["--LabApp.expose_app_in_browser=True"]
    env = dict(
        os.environ,
        JUPYTERLAB_SETTINGS_DIR=str(settings),
        JUPYTERLAB_WORKSPACES_DIR=str(base / "workspaces"),
        JUPYTER_RUNTIME_DIR=str(base / "runtime"),
        IPYTHONDIR=str(base / "ipython"),
    )
    env.pop("MPLBACKEND", None)  # the kernel draws inline, as on a student's machine
    log = base / "jupyterlab.log"
    with open(log, "wb") as fh:
        proc = subprocess.Popen(cmd, cwd=root, stdout=fh, stderr=subprocess.STDOUT, env=env)
    server = Lab(root, port, token, proc, log)
    deadline = time.monotonic() + 120
    while True:
        if proc.poll() is not None:
            pytest.fail(
                f"JupyterLab exited ({proc.returncode}): {server.log_tail()}", pytrace=False
            )
        try:
            server.api("api/status")
            break
        except OSError:
            if time.monotonic() > deadline:
                proc.kill()
                pytest.fail(
                    f"JupyterLab did not answer in 120 s: {server.log_tail()}", pytrace=False
                )
            time.sleep(0.5)
    yield server
    proc.terminate()
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="session")
def screenshots() -> Path:
    """Where the browser tests keep their screenshots (a build artefact, gitignored)."""
    d = ROOT / "build" / "screenshots"
    d.mkdir(parents=True, exist_ok=True)
    return d


def pytest_collection_modifyitems(items):
    for it in items:
        if "tests/browser/" in str(it.path).replace(os.sep, "/"):
            it.add_marker(pytest.mark.browser)
