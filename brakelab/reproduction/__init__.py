"""The papers' experiments: what the report's claims read of the models.

The floor between the numeric models (:mod:`brakelab.numeric`) and the report
(:mod:`brakelab.report`). A model knows its equations, parameters, cases and runs; the
experiments here know the papers: the identifications of the values no source gives
(from declared claims), the ablations from the simpler models to the paper's elements,
what each missed claim would take, Fig. 15's piston study, Table 2's degrees of freedom
and the evidence the claims read (the models' values keyed by claim ID, kept on disk by
:func:`brakelab.cache.results`). They read the papers' values from
:mod:`brakelab.targets` (the data layer) and never import the report.
"""
