"""olisipo_pgm: adaptive execution of PDDL 2.1 temporal plans under uncertainty.

An implementation of OLISIPO (Ribeiro, Lima, Cashmore, Micheli, Ventura; TIME 2021)
built on explicit plan Dynamic Bayesian Networks.  The normative model is docs/MODEL.md;
the package reads top to bottom the way a plan flows through it:

``pddl`` -> ``planning`` -> ``partial_order`` -> ``model`` -> ``dbn`` / ``exact`` ->
``evaluator`` -> ``search`` -> ``executor`` -> ``baselines`` -> ``world`` ->
``experiment`` -> ``report`` -> ``cli``.

Heavy dependencies (pgmpy, unified-planning engines, matplotlib) are imported lazily.
"""

__version__ = "0.1.0"
