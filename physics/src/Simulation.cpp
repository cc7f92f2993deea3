// Simulation.cpp — the Bullet world behind physics::Simulation: one btRigidBody per body (frame
// at the COM along the principal axes, compound-of-capsules collision), a ground plane, and the
// implicit cable solve (CableSolver: backward Euler, one sparse SPD solve) run before every
// single Bullet substep. Each substep is one
// stepSimulation(h, 0) call, so gravity is applied and cleared exactly once per substep.
#include "physics/Simulation.h"

#include "CableSolver.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

namespace physics {

namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
    return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
Eigen::Vector3d toEigen(const btVector3& v) {
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

btMatrix3x3 toBtMatrix(const Eigen::Matrix3d& m) {
    return btMatrix3x3(btScalar(m(0, 0)), btScalar(m(0, 1)), btScalar(m(0, 2)), btScalar(m(1, 0)),
                       btScalar(m(1, 1)), btScalar(m(1, 2)), btScalar(m(2, 0)), btScalar(m(2, 1)),
                       btScalar(m(2, 2)));
}
Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r(i, j) = m[i][j];
    return r;
}

constexpr int kGroupBody = 1;
constexpr int kGroupGround = 2;
constexpr double kTouchDistance = 1e-4; // m: closer than this counts as a contact

} // namespace

struct Simulation::Impl {
    Scene scene;
    SimulationOptions options;
    std::vector<std::string> errors;

    std::unique_ptr<btDefaultCollisionConfiguration> configuration;
    std::unique_ptr<btCollisionDispatcher> dispatcher;
    std::unique_ptr<btDbvtBroadphase> broadphase;
    std::unique_ptr<btSequentialImpulseConstraintSolver> constraintSolver;
    std::unique_ptr<btDiscreteDynamicsWorld> world;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    std::unique_ptr<btRigidBody> ground;

    std::vector<Eigen::Matrix3d> principalFrame;   // body frame → world at the design
    std::vector<Eigen::Matrix3d> principalInertia; // diagonal, body frame
    std::vector<double> bodySize;                  // m, reach from the COM (for rim speeds)
    std::vector<detail::SolverBody> solverBodies;
    std::vector<detail::SolverCable> cables;
    std::vector<double> peak;
    detail::CableSolver cableSolver;

    double h = 1e-3;
    double time = 0.0;
    long long substeps = 0;
    bool diverged = false;
    std::string divergenceReason;
    std::set<std::pair<int, int>> touchedEver;
    std::vector<Contact> overlapsAtDesign;
    std::vector<char> groundSkipped; // per body: its ground pair is off this substep (far above)

    void build();
    void teardown();
    void updateGroundPairs();
    bool substep();
    std::vector<Contact> currentContacts() const;
    void findDesignOverlaps();
};

void Simulation::Impl::teardown() {
    if (world) {
        for (auto& b : bodies)
            world->removeRigidBody(b.get());
        if (ground)
            world->removeRigidBody(ground.get());
    }
    world.reset();
    bodies.clear();
    ground.reset();
    shapes.clear();
    constraintSolver.reset();
    broadphase.reset();
    dispatcher.reset();
    configuration.reset();
}

