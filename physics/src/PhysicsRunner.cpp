// PhysicsRunner.cpp — the static analysis and the simulation on worker threads (std::thread), their
// results posted back to the runner's thread with queued invocations.
#include "physics/PhysicsRunner.h"

#include <QMetaObject>
#include <QPointer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace physics {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Largest distance from a body's COM to its capsules and cable anchors (for rim speeds).
std::vector<double> bodyReach(const Scene& scene) {
    std::vector<double> reach(scene.bodies.size(), 1e-3);
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        const Body& b = scene.bodies[i];
        for (const Capsule& c : b.collision)
            reach[i] = std::max(
                {reach[i], (c.a - b.com).norm() + c.radius, (c.b - b.com).norm() + c.radius});
    }
    for (const Cable& c : scene.cables) {
        if (c.bodyA >= 0 && static_cast<size_t>(c.bodyA) < reach.size())
            reach[static_cast<size_t>(c.bodyA)] =
                std::max(reach[static_cast<size_t>(c.bodyA)],
                         (c.anchorA - scene.bodies[static_cast<size_t>(c.bodyA)].com).norm());
        if (c.bodyB >= 0 && static_cast<size_t>(c.bodyB) < reach.size())
            reach[static_cast<size_t>(c.bodyB)] =
                std::max(reach[static_cast<size_t>(c.bodyB)],
                         (c.anchorB - scene.bodies[static_cast<size_t>(c.bodyB)].com).norm());
    }
    return reach;
}

} // namespace

// --- Static worker ------------------------------------------------------------------------------

struct PhysicsRunner::StaticJob {
    quint64 generation = 0;
    Scene scene;
    std::shared_ptr<const AdapterMap> map;
    DocumentNames names;
    StaticOptions options;
    StaticVerdictOptions verdictOptions;
};

struct PhysicsRunner::StaticWorker {
    std::mutex mutex;
    std::condition_variable wake;
    std::optional<StaticJob> pending;
    bool running = false;
    bool quit = false;
    std::thread thread;

    void loop(PhysicsRunner* runner) {
        for (;;) {
            StaticJob job;
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return quit || pending.has_value(); });
                if (quit)
                    return;
                job = std::move(*pending);
                pending.reset();
                running = true;
            }
            const auto t0 = Clock::now();
            const StaticAnalysis analysis = analyse(job.scene, job.options);
            StaticResult result;
            result.generation = job.generation;
            result.verdict =
                reportStatic(job.names, *job.map, job.scene, analysis, job.verdictOptions);
            result.map = job.map;
            result.milliseconds = secondsSince(t0) * 1000.0;
            {
                std::lock_guard lock(mutex);
                running = false;
            }
            QMetaObject::invokeMethod(
                runner, [runner, result = std::move(result)] { runner->deliverStatic(result); },
                Qt::QueuedConnection);
        }
    }
};

// --- Simulation worker --------------------------------------------------------------------------

struct PhysicsRunner::SimControl {
    std::mutex mutex;
    std::condition_variable wake;
    bool paused = false;
    int stepRequests = 0;
    bool resetRequested = false;
    std::atomic<bool> cancelRequested{false};
    std::atomic<bool> exited{false};

    quint64 run = 0;
    Scene scene;
    std::shared_ptr<const AdapterMap> map;
    DocumentNames names;
    SimulationRunOptions options;

    void loop(PhysicsRunner* runner);
};

