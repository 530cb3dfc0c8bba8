"""Stage 1, the model: descriptions (YAML, validated, frozen) and their dynamics graphs.

``description`` (dataclasses), ``loader`` (YAML, strict validation) with ``expr`` (numbers),
``kinematics`` (DH and planar frames), ``planar`` (compact planar chains), ``linalg`` and
``dynamics`` (``B``, ``S``, ``J``, ``K``, ``M_mixed``, ``n``, the plant, eqs. (1)-(6)).
"""
