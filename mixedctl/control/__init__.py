"""Stage 2, the controller: structure, jets, dynamic feedback linearization, references.

``structure`` (compensator structure from the zero pattern of ``S_EE``), ``taylor`` and
``jets`` (Taylor jets through SX graphs), ``controller`` (Section 3 of the paper),
``poles`` (pole placement (25)), ``trajectory`` (rest-to-rest references), ``rk4`` (the
closed-loop RK4 step graph) and ``prepare`` (description -> controller, gains, reference).
Imports only ``mixedctl.model``.
"""