void PhysicsRunner::SimControl::loop(PhysicsRunner* runner) {
    const quint64 runId = run;
    auto post = [runner](auto fn) {
        QMetaObject::invokeMethod(runner, std::move(fn), Qt::QueuedConnection);
    };
    auto postState = [&](SimulationState s) {
        post([runner, runId, s] {
            if (runner->simRun_ == runId)
                runner->setSimState(s);
        });
    };

    const StaticAnalysis statics = analyse(scene, options.verdict.statics);
    Simulation sim(scene, options.verdict.simulation);
    const std::vector<double> reach = bodyReach(scene);
    const SettleOptions& settle = options.verdict.settle;

    auto makeFrame = [&](bool diverged) {
        SimulationFrame f;
        f.run = runId;
        f.time = sim.time();
        f.map = map;
        f.hoops = map->bodies;
        f.kineticEnergy = sim.kineticEnergy();
        f.diverged = diverged;
        const int nb = sim.bodyCount();
        for (int i = 0; i < nb; ++i) {
            const Eigen::Isometry3d delta = sim.pose(i);
            f.deltas.push_back(deltaToMillimetres(delta));
            f.hoopPoses.push_back(
                currentHoopTransform(map->designTransforms[static_cast<size_t>(i)], delta));
            const double speed = sim.linearVelocity(i).norm() +
                                 sim.angularVelocity(i).norm() * reach[static_cast<size_t>(i)];
            f.maxSpeed = std::max(
                f.maxSpeed, std::isfinite(speed) ? speed : std::numeric_limits<double>::infinity());
        }
        for (int j = 0; j < sim.cableCount(); ++j)
            f.tensions.push_back(sim.tension(j));
        for (const Contact& c : sim.contacts()) {
            ContactReport r;
            if (c.bodyA >= 0)
                r.a = map->bodies[static_cast<size_t>(c.bodyA)];
            if (c.bodyB >= 0)
                r.b = map->bodies[static_cast<size_t>(c.bodyB)];
            r.aName = names.hoopName(r.a);
            r.bName = c.bodyB == kWorld ? QStringLiteral("ground") : names.hoopName(r.b);
            f.contacts.push_back(r);
        }
        return f;
    };
    auto postFrame = [&](bool diverged) {
        post([runner, f = makeFrame(diverged)] {
            if (runner->simRun_ == f.run)
                emit runner->simulationFrame(f);
        });
    };

    if (!sim.isValid()) {
        Verdict v;
        v.statics = statics;
        v.reasons.push_back("invalid scene");
        SimulationResult r;
        r.run = runId;
        r.map = map;
        r.verdict = reportVerdict(names, *map, scene, v);
        r.verdict.valid = false;
        r.verdict.stable = false;
        for (const std::string& e : sim.errors())
            r.verdict.reasons << QString::fromStdString(e);
        post([runner, r] {
            if (runner->simRun_ != r.run)
                return;
            runner->setSimState(SimulationState::Finished);
            emit runner->simulationFinished(r);
        });
        exited = true;
        return;
    }

    postFrame(false);
    const double chunk =
        0.01; // settle checks every 10 ms of simulated time, like Simulation::settle
    double holdStart = -1.0;
    bool finished = false;
    double wallUsed = 0.0; // wall time spent stepping since the design / the last reset
    Clock::time_point lastEmit = Clock::now();

    auto finish = [&](bool settled, bool budgetExceeded, const std::string& reason) {
        SettleResult sr;
        sr.settled = settled;
        sr.diverged = sim.diverged();
        sr.budgetExceeded = budgetExceeded;
        sr.reason = sim.diverged() ? sim.divergenceReason() : reason;
        sr.timeToSettle = settled ? std::max(0.0, holdStart) : sim.time();
        sr.simulatedSeconds = sim.time();
        sr.wallSeconds = wallUsed;
        for (int i = 0; i < sim.bodyCount(); ++i) {
            sr.maxDisplacement = std::max(sr.maxDisplacement, sim.displacement(i).norm());
            sr.maxRotation = std::max(sr.maxRotation, sim.rotationAngle(i));
            sr.maxSpeed = std::max(sr.maxSpeed, sim.linearVelocity(i).norm() +
                                                    sim.angularVelocity(i).norm() *
                                                        reach[static_cast<size_t>(i)]);
        }
        if (!std::isfinite(sr.maxDisplacement))
            sr.maxDisplacement = std::numeric_limits<double>::infinity();
        sr.kineticEnergy = sim.kineticEnergy();
        const Verdict verdict = judge(scene, statics, sim, sr, options.verdict);
        SimulationResult r;
        r.run = runId;
        r.map = map;
        r.verdict = reportVerdict(names, *map, scene, verdict);
        postFrame(sim.diverged());
        post([runner, r] {
            if (runner->simRun_ != r.run)
                return;
            runner->setSimState(SimulationState::Finished);
            emit runner->simulationFinished(r);
        });
        finished = true;
    };

    bool unsent = false; // the state after the last frame stepped has not been posted
    for (;;) {
        bool single = false;
        {
            std::unique_lock lock(mutex);
            if (unsent && paused && !cancelRequested) { // show where it stopped
                lock.unlock();
                postFrame(false);
                lastEmit = Clock::now();
                unsent = false;
                lock.lock();
            }
            wake.wait(lock, [&] {
                return cancelRequested || resetRequested || stepRequests > 0 ||
                       (!paused && !finished);
            });
            if (cancelRequested)
                break;
            if (resetRequested) {
                resetRequested = false;
                stepRequests = 0;
                paused = true;
                lock.unlock();
                sim.reset();
                holdStart = -1.0;
                finished = false;
                wallUsed = 0.0;
                postFrame(false);
                postState(SimulationState::Paused);
                continue;
            }
            if (stepRequests > 0) {
                --stepRequests;
                single = true;
            }
        }
        if (sim.diverged()) { // nothing more to step until reset
            if (!finished)
                finish(false, false, "simulation diverged");
            continue;
        }

        // One frame of simulated time (whole substeps), in 10 ms chunks with a settle check after
        // each.
        const auto frameStart = Clock::now();
        const double h = sim.substepSeconds();
        const long long frameSteps = std::max(1LL, std::llround(options.frameSeconds / h));
        const long long chunkSteps = std::max(1LL, std::llround(chunk / h));
        long long done = 0;
        bool stop = false;
        while (done < frameSteps && !cancelRequested) {
            const double remainingBudget = options.wallBudgetPerFrame - secondsSince(frameStart);
            if (options.wallBudgetPerFrame > 0.0 && remainingBudget <= 0.0)
                break; // frame over budget
            const long long before = sim.substeps();
            const StepStatus st =
                sim.step(static_cast<double>(std::min(chunkSteps, frameSteps - done)) * h,
                         options.wallBudgetPerFrame > 0.0 ? remainingBudget : 0.0);
            done += std::max(1LL, sim.substeps() - before);
            if (st == StepStatus::Diverged || st == StepStatus::Invalid) {
                wallUsed += secondsSince(frameStart);
                finish(false, false, "simulation diverged");
                stop = true;
                break;
            }
            if (finished)
                continue; // after the verdict: animate on, judge no more
            double maxSpeed = 0.0;
            for (int i = 0; i < sim.bodyCount(); ++i)
                maxSpeed = std::max(maxSpeed, sim.linearVelocity(i).norm() +
                                                  sim.angularVelocity(i).norm() *
                                                      reach[static_cast<size_t>(i)]);
            if (maxSpeed < settle.speedTolerance) {
                if (holdStart < 0.0)
                    holdStart = sim.time();
                if (sim.time() - holdStart >= settle.holdSeconds - 1e-9) {
                    wallUsed += secondsSince(frameStart);
                    finish(true, false, {});
                    stop = true;
                    break;
                }
            } else {
                holdStart = -1.0;
            }
            if (sim.time() >= settle.maxSeconds - 1e-9) {
                wallUsed += secondsSince(frameStart);
                finish(false, false,
                       "still moving after " + QString::number(settle.maxSeconds).toStdString() +
                           " s");
                stop = true;
                break;
            }
            if (settle.wallClockBudget > 0.0 &&
                wallUsed + secondsSince(frameStart) >= settle.wallClockBudget) {
                wallUsed += secondsSince(frameStart);
                finish(false, true,
                       "wall-clock budget of " +
                           QString::number(settle.wallClockBudget).toStdString() + " s spent");
                stop = true;
                break;
            }
        }
        if (cancelRequested)
            break;
        if (stop)
            continue;
        wallUsed += secondsSince(frameStart);

        const double minInterval = options.maxFrameRate > 0.0 ? 1.0 / options.maxFrameRate : 0.0;
        if (single || secondsSince(lastEmit) >= minInterval) {
            postFrame(false);
            lastEmit = Clock::now();
            unsent = false;
        } else {
            unsent = true;
        }
        if (options.realTime && !single) {
            const auto due = frameStart + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(options.frameSeconds));
            std::unique_lock lock(mutex);
            wake.wait_until(lock, due, [&] {
                return cancelRequested || resetRequested || stepRequests > 0 || paused;
            });
        }
    }
    exited = true;
}

