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

/// One static request: the document's data as it was at the request (copied on the caller's
/// thread; Qt's strings and maps are shared, not copied), and the options then in force. The
/// worker rebuilds a private Document from it, so that nothing on the worker reads the caller's
/// document while the caller edits it.
struct PhysicsRunner::StaticJob {
    quint64 generation = 0;
    model::DocumentData data;
    AdapterOptions adapterOptions;
    StaticOptions options;
    StaticVerdictOptions verdictOptions;
};

struct PhysicsRunner::StaticWorker {
    std::mutex mutex;
    std::condition_variable wake;
    std::optional<StaticJob> pending;
    bool running = false;
    bool quit = false;
    std::atomic<int> skipped{0}; ///< superseded while their scene was built: never analysed
    std::thread thread;

    /// A newer request is waiting: the one in hand is stale.
    bool superseded() {
        std::lock_guard lock(mutex);
        return quit || pending.has_value();
    }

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
            // The document of the request, private to this thread: its solids are swept and its
            // strings derived here, not on the caller's thread.
            const auto t0 = Clock::now();
            model::Document document;
            document.reset(std::move(job.data));
            auto map = std::make_shared<AdapterMap>();
            const Scene scene = sceneFromDocument(document, job.adapterOptions, map.get());
            const DocumentNames names = DocumentNames::of(document);
            const double sceneMs = secondsSince(t0) * 1000.0;
            if (superseded()) {
                ++skipped; // the newer request runs next
                std::lock_guard lock(mutex);
                running = false;
                continue;
            }
            const auto t1 = Clock::now();
            const StaticAnalysis analysis = analyse(scene, job.options);
            StaticResult result;
            result.generation = job.generation;
            result.verdict = reportStatic(names, *map, scene, analysis, job.verdictOptions);
            result.milliseconds = secondsSince(t1) * 1000.0;
            result.sceneMilliseconds = sceneMs;
            // The diagnosis reads the document (surface points for hook suggestions): this one,
            // which is the document the verdict describes.
            const auto t2 = Clock::now();
            result.diagnosis = diagnose(document, *map, scene, result.verdict);
            result.diagnosed = true;
            result.diagnosisMilliseconds = secondsSince(t2) * 1000.0;
            result.map = std::move(map);
            {
                std::lock_guard lock(mutex);
                running = false;
            }
            runner->postToThisThread(
                [runner, result = std::move(result)] { runner->deliverStatic(result); });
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
    class Run;
};

/// One run of the simulation worker: the simulation, the settle check (as Simulation::settle does
/// it, in 10 ms chunks of simulated time) and what is posted back to the runner.
class PhysicsRunner::SimControl::Run {
public:
    Run(SimControl& control, PhysicsRunner* runner)
        : c_(control), runner_(runner), runId_(control.run),
          statics_(analyse(control.scene, control.options.verdict.statics)),
          sim_(control.scene, control.options.verdict.simulation), reach_(bodyReach(control.scene)),
          settle_(control.options.verdict.settle) {}

    void execute() {
        if (!sim_.isValid()) {
            reportInvalidScene();
            return;
        }
        postFrame(false);
        lastEmit_ = Clock::now();
        for (;;) {
            bool single = false;
            const Wake wake = waitForWork(single);
            if (wake == Wake::Cancel)
                break;
            if (wake == Wake::Reset) {
                restart();
                continue;
            }
            if (sim_.diverged()) { // nothing more to step until reset
                if (!finished_)
                    finish(false, false, "simulation diverged");
                continue;
            }
            const auto frameStart = Clock::now();
            const FrameEnd end = stepFrame(frameStart);
            if (end == FrameEnd::Cancelled)
                break;
            if (end == FrameEnd::Judged)
                continue;
            wallUsed_ += secondsSince(frameStart);
            deliverFrame(single);
            if (c_.options.realTime && !single)
                waitForFrameTime(frameStart);
        }
    }

private:
    static constexpr double kChunkSeconds = 0.01; // settle checks every 10 ms of simulated time

