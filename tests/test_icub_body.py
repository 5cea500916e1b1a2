"""iCub's upper body (issue 28): the bodies of 4 to 20 joints, the k-task projection on them
(Eq. 1.34 applied recursively) and the hand's Jacobian composed from sub-chain models."""

from __future__ import annotations

import numpy as np
import pytest

from redlearn.control.composition import compose_position_jacobian
from redlearn.control.linalg import prioritized_stack
from redlearn.robots.icub import ICubArm
from redlearn.robots.icub_body import BODIES, CHAINS, ICubBody


@pytest.fixture(scope="module")
def bodies() -> dict[int, ICubBody]:
    return {dof: ICubBody(dof) for dof in BODIES}


def test_each_body_has_its_joints_and_the_urdf_limits(bodies) -> None:
    for dof, body in bodies.items():
        assert body.n == dof == len(set(body.joints))
        assert np.all(body.upper > body.lower)
    assert bodies[20].points == ("left_hand", "right_hand")
    assert bodies[10].points == ("left_hand",)
    with pytest.raises(ValueError, match="dof must be one of"):
        ICubBody(12)
    with pytest.raises(ValueError, match="no point or frame 'right_hand'"):
        bodies[10].position(np.zeros(10), "right_hand")


def test_the_4_dof_body_is_chapter_5s_arm(bodies) -> None:
    """Its left hand is chapter 5's fingertip (the same URDF, joints, point; other limits)."""
    arm, body = ICubArm(), bodies[4]
    for q in ICubArm().random_configurations(np.random.default_rng(0), 20):
        np.testing.assert_allclose(body.position(q, "left_hand"), arm.position(q), atol=1e-12)
        np.testing.assert_allclose(body.jacobian(q, "left_hand"),
                                   arm.jacobian(q), atol=1e-12)


@pytest.mark.parametrize("dof", [10, 20])
def test_jacobians_are_the_derivatives(bodies, dof: int) -> None:
    body, h = bodies[dof], 1e-6
    q = body.random_configurations(np.random.default_rng(dof), 1)[0]
    E = np.eye(dof)
    for point in body.points:
        J = body.jacobian(q, point)
        Jn = np.stack([(body.position(q + h * e, point) - body.position(q - h * e, point))
                       / (2 * h) for e in E], axis=1)
        np.testing.assert_allclose(J, Jn, atol=1e-8)
    if dof == 20:
        Jn = np.stack([(body.gaze(q + h * e) - body.gaze(q - h * e)) / (2 * h) for e in E], 1)
        np.testing.assert_allclose(body.gaze_jacobian(q), Jn, atol=1e-8)


def test_the_same_angles_mirror_the_hands(bodies) -> None:
    body = bodies[17]
    left, right = body.columns("left_arm"), body.columns("right_arm")
    for q in body.random_configurations(np.random.default_rng(1), 10):
        q[body.columns("torso")] = 0.0
        q[right] = q[left]
        pl, pr = body.position(q, "left_hand"), body.position(q, "right_hand")
        np.testing.assert_allclose(pr, pl * np.array([1.0, -1.0, 1.0]), atol=1e-5)


@pytest.mark.parametrize("side", ["left", "right"])
def test_the_hand_jacobian_composed_from_exact_sub_chains_is_the_whole_chains(
        bodies, side: str) -> None:
    """The 20-joint body's hand Jacobian equals the composition of two smaller models: the
    shoulder base frame's pose and 6×3 Jacobian from a torso model (the 10- or 17-joint body,
    where it depends on the torso only), and the hand in the shoulder frame from an arm model
    with the torso locked at 0 (the 7-joint left arm; the 17-joint body with the torso at 0
    for the right arm)."""
    whole = bodies[20]
    hand, base_name, chain = f"{side}_hand", f"{side}_arm_base", f"{side}_arm"
    torso_model = bodies[10] if side == "left" else bodies[17]
    arm_model = bodies[7] if side == "left" else bodies[17]
    t, c = whole.columns("torso"), whole.columns(chain)
    tt, tc = torso_model.columns("torso"), torso_model.columns(chain)
    ac = arm_model.columns(chain)
    rest = arm_model.pose(np.zeros(arm_model.n), base_name)  # the arm's base, torso at 0
    for q in whole.random_configurations(np.random.default_rng(2), 20):
        qt = np.zeros(torso_model.n)
        qt[tt], qt[tc] = q[t], q[c]
        base = torso_model.pose(qt, base_name)
        Jb6 = torso_model.frame_jacobian(qt, base_name)
        assert np.abs(np.delete(Jb6, tt, axis=1)).max() == 0.0  # the torso moves it, alone
        qa = np.zeros(arm_model.n)
        qa[ac] = q[c]
        a = rest.rotation.T @ (arm_model.position(qa, hand) - rest.position)
        J_a = rest.rotation.T @ arm_model.jacobian(qa, hand)[:, ac]
        Jb, Jc = compose_position_jacobian(base.rotation, Jb6[:, tt], a, J_a)
        J = whole.jacobian(q, hand)
        np.testing.assert_allclose(Jb, J[:, t], atol=1e-12)
        np.testing.assert_allclose(Jc, J[:, c], atol=1e-12)
        assert np.abs(np.delete(J, np.concatenate([t, c]), axis=1)).max() == 0.0
        np.testing.assert_allclose(base.position + base.rotation @ a, whole.position(q, hand),
                                   atol=1e-12)


