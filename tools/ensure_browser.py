"""Make sure the system's headless Chromium and its driver are there for the browser tests.

    python tools/ensure_browser.py

The browser tests (tests/browser/) drive Debian's ``chromium`` with ``chromedriver``;
no browser is ever downloaded by a test tool. If both are on PATH this does nothing.
Otherwise, as root on a Debian-like system, it installs them from the system's package
manager (apt-get); anywhere else it prints the one command to run and exits 1.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

NEEDED = {"chromium": "chromium", "chromedriver": "chromium-driver"}


def missing() -> list[str]:
    return [pkg for exe, pkg in NEEDED.items() if shutil.which(exe) is None]


def main() -> int:
    todo = missing()
    if not todo:
        return 0
    apt = shutil.which("apt-get")
    if apt and hasattr(os, "geteuid") and os.geteuid() == 0:
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        print(f"ensure_browser: installing {' '.join(todo)} with apt-get", flush=True)
        subprocess.run([apt, "update", "-q"], check=True, env=env, stdout=subprocess.DEVNULL)
        subprocess.run(
            [apt, "install", "-y", "-q", *todo], check=True, env=env, stdout=subprocess.DEVNULL
        )
        if not missing():
            return 0
    print(
        "ensure_browser: the browser tests need the system's Chromium and ChromeDriver; "
        f"install them, e.g. 'sudo apt-get install -y {' '.join(NEEDED.values())}'",
        file=sys.stderr,
    )
    return 1


if __name__ == "__main__":
    sys.exit(main())