    enum class Wake { Cancel, Reset, Work };
    enum class FrameEnd { Stepped, Judged, Cancelled };

    template <class Fn> void post(Fn fn) { runner_->postToThisThread(std::move(fn)); }

    void postState(SimulationState s) {
        post([runner = runner_, runId = runId_, s] {
            if (runner->simRun_ == runId)
                runner->setSimState(s);
        });
    }

    /// Largest rim speed of any body (linear + angular × reach).
    double maxSpeed() const {
        double maxSpeed = 0.0;
        for (int i = 0; i < sim_.bodyCount(); ++i)
            maxSpeed = std::max(maxSpeed,
                                sim_.linearVelocity(i).norm() + sim_.angularVelocity(i).norm() *
                                                                    reach_[static_cast<size_t>(i)]);
        return maxSpeed;
    }

    SimulationFrame makeFrame(bool diverged) const {
        SimulationFrame f;
        f.run = runId_;
        f.time = sim_.time();
        f.map = c_.map;
        f.hoops = c_.map->bodies;
        f.kineticEnergy = sim_.kineticEnergy();
        f.diverged = diverged;
        const int nb = sim_.bodyCount();
        for (int i = 0; i < nb; ++i) {
            const Eigen::Isometry3d delta = sim_.pose(i);
            f.deltas.push_back(deltaToMillimetres(delta));
            f.hoopPoses.push_back(
                currentHoopTransform(c_.map->designTransforms[static_cast<size_t>(i)], delta));
            const double speed = sim_.linearVelocity(i).norm() +
                                 sim_.angularVelocity(i).norm() * reach_[static_cast<size_t>(i)];
            f.maxSpeed = std::max(
                f.maxSpeed, std::isfinite(speed) ? speed : std::numeric_limits<double>::infinity());
        }
        for (int j = 0; j < sim_.cableCount(); ++j)
            f.tensions.push_back(sim_.tension(j));
        for (const Contact& contact : sim_.contacts()) {
            ContactReport r;
            if (contact.bodyA >= 0)
                r.a = c_.map->bodies[static_cast<size_t>(contact.bodyA)];
            if (contact.bodyB >= 0)
                r.b = c_.map->bodies[static_cast<size_t>(contact.bodyB)];
            r.aName = c_.names.hoopName(r.a);
            r.bName = contact.bodyB == kWorld ? QStringLiteral("ground") : c_.names.hoopName(r.b);
            f.contacts.push_back(r);
        }
        return f;
    }

    void postFrame(bool diverged) {
        post([runner = runner_, f = makeFrame(diverged)] {
            if (runner->simRun_ == f.run)
                emit runner->simulationFrame(f);
        });
    }

    void postFinished(const SimulationResult& r) {
        post([runner = runner_, r] {
            if (runner->simRun_ != r.run)
                return;
            runner->setSimState(SimulationState::Finished);
            emit runner->simulationFinished(r);
        });
    }

    /// The scene cannot be simulated: a finished run whose verdict says why.
    void reportInvalidScene() {
        Verdict v;
        v.statics = statics_;
        v.reasons.push_back("invalid scene");
        SimulationResult r;
        r.run = runId_;
        r.map = c_.map;
        r.verdict = reportVerdict(c_.names, *c_.map, c_.scene, v);
        r.verdict.valid = false;
        r.verdict.stable = false;
        for (const std::string& e : sim_.errors())
            r.verdict.reasons << QString::fromStdString(e);
        postFinished(r);
    }

