"""MuJoCo as the second plant (``mixedctl mujoco``).

MJCF export, its physics in the project's state, closed loops and videos.
"""