void Simulation::Impl::build() {
    teardown();
    time = 0.0;
    substeps = 0;
    diverged = false;
    divergenceReason.clear();
    touchedEver.clear();
    overlapsAtDesign.clear();
    h = 1.0 / std::max(options.substepHz, 1.0);

    configuration = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    constraintSolver = std::make_unique<btSequentialImpulseConstraintSolver>();
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      constraintSolver.get(), configuration.get());
    world->setGravity(toBt(scene.gravity));

    const size_t nb = scene.bodies.size();
    principalFrame.assign(nb, Eigen::Matrix3d::Identity());
    principalInertia.assign(nb, Eigen::Matrix3d::Identity());
    bodySize.assign(nb, 0.0);
    solverBodies.assign(nb, {});
    for (size_t i = 0; i < nb; ++i) {
        const Body& b = scene.bodies[i];
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(
            0.5 * (b.inertiaWorld + b.inertiaWorld.transpose()));
        Eigen::Matrix3d R0 = es.eigenvectors();
        if (R0.determinant() < 0.0)
            R0.col(2) = -R0.col(2);
        principalFrame[i] = R0;
        principalInertia[i] = es.eigenvalues().asDiagonal();

        auto compound = std::make_unique<btCompoundShape>();
        for (const Capsule& c : b.collision) {
            const Eigen::Vector3d a = R0.transpose() * (c.a - b.com),
                                  e = R0.transpose() * (c.b - b.com);
            bodySize[i] = std::max({bodySize[i], a.norm() + c.radius, e.norm() + c.radius});
            const double len = (e - a).norm();
            btTransform child;
            child.setIdentity();
            child.setOrigin(toBt(0.5 * (a + e)));
            std::unique_ptr<btCollisionShape> shape;
            if (len < 1e-9) {
                shape = std::make_unique<btSphereShape>(btScalar(c.radius));
            } else {
                shape = std::make_unique<btCapsuleShape>(btScalar(c.radius),
                                                         btScalar(len)); // along local Y
                const Eigen::Quaterniond q =
                    Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), (e - a) / len);
                child.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()),
                                               btScalar(q.w())));
            }
            compound->addChildShape(child, shape.get());
            shapes.push_back(std::move(shape));
        }
        for (const Cable& c : scene.cables) {
            if (c.bodyA == static_cast<int>(i))
                bodySize[i] = std::max(bodySize[i], (c.anchorA - b.com).norm());
            if (c.bodyB == static_cast<int>(i))
                bodySize[i] = std::max(bodySize[i], (c.anchorB - b.com).norm());
        }
        const Eigen::Vector3d I = es.eigenvalues();
        btRigidBody::btRigidBodyConstructionInfo info(btScalar(b.mass), nullptr, compound.get(),
                                                      toBt(I));
        info.m_friction = btScalar(options.friction);
        info.m_rollingFriction = btScalar(options.rollingFriction);
        info.m_spinningFriction = btScalar(options.rollingFriction);
        info.m_restitution = 0;
        // Bullet would damp the velocity before adding gravity (in its solver), which at rest
        // shaves the damping fraction off gravity: damping is applied in substep() instead.
        info.m_linearDamping = 0;
        info.m_angularDamping = 0;
        btTransform t;
        t.setIdentity();
        t.setBasis(toBtMatrix(R0));
        t.setOrigin(toBt(b.com));
        info.m_startWorldTransform = t;
        auto body = std::make_unique<btRigidBody>(info);
        body->setActivationState(DISABLE_DEACTIVATION);
        body->setUserIndex(static_cast<int>(i));
        body->setSleepingThresholds(0, 0);
        shapes.push_back(std::move(compound));
        world->addRigidBody(body.get(), kGroupBody,
                            options.collideBodies ? (kGroupBody | kGroupGround) : kGroupGround);
        bodies.push_back(std::move(body));
    }
    if (scene.hasGround) {
        const Eigen::Vector3d up = upDirection(scene);
        auto plane = std::make_unique<btStaticPlaneShape>(toBt(up), btScalar(scene.groundHeight));
        btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, plane.get());
        info.m_friction = btScalar(options.friction);
        info.m_rollingFriction = btScalar(options.rollingFriction);
        info.m_spinningFriction = btScalar(options.rollingFriction);
        ground = std::make_unique<btRigidBody>(info);
        ground->setUserIndex(kWorld);
        shapes.push_back(std::move(plane));
        world->addRigidBody(ground.get(), kGroupGround, kGroupBody);
    }

    cables.assign(scene.cables.size(), {});
    peak.assign(scene.cables.size(), 0.0);
    for (size_t j = 0; j < scene.cables.size(); ++j) {
        const Cable& c = scene.cables[j];
        detail::SolverCable& s = cables[j];
        s.bodyA = c.bodyA;
        s.bodyB = c.bodyB;
        const Body& A = scene.bodies[static_cast<size_t>(c.bodyA)];
        s.localA = principalFrame[static_cast<size_t>(c.bodyA)].transpose() * (c.anchorA - A.com);
        if (c.bodyB == kWorld) {
            s.localB = c.anchorB;
        } else {
            const Body& B = scene.bodies[static_cast<size_t>(c.bodyB)];
            s.localB =
                principalFrame[static_cast<size_t>(c.bodyB)].transpose() * (c.anchorB - B.com);
        }
        s.restLength = restLength(c);
        s.stiffness = c.EA / s.restLength;
        s.dampingRatio = c.dampingRatio;
        s.length = designLength(c);
    }
    cableSolver.initialise(static_cast<int>(nb), cables);
    groundSkipped.assign(nb, 0);
    findDesignOverlaps();
}

