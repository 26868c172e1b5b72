"""The benchmarks time computations: the results cache (brakelab.cache.results) is off
in this process, so a repeated simulation is solved, not loaded. The benchmarks of whole
processes (bench_reproduce, bench_chapters, bench_startup) set their own environment."""

import os

os.environ["BRAKELAB_RESULTS"] = "off"