    /// The verdict: judged from the settle figures, posted with the last frame. The simulation
    /// animates on afterwards, judged no more.
    void finish(bool settled, bool budgetExceeded, const std::string& reason) {
        SettleResult sr;
        sr.settled = settled;
        sr.diverged = sim_.diverged();
        sr.budgetExceeded = budgetExceeded;
        sr.reason = sim_.diverged() ? sim_.divergenceReason() : reason;
        sr.timeToSettle = settled ? std::max(0.0, holdStart_) : sim_.time();
        sr.simulatedSeconds = sim_.time();
        sr.wallSeconds = wallUsed_;
        for (int i = 0; i < sim_.bodyCount(); ++i) {
            sr.maxDisplacement = std::max(sr.maxDisplacement, sim_.displacement(i).norm());
            sr.maxRotation = std::max(sr.maxRotation, sim_.rotationAngle(i));
            sr.maxSpeed = std::max(sr.maxSpeed, sim_.linearVelocity(i).norm() +
                                                    sim_.angularVelocity(i).norm() *
                                                        reach_[static_cast<size_t>(i)]);
        }
        if (!std::isfinite(sr.maxDisplacement))
            sr.maxDisplacement = std::numeric_limits<double>::infinity();
        sr.kineticEnergy = sim_.kineticEnergy();
        const Verdict verdict = judge(c_.scene, statics_, sim_, sr, c_.options.verdict);
        SimulationResult r;
        r.run = runId_;
        r.map = c_.map;
        r.verdict = reportVerdict(c_.names, *c_.map, c_.scene, verdict);
        postFrame(sim_.diverged());
        postFinished(r);
        finished_ = true;
    }

    /// Waits until there is something to do: a cancel, a reset, a single step or running on.
    /// When paused with a stepped state not yet shown, shows it first.
    Wake waitForWork(bool& single) {
        std::unique_lock lock(c_.mutex);
        if (unsent_ && c_.paused && !c_.cancelRequested) { // show where it stopped
            lock.unlock();
            postFrame(false);
            lastEmit_ = Clock::now();
            unsent_ = false;
            lock.lock();
        }
        c_.wake.wait(lock, [&] {
            return c_.cancelRequested || c_.resetRequested || c_.stepRequests > 0 ||
                   (!c_.paused && !finished_);
        });
        if (c_.cancelRequested)
            return Wake::Cancel;
        if (c_.resetRequested) {
            c_.resetRequested = false;
            c_.stepRequests = 0;
            c_.paused = true;
            return Wake::Reset;
        }
        if (c_.stepRequests > 0) {
            --c_.stepRequests;
            single = true;
        }
        return Wake::Work;
    }

    /// Back to the design, paused, judged afresh.
    void restart() {
        sim_.reset();
        holdStart_ = -1.0;
        finished_ = false;
        wallUsed_ = 0.0;
        postFrame(false);
        postState(SimulationState::Paused);
    }

    /// One frame of simulated time (whole substeps) in 10 ms chunks, the settle check after each
    /// until the verdict is in; within the frame's wall-clock budget.
    FrameEnd stepFrame(Clock::time_point frameStart) {
        const SimulationRunOptions& options = c_.options;
        const double h = sim_.substepSeconds();
        const long long frameSteps = std::max(1LL, std::llround(options.frameSeconds / h));
        const long long chunkSteps = std::max(1LL, std::llround(kChunkSeconds / h));
        long long done = 0;
        bool judged = false;
        while (done < frameSteps && !c_.cancelRequested) {
            const double remainingBudget = options.wallBudgetPerFrame - secondsSince(frameStart);
            if (options.wallBudgetPerFrame > 0.0 && remainingBudget <= 0.0)
                break; // frame over budget
            const long long before = sim_.substeps();
            const StepStatus st =
                sim_.step(static_cast<double>(std::min(chunkSteps, frameSteps - done)) * h,
                          options.wallBudgetPerFrame > 0.0 ? remainingBudget : 0.0);
            done += std::max(1LL, sim_.substeps() - before);
            if (st == StepStatus::Diverged || st == StepStatus::Invalid) {
                wallUsed_ += secondsSince(frameStart);
                finish(false, false, "simulation diverged");
                judged = true;
                break;
            }
            if (finished_)
                continue; // after the verdict: animate on, judge no more
            if (settleCheck(frameStart)) {
                judged = true;
                break;
            }
        }
        if (c_.cancelRequested)
            return FrameEnd::Cancelled;
        return judged ? FrameEnd::Judged : FrameEnd::Stepped;
    }

