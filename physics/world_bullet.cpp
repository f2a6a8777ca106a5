// physics/world_bullet.cpp: the Bullet adapter of physics/world.h, the only C++ file of physics/.
// Every entry point catches all exceptions: nothing C++ crosses the C boundary.
#include "physics/world.h"

#include <btBulletDynamicsCommon.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>

namespace {

// One constraint row along the impact axis between bodies A and B, as Bullet's sequential-impulse solver
// takes it from any joint (btTypedConstraint: getInfo1 counts the rows, getInfo2 fills them): Jacobian +x
// on A and -x on B, a target for v_A - v_B, and bounds on the impulse λ (A gets +λ, B gets -λ).
//  - a spring, rest where the origins coincide: both bounds are the impulse -w (k e + c r) dt, e = x_A - x_B
//    at the start of the step, r the rate of e there (advance_rate), w the onset weight (1 but in the step
//    a pad starts to push). The solver applies exactly that, in its first iteration and in any order.
//    (btGeneric6DofSpring2Constraint with USE_INFINITE_ERROR gives the same row at six axes' cost, except
//    that it applies the damping part alone when that opposes the elastic part and is larger.)
//  - a velocity motor: the target `velocity`, bounds +-max_force dt (Coulomb friction with stiction, or
//    a velocity-controlled drive).
class AxisRow : public btTypedConstraint {
 public:
  AxisRow(btRigidBody &a, btRigidBody &b) : btTypedConstraint(SLIDER_CONSTRAINT_TYPE, a, b) { enableFeedback(true); }

  void set_spring(double stiffness, double damping, double weight) {
    motor_ = false;
    stiffness_ = stiffness;
    damping_ = damping;
    weight_ = weight;
  }
  void set_motor(double velocity, double max_force) {
    motor_ = true;
    velocity_ = velocity;
    max_force_ = max_force;
  }
  void set_target_velocity(double velocity) { velocity_ = velocity; }

  // The rate r of e = x_A - x_B the coming step's damping takes [m/s]. Bullet's velocities are those of
  // the half steps around the positions (a symplectic Euler step is a leapfrog), so the rate at the
  // start of the step is extrapolated from the last two, (3 v_now - v_before) / 2: the damping force is
  // then second-order accurate in dt, not first. Unless `extrapolate` (steps too long for it to be stable)
  // or at the first step: the latest rate.
  double advance_rate(bool extrapolate) {
    rate_ = next_rate(extrapolate);
    previous_ = m_rbA.getLinearVelocity().x() - m_rbB.getLinearVelocity().x();
    return rate_;
  }
  // The rate the next advance_rate() will take, without advancing [m/s].
  double next_rate(bool extrapolate) const {
    const double now = m_rbA.getLinearVelocity().x() - m_rbB.getLinearVelocity().x();
    return (extrapolate && !std::isnan(previous_)) ? 1.5 * now - 0.5 * previous_ : now;
  }
  // The damping part w c r of the spring's force in the coming step [N].
  double damping_force() const { return motor_ ? 0.0 : weight_ * damping_ * rate_; }

  void getInfo1(btConstraintInfo1 *info) override {
    info->m_numConstraintRows = 1;
    info->nub = 0;
  }
  void getInfo2(btConstraintInfo2 *info) override {
    const double dt = 1.0 / info->fps;
    info->m_J1linearAxis[0] = 1;  // the solver cleared the row: every other entry is 0
    info->m_J2linearAxis[0] = -1;
    if (motor_) {
      info->m_constraintError[0] = velocity_;
      info->m_lowerLimit[0] = -max_force_ * dt;
      info->m_upperLimit[0] = max_force_ * dt;
    } else {
      const double e = m_rbA.getCenterOfMassPosition().x() - m_rbB.getCenterOfMassPosition().x();
      const double impulse = -weight_ * (stiffness_ * e + damping_ * rate_) * dt;
      info->m_constraintError[0] = 0;
      info->m_lowerLimit[0] = impulse;
      info->m_upperLimit[0] = impulse;
    }
  }
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

