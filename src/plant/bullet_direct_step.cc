#include "src/plant/bullet_direct_step.h"

namespace cartpole::bullet {
namespace {

// btMultiBodyDynamicsWorld::solveExternalForces up to the integration: the cleared constraint
// forces, gravity added after the forces already applied. (Its forwardKinematics only caches each
// link's world transform for the constraints and the debug drawer, of which there are none.)
void begin_step(btMultiBody& body, const DirectStepSettings& settings, bool add_gravity) {
  body.clearConstraintForces();
  if (!add_gravity) return;  // forces that no pass reads: cleared again below, unread
  body.addBaseForce(settings.gravity * body.getBaseMass());
  for (int j = 0; j < body.getNumLinks(); ++j) body.addLinkForce(j, settings.gravity * body.getLinkMass(j));
}

void articulated_body_pass(btMultiBody& body, btScalar dt, const DirectStepSettings& settings,
                           DirectStepScratch& scratch) {
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, scratch.r, scratch.v, scratch.m,
                                                           /*isConstraintPass=*/false,
                                                           settings.joint_feedback_in_world_space,
                                                           settings.joint_feedback_in_joint_frame);
}

// Where btMultiBodyDynamicsWorld's RK4 leaves its position increments (base dofs first), read by
// integrateMultiBodyTransforms.
btScalar* rk4_position_change(btMultiBody& body) {
  return const_cast<btScalar*>(body.getVelocityVector()) + 6 + body.getNumDofs() +
         body.getNumDofs() * body.getNumDofs();
}

// The rest of stepSimulation: solveInternalConstraints applies the (zero) solver impulses;
// integrateMultiBodyTransforms steps the positions, from the RK4 increments when given, else from
// the velocities; updateActivationState (can_sleep false: stays awake). Its move of the colliders
// (updateCollisionObjectWorldTransforms) feeds only the broadphase, which never runs here.
void end_step(btMultiBody& body, const DirectStepSettings& settings, btScalar* position_change) {
  body.processDeltaVeeMultiDof2();
  if (position_change) {
    body.stepPositionsMultiDof(1, nullptr, position_change);
  } else {
    body.stepPositionsMultiDof(settings.dt);
  }
  body.checkMotionAndSleepIfRequired(settings.dt);
}

}  // namespace

