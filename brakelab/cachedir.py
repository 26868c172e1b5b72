"""Where brakelab keeps what it computes once: the folder of every on-disk cache.

``$BRAKELAB_CACHE`` if set, else ``~/.cache/brakelab``; ``BRAKELAB_CACHE=off``: no
folder (every cache then lives in memory for the process only). Below it each cache
has its subfolder: ``pint`` (the unit registry's parsed definitions,
:mod:`brakelab.units`), the derivations (:func:`brakelab.cache.derivation`),
``generated`` (:mod:`brakelab.codegen`), ``results`` (:func:`brakelab.cache.results`),
``claims`` (:mod:`brakelab.report.claim_cache`), ``figures``
(:mod:`brakelab.plots.render`). A bottom-floor module: it imports nothing of brakelab.
"""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir() -> Path | None:
    """The cache folder, or None when ``BRAKELAB_CACHE=off``."""
    env = os.environ.get("BRAKELAB_CACHE")
    if env == "off":
        return None
    return Path(env) if env else Path.home() / ".cache" / "brakelab"