 private:
  bool motor_ = false;
  double stiffness_ = 0, damping_ = 0, weight_ = 1, velocity_ = 0, max_force_ = 0;
  double rate_ = 0, previous_ = NAN;
};

// A dynamics world for bodies that never collide (none has a shape that takes part): a step is Bullet's
// own step without its collision pipeline. btDiscreteDynamicsWorld::stepSimulation spends most of its
// time on things these bodies do not need: the broadphase and AABB updates, predictive contacts, islands,
// sorting constraints into them, the CCD prediction of transforms, motion states and profiling. What
// remains is what moves the bodies, in Bullet's order: gravity as a force, the sequential-impulse
// solver over all bodies and constraint rows as one island (it also applies the forces), the positions
// advanced by the new velocities, forces cleared.
class AxisWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  void step(btScalar dt) {
    btRigidBody **bodies = m_nonStaticRigidBodies.size() ? &m_nonStaticRigidBodies[0] : nullptr;
    const int count = m_nonStaticRigidBodies.size();
    for (int i = 0; i < count; i++) bodies[i]->applyGravity();
    m_solverInfo.m_timeStep = dt;
    m_constraintSolver->prepareSolve(count, 0);
    m_constraintSolver->solveGroup(reinterpret_cast<btCollisionObject **>(bodies), count, nullptr, 0,
                                   m_constraints.size() ? &m_constraints[0] : nullptr, m_constraints.size(),
                                   m_solverInfo, nullptr, m_dispatcher1);
    m_constraintSolver->allSolved(m_solverInfo, nullptr);
    // Bullet's integrateTransform moves the origin by v dt; these bodies cannot turn (angular factor 0),
    // so its quaternion round trip (a quarter of the step) leaves the rotation as it is: translate only.
    for (int i = 0; i < count; i++) {
      bodies[i]->translate(bodies[i]->getLinearVelocity() * dt);
      bodies[i]->clearForces();
    }
  }
};

}  // namespace

struct phys_world {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  AxisWorld world{&dispatcher, &broadphase, &solver, &config};
  btEmptyShape shape;

  const phys_model *model = nullptr;
  double dt = 0;
  double start_time = 0;  // [s] the clock at setup
  long steps = 0;
  std::unique_ptr<btRigidBody> ground, drive, link, bumper, carrier, front;
  std::unique_ptr<AxisRow> joint, pad, spring, coupling, friction, motor;
  btRigidBody *drive_body = nullptr;  // the drive, or the link of a rigid robot
  bool extrapolate = false;           // damping rates extrapolated (AxisRow::advance_rate)
  double last_compression = 0;        // [m] pad compression at the start of the last step
  bool pad_was_active = false;        // the pad pushed in the last step
  bool stuck = true;                  // the carrier sticks on its guide (static friction holds it)
  double static_friction = 0, sliding_friction = 0;  // [N]
};

namespace {

void put(char *msg, size_t size, const char *text) {
  if (msg && size) std::snprintf(msg, size, "%s", text);
}

void clear(phys_world *w) {
  for (auto *c : {&w->joint, &w->pad, &w->spring, &w->coupling, &w->friction, &w->motor})
    if (*c) {
      w->world.removeConstraint(c->get());
      c->reset();
    }
  for (auto *b : {&w->ground, &w->drive, &w->link, &w->bumper, &w->carrier, &w->front})
    if (*b) {
      w->world.removeRigidBody(b->get());
      b->reset();
    }
  w->drive_body = nullptr;
}

std::unique_ptr<btRigidBody> make_body(phys_world *w, double mass, double x, double v) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &w->shape,
                                                mass > 0 ? btVector3(1, 1, 1) : btVector3(0, 0, 0));
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(btVector3(x, 0, 0));
  info.m_friction = 0;
  info.m_linearSleepingThreshold = 0;
  info.m_angularSleepingThreshold = 0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearFactor(btVector3(1, 0, 0));  // the impact axis only
  body->setAngularFactor(0);
  body->setActivationState(DISABLE_DEACTIVATION);
  // no rotation: the implicit gyroscopic term (on by default) would only cost time
  body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  body->setLinearVelocity(btVector3(v, 0, 0));
  w->world.addRigidBody(body.get(), 0, 0);  // group and mask 0: no collision detection at all
  return body;
}

std::unique_ptr<AxisRow> make_row(phys_world *w, btRigidBody &a, btRigidBody &b) {
  auto row = std::make_unique<AxisRow>(a, b);
  w->world.addConstraint(row.get(), true);
  return row;
}

