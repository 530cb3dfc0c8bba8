"""Structure analysis: which dynamic compensator the controller needs.

Read off the zero patterns of ``S_EE(q)``, of the velocity coefficient ``C_EE(q, qd)``
(``couplings.py``; zero for constant ``S``) and of ``B~_RE``. Elastic joints are numbered
``1..N_e`` in chain order. The generalized force ``f_Ei`` must be differentiated ``r_i``
times before the intermediate input ``wbar_Ei = theta_i^[r_i]`` appears; its equation holds
``theta_j^[k+2]`` of every later joint ``j`` with ``S_ij`` not identically zero (degree
``d_ij = 2``) and ``theta_j^[k+1]`` of those with only ``C_ij`` (``d_ij = 1``), so ``theta_j``
must be known to order ``r_i + d_ij``:

    r_j = max(2, max(r_i + d_ij for i < j)),
    R = max r_j (0 without elastic joints),

input chains ``phi_j`` of length ``r_j - 2`` (13), balancing chains ``psi_j`` of length
``R - r_j`` (17), rigid-joint chains ``zeta`` of length ``R`` (19) and output chains of length
``R + 2``; the compensator dimension is ``P = N R - 2 N_e``. With every upper entry of ``S_EE``
nonzero, ``r_j = 2 j`` and ``P = 2 N_e (N - 1)`` as in the paper; with ``S_EE = 0``, ``R = 2``
and ``P = 2 N_r``; without elastic joints ``P = 0`` (computed torque). A degree-1 coupling
(perpendicular neighbouring axes of a spatial arm: ``S_ij = 0`` but ``S_lj`` turns with
``q_i``) makes odd orders possible.

A rigid joint whose column of ``B~_RE^T`` vanishes still gets its ``zeta`` chain: its
velocity generally enters ``n_E``, so the chain keeps the construction exact (``P`` is then an
upper bound, as the paper notes); such columns are reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import DynamicsModel
from .couplings import motor_couplings

__all__ = ["Structure", "analyze_structure", "sample_configurations"]

_SAMPLES = 8
_ZERO_TOL = 1e-9


@dataclass(frozen=True)
class Structure:
    """The compensator layout required by the controller.

    Attributes:
        pattern: ``R``/``E`` per joint in joint order.
        n_rigid: ``N_r``.
        n_elastic: ``N_e``.
        S_constant: whether all of ``S`` is independent of ``q`` (informational).
        S_elastic_constant: whether the columns of ``S`` of the elastic joints' motors are
            (required by the controller; a rigid joint's column is link-side inertia).
        S_varying: the configuration-dependent entries of elastic columns, as
            ``(row joint, column joint, joints it depends on)`` (joint-order indices).
        S_EE: the ``S_EE`` block (N_e x N_e) at the first sample, elastic joints in chain
            order (the constant block when ``S_elastic_constant``).
        couplings: for each elastic joint ``i`` the later elastic joints ``j`` with
            ``S_EE[i, j]`` not identically zero (0-based within the elastic joints).
        velocity_couplings: for each elastic joint ``i`` the later ``j`` with ``S_EE[i, j]``
            identically zero but ``C_EE[i, j]`` not (degree-1 couplings).
        r: differentiation order ``r_i`` of each ``f_Ei``.
        R: common order ``max r_i`` (0 without elastic joints).
        phi_lengths: length ``r_i - 2`` of each ``phi_Ei`` chain.
        psi_lengths: length ``R - r_i`` of each ``psi_Ei`` chain.
        zeta_length: length ``R`` of each rigid joint's ``zeta_R`` chain.
        compensator_dim: ``P``.
        chain_length: integrators from ``v_i`` to ``q_i`` (``R + 2``), the same for every joint.
        bre_zero_columns: joint-order indices of rigid joints whose column of ``B~_RE^T`` is 0.
    """

    pattern: str
    n_rigid: int
    n_elastic: int
    S_constant: bool
    S_elastic_constant: bool
    S_varying: tuple[tuple[int, int, tuple[int, ...]], ...]
    S_EE: NDArray[np.float64]
    couplings: tuple[tuple[int, ...], ...]
    velocity_couplings: tuple[tuple[int, ...], ...]
    r: tuple[int, ...]
    R: int
    phi_lengths: tuple[int, ...]
    psi_lengths: tuple[int, ...]
    zeta_length: int
    compensator_dim: int
    chain_length: int
    bre_zero_columns: tuple[int, ...]

    @property
    def n_joints(self) -> int:
        """Number of joints ``N``."""
        return self.n_rigid + self.n_elastic

    @property
    def chain_lengths(self) -> tuple[int, ...]:
        """Chain length per joint, joint order."""
        return (self.chain_length,) * self.n_joints

    @property
    def static_feedback(self) -> bool:
        """Whether a static state feedback suffices (``P = 0``)."""
        return self.compensator_dim == 0

    @property
    def S_EE_zero(self) -> bool:
        """Whether ``S_EE`` and ``C_EE`` vanish (the case of [11], chains of 4)."""
        return not any(self.couplings) and not any(self.velocity_couplings)

    def partners(self, i: int) -> tuple[int, ...]:
        """Later elastic joints whose motor enters the equation of elastic joint ``i``."""
        return tuple(sorted(self.couplings[i] + self.velocity_couplings[i]))


def sample_configurations(model: DynamicsModel, count: int, seed: int) -> NDArray[np.float64]:
    """Random link configurations: angles in ``[-pi, pi]``, prismatic offsets in ``[-0.5, 0.5]`` m.

    Args:
        model: the dynamic model.
        count: how many configurations.
        seed: seed of the generator.

    Returns:
        Array ``(count, N)``.
    """
    rng = np.random.default_rng(seed)
    scale = np.array([np.pi if j.type == "revolute" else 0.5 for j in model.desc.joints])
    samples: NDArray[np.float64] = rng.uniform(-1.0, 1.0, size=(count, model.n_joints)) * scale
    return samples


def _levels(
    couplings: tuple[tuple[int, ...], ...], velocity: tuple[tuple[int, ...], ...]
) -> tuple[int, ...]:
    """``r_j = max(2, max(r_i + d_ij))`` with ``d_ij`` 2 (``S_ij``) or 1 (``C_ij`` only)."""
    levels: list[int] = []
    for j in range(len(couplings)):
        before = [levels[i] + 2 for i in range(j) if j in couplings[i]]
        before += [levels[i] + 1 for i in range(j) if j in velocity[i]]
        levels.append(max([2, *before]))
    return tuple(levels)


def _dependencies(
    model: DynamicsModel, configs: NDArray[np.float64], tol: float
) -> list[list[tuple[int, ...]]]:
    """``deps[i][j]``: the joints ``k`` with ``dS_ij/dq_k`` nonzero at some sample.

    Sampled rather than read off the graph, which keeps variables whose effects cancel.
    """
    n = model.n_joints
    f = ca.Function("dS", [model.q], [ca.jacobian(ca.vec(model.S), model.q)])
    mags = np.zeros((n * n, n))
    for q in configs:
        mags = np.maximum(mags, np.abs(np.asarray(f(q), dtype=float)))
    # vec is column-major: row i + n j of the Jacobian is S[i, j]
    return [
        [tuple(k for k in range(n) if mags[i + n * j, k] > tol) for j in range(n)] for i in range(n)
    ]


def _velocity_couplings(
    model: DynamicsModel, configs: NDArray[np.float64], tol: float
) -> NDArray[np.bool_]:
    """Sampled nonzero pattern of ``C_EE(q, qd)`` (random ``qd`` in [-1, 1])."""
    mc = motor_couplings(model)
    f = ca.Function("C_EE", [model.q, model.qd], [mc.C_EE])
    rng = np.random.default_rng(20240612)
    n_e = mc.C_EE.size1()
    mags = np.zeros((n_e, n_e))
    for q in configs:
        qd = rng.uniform(-1.0, 1.0, q.size)
        mags = np.maximum(mags, np.abs(np.asarray(f(q, qd), dtype=float)))
    return mags > tol


def analyze_structure(model: DynamicsModel) -> Structure:
    """Read the compensator structure off the model's zero patterns.

    ``S`` is sampled at several configurations; it counts as constant when every sample agrees
    with the first to 1e-9 relative. Entries below 1e-9 relative to ``max |S|`` are zero.

    Args:
        model: the dynamic model.

    Returns:
        The structure the controller must use.
    """
    desc = model.desc
    rigid, elastic = desc.rigid_indices, desc.elastic_indices
    n, n_e, n_r = desc.n_joints, len(elastic), len(rigid)
    configs = sample_configurations(model, _SAMPLES, seed=20240611)
    zero_qd = np.zeros(n)
    s_samples = [model.terms_num(q, zero_qd)["S"] for q in configs]
    s_ref = s_samples[0]
    scale = max(1.0, float(np.max(np.abs(s_ref))))
    s_constant = all(np.max(np.abs(s - s_ref)) <= _ZERO_TOL * scale for s in s_samples)
    deps = _dependencies(model, configs, _ZERO_TOL * scale)
    varies = np.zeros_like(s_ref, dtype=bool)
    for sample in s_samples:
        varies |= np.abs(sample - s_ref) > _ZERO_TOL * scale
    s_varying = tuple((i, j, deps[i][j]) for j in elastic for i in range(n) if varies[i, j])
    s_ee = s_ref[np.ix_(elastic, elastic)] if n_e else np.zeros((0, 0))
    s_ee_max = np.zeros_like(s_ee)
    for sample in s_samples:
        s_ee_max = np.maximum(s_ee_max, np.abs(sample[np.ix_(elastic, elastic)]))
    nonzero = s_ee_max > _ZERO_TOL * scale
    couplings = tuple(tuple(j for j in range(i + 1, n_e) if nonzero[i, j]) for i in range(n_e))
    c_nonzero = (
        _velocity_couplings(model, configs, _ZERO_TOL * scale)
        if s_varying
        else np.zeros((n_e, n_e), dtype=bool)
    )
    velocity = tuple(
        tuple(j for j in range(i + 1, n_e) if c_nonzero[i, j] and not nonzero[i, j])
        for i in range(n_e)
    )
    r = _levels(couplings, velocity)
    big_r = max(r, default=0)

    bre_zero: list[int] = []
    if n_e:
        mags = np.zeros(n_r)
        for q in configs:
            m_mixed = model.M_mixed_num(q)
            mags = np.maximum(mags, np.max(np.abs(m_mixed[:n_r, n_r : n_r + n_e]), axis=1))
        m_scale = max(1.0, float(np.max(mags, initial=0.0)))
        bre_zero = [rigid[k] for k in range(n_r) if mags[k] <= _ZERO_TOL * m_scale]
    return Structure(
        pattern=desc.pattern,
        n_rigid=n_r,
        n_elastic=n_e,
        S_constant=bool(s_constant),
        S_elastic_constant=not s_varying,
        S_varying=s_varying,
        S_EE=np.where(nonzero, s_ee, 0.0),
        couplings=couplings,
        velocity_couplings=velocity,
        r=r,
        R=big_r,
        phi_lengths=tuple(ri - 2 for ri in r),
        psi_lengths=tuple(big_r - ri for ri in r),
        zeta_length=big_r,
        compensator_dim=n * big_r - 2 * n_e,
        chain_length=big_r + 2,
        bre_zero_columns=tuple(bre_zero),
    )