// A body whose lowest possible point (COM height minus its reach) stays far above the ground over
// the coming substep cannot touch it: its pair with the ground is switched off for that substep.
// The ground is an infinite plane, so Bullet would otherwise test every capsule of every hanging
// hoop against it on every substep (a third of a substep's time on large.sculpt). Bullet keeps
// contact points only within its contact-breaking threshold (millimetres for a hoop), far inside
// kGroundSkipGap, so the contacts and the motion are exactly those without the shortcut.
void Simulation::Impl::updateGroundPairs() {
    if (!ground)
        return;
    constexpr double kGroundSkipGap = 0.05; // m
    const Eigen::Vector3d up = upDirection(scene);
    for (size_t i = 0; i < bodies.size(); ++i) {
        btRigidBody& rb = *bodies[i];
        const double speed = double(rb.getLinearVelocity().length()) +
                             double(rb.getAngularVelocity().length()) * bodySize[i];
        const double gap =
            up.dot(toEigen(rb.getWorldTransform().getOrigin())) - bodySize[i] - scene.groundHeight;
        const char skip = gap > kGroundSkipGap + 2.0 * speed * h ? 1 : 0;
        if (skip != groundSkipped[i]) {
            rb.setIgnoreCollisionCheck(ground.get(), skip != 0); // one side is enough
            groundSkipped[i] = skip;
        }
    }
}

void Simulation::Impl::findDesignOverlaps() {
    if (!options.collideBodies || bodies.size() < 2)
        return;
    world->performDiscreteCollisionDetection();
    std::vector<std::pair<btRigidBody*, btRigidBody*>> ignore;
    for (const Contact& c : currentContacts()) {
        if (c.bodyB == kWorld)
            continue;
        overlapsAtDesign.push_back(c);
        ignore.emplace_back(bodies[static_cast<size_t>(c.bodyA)].get(),
                            bodies[static_cast<size_t>(c.bodyB)].get());
    }
    for (auto [a, b] : ignore) {
        a->setIgnoreCollisionCheck(b, true);
        b->setIgnoreCollisionCheck(a, true);
        world->getBroadphase()->getOverlappingPairCache()->removeOverlappingPair(
            a->getBroadphaseHandle(), b->getBroadphaseHandle(), dispatcher.get());
    }
}

std::vector<Contact> Simulation::Impl::currentContacts() const {
    std::vector<Contact> out;
    const int nm = dispatcher->getNumManifolds();
    for (int m = 0; m < nm; ++m) {
        const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
        double minDistance = 1e30;
        for (int p = 0; p < manifold->getNumContacts(); ++p)
            minDistance = std::min(minDistance, double(manifold->getContactPoint(p).getDistance()));
        if (manifold->getNumContacts() == 0 || minDistance > kTouchDistance)
            continue;
        int a = manifold->getBody0()->getUserIndex(), b = manifold->getBody1()->getUserIndex();
        if (a == kWorld)
            std::swap(a, b);
        if (b != kWorld && b < a)
            std::swap(a, b);
        Contact c{a, b, std::max(0.0, -minDistance)};
        auto same = std::find(out.begin(), out.end(), c);
        if (same == out.end())
            out.push_back(c);
        else
            same->depth = std::max(same->depth, c.depth);
    }
    return out;
}