def test_a_base_frame_is_at_its_chains_first_joint(bodies) -> None:
    import pinocchio as pin

    body = bodies[20]
    q = body.random_configurations(np.random.default_rng(4), 1)[0]
    pin.forwardKinematics(body.model, body.data, body._pin_q(q))
    for chain, joint in (("left_arm", "l_shoulder_pitch"), ("right_arm", "r_shoulder_pitch"),
                         ("neck", "neck_pitch")):
        j = body.model.getJointId(joint)
        # the joint's placement in its parent, before the joint's own rotation
        M = body.data.oMi[body.model.parents[j]] * body.model.jointPlacements[j]
        pose = body.pose(q, f"{chain}_base")
        np.testing.assert_allclose(pose.position, M.translation, atol=1e-14)
        np.testing.assert_allclose(pose.rotation, M.rotation, atol=1e-14)
        np.testing.assert_allclose(pose.position, body.data.oMi[j].translation, atol=1e-14)


def test_the_20_joint_jacobians_touch_only_their_chains(bodies) -> None:
    """Pinocchio orders the 20 joints torso, left arm, neck, right arm; the body's columns
    are torso, left arm, right arm, neck: each task's Jacobian is zero on the others' joints."""
    body = bodies[20]
    q = body.random_configurations(np.random.default_rng(5), 1)[0]
    cols = {c: body.columns(c) for c in ("torso", "left_arm", "right_arm", "neck")}
    assert list(cols["neck"]) == [17, 18, 19] and list(cols["right_arm"]) == list(range(10, 17))
    for task, free in (("left_hand", ("right_arm", "neck")), ("right_hand", ("left_arm", "neck"))):
        J = body.jacobian(q, task)
        for chain in free:
            assert np.abs(J[:, cols[chain]]).max() == 0.0
        assert np.abs(J[:, cols["torso"]]).max() > 0.01  # the torso moves both hands
    G = body.gaze_jacobian(q)
    assert np.abs(G[:, np.concatenate([cols["left_arm"], cols["right_arm"]])]).max() == 0.0
    assert np.abs(G[:, cols["neck"]]).max() > 0.1


def test_the_k_task_projection_keeps_each_higher_priority_task(bodies) -> None:
    """Left hand (3), right hand (3), gaze (2), a conflicting second left-hand goal (3) and a
    posture task (20) in the last null space: each task's velocity is the one the tasks above
    it alone produce, to 1e-10, and the feasible ones are met."""
    body = bodies[20]
    rng = np.random.default_rng(3)
    for q in body.random_configurations(rng, 10):
        Js = [body.jacobian(q, "left_hand"), body.jacobian(q, "right_hand"),
              body.gaze_jacobian(q), body.jacobian(q, "left_hand"), np.eye(20)]
        nus = [rng.normal(size=J.shape[0]) for J in Js]
        dims = np.array([J.shape[0] for J in Js])
        J, nu = np.vstack(Js), np.concatenate(nus)
        qd = prioritized_stack(J, nu, dims)
        stop = 0
        for k in range(1, len(Js)):
            stop += dims[k - 1]
            qd_k = prioritized_stack(J[:stop], nu[:stop], dims[:k])
            np.testing.assert_allclose(J[:stop] @ qd, J[:stop] @ qd_k, atol=1e-10)
        np.testing.assert_allclose(J[:8] @ qd, nu[:8], atol=1e-10)  # 8 rows of 20 joints
        assert np.abs(J[8:11] @ qd - nu[8:11]).max() > 1e-3  # the conflict is real


def test_chains_partition_the_20_joints() -> None:
    assert sorted(sum(CHAINS.values(), ())) == sorted(BODIES[20])


@pytest.mark.parametrize("dof", [10, 17, 20])
def test_pybullet_loads_the_body_as_pinocchio_models_it(dof: int, tmp_path) -> None:
    """The tree URDF of the bigger bodies (torso, arms, neck; the locked links' inertias merged)
    in PyBullet: the hands where Pinocchio puts them (to its single-precision link frames) and
    the same inverse dynamics, over random configurations: the groundwork of the simulator and
    robot backends beyond chapter 5's arm."""
    import pybullet as pb

    body = ICubBody(dof)
    path = tmp_path / "body.urdf"
    path.write_text(body.to_urdf())
    cid = pb.connect(pb.DIRECT)
    try:
        pb.setGravity(0.0, 0.0, -9.81, physicsClientId=cid)
        uid = pb.loadURDF(str(path), useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE,
                          physicsClientId=cid)
        index = {pb.getJointInfo(uid, j, physicsClientId=cid)[1].decode(): j
                 for j in range(pb.getNumJoints(uid, physicsClientId=cid))}
        assert sorted(index) == sorted(body.joints)
        order = [index[n] for n in body.joints]  # PyBullet index of each of body.joints
        rng = np.random.default_rng(dof)
        for q in body.random_configurations(rng, 10):
            for j, qj in zip(order, q, strict=True):
                pb.resetJointState(uid, j, float(qj), 0.0, physicsClientId=cid)
            for point in body.points:
                joint, offset = body.link_offset(point)
                state = pb.getLinkState(uid, index[joint], computeForwardKinematics=1,
                                        physicsClientId=cid)
                R = np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)
                np.testing.assert_allclose(np.array(state[4]) + R @ offset,
                                           body.position(q, point), atol=1e-6)
            qd, qdd = rng.normal(size=body.n), rng.normal(size=body.n)
            pb_q = np.empty(body.n)
            pb_q[order], pb_qd, pb_qdd = q, np.empty(body.n), np.empty(body.n)
            pb_qd[order], pb_qdd[order] = qd, qdd
            tau = np.array(pb.calculateInverseDynamics(uid, pb_q.tolist(), pb_qd.tolist(),
                                                       pb_qdd.tolist(), physicsClientId=cid))
            np.testing.assert_allclose(tau[order], body.inverse_dynamics(q, qd, qdd), atol=1e-8)
    finally:
        pb.disconnect(cid)
