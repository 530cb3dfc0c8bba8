"""Stage 4, code generation: C as data, compiled and written with its manifest.

``generate`` (CasADi's C plus the rollout layer, returned as text), ``c_templates`` (the
hand-written C99 layer), ``c_schedule`` and ``c_emit`` (latency-ordered straight-line C of the
hot closed-loop step), ``build`` (the compiler) and ``artifacts`` (files, cache, manifest).
Imports only ``mixedctl.model`` and ``mixedctl.control``.
"""
