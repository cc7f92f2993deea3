// EditorSession: one editing session — the document, the selection and the services that work on
// them: the file state (current path, recent files, autosave), the physics (the live static check
// after every edit, the simulation, the current verdict and its diagnosis), the tracked input
// (cursor hub, devices, recorder) and, once the window has views, the tools and the cursor-driven
// tools. The main window, the panels and the actions observe the session and call it; none of them
// owns a service (the role ParaView's pqApplicationCore plays; docs/ARCHITECTURE.md).
#pragma once

#include "physics/Diagnosis.h"
#include "physics/PhysicsRunner.h"

#include <QObject>

#include <functional>
#include <memory>

class QTimer;
class QWidget;

namespace model {
class Document;
}
namespace views {
class SelectionModel;
class ViewLayout;
} // namespace views

namespace app {

class CursorToolDriver;
class DeviceServices;
class DocumentFiles;
class ToolManager;

class EditorSession : public QObject {
    Q_OBJECT
public:
    /// `window` parents the dialogs the file state asks (unsaved changes, recovery); the session
    /// is its child.
    explicit EditorSession(QWidget* window);
    ~EditorSession() override;

    model::Document& document() const { return *document_; }
    views::SelectionModel& selection() const { return *selection_; }
    physics::PhysicsRunner& physics() { return runner_; }
    DocumentFiles& files() const { return *files_; }
    DeviceServices& devices() const { return *devices_; }

    /// The tools work in the views: made once the window has them. `showMessage` is the status
    /// bar.
    void attachViews(views::ViewLayout& layout, std::function<void(const QString&)> showMessage);
    ToolManager& tools() const { return *tools_; }
    CursorToolDriver& cursorTools() const { return *cursorTools_; }

    // --- The live check -----------------------------------------------------------------------
    /// Re-run the static analysis in the background after every edit, once the edits settle
    /// (debounced: 150 ms without an edit, so a drag leads to one check). The UI thread only
    /// copies the document's data (PhysicsRunner); the scene, the analysis and the diagnosis are
    /// made on the worker. With the live check on, a result of a revision older than the
    /// document's (an edit came after its request: a newer check follows) is dropped, never
    /// shown; with it off, such a result is shown, marked not current (verdictCurrent()).
    void setLiveCheck(bool on);
    bool liveCheck() const { return live_; }
    /// Queues a check now (also when the live check is off).
    void checkNow();
    /// What the live check cost the UI thread: its handlers (an edit's bookkeeping, a request, a
    /// result's delivery), timed in this thread's CPU time, and what happened to the results.
    struct LiveCheckStats {
        int edits = 0;             ///< document edits seen
        int requests = 0;          ///< static checks queued
        int delivered = 0;         ///< static verdicts shown
        int droppedStale = 0;      ///< static results dropped: an edit came after their request
        double handlerMs = 0.0;    ///< total CPU ms in the handlers (observers not included)
        double maxHandlerMs = 0.0; ///< the longest single handler
        double observersMs = 0.0;  ///< total CPU ms the verdictChanged observers took (panels)
        double maxObserversMs = 0.0;
    };
    const LiveCheckStats& liveCheckStats() const { return stats_; }
    void resetLiveCheckStats() { stats_ = {}; }
    /// Starts the simulation of the document (20 s at most); the verdict follows when it settles.
    void startSimulation();

    /// The verdict last delivered (static, or static + simulation) and its diagnosis.
    bool hasVerdict() const { return hasVerdict_; }
    const physics::DocumentVerdict& verdict() const { return verdict_; }
    const physics::Diagnosis& diagnosis() const { return diagnosis_; }
    bool verdictSimulated() const { return verdict_.simulated; }
    /// The verdict describes the document as it is now (no edit since its request).
    bool verdictCurrent() const { return hasVerdict_ && verdictRevision_ == revision_; }
    /// The document's revision: counts its edits, and every open, revert or new file. A result
    /// is shown only for the document it was computed for: one requested before the document was
    /// replaced (open, revert, new) is dropped, and the verdict is cleared at the replacement.
    quint64 revision() const { return revision_; }
    /// The revision the verdict was computed for (0 before the first).
    quint64 verdictRevision() const { return verdictRevision_; }
    /// Whether a simulation runs (or is paused, or finished and still shown) for this document.
    bool simulationActive() const;

signals:
    /// A new verdict (after an edit, a check, or a simulation) with its diagnosis.
    void verdictChanged();
    /// The simulation started (the views animate its frames; the verdict comes at the end).
    void simulationStarted();
    /// The document was replaced (open, revert, new): the verdict is gone until the new check.
    void verdictCleared();

private:
    void documentEdited();
    void documentReplaced();
    void staticResultReady(const physics::StaticResult& result);
    /// `diagnosis`: made with the verdict (static results); null: made here if it is current.
    /// Returns the CPU ms the verdictChanged observers took.
    double deliver(const physics::DocumentVerdict& verdict,
                   const std::shared_ptr<const physics::AdapterMap>& map, quint64 revision,
                   const physics::Diagnosis* diagnosis = nullptr);
    void countHandler(double cpuMs);

    model::Document* document_;
    views::SelectionModel* selection_;
    DocumentFiles* files_;
    DeviceServices* devices_;
    ToolManager* tools_ = nullptr;
    CursorToolDriver* cursorTools_ = nullptr;
    physics::PhysicsRunner runner_;
    QTimer* debounce_;
    bool live_ = true;
    quint64 revision_ = 0;          ///< counts edits of the document (and replacements)
    quint64 replacedAt_ = 0;        ///< the revision the current document was loaded at
    quint64 requestedRevision_ = 0; ///< the revision the latest static request describes
    quint64 simulatedRevision_ = 0;
    quint64 verdictRevision_ = 0;
    bool hasVerdict_ = false;
    physics::DocumentVerdict verdict_;
    physics::Diagnosis diagnosis_;
    LiveCheckStats stats_;
};

} // namespace app