// --- PhysicsRunner ------------------------------------------------------------------------------

PhysicsRunner::PhysicsRunner(QObject* parent) : QObject(parent) {
    qRegisterMetaType<physics::StaticResult>();
    qRegisterMetaType<physics::SimulationFrame>();
    qRegisterMetaType<physics::SimulationResult>();
}

PhysicsRunner::~PhysicsRunner() {
    if (staticWorker_) {
        {
            std::lock_guard lock(staticWorker_->mutex);
            staticWorker_->quit = true;
        }
        staticWorker_->wake.notify_all();
        if (staticWorker_->thread.joinable())
            staticWorker_->thread.join();
    }
    stopSimulationThread(true);
    for (auto& [control, thread] : retired_)
        if (thread.joinable())
            thread.join();
}

quint64 PhysicsRunner::requestStaticAnalysis(const model::Document& document) {
    StaticJob job;
    job.generation = ++staticGeneration_;
    auto map = std::make_shared<AdapterMap>();
    job.scene = sceneFromDocument(document, adapterOptions_, map.get());
    job.map = std::move(map);
    job.names = DocumentNames::of(document);
    job.options = staticOptions_;
    job.verdictOptions = staticVerdictOptions_;
    if (!staticWorker_) {
        staticWorker_ = std::make_unique<StaticWorker>();
        staticWorker_->thread = std::thread([w = staticWorker_.get(), this] { w->loop(this); });
    }
    {
        std::lock_guard lock(staticWorker_->mutex);
        if (staticWorker_->pending)
            ++droppedStatic_; // superseded before it ran
        staticWorker_->pending = std::move(job);
    }
    staticWorker_->wake.notify_one();
    return staticGeneration_;
}

