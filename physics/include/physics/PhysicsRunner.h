// physics/PhysicsRunner.h — runs the physics of a document off the GUI thread:
//  * the static analysis after each edit (requestStaticAnalysis): the caller's thread only copies
//    the document's plain data (model::DocumentData); a worker rebuilds the document from it
//    (sweeps, strings), builds the Scene, runs analyse() and the diagnosis. Requests coalesce
//    (while one runs only the latest waiting one runs next), a request superseded while its
//    scene was being built is not analysed, and results of superseded requests are dropped, so
//    staticAnalysisReady always describes the latest request;
//  * the simulation (startSimulation) on its own worker thread, controlled by pause / resume /
//    step / reset / cancel; frames come at most maxFrameRate times a second, the verdict once the
//    hoops have settled (or the time or wall-clock budget ran out, or it diverged).
// Every signal is emitted on the thread the runner lives in (the GUI thread); a static request
// blocks it for the copy of the DocumentData (well under a millisecond for large.sculpt), a
// simulation start for the building of its Scene. Uses std::thread (no QtConcurrent).
#pragma once

#include "physics/Diagnosis.h"
#include "physics/DocumentPhysics.h"
#include "physics/Simulation.h"
#include "physics/Verdict.h"

#include <QMetaType>
#include <QObject>

#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace physics {

/// The static analysis of one request, mapped to the document.
struct StaticResult {
    quint64 generation = 0;                ///< the request's number (requestStaticAnalysis)
    DocumentVerdict verdict;               ///< static verdict, hoop sag, per-string tensions…
    std::shared_ptr<const AdapterMap> map; ///< physics indices ↔ document ids
    double milliseconds = 0.0;             ///< wall time of analyse() on the worker
    double sceneMilliseconds = 0.0; ///< wall time of the document and Scene build on the worker
    /// The verdict's diagnosis (physics/Diagnosis.h), made on the worker from the document as it
    /// was at the request.
    Diagnosis diagnosis;
    bool diagnosed = false;
    double diagnosisMilliseconds = 0.0;
};

/// One animation frame of the simulation.
struct SimulationFrame {
    quint64 run = 0;                          ///< startSimulation's number
    double time = 0.0;                        ///< simulated s since the design (or the last reset)
    std::vector<model::HoopId> hoops;         ///< per body, AdapterMap::bodies order
    std::vector<Eigen::Isometry3d> hoopPoses; ///< current hoop-local → world, mm (what to draw)
    std::vector<Eigen::Isometry3d> deltas;    ///< design → current, world, mm
    double kineticEnergy = 0.0;               ///< J
    double maxSpeed = 0.0;                    ///< m/s (COM + rim)
    std::vector<double> tensions;             ///< N, per cable, AdapterMap::cables order
    std::vector<ContactReport> contacts;      ///< pairs touching now
    bool diverged = false;
    std::shared_ptr<const AdapterMap> map;
};

/// The end of a simulation run.
struct SimulationResult {
    quint64 run = 0;
    DocumentVerdict verdict; ///< static + simulation, mapped to the document
    std::shared_ptr<const AdapterMap> map;
};

struct SimulationRunOptions {
    VerdictOptions verdict;           ///< simulation, settle (maxSeconds, speed/hold, total
                                      ///< wallClockBudget) and tolerances
    double frameSeconds = 1.0 / 30.0; ///< simulated time per frame (and per step())
    double maxFrameRate = 30.0;       ///< frames emitted per wall second, at most
    bool realTime = true;             ///< pace the simulation to the wall clock
    double wallBudgetPerFrame = 0.25; ///< s of wall time one frame may take, at most
    bool startPaused = false;
    AdapterOptions adapter;
};

class PhysicsRunner : public QObject {
    Q_OBJECT
public:
    enum class SimulationState { Idle, Running, Paused, Finished };
    Q_ENUM(SimulationState)

    explicit PhysicsRunner(QObject* parent = nullptr);
    ~PhysicsRunner() override; ///< stops and joins the workers

    void setAdapterOptions(const AdapterOptions& options) { adapterOptions_ = options; }
    void setStaticOptions(const StaticOptions& options) { staticOptions_ = options; }
    void setStaticVerdictOptions(const StaticVerdictOptions& options) {
        staticVerdictOptions_ = options;
    }

    /// Copies the document's data now and queues its analysis; returns the request's generation.
    quint64 requestStaticAnalysis(const model::Document& document);
    quint64 staticGeneration() const { return staticGeneration_; } ///< the latest request
    bool staticBusy() const; ///< a request is queued or running
    /// Requests superseded before they were analysed or emitted.
    int droppedStaticResults() const;

    /// Starts (or restarts) the simulation of the document; returns the run's number.
    quint64 startSimulation(const model::Document& document,
                            const SimulationRunOptions& options = {});
    void pause();
    void resume();
    void step();   ///< one frame (pauses first)
    void reset();  ///< back to the designed pose at rest, time 0, paused; emits a frame
    void cancel(); ///< stops the run; emits simulationCancelled
    SimulationState simulationState() const { return simState_; }
    quint64 simulationRun() const { return simRun_; }

signals:
    void staticAnalysisReady(const physics::StaticResult& result);
    void simulationFrame(const physics::SimulationFrame& frame);
    void simulationFinished(const physics::SimulationResult& result);
    void simulationCancelled(quint64 run);
    void simulationStateChanged(physics::PhysicsRunner::SimulationState state);

private:
    struct StaticJob;
    struct StaticWorker;
    struct SimControl;

    /// What a worker hands to this object's (the UI) thread: queued under mailboxMutex_ and run
    /// there by drainMailbox(), which a string-named queued call starts. The hand-over is a
    /// std::mutex that ThreadSanitizer sees, not the event queue inside the uninstrumented Qt
    /// (a lambda posted with QMetaObject::invokeMethod carries its captures through that queue).
    void postToThisThread(std::function<void()> fn);
    Q_INVOKABLE void drainMailbox();

    void deliverStatic(const StaticResult& result);
    void setSimState(SimulationState state);
    void stopSimulationThread(bool join);
    void joinRetired();

    AdapterOptions adapterOptions_;
    StaticOptions staticOptions_;
    StaticVerdictOptions staticVerdictOptions_;
    quint64 staticGeneration_ = 0;
    int droppedStatic_ = 0;
    std::unique_ptr<StaticWorker> staticWorker_;

    quint64 simRun_ = 0;
    SimulationState simState_ = SimulationState::Idle;
    std::shared_ptr<SimControl> sim_;
    std::thread simThread_;
    /// Cancelled runs, joined once they have exited (they stop within one frame's budget).
    std::vector<std::pair<std::shared_ptr<SimControl>, std::thread>> retired_;

    std::mutex mailboxMutex_;
    std::vector<std::function<void()>> mailbox_;
};

} // namespace physics

Q_DECLARE_METATYPE(physics::StaticResult)
Q_DECLARE_METATYPE(physics::SimulationFrame)
Q_DECLARE_METATYPE(physics::SimulationResult)
