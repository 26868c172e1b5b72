"""brakelab: a reproduction workbook for friction-brake dynamics.

It reproduces every figure, table and number of two papers:

- paper A: V.A. Ryzhikov, D.Y. Batyshchev, "Differential Braking Device", Procedia
  Engineering 206 (2017) 1570-1576, doi:10.1016/j.proeng.2017.10.679;
- paper B: "3-D computer research and comparative analysis of dynamic aspects of drum
  brakes and caliper disc brakes" (crane hoisting mechanisms; SolidWorks Motion with
  the ADAMS solver); the copy the project works from gives no authors, journal or DOI.

Floors, from bottom to top (each imports only its own and those below it; ARCHITECTURE.md
and ``tests/test_layers.py``):

- base (:mod:`brakelab.errors`, :mod:`brakelab.jsonio`, :mod:`brakelab.cachedir`, ...)
  and data (:mod:`brakelab.units`, :mod:`brakelab.params`, :mod:`brakelab.data`,
  :mod:`brakelab.targets`: the parameter sets and the papers' values, ``data/*.toml``,
  every value with its unit and its source), then :mod:`brakelab.cache`;
- :mod:`brakelab.symbolic` -- sympy derivations, symbols named as in the papers;
- :mod:`brakelab.codegen` -- the one bridge from sympy to numpy (lambdify);
- :mod:`brakelab.numeric` -- the models: fast numeric functions and solvers built from
  the symbolic layer, each declared as a :mod:`brakelab.numeric.protocol` model
  (:mod:`brakelab.simulate` gathers them for the CLI);
- :mod:`brakelab.reproduction` -- the papers' experiments on the models
  (identifications, ablations, what-it-takes, the evidence the claims read);
- :mod:`brakelab.plots`, then :mod:`brakelab.report` -- the claim-by-claim reproduction
  report, then :mod:`brakelab.widgets` -- sliders;
- :mod:`brakelab.cli` (the ``brakelab`` command), the book's frames, the classroom.
"""

__version__ = "0.1.0"

from brakelab.errors import BrakelabError, ParameterError, SolverError  # noqa: E402

__all__ = ["BrakelabError", "ParameterError", "SolverError", "__version__"]
