"""Stage 3, the sampled loop's contract, written once (every loop reads it from here).

The compiled loops, their Python mirror, the batched lanes and the MuJoCo loop all take
``layout`` (the settings as one record, their packed layout and its C view, the fault
codes), ``kinds`` (one row per controller kind), ``scenario`` + ``study`` (the scenario
file, its Monte Carlo section) and ``inputs`` (the scenario turned into the loop's inputs).
Imports only ``mixedctl.model`` and ``mixedctl.control``.
"""