// Bodies at rest positions: link and bumper meet at x = 0, so the pad compression is x_L - x_B, the
// joint spring's extension is x_L - x_D and the PFMD spring's compression is x_B - x_carrier.
void build(phys_world *w, const phys_model *m, double gap) {
  const double v = m->speed;
  // Gravity along +x (a drop test) acts on the robot's bodies: they start the approach (gap / v long)
  // slower and nearer, so that they meet the bumper at v.
  const double g = m->gravity, approach = gap / v;
  const double v0 = v - g * approach, x0 = -(gap - 0.5 * g * approach * approach);
  w->ground = make_body(w, 0, 0, 0);
  w->link = make_body(w, m->link_mass, x0, v0);
  w->link->setGravity(btVector3(g, 0, 0));  // after addRigidBody, which sets the world's (zero) gravity
  w->drive_body = w->link.get();
  if (m->drive_mass > 0) {
    w->drive = make_body(w, m->drive_mass, x0, v0);
    w->drive->setGravity(btVector3(g, 0, 0));
    w->drive_body = w->drive.get();
    w->joint = make_row(w, *w->drive, *w->link);
    w->joint->set_spring(m->joint_stiffness, m->joint_damping, 1.0);
  }
  w->bumper = make_body(w, m->bumper_mass, 0, 0);
  w->pad = make_row(w, *w->link, *w->bumper);
  w->pad->set_spring(0, 0, 1.0);
  w->pad->setEnabled(false);
  btRigidBody *rest = w->ground.get(), *base;
  if (m->free_mass > 0) {
    w->carrier = make_body(w, phys_model_carrier_mass(m), 0, 0);
    rest = w->carrier.get();
  }
  base = rest;
  if (phys_model_has_front(m)) {  // the spring's base is a body of its own, coupled to the rest
    double k, d;
    phys_model_front_coupling(m, &k, &d);
    w->front = make_body(w, phys_model_front_mass(m), 0, 0);
    base = w->front.get();
    w->coupling = make_row(w, *w->front, *rest);
    w->coupling->set_spring(k, d, 1.0);
  }
  w->spring = make_row(w, *w->bumper, *base);
  w->spring->set_spring(m->spring_stiffness, 0, 1.0);
  // The velocity motors come after every spring row: a spring row applies its fixed impulse whatever the
  // order, and a motor solved after them sees the velocities they leave, so one solver iteration is exact.
  w->sliding_friction = m->guide_friction;
  w->static_friction = std::fmax(m->guide_static_friction, m->guide_friction);
  w->stuck = true;
  if (m->free_mass > 0 && w->static_friction > 0) {
    w->friction = make_row(w, *w->carrier, *w->ground);
    w->friction->set_motor(0, w->static_friction);  // Coulomb: hold still with at most the friction force
  }
  if (m->drive == PHYS_DRIVE_STOP) {
    w->motor = make_row(w, *w->drive_body, *w->ground);
    w->motor->set_motor(v, m->drive_force_limit);  // the speed controller, torque-limited
  }
}

double x_of(const btRigidBody *b) { return b->getCenterOfMassPosition().x(); }
double v_of(const btRigidBody *b) { return b->getLinearVelocity().x(); }

// Re-parameterises the pad from the state at the start of the step; off while it would pull. At the
// instant of contact (d = 0 and closing: a run starts there) the pad pushes with the law's limit from
// inside, d -> 0+ (a Kelvin-Voigt pad's d_D v). In the step it starts to push, its impulse is weighted:
// a step's impulse stands for the force over [t - dt/2, t + dt/2], and the force acts only since contact
// (interpolated between the steps), so the weight is 1/2 + (t - t_contact) / dt.
void update_pad(phys_world *w) {
  const double d = x_of(w->link.get()) - x_of(w->bumper.get());
  const double rate = w->pad->advance_rate(w->extrapolate);
  if (w->joint) w->joint->advance_rate(w->extrapolate);
  if (w->coupling) w->coupling->advance_rate(w->extrapolate);
  double k = 0, c = 0, weight = 1;
  const bool touching = d > 0 || (d == 0 && rate > 0);
  const bool active = touching && phys_pad_coefficients(w->model, d > 0 ? d : DBL_MIN, rate, &k, &c);
  if (active && !w->pad_was_active && w->last_compression <= 0) {
    const double since = (d > 0 && w->steps > 0) ? w->dt * d / (d - w->last_compression) : 0.0;
    weight = 0.5 + since / w->dt;
  }
  if (active) w->pad->set_spring(k, c, weight);
  w->pad->setEnabled(active);
  w->last_compression = d;
  w->pad_was_active = active;
}