void direct_rk4_step(btMultiBody& body, const DirectStepSettings& settings, DirectStepScratch& scratch) {
  begin_step(body, settings, /*add_gravity=*/true);
  const btScalar h = settings.dt;
  const int num_dofs = body.getNumDofs() + 6;
  const int num_pos_vars = body.getNumPosVars() + 7;
  scratch.rk4.resize(2 * num_pos_vars + 8 * num_dofs + 2 * num_dofs);
  btScalar* memory = &scratch.rk4[0];
  btScalar* q0 = memory;
  btScalar* qx = q0 + num_pos_vars;
  btScalar* qd0 = qx + num_pos_vars;
  btScalar* qd1 = qd0 + num_dofs;
  btScalar* qd2 = qd1 + num_dofs;
  btScalar* qd3 = qd2 + num_dofs;
  btScalar* qdd0 = qd3 + num_dofs;
  btScalar* qdd1 = qdd0 + num_dofs;
  btScalar* qdd2 = qdd1 + num_dofs;
  btScalar* qdd3 = qdd2 + num_dofs;
  btScalar* delta_q = qdd3 + num_dofs;
  btScalar* delta_qd = delta_q + num_dofs;

  q0[0] = body.getWorldToBaseRot().x();
  q0[1] = body.getWorldToBaseRot().y();
  q0[2] = body.getWorldToBaseRot().z();
  q0[3] = body.getWorldToBaseRot().w();
  q0[4] = body.getBasePos().x();
  q0[5] = body.getBasePos().y();
  q0[6] = body.getBasePos().z();
  for (int link = 0; link < body.getNumLinks(); ++link) {
    for (int dof = 0; dof < body.getLink(link).m_posVarCount; ++dof) {
      q0[7 + body.getLink(link).m_cfgOffset + dof] = body.getLink(link).m_jointPos[dof];
    }
  }
  for (int dof = 0; dof < num_dofs; ++dof) qd0[dof] = body.getVelocityVector()[dof];

  auto reset_qx = [&] {
    for (int i = 0; i < num_pos_vars; ++i) qx[i] = q0[i];
  };
  auto euler = [](btScalar dt, const btScalar* derivative, const btScalar* current, btScalar* value, int size) {
    for (int i = 0; i < size; ++i) value[i] = current[i] + dt * derivative[i];
  };
  auto set_velocities = [&](const btScalar* data) {
    btScalar* velocity = const_cast<btScalar*>(body.getVelocityVector());
    for (int i = 0; i < num_dofs; ++i) velocity[i] = data[i];
  };
  auto accelerations_into = [&](btScalar* qdd) {
    articulated_body_pass(body, 0., settings, scratch);
    const btScalar* output = &scratch.r[body.getNumDofs()];
    for (int i = 0; i < num_dofs; ++i) qdd[i] = output[i];
  };

  accelerations_into(qdd0);
  reset_qx();
  body.stepPositionsMultiDof(btScalar(.5) * h, qx, qd0);
  euler(btScalar(.5) * h, qdd0, qd0, qd1, num_dofs);
  set_velocities(qd1);
  accelerations_into(qdd1);
  reset_qx();
  body.stepPositionsMultiDof(btScalar(.5) * h, qx, qd1);
  euler(btScalar(.5) * h, qdd1, qd0, qd2, num_dofs);
  set_velocities(qd2);
  accelerations_into(qdd2);
  reset_qx();
  body.stepPositionsMultiDof(h, qx, qd2);
  euler(h, qdd2, qd0, qd3, num_dofs);
  set_velocities(qd3);
  accelerations_into(qdd3);
  for (int i = 0; i < num_dofs; ++i) {
    delta_q[i] = h / btScalar(6.) * (qd0[i] + 2 * qd1[i] + 2 * qd2[i] + qd3[i]);
    delta_qd[i] = h / btScalar(6.) * (qdd0[i] + 2 * qdd1[i] + 2 * qdd2[i] + qdd3[i]);
  }
  set_velocities(qd0);
  body.applyDeltaVeeMultiDof(delta_qd, 1);
  btScalar* position_change = rk4_position_change(body);
  for (int i = 0; i < num_dofs; ++i) position_change[i] = delta_q[i];
  body.clearForcesAndTorques();
  end_step(body, settings, position_change);
}

void direct_replaced_rk4_step(btMultiBody& body, const DirectStepSettings& settings, const StepReplacement& replacement) {
  begin_step(body, settings, /*add_gravity=*/false);
  // Bullet's RK4 would leave the fixed base's velocity at zero (its accelerations are zero) and
  // the base increments zero; every link's velocity and increment is then overwritten.
  btScalar* position_change = rk4_position_change(body);
  for (int i = 0; i < 6; ++i) position_change[i] = 0;
  for (int link = 0; link < body.getNumLinks(); ++link) {
    body.setJointVel(link, replacement.velocity[static_cast<size_t>(link)]);
    position_change[6 + link] = replacement.position_change[static_cast<size_t>(link)];
  }
  body.clearForcesAndTorques();
  end_step(body, settings, position_change);
}

void direct_semi_implicit_step(btMultiBody& body, const DirectStepSettings& settings, DirectStepScratch& scratch) {
  begin_step(body, settings, /*add_gravity=*/true);
  articulated_body_pass(body, settings.dt, settings, scratch);
  body.clearForcesAndTorques();
  end_step(body, settings, nullptr);
}

}  // namespace cartpole::bullet
