"""olisipo_pgm: adaptive execution of PDDL 2.1 temporal plans under uncertainty.

An implementation of OLISIPO (Ribeiro, Lima, Cashmore, Micheli, Ventura; TIME 2021)
built on explicit plan Dynamic Bayesian Networks.  The normative model is docs/MODEL.md;
the package reads top to bottom the way a plan flows through it, and a module
imports only modules above it (``verification/import_graph.py`` checks that
the imports have no cycle; ``tests/test_import_graph.py`` that they go up this
list, the same as README's Layout and docs/INTERFACES.md)::

    olisipo_pgm/
      errors.py          OlisipoError and its subclasses (input errors carry path:line:col)
      files.py           atomic writes (temporary file, fsync, rename), inputs refused unless regular files
      supervision.py     no process outlives olisipo: workers watch their parent, guarded planner groups
      registry.py        the one registry mechanism: names bound to lazy "module:attr" targets
      identity.py        the identity-keyed cache of what is compiled from immutable objects
      pddl/              PDDL 2.1 via unified-planning -> a ground, immutable problem
        vocabulary.py    Literal, Happening, Action, GroundProblem, open_sets: read it first
        text.py          the source text: positions, features, rewrites
        reading.py       unified-planning's parse and the places of its errors
        grounding.py     ground(up_problem, domain, problem, names) -> GroundProblem
        cache.py         the ground problems read before, kept by the files' contents
        loading.py       load_problem: read, ground, refuse an unreachable goal
      model.py           the probability model and its YAML / original-text loaders
      data/              bundled domains, problems, probability files, the paper's raw trials
      planning/          time-triggered plans from a planner, a plan file or a command
        plans.py         PlanStep, TimedPlan and its happenings in time order
        text.py          the plan text format (POPF / OPTIC / LPG output)
        state.py         the unified-planning problem of an observed state
        ground_encoding.py  a problem as ground fluents and actions, for an engine that cannot read it
        validation.py    validate_plan: durations, PDDL 2.1 point by point, unified-planning
        base.py          the Planner base (validation around each adapter's _plan), caching
        sandbox.py       planner processes: fork, address-space limit, deadline
        up_engine.py     adapter: unified-planning engines (tamer, aries)
        lpg.py           adapter: LPG-td, the binary up-lpg ships
        plan_file.py     adapter: a fixed plan file
        command.py       adapter: an external planner command
        registry.py      PLANNERS, register_planner, make_planner
        plan_cache.py    a deterministic planner's first plan, kept by the files' contents
      partial_order.py   Π and Π^f (networkx) and the incremental STN check
      compiled.py        the floor under the model's arithmetic: chains, drift, effect tables
      dbn.py             the explicit plan DBN (pgmpy) of one order, the three pruning rules
      exact.py           exact P(A), P(A ∩ G): METHODS (variable elimination, einsum, pyAgrum)
      export.py          a plan DBN in BIF / XMLBIF / UAI / NET, and read back through METHODS
      drawing.py         a plan DBN drawn in the paper's style (graphviz or matplotlib)
      evaluator.py       the fast incremental evaluator (push/pop), the literal sets R_i
      structure.py       Π^f's nodes as bit masks: dead ends, needed nodes, live facts, groups
      bounds.py          PGen's bound protocol and its goal/landmark bound
      layer_bound.py     the layer-price bound (groups competing for layers) and MinBound
      incumbents.py      PGen's incumbents: greedy, beam, adjacent swaps, block moves
      search.py          PGen: branch and bound over Π^f with merging (and an exhaustive oracle)
      dispatch.py        the dispatcher protocol, budgets, DISPATCHERS (roles, colours, options)
      world.py           the perturbed world of docs/MODEL.md section 4
      executor.py        PExec and the Olisipo executor with replanning (hooks for refinements)
      rollout.py         the closed-loop value of an order: PExec in the believed world
      plus.py            olisipo-plus: plans for goal orders, chosen closed-loop
      once.py            olisipo-once: the ablation with PGen only when a plan is made
      baselines.py       the Esterel and sequential dispatchers
      optimal.py         the ceiling: exact value iteration of the world, the optimal dispatcher
      generator.py       SF/AF factory problems with m machines and random probability files
      statistics.py      Wilson intervals, Table 1's improvement interval, M1-M3 of outcomes
      results.py         the results store: trial outcomes in JSON lines, a locked folder
      experiment.py      the harness: trials, seeds, joblib / Dask workers, run_experiment
      fit.py             probabilities fitted from execution traces
      misspecify.py      believed models drawn around the world's (--misspecify)
      learn.py           olisipo-learn: Beta posteriors from every observation, learning chains
      report.py          Table 1, Figures 4-6, the side-by-side with the paper
      testing.py         checks for your own domains: Hypothesis strategies, the three-way check
      cli/               one module per subcommand (ORDER, register(subparsers))

Heavy dependencies (pgmpy, unified-planning engines, matplotlib) are imported lazily.
"""

__version__ = "0.1.0"