bool Simulation::Impl::substep() {
    const Eigen::Vector3d gh = scene.gravity * h;
    for (size_t i = 0; i < bodies.size(); ++i) {
        const btRigidBody& rb = *bodies[i];
        detail::SolverBody& s = solverBodies[i];
        s.position = toEigen(rb.getWorldTransform().getOrigin());
        s.orientation = toEigen(rb.getWorldTransform().getBasis());
        s.linearVelocity = toEigen(rb.getLinearVelocity()) + gh;
        s.angularVelocity = toEigen(rb.getAngularVelocity());
        s.mass = scene.bodies[i].mass;
        s.inverseMass = 1.0 / s.mass;
        s.inertiaWorld = s.orientation * principalInertia[i] * s.orientation.transpose();
        s.inverseInertiaWorld =
            s.orientation * principalInertia[i].inverse() * s.orientation.transpose();
    }
    cableSolver.solve(solverBodies, cables, h);
    // Air drag as in Bullet (v ← v·(1 − d)^h), on the velocity after the substep.
    const double linearFactor = std::pow(1.0 - std::clamp(options.linearDamping, 0.0, 1.0), h);
    const double angularFactor = std::pow(1.0 - std::clamp(options.angularDamping, 0.0, 1.0), h);
    for (size_t i = 0; i < bodies.size(); ++i) {
        // Bullet adds h·g itself during stepSimulation.
        bodies[i]->setLinearVelocity(toBt(linearFactor * solverBodies[i].linearVelocity - gh));
        bodies[i]->setAngularVelocity(toBt(angularFactor * solverBodies[i].angularVelocity));
    }
    updateGroundPairs();
    world->stepSimulation(btScalar(h), 0, btScalar(h));
    time += h;
    ++substeps;
    for (size_t j = 0; j < cables.size(); ++j)
        peak[j] = std::max(peak[j], cables[j].tension);

    for (size_t i = 0; i < bodies.size(); ++i) {
        const btRigidBody& rb = *bodies[i];
        const Eigen::Vector3d x = toEigen(rb.getWorldTransform().getOrigin());
        const Eigen::Vector3d v = toEigen(rb.getLinearVelocity()),
                              w = toEigen(rb.getAngularVelocity());
        const std::string who = "body " + std::to_string(i);
        if (!x.allFinite() || !v.allFinite() || !w.allFinite()) {
            divergenceReason = who + ": position or velocity is not a number";
        } else if (v.norm() + w.norm() * bodySize[i] > options.maxSpeed) {
            divergenceReason = who + ": speed beyond " + std::to_string(options.maxSpeed) + " m/s";
        } else if ((x - scene.bodies[i].com).norm() > options.maxDisplacement) {
            divergenceReason =
                who + ": moved farther than " + std::to_string(options.maxDisplacement) + " m";
        }
        if (!divergenceReason.empty()) {
            diverged = true;
            divergenceReason = "simulation diverged: " + divergenceReason;
            return false;
        }
    }
    for (const Contact& c : currentContacts())
        touchedEver.insert({c.bodyA, c.bodyB});
    return true;
}

Simulation::Simulation(const Scene& scene, const SimulationOptions& options)
    : d(std::make_unique<Impl>()) {
    d->scene = scene;
    d->options = options;
    d->errors = validate(scene);
    if (!(options.substepHz > 0.0) || !std::isfinite(options.substepHz))
        d->errors.push_back("substep rate must be positive");
    if (d->errors.empty())
        d->build();
}

Simulation::~Simulation() {
    if (d)
        d->teardown();
}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

bool Simulation::isValid() const {
    return d->errors.empty();
}
const std::vector<std::string>& Simulation::errors() const {
    return d->errors;
}

StepStatus Simulation::step(double seconds, double wallClockBudget) {
    if (!isValid())
        return StepStatus::Invalid;
    if (d->diverged)
        return StepStatus::Diverged;
    const auto start = std::chrono::steady_clock::now();
    const long long n = std::llround(seconds / d->h);
    for (long long k = 0; k < n; ++k) {
        if (!d->substep())
            return StepStatus::Diverged;
        if (wallClockBudget > 0.0 && (k & 15) == 15 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
                wallClockBudget)
            return StepStatus::BudgetExceeded;
    }
    return StepStatus::Ok;
}

void Simulation::reset() {
    if (isValid())
        d->build();
}

