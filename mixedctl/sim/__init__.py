"""Stage 5, simulation: the compiled library at run time and the reference loop.

``runtime`` (ctypes binding of a generated library), ``rollout`` (closed loop in one C call),
``simulate`` (the Python reference loop over the CasADi graphs), ``verify`` (exactness of the
closed loop) and ``stability`` (RK4 step-size warnings). Imports the stages above it.
"""
