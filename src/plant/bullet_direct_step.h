// One physics step of a btMultiBody done directly, without btMultiBodyDynamicsWorld::stepSimulation,
// for the case where the world holds nothing else that can act: one awake multibody with a fixed
// base, no joint feedback, no multibody or typed constraint (no joint limit, no friction motor),
// colliders that never pair (filter mask 0). Each function makes the same Bullet calls on the
// multibody, in the same order and with the same floating-point operations, as stepSimulation(dt, 0)
// does in that world, so the multibody's state after the step is the world's to the bit
// (tests/plant/bullet_direct_step_test.cc compares them step by step). What they leave out has
// nothing to act on:
//  - predictUnconstraintMotion: only the interpolation transforms used by continuous collision;
//  - forwardKinematics and updateCollisionObjectWorldTransforms: the links' cached world
//    transforms and the colliders' transforms, read only by constraints, the debug drawer and the
//    broadphase (BulletPlant reads link poses from the joint coordinates, and moves the colliders
//    in set_state);
//  - createPredictiveContacts, performDiscreteCollisionDetection (AABBs, broadphase, dispatch):
//    no collider pair can form, so no manifold exists;
//  - calculateSimulationIslands, the island callback and the constraint solver: with no contact
//    and no constraint, solveMultiBodyGroup has no row to solve and leaves every deltaV zero;
//  - the world's per-step heap allocations (its RK4 buffers), kept here in DirectStepScratch.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <array>

namespace cartpole::bullet {

// Bullet's scratch arrays for the multibody routines, reused from step to step.
struct DirectStepScratch {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  btAlignedObjectArray<btScalar> rk4;  // btMultiBodyDynamicsWorld allocates these per step
};

// What the world passes to the multibody routines.
struct DirectStepSettings {
  btScalar dt = 0;
  btVector3 gravity{0, 0, 0};
  bool joint_feedback_in_world_space = false;  // btContactSolverInfo's flags, passed through
  bool joint_feedback_in_joint_frame = false;
};

// The end of a step computed elsewhere (FrictionalStepper), for a two-link multibody: what
// JointDynamicsWorld writes over Bullet's RK4 increments.
struct StepReplacement {
  std::array<btScalar, 2> velocity{};         // joint velocities at the end of the step
  std::array<btScalar, 2> position_change{};  // joint coordinate increments over the step
};

// stepSimulation with useRK4Integration(true): btMultiBodyDynamicsWorld's RK4 (four
// articulated-body passes), then the position update from its increments. Its last
// articulated-body pass ("ugly hack which resets the cached data to t0 (needed for constraint
// solver)") is left out: only the constraint solver reads its results, and the position update
// recomputes every link cache from the new joint positions.
void direct_rk4_step(btMultiBody& body, const DirectStepSettings& settings, DirectStepScratch& scratch);

// The same step when JointDynamicsWorld replaces the RK4 result of every link by `replacement`:
// Bullet's RK4 passes, whose link results would all be overwritten, are skipped (with a fixed base
// the base rows of its increments are zero, as written here).
void direct_replaced_rk4_step(btMultiBody& body, const DirectStepSettings& settings, const StepReplacement& replacement);

// stepSimulation with Bullet's default integrator (semi-implicit Euler): one articulated-body pass
// that adds dt times the accelerations to the velocities, then the positions from the new
// velocities.
void direct_semi_implicit_step(btMultiBody& body, const DirectStepSettings& settings, DirectStepScratch& scratch);

}  // namespace cartpole::bullet