bool PhysicsRunner::staticBusy() const {
    if (!staticWorker_)
        return false;
    std::lock_guard lock(staticWorker_->mutex);
    return staticWorker_->running || staticWorker_->pending.has_value();
}

void PhysicsRunner::deliverStatic(const StaticResult& result) {
    if (result.generation != staticGeneration_) { // a newer request exists: this one is stale
        ++droppedStatic_;
        return;
    }
    emit staticAnalysisReady(result);
}

void PhysicsRunner::setSimState(SimulationState state) {
    if (simState_ == state)
        return;
    simState_ = state;
    emit simulationStateChanged(state);
}

void PhysicsRunner::joinRetired() {
    for (auto it = retired_.begin(); it != retired_.end();) {
        if (it->first->exited) {
            if (it->second.joinable())
                it->second.join();
            it = retired_.erase(it);
        } else {
            ++it;
        }
    }
}

void PhysicsRunner::stopSimulationThread(bool join) {
    if (!sim_)
        return;
    {
        std::lock_guard lock(sim_->mutex); // under the lock: the worker cannot miss the wake-up
        sim_->cancelRequested = true;
    }
    sim_->wake.notify_all();
    if (join) {
        if (simThread_.joinable())
            simThread_.join();
    } else {
        retired_.emplace_back(sim_, std::move(simThread_));
    }
    sim_.reset();
    simThread_ = std::thread();
}

quint64 PhysicsRunner::startSimulation(const model::Document& document,
                                       const SimulationRunOptions& options) {
    stopSimulationThread(false);
    joinRetired();
    auto control = std::make_shared<SimControl>();
    control->run = ++simRun_;
    auto map = std::make_shared<AdapterMap>();
    control->scene = sceneFromDocument(document, options.adapter, map.get());
    control->map = std::move(map);
    control->names = DocumentNames::of(document);
    control->options = options;
    control->paused = options.startPaused;
    sim_ = control;
    simThread_ = std::thread([control, this] { control->loop(this); });
    setSimState(options.startPaused ? SimulationState::Paused : SimulationState::Running);
    return simRun_;
}

void PhysicsRunner::pause() {
    if (!sim_ || simState_ == SimulationState::Finished)
        return;
    {
        std::lock_guard lock(sim_->mutex);
        sim_->paused = true;
    }
    sim_->wake.notify_all();
    setSimState(SimulationState::Paused);
}

void PhysicsRunner::resume() {
    if (!sim_ || simState_ == SimulationState::Finished)
        return;
    {
        std::lock_guard lock(sim_->mutex);
        sim_->paused = false;
    }
    sim_->wake.notify_all();
    setSimState(SimulationState::Running);
}

void PhysicsRunner::step() {
    if (!sim_)
        return;
    {
        std::lock_guard lock(sim_->mutex);
        sim_->paused = true;
        ++sim_->stepRequests;
    }
    sim_->wake.notify_all();
    if (simState_ == SimulationState::Running)
        setSimState(SimulationState::Paused);
}

void PhysicsRunner::reset() {
    if (!sim_)
        return;
    {
        std::lock_guard lock(sim_->mutex);
        sim_->resetRequested = true;
        sim_->paused = true;
    }
    sim_->wake.notify_all();
    setSimState(SimulationState::Paused);
}

void PhysicsRunner::cancel() {
    if (!sim_)
        return;
    const quint64 run = simRun_;
    stopSimulationThread(false);
    joinRetired();
    ++simRun_; // whatever the cancelled run still posts is ignored
    setSimState(SimulationState::Idle);
    emit simulationCancelled(run);
}

} // namespace physics