    /// After a chunk: settled (held still long enough), out of simulated time or out of wall-clock
    /// budget give the verdict (true).
    bool settleCheck(Clock::time_point frameStart) {
        if (maxSpeed() < settle_.speedTolerance) {
            if (holdStart_ < 0.0)
                holdStart_ = sim_.time();
            if (sim_.time() - holdStart_ >= settle_.holdSeconds - 1e-9) {
                wallUsed_ += secondsSince(frameStart);
                finish(true, false, {});
                return true;
            }
        } else {
            holdStart_ = -1.0;
        }
        if (sim_.time() >= settle_.maxSeconds - 1e-9) {
            wallUsed_ += secondsSince(frameStart);
            finish(false, false,
                   "still moving after " + QString::number(settle_.maxSeconds).toStdString() +
                       " s");
            return true;
        }
        if (settle_.wallClockBudget > 0.0 &&
            wallUsed_ + secondsSince(frameStart) >= settle_.wallClockBudget) {
            wallUsed_ += secondsSince(frameStart);
            finish(false, true,
                   "wall-clock budget of " +
                       QString::number(settle_.wallClockBudget).toStdString() + " s spent");
            return true;
        }
        return false;
    }

    /// Posts the frame now (a single step always), or leaves it for later when frames come faster
    /// than maxFrameRate.
    void deliverFrame(bool single) {
        const double minInterval =
            c_.options.maxFrameRate > 0.0 ? 1.0 / c_.options.maxFrameRate : 0.0;
        if (single || secondsSince(lastEmit_) >= minInterval) {
            postFrame(false);
            lastEmit_ = Clock::now();
            unsent_ = false;
        } else {
            unsent_ = true;
        }
    }

    /// Real time: sleeps out the rest of the frame (woken early by a request).
    void waitForFrameTime(Clock::time_point frameStart) {
        const auto due = frameStart + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(c_.options.frameSeconds));
        std::unique_lock lock(c_.mutex);
        c_.wake.wait_until(lock, due, [&] {
            return c_.cancelRequested || c_.resetRequested || c_.stepRequests > 0 || c_.paused;
        });
    }

    SimControl& c_;
    PhysicsRunner* runner_;
    const quint64 runId_;
    const StaticAnalysis statics_;
    Simulation sim_;
    const std::vector<double> reach_;
    const SettleOptions& settle_;
    double holdStart_ = -1.0;
    bool finished_ = false;
    double wallUsed_ = 0.0; // wall time spent stepping since the design / the last reset
    Clock::time_point lastEmit_;
    bool unsent_ = false; // the state after the last frame stepped has not been posted
};

void PhysicsRunner::SimControl::loop(PhysicsRunner* runner) {
    Run(*this, runner).execute();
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
    job.data = document.data(); // the only work on this thread: a copy of the plain data
    job.adapterOptions = adapterOptions_;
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

int PhysicsRunner::droppedStaticResults() const {
    return droppedStatic_ + (staticWorker_ ? staticWorker_->skipped.load() : 0);
}

bool PhysicsRunner::staticBusy() const {
    if (!staticWorker_)
        return false;
    std::lock_guard lock(staticWorker_->mutex);
    return staticWorker_->running || staticWorker_->pending.has_value();
}

void PhysicsRunner::postToThisThread(std::function<void()> fn) {
    bool first = false;
    {
        std::lock_guard lock(mailboxMutex_);
        first = mailbox_.empty();
        mailbox_.push_back(std::move(fn));
    }
    if (first) // one queued call drains everything posted until it runs
        QMetaObject::invokeMethod(this, "drainMailbox", Qt::QueuedConnection);
}

void PhysicsRunner::drainMailbox() {
    std::vector<std::function<void()>> work;
    {
        std::lock_guard lock(mailboxMutex_);
        work.swap(mailbox_);
    }
    for (std::function<void()>& fn : work)
        fn();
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
