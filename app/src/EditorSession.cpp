// EditorSession: see app/EditorSession.h.
#include "app/EditorSession.h"

#include "DeviceServices.h"
#include "DocumentFiles.h"
#include "HeadTrackedView.h"
#include "model/Document.h"
#include "tools/CursorToolDriver.h"
#include "tools/PaintTool.h"
#include "tools/ToolManager.h"
#include "views/Selection.h"

#include <QTimer>
#include <QWidget>

#include <algorithm>
#include <ctime>

namespace app {

namespace {

/// CPU time of the calling thread (ms): what a handler costs the UI thread, whatever else the
/// machine runs meanwhile (the worker, other processes).
double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

} // namespace

EditorSession::EditorSession(QWidget* window) : QObject(window) {
    document_ = new model::Document(this);
    selection_ = new views::SelectionModel(this);
    files_ = new DocumentFiles(*document_, window, this);
    devices_ = new DeviceServices(this);
    // Objects that disappear (undo, eraser, load) leave the selection.
    using model::Document;
    for (auto signal : {&Document::hoopRemoved})
        connect(document_, signal, selection_, [this] { selection_->prune(*document_); });
    connect(document_, &Document::sectorRemoved, selection_,
            [this] { selection_->prune(*document_); });
    connect(document_, &Document::stringingRemoved, selection_,
            [this] { selection_->prune(*document_); });
    connect(document_, &Document::hookRemoved, selection_,
            [this] { selection_->prune(*document_); });
    connect(document_, &Document::documentReset, selection_, [this] { selection_->clear(); });

    debounce_ = new QTimer(this);
    debounce_->setSingleShot(true);
    debounce_->setInterval(150);
    connect(debounce_, &QTimer::timeout, this, &EditorSession::checkNow);
    // Every edit schedules a check; a burst of edits (a drag) leads to one.
    for (auto signal :
         {&Document::hoopAdded, &Document::hoopRemoved, &Document::hoopGeometryChanged,
          &Document::hoopPoseChanged, &Document::hoopMaterialChanged})
        connect(document_, signal, this, &EditorSession::documentEdited);
    for (auto signal :
         {&Document::stringingAdded, &Document::stringingRemoved, &Document::stringingChanged})
        connect(document_, signal, this, &EditorSession::documentEdited);
    for (auto signal : {&Document::hookAdded, &Document::hookRemoved, &Document::hookChanged})
        connect(document_, signal, this, &EditorSession::documentEdited);
    connect(document_, &Document::sceneChanged, this, &EditorSession::documentEdited);
    // Open, revert, new: the verdict belongs to the document that was there; it goes, and so
    // does a running simulation; the new document is checked at once.
    connect(document_, &Document::documentReset, this, &EditorSession::documentReplaced);

    connect(&runner_, &physics::PhysicsRunner::staticAnalysisReady, this,
            &EditorSession::staticResultReady);
    connect(&runner_, &physics::PhysicsRunner::simulationFinished, this,
            [this](const physics::SimulationResult& result) {
                deliver(result.verdict, result.map, simulatedRevision_);
            });
    documentEdited();
}

EditorSession::~EditorSession() = default;

void EditorSession::attachViews(views::ViewLayout& layout,
                                std::function<void(const QString&)> showMessage) {
    if (tools_)
        return;
    tools_ = new ToolManager(ToolContext{*document_, *selection_, layout, std::move(showMessage),
                                         devices_->mouseCursor()},
                             this);
    tools_->attach();
    cursorTools_ = new CursorToolDriver(devices_->cursors(), *document_, *selection_, layout,
                                        *tools_->find<PaintTool>(), this);
    // Grasping with a WiiMote rumbles it; the button mapping follows the Devices panel.
    connect(cursorTools_, &CursorToolDriver::graspStarted, devices_, &DeviceServices::rumble);
    connect(devices_, &DeviceServices::buttonMappingChanged, cursorTools_,
            &CursorToolDriver::setButtons);
    cursorTools_->setButtons(devices_->drawButton(), devices_->graspButton());
    devices_->headTracking().setViewLayout(&layout); // the head drives the active view
}

void EditorSession::setLiveCheck(bool on) {
    live_ = on;
    if (on)
        debounce_->start();
}

void EditorSession::countHandler(double cpuMs) {
    stats_.handlerMs += cpuMs;
    stats_.maxHandlerMs = std::max(stats_.maxHandlerMs, cpuMs);
}

void EditorSession::documentEdited() {
    const double t0 = threadCpuMs();
    ++revision_;
    ++stats_.edits;
    if (live_)
        debounce_->start(); // (re)started: the check waits until the edits settle
    countHandler(threadCpuMs() - t0);
}

void EditorSession::documentReplaced() {
    if (runner_.simulationState() != physics::PhysicsRunner::SimulationState::Idle)
        runner_.cancel();
    ++revision_;
    replacedAt_ = revision_;
    hasVerdict_ = false;
    verdict_ = physics::DocumentVerdict();
    diagnosis_ = physics::Diagnosis();
    verdictRevision_ = 0;
    emit verdictCleared();
    checkNow(); // supersedes a request for the previous document
}

bool EditorSession::simulationActive() const {
    return runner_.simulationState() != physics::PhysicsRunner::SimulationState::Idle;
}

void EditorSession::checkNow() {
    const double t0 = threadCpuMs();
    debounce_->stop();
    requestedRevision_ = revision_;
    runner_.requestStaticAnalysis(*document_); // copies the data; the rest is the worker's
    ++stats_.requests;
    countHandler(threadCpuMs() - t0);
}

void EditorSession::staticResultReady(const physics::StaticResult& result) {
    const double t0 = threadCpuMs();
    double observers = 0.0;
    // While a simulation runs its verdict is the one to show; once it has finished, a check of a
    // later revision (an edit since) replaces it.
    using State = physics::PhysicsRunner::SimulationState;
    const State state = runner_.simulationState();
    const bool show = state == State::Idle ||
                      (state == State::Finished && requestedRevision_ > simulatedRevision_);
    if (show && result.generation == runner_.staticGeneration()) {
        if (live_ && requestedRevision_ != revision_) {
            // Stale: the document was edited after the request, and the live check queues a new
            // one once the edits settle. Showing this one would only cost the UI thread (panels,
            // tension colours) in the middle of a drag.
            ++stats_.droppedStale;
        } else {
            observers = deliver(result.verdict, result.map, requestedRevision_,
                                result.diagnosed ? &result.diagnosis : nullptr);
            ++stats_.delivered;
        }
    }
    countHandler(threadCpuMs() - t0 - observers);
}

void EditorSession::startSimulation() {
    physics::SimulationRunOptions options;
    options.verdict.settle.maxSeconds = 20.0;
    simulatedRevision_ = revision_;
    runner_.startSimulation(*document_, options);
    emit simulationStarted();
}

double EditorSession::deliver(const physics::DocumentVerdict& verdict,
                              const std::shared_ptr<const physics::AdapterMap>& map,
                              quint64 revision, const physics::Diagnosis* diagnosis) {
    if (revision < replacedAt_)
        return 0.0; // computed for the document that was there before this one
    verdict_ = verdict;
    hasVerdict_ = true;
    verdictRevision_ = revision;
    if (diagnosis) {
        diagnosis_ = *diagnosis; // made on the worker, from the document the verdict describes
    } else if (revision == revision_ && map) {
        // The diagnosis reads the document (surface points for hook suggestions): only for a
        // verdict of the document as it is; an older one keeps the figures and waits for the next
        // check.
        physics::AdapterOptions adapter;
        const physics::Scene scene = physics::sceneFromDocument(*document_, adapter);
        diagnosis_ = physics::diagnose(*document_, *map, scene, verdict_);
    }
    const double t0 = threadCpuMs();
    emit verdictChanged();
    const double observers = threadCpuMs() - t0;
    stats_.observersMs += observers;
    stats_.maxObserversMs = std::max(stats_.maxObserversMs, observers);
    return observers;
}

} // namespace app
