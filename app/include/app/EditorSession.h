// EditorSession: one editing session — the document, the selection and the services that work on
// them: the physics (the live static check after every edit, the simulation) and, from it, the
// current verdict and its diagnosis. The main window, the panels and the actions observe the
// session; none of them owns a service (the role ParaView's pqApplicationCore plays). First step
// of the app-layer redesign: the physics moved here from the Physics panel; the tools, devices and
// file state still live in the main window (docs/ARCHITECTURE.md, "The editor session").
#pragma once

#include "physics/Diagnosis.h"
#include "physics/PhysicsRunner.h"

#include <QObject>

#include <memory>

class QTimer;

namespace model {
class Document;
}
namespace views {
class SelectionModel;
}

namespace app {

class EditorSession : public QObject {
    Q_OBJECT
public:
    explicit EditorSession(QObject* parent = nullptr);
    ~EditorSession() override;

    model::Document& document() const { return *document_; }
    views::SelectionModel& selection() const { return *selection_; }
    physics::PhysicsRunner& physics() { return runner_; }

    // --- The live check -----------------------------------------------------------------------
    /// Re-run the static analysis in the background after every edit (debounced, 150 ms).
    void setLiveCheck(bool on);
    bool liveCheck() const { return live_; }
    /// Queues a check now (also when the live check is off).
    void checkNow();
    /// Starts the simulation of the document (20 s at most); the verdict follows when it settles.
    void startSimulation();

    /// The verdict last delivered (static, or static + simulation) and its diagnosis.
    bool hasVerdict() const { return hasVerdict_; }
    const physics::DocumentVerdict& verdict() const { return verdict_; }
    const physics::Diagnosis& diagnosis() const { return diagnosis_; }
    bool verdictSimulated() const { return verdict_.simulated; }
    /// The verdict describes the document as it is now (no edit since its request).
    bool verdictCurrent() const { return hasVerdict_ && verdictRevision_ == revision_; }

signals:
    /// A new verdict (after an edit, a check, or a simulation) with its diagnosis.
    void verdictChanged();
    /// The simulation started (the views animate its frames; the verdict comes at the end).
    void simulationStarted();

private:
    void documentEdited();
    void deliver(const physics::DocumentVerdict& verdict,
                 const std::shared_ptr<const physics::AdapterMap>& map, quint64 revision);

    model::Document* document_;
    views::SelectionModel* selection_;
    physics::PhysicsRunner runner_;
    QTimer* debounce_;
    bool live_ = true;
    quint64 revision_ = 0;          ///< counts edits of the document
    quint64 requestedRevision_ = 0; ///< the revision the latest static request describes
    quint64 simulatedRevision_ = 0;
    quint64 verdictRevision_ = 0;
    bool hasVerdict_ = false;
    physics::DocumentVerdict verdict_;
    physics::Diagnosis diagnosis_;
};

} // namespace app