SettleResult Simulation::settle(const SettleOptions& options) {
    SettleResult result;
    if (!isValid()) {
        result.reason = "invalid scene";
        return result;
    }
    const auto start = std::chrono::steady_clock::now();
    const double t0 = time();
    const double chunk = std::max(d->h, 0.01);
    double calmSince = -1.0;
    auto elapsedWall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::vector<Eigen::Isometry3d> before(static_cast<size_t>(bodyCount()));
    while (time() - t0 < options.maxSeconds) {
        const double tBefore = time();
        for (int i = 0; i < bodyCount(); ++i)
            before[static_cast<size_t>(i)] = pose(i);
        const double budgetLeft =
            options.wallClockBudget > 0.0 ? options.wallClockBudget - elapsedWall() : 0.0;
        if (options.wallClockBudget > 0.0 && budgetLeft <= 0.0) {
            result.budgetExceeded = true;
            break;
        }
        const StepStatus status = step(chunk, options.wallClockBudget > 0.0 ? budgetLeft : 0.0);
        if (status == StepStatus::Diverged) {
            result.diverged = true;
            break;
        }
        if (status == StepStatus::BudgetExceeded) {
            result.budgetExceeded = true;
            break;
        }
        // The speed over the chunk (its net motion divided by its length), not the velocity at its
        // end: Bullet's single-precision poses leave a jitter of about 1e-4 m/s from step to step
        // (6e-8 m of rounding per millisecond), which a sculpture at rest would otherwise never
        // get below. A real drift or swing moves the pose over the chunk as much as its velocity
        // says.
        double maxSpeed = 0.0;
        const double dt = std::max(time() - tBefore, 1e-12);
        for (int i = 0; i < bodyCount(); ++i) {
            const Eigen::Isometry3d now = pose(i), was = before[static_cast<size_t>(i)];
            const Eigen::Vector3d com = d->scene.bodies[static_cast<size_t>(i)].com;
            const double moved = (now * com - was * com).norm();
            const double turned =
                Eigen::AngleAxisd(
                    Eigen::Quaterniond(now.linear() * was.linear().transpose()).normalized())
                    .angle();
            maxSpeed =
                std::max(maxSpeed, (moved + turned * d->bodySize[static_cast<size_t>(i)]) / dt);
        }
        if (maxSpeed < options.speedTolerance) {
            if (calmSince < 0.0)
                calmSince = time();
            if (time() - calmSince >= options.holdSeconds - 1e-12) {
                result.settled = true;
                result.timeToSettle = calmSince - t0;
                break;
            }
        } else {
            calmSince = -1.0;
        }
    }
    result.simulatedSeconds = time() - t0;
    result.wallSeconds = elapsedWall();
    for (int i = 0; i < bodyCount(); ++i) {
        result.maxDisplacement = std::max(result.maxDisplacement, displacement(i).norm());
        result.maxRotation = std::max(result.maxRotation, rotationAngle(i));
        result.maxSpeed = std::max(result.maxSpeed, linearVelocity(i).norm() +
                                                        angularVelocity(i).norm() *
                                                            d->bodySize[static_cast<size_t>(i)]);
    }
    result.kineticEnergy = kineticEnergy();
    // A diverged state may hold infinities or NaN: report "infinite", never NaN.
    for (double* v :
         {&result.maxDisplacement, &result.maxRotation, &result.maxSpeed, &result.kineticEnergy})
        if (!std::isfinite(*v))
            *v = std::numeric_limits<double>::infinity();
    if (result.diverged)
        result.reason = d->divergenceReason;
    else if (result.budgetExceeded)
        result.reason = "wall-clock budget exceeded before settling";
    else if (!result.settled)
        result.reason = "still moving after " + std::to_string(options.maxSeconds) + " s";
    return result;
}

double Simulation::time() const {
    return d->time;
}
long long Simulation::substeps() const {
    return d->substeps;
}
double Simulation::substepSeconds() const {
    return d->h;
}
int Simulation::bodyCount() const {
    return static_cast<int>(d->bodies.size());
}
int Simulation::cableCount() const {
    return static_cast<int>(d->cables.size());
}

