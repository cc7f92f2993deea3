// PhysicsDock: does it hold? It observes the editor session's physics (the live static check after
// every edit, the simulation) and shows the verdict as a designer can act on it: a one-line
// headline, right under it the simulation controls (start / pause / step / reset / stop, the views
// animate it; on a 1024×768 screen headline and Simulate show without scrolling), the three most
// important problems each with its cause and a suggested fix, a table of the parts sorted by how
// far each is from holding (click a row: the part is selected and framed), and the full figures
// behind a Details button. Below: the options, kinetic energy over time, a tension histogram and
// the teaching view of how near the design is to a self-stress (SelfStressPlot). A verdict is shown
// only for the open document (EditorSession::verdictCleared). Owns no service.
#pragma once

#include "physics/PhysicsRunner.h"

#include <QDockWidget>

class QCheckBox;
class QLabel;
class QVBoxLayout;
class QPushButton;
class QScrollArea;
class QToolButton;
class QTreeWidget;

QT_BEGIN_NAMESPACE
class QBarSet;
class QChart;
class QLineSeries;
class QBarSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace model {
class Document;
}
namespace views {
class ViewLayout;
}

namespace app {

class EditorSession;
class SelfStressPlot;

class PhysicsDock : public QDockWidget {
    Q_OBJECT
public:
    PhysicsDock(EditorSession& session, views::ViewLayout& layout, QWidget* parent = nullptr);
    ~PhysicsDock() override;

    physics::PhysicsRunner& runner();
    /// The verdict last shown (static or simulated).
    const physics::DocumentVerdict& verdict() const;
    bool hasVerdict() const;
    /// The headline shown (one line of plain words).
    QString verdictText() const;
    /// The problems shown under the headline (plain text, one per line).
    QString problemsText() const;
    /// The full figures and reasons (what Details shows).
    QString detailsText() const;
    /// The simulation's time line ("t = 1.23 s · …"; empty when none runs).
    QString simulationTimeText() const;
    QPushButton* simulateButton() const { return simulate_; }
    QLabel* verdictLabel() const { return verdictLabel_; }
    int energySamples() const;
    QTreeWidget* partsTable() const { return parts_; }
    QScrollArea* scrollArea() const { return scroll_; }
    SelfStressPlot* selfStressPlot() const { return selfStress_; }

    void setLiveCheck(bool on);
    void startSimulation();

private:
    void buildVerdict(QWidget* page, QVBoxLayout* column);
    void buildPartsTable(QWidget* page, QVBoxLayout* column);
    void buildDetails(QWidget* page, QVBoxLayout* column);
    void buildControls(QWidget* page, QVBoxLayout* column);
    void buildOptions(QWidget* page, QVBoxLayout* column);
    QWidget* buildCharts(QWidget* page);
    void followSession();
    void wireControls();
    void showVerdict();
    void showParts();
    void showFrame(const physics::SimulationFrame& frame);
    void updateHistogram(const physics::DocumentVerdict& verdict);
    void updateButtons();
    void stopAnimation();
    void partActivated(quint64 hoopId);

    EditorSession& session_;
    model::Document& document_;
    views::ViewLayout& layout_;
    QScrollArea* scroll_;
    QLabel* verdictLabel_;
    QLabel* problems_;
    QToolButton* detailsButton_;
    QLabel* figures_;
    QLabel* simTime_;
    QCheckBox* live_;
    QCheckBox* colourByTension_;
    QPushButton* simulate_;
    QPushButton* pause_;
    QPushButton* step_;
    QPushButton* reset_;
    QPushButton* cancel_;
    QTreeWidget* parts_;
    SelfStressPlot* selfStress_ = nullptr;
    QChart* energyChart_;
    QLineSeries* energy_;
    QValueAxis* energyX_;
    QValueAxis* energyY_;
    QBarSet* histogram_;
    QValueAxis* histogramY_;
};

} // namespace app