// Coulomb friction with a breakaway force: the static bound while the carrier sticks (the last step's
// friction held it, below its bound), the sliding bound while it slides.
void update_friction(phys_world *w) {
  if (!w->friction || w->static_friction == w->sliding_friction) return;
  const double bound = w->stuck ? w->static_friction : w->sliding_friction;
  w->friction->set_motor(0, bound);
}

void note_friction(phys_world *w) {
  if (!w->friction || w->static_friction == w->sliding_friction) return;
  const double bound = (w->stuck ? w->static_friction : w->sliding_friction) * w->dt;
  w->stuck = std::fabs(w->friction->getAppliedImpulse()) < bound * (1 - 1e-9);
}

}  // namespace

extern "C" {

phys_world *phys_world_create(char *msg, size_t msg_size) {
  try {
    auto *w = new phys_world();
    w->world.setGravity(btVector3(0, 0, 0));
    w->world.setForceUpdateAllAabbs(false);  // no collision shapes take part: skip the AABB pass
    return w;
  } catch (const std::exception &e) {
    put(msg, msg_size, e.what());
  } catch (...) {
    put(msg, msg_size, "Bullet: unknown error creating the world");
  }
  return nullptr;
}

void phys_world_free(phys_world *w) {
  if (!w) return;
  try {
    clear(w);
    delete w;
  } catch (...) {
  }
}

phys_status phys_world_setup(phys_world *w, const phys_model *m, double dt, double gap, double start_time,
                             int iterations, char *msg, size_t msg_size) {
  if (!w || !m || !(dt > 0) || !(gap >= 0) || !std::isfinite(start_time) || iterations < 1) {
    put(msg, msg_size, "phys_world_setup: invalid arguments");
    return PHYS_ERR_INVALID;
  }
  try {
    clear(w);
    w->model = m;
    w->dt = dt;
    w->start_time = start_time;
    w->steps = 0;
    w->world.getSolverInfo().m_numIterations = iterations;
    w->extrapolate = phys_model_extrapolates_damping(m, dt) != 0;
    w->last_compression = -gap;
    w->pad_was_active = false;
    build(w, m, gap);
    return PHYS_OK;
  } catch (const std::bad_alloc &) {
    put(msg, msg_size, "out of memory building the Bullet world");
    return PHYS_ERR_NOMEM;
  } catch (const std::exception &e) {
    put(msg, msg_size, e.what());
  } catch (...) {
    put(msg, msg_size, "Bullet: unknown error building the world");
  }
  return PHYS_ERR_ENGINE;
}

void phys_world_set_drive_velocity(phys_world *w, double velocity) {
  if (w && w->motor) w->motor->set_target_velocity(velocity);
}

void phys_world_state(const phys_world *w, phys_state *s) {
  *s = phys_state{};
  if (!w || !w->link) return;
  s->time = w->start_time + (double)w->steps * w->dt;
  const btRigidBody *bodies[PHYS_NBODY] = {w->drive_body, w->link.get(), w->bumper.get(), w->carrier.get(),
                                           w->front ? w->front.get() : w->carrier.get()};
  for (int i = 0; i < PHYS_NBODY; i++) {
    s->position[i] = bodies[i] ? x_of(bodies[i]) : 0.0;
    s->velocity[i] = bodies[i] ? v_of(bodies[i]) : 0.0;
  }
  // The applied impulse acts on body A (carrier, drive) along +x.
  s->friction_impulse = w->friction ? w->friction->getAppliedImpulse() : 0.0;
  s->drive_impulse = w->motor ? w->motor->getAppliedImpulse() : 0.0;
  s->pad_active = w->pad && w->pad->isEnabled();
  if (w->pad)
    s->pad_force = phys_pad_force(w->model, s->position[PHYS_LINK] - s->position[PHYS_BUMPER],
                                  w->pad->next_rate(w->extrapolate));
  s->pad_damping_force = s->pad_active ? w->pad->damping_force() : 0.0;
  s->joint_damping_force = w->joint ? -w->joint->damping_force() : 0.0;  // the joint row's e is x_D - x_L
  s->coupling_damping_force = w->coupling ? w->coupling->damping_force() : 0.0;  // e is x_front - x_rest
}

phys_status phys_world_step(phys_world *w, phys_state *s, char *msg, size_t msg_size) {
  try {
    update_pad(w);
    update_friction(w);
    w->world.step(w->dt);
    note_friction(w);
    w->steps++;
    phys_world_state(w, s);
    return PHYS_OK;
  } catch (const std::exception &e) {
    put(msg, msg_size, e.what());
  } catch (...) {
    put(msg, msg_size, "Bullet: unknown error while stepping");
  }
  return PHYS_ERR_ENGINE;
}

phys_status phys_world_step_engine_only(phys_world *w, long steps) {
  try {
    for (long i = 0; i < steps; i++) w->world.step(w->dt);
    w->steps += steps;
    return PHYS_OK;
  } catch (...) {
    return PHYS_ERR_ENGINE;
  }
}

}  // extern "C"