Eigen::Isometry3d Simulation::pose(int body) const {
    const auto i = static_cast<size_t>(body);
    const btTransform& t = d->bodies[i]->getWorldTransform();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = toEigen(t.getBasis()) * d->principalFrame[i].transpose();
    T.translation() = toEigen(t.getOrigin()) - T.linear() * d->scene.bodies[i].com;
    return T;
}

Eigen::Vector3d Simulation::comPosition(int body) const {
    return toEigen(d->bodies[static_cast<size_t>(body)]->getWorldTransform().getOrigin());
}

Eigen::Vector3d Simulation::displacement(int body) const {
    return comPosition(body) - d->scene.bodies[static_cast<size_t>(body)].com;
}

double Simulation::rotationAngle(int body) const {
    Eigen::Matrix3d R = pose(body).linear();
    return Eigen::AngleAxisd(Eigen::Quaterniond(R).normalized()).angle();
}

Eigen::Vector3d Simulation::linearVelocity(int body) const {
    return toEigen(d->bodies[static_cast<size_t>(body)]->getLinearVelocity());
}

Eigen::Vector3d Simulation::angularVelocity(int body) const {
    return toEigen(d->bodies[static_cast<size_t>(body)]->getAngularVelocity());
}

void Simulation::setVelocity(int body, const Eigen::Vector3d& linear,
                             const Eigen::Vector3d& angular) {
    d->bodies[static_cast<size_t>(body)]->setLinearVelocity(toBt(linear));
    d->bodies[static_cast<size_t>(body)]->setAngularVelocity(toBt(angular));
}

double Simulation::kineticEnergy() const {
    return energy().kinetic;
}

Energy Simulation::energy() const {
    Energy e;
    for (size_t i = 0; i < d->bodies.size(); ++i) {
        const btRigidBody& rb = *d->bodies[i];
        const Body& b = d->scene.bodies[i];
        const Eigen::Vector3d v = toEigen(rb.getLinearVelocity()),
                              w = toEigen(rb.getAngularVelocity());
        const Eigen::Matrix3d R = toEigen(rb.getWorldTransform().getBasis());
        const Eigen::Vector3d wBody = R.transpose() * w;
        e.kinetic +=
            0.5 * b.mass * v.squaredNorm() + 0.5 * wBody.dot(d->principalInertia[i] * wBody);
        e.gravitational -=
            b.mass * d->scene.gravity.dot(toEigen(rb.getWorldTransform().getOrigin()) - b.com);
    }
    for (size_t j = 0; j < d->cables.size(); ++j) {
        const double stretch = cableLength(static_cast<int>(j)) - d->cables[j].restLength;
        if (stretch > 0.0)
            e.elastic += 0.5 * d->cables[j].stiffness * stretch * stretch;
    }
    return e;
}

double Simulation::tension(int cable) const {
    return d->cables[static_cast<size_t>(cable)].tension;
}
double Simulation::peakTension(int cable) const {
    return d->peak[static_cast<size_t>(cable)];
}

double Simulation::cableLength(int cable) const {
    const detail::SolverCable& c = d->cables[static_cast<size_t>(cable)];
    auto point = [&](int body, const Eigen::Vector3d& local) -> Eigen::Vector3d {
        if (body < 0)
            return local;
        const btTransform& t = d->bodies[static_cast<size_t>(body)]->getWorldTransform();
        return toEigen(t.getOrigin()) + toEigen(t.getBasis()) * local;
    };
    return (point(c.bodyB, c.localB) - point(c.bodyA, c.localA)).norm();
}

std::vector<Contact> Simulation::contacts() const {
    return isValid() ? d->currentContacts() : std::vector<Contact>{};
}

std::vector<Contact> Simulation::contactsEver() const {
    std::vector<Contact> out;
    for (auto [a, b] : d->touchedEver)
        out.push_back({a, b, 0.0});
    return out;
}

std::vector<Contact> Simulation::designOverlaps() const {
    return d->overlapsAtDesign;
}
bool Simulation::diverged() const {
    return d->diverged;
}
std::string Simulation::divergenceReason() const {
    return d->divergenceReason;
}

} // namespace physics
