"""Identification: the description's parameters from a real loop's log.

Stage 4 (after ``sampled``, whose log it reads): the log's positions filtered and
differentiated without phase lag (``jets``), the regressor of ``model/regressor.py`` stacked
over the log and solved by weighted least squares for the base parameters (``least_squares``).
"""