// ================================================================================================
// Robot arm dynamics for physics/robot_mass.h: an arm as a fixed-base btMultiBody (Featherstone's
// articulated-body algorithm). Independent of the impact world above; it shares only this file, the one
// Bullet adapter of physics/. It computes the inverse joint-space mass matrix with
// calcAccelerationDeltasMultiDof (joint accelerations of unit joint torques at rest, no gravity: the
// columns of M^-1) and the contact point's Jacobian with fillContactJacobianMultiDof.
// ================================================================================================

#include "physics/robot_mass.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLink.h>

#include <algorithm>
#include <vector>

namespace {

btMatrix3x3 arm_matrix(const double r[9]) { return btMatrix3x3(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]); }
btVector3 arm_vector(const double v[3]) { return btVector3(v[0], v[1], v[2]); }

// A link as btMultiBody takes it: a frame at the centre of mass along the principal axes of inertia.
struct ArmLink {
  double mass = 0;
  btVector3 com{0, 0, 0};  // centre of mass in the link frame
  btMatrix3x3 axes;        // principal axes in the link frame (columns)
  btVector3 moments{0, 0, 0};  // principal moments of inertia [kg m^2]
};

// Inertia about the origin of a point mass m at r: m (|r|^2 E - r r^T).
btMatrix3x3 point_inertia(double m, const btVector3 &r) {
  const double rr = r.dot(r);
  return btMatrix3x3(m * (rr - r.x() * r.x()), -m * r.x() * r.y(), -m * r.x() * r.z(),  //
                     -m * r.y() * r.x(), m * (rr - r.y() * r.y()), -m * r.y() * r.z(),  //
                     -m * r.z() * r.x(), -m * r.z() * r.y(), m * (rr - r.z() * r.z()));
}

// The link of joint j; the last link also carries the payload, a point mass at `point` (link frame).
ArmLink arm_link(const phys_arm_joint &j, double payload, const btVector3 &point, bool carries_payload) {
  ArmLink link;
  const double *t = j.inertia;
  btMatrix3x3 inertia(t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2]);
  btVector3 com = arm_vector(j.com);
  link.mass = j.mass;
  if (carries_payload && payload > 0) {  // parallel-axis theorem about the joint centre of mass
    const double mass = j.mass + payload;
    const btVector3 joint_com = (com * j.mass + point * payload) / mass;
    btMatrix3x3 shifted = point_inertia(j.mass, com - joint_com);
    btMatrix3x3 added = point_inertia(payload, point - joint_com);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) inertia[r][c] += shifted[r][c] + added[r][c];
    link.mass = mass;
    com = joint_com;
  }
  link.com = com;
  inertia.diagonalize(link.axes, btScalar(1e-15), 100);  // inertia_old = axes * diagonal * axes^T
  link.moments = btVector3(std::max(btScalar(0), inertia[0][0]), std::max(btScalar(0), inertia[1][1]),
                           std::max(btScalar(0), inertia[2][2]));
  return link;
}

// Fills `body` (n links) from the arm; the last link carries the payload at `contact` (its frame).
void build_arm(btMultiBody &body, const phys_arm &arm, double payload, const btVector3 &contact, ArmLink *links) {
  btMatrix3x3 parent_axes = btMatrix3x3::getIdentity();
  btVector3 parent_com(0, 0, 0);  // the base frame is the base's Bullet frame
  const int n = arm.joint_count;
  for (int i = 0; i < n; i++) {
    const phys_arm_joint &j = arm.joints[i];
    links[i] = arm_link(j, payload, contact, i == n - 1);
    const ArmLink &l = links[i];
    // This link's Bullet frame in its parent's at joint position 0; Bullet wants the parent-to-this rotation.
    const btMatrix3x3 this_in_parent = parent_axes.transpose() * arm_matrix(j.joint.rotation) * l.axes;
    btQuaternion parent_to_this;
    this_in_parent.transpose().getRotation(parent_to_this);
    const btVector3 axis = l.axes.transpose() * btVector3(0, 0, 1);  // the joint frame's z in this frame
    const btVector3 parent_com_to_pivot = parent_axes.transpose() * (arm_vector(j.joint.origin) - parent_com);
    const btVector3 pivot_to_com = l.axes.transpose() * l.com;
    if (j.kind == PHYS_JOINT_PRISMATIC)
      body.setupPrismatic(i, l.mass, l.moments, i - 1, parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
    else
      body.setupRevolute(i, l.mass, l.moments, i - 1, parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
    parent_axes = l.axes;
    parent_com = l.com;
  }
  body.finalizeMultiDof();
}

}  // namespace

extern "C" {

phys_status phys_arm_bullet_dynamics(const phys_arm *arm, const double *q, double payload_mass, const double offset[3],
                                     double *inverse_mass, double *jacobian, double point[3], double tool_axis[3],
                                     char *msg, size_t msg_size) {
  if (!arm || !q || !offset || !inverse_mass || !jacobian || !point || arm->joint_count < 1 ||
      arm->joint_count > PHYS_ARM_MAX_JOINTS || !(payload_mass >= 0) || !std::isfinite(payload_mass)) {
    put(msg, msg_size, "phys_arm_bullet_dynamics: invalid arguments");
    return PHYS_ERR_INVALID;
  }
  try {
    const int n = arm->joint_count;
    const btMatrix3x3 flange = arm_matrix(arm->flange.rotation);
    const btVector3 contact = flange * arm_vector(offset) + arm_vector(arm->flange.origin);  // last link frame
    ArmLink links[PHYS_ARM_MAX_JOINTS];
    btMultiBody body(n, 1.0, btVector3(1, 1, 1), true, false);  // fixed base at the origin, unrotated
    build_arm(body, *arm, payload_mass, contact, links);
    for (int i = 0; i < n; i++) body.setJointPos(i, q[i]);

    // At rest without gravity or forces, the articulated-body pass caches what calcAccelerationDeltas needs;
    // dt = 0 leaves the (zero) velocities untouched.
    btAlignedObjectArray<btScalar> scratch_r;
    btAlignedObjectArray<btVector3> scratch_v;
    btAlignedObjectArray<btMatrix3x3> scratch_m;
    body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, scratch_r, scratch_v, scratch_m, false, false, false);
    std::vector<btScalar> torque(6 + n), accel(6 + n);  // Bullet's layout: 6 base entries, then the joints
    for (int k = 0; k < n; k++) {
      std::fill(torque.begin(), torque.end(), btScalar(0));
      torque[6 + k] = 1;
      body.calcAccelerationDeltasMultiDof(torque.data(), accel.data(), scratch_r, scratch_v);
      for (int i = 0; i < n; i++) inverse_mass[i * n + k] = accel[6 + i];
    }

    const ArmLink &last = links[n - 1];
    const btVector3 world = body.localPosToWorld(n - 1, last.axes.transpose() * (contact - last.com));
    for (int k = 0; k < 3; k++) point[k] = world[k];
    std::vector<btScalar> row(6 + n);
    for (int k = 0; k < 3; k++) {
      btVector3 normal(0, 0, 0);
      normal[k] = 1;
      body.fillContactJacobianMultiDof(n - 1, world, normal, row.data(), scratch_r, scratch_v, scratch_m);
      for (int i = 0; i < n; i++) jacobian[k * n + i] = row[6 + i];
    }
    if (tool_axis) {
      const btVector3 axis = body.localDirToWorld(n - 1, last.axes.transpose() * flange.getColumn(2));
      for (int k = 0; k < 3; k++) tool_axis[k] = axis[k];
    }
    return PHYS_OK;
  } catch (const std::bad_alloc &) {
    put(msg, msg_size, "out of memory building the Bullet multibody");
    return PHYS_ERR_NOMEM;
  } catch (const std::exception &e) {
    put(msg, msg_size, e.what());
  } catch (...) {
    put(msg, msg_size, "Bullet: unknown error computing the arm's mass matrix");
  }
  return PHYS_ERR_ENGINE;
}

}  // extern "C"
