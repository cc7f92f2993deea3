// PhysicsDock: does it hold? The instant static check re-runs in the background after every edit
// and colours the strings by tension; the Bullet simulation runs in a worker thread with
// start / pause / step / reset / cancel while the views animate it. Shows the verdict with its
// figures, each hoop's sag, a plot of kinetic energy over time, a tension histogram and the teaching
// view of how near the design is to a self-stress (SelfStressPlot).
#pragma once

#include "physics/PhysicsRunner.h"

#include <QDockWidget>

class QCheckBox;
class QLabel;
class QPushButton;
class QTimer;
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
class SelectionModel;
class ViewLayout;
}

namespace app {

class PhysicsDock : public QDockWidget {
    Q_OBJECT
public:
    /// `selection` (may be null) is what the teaching view's "selected part" parameters vary.
    PhysicsDock(model::Document& document, views::ViewLayout& layout, QWidget* parent = nullptr,
                const views::SelectionModel* selection = nullptr);
    ~PhysicsDock() override;

    physics::PhysicsRunner& runner() { return runner_; }
    /// The verdict last shown (static or simulated).
    const physics::DocumentVerdict& verdict() const { return verdict_; }
    bool hasVerdict() const { return hasVerdict_; }
    QString verdictText() const;
    class SelfStressPlot* selfStressPlot() const { return selfStress_; }
    int energySamples() const;

    void setLiveCheck(bool on);
    void startSimulation();

private:
    void scheduleStaticCheck();
    void showVerdict(const physics::DocumentVerdict& verdict, bool simulated);
    void showFrame(const physics::SimulationFrame& frame);
    void updateHistogram(const physics::DocumentVerdict& verdict);
    void updateButtons();
    void stopAnimation();

    model::Document& document_;
    views::ViewLayout& layout_;
    physics::PhysicsRunner runner_;
    physics::DocumentVerdict verdict_;
    bool hasVerdict_ = false;
    QTimer* debounce_;
    QLabel* verdictLabel_;
    QLabel* figures_;
    QLabel* simTime_;
    QCheckBox* live_;
    QCheckBox* colourByTension_;
    QPushButton* simulate_;
    QPushButton* pause_;
    QPushButton* step_;
    QPushButton* reset_;
    QPushButton* cancel_;
    QTreeWidget* hoops_;
    class SelfStressPlot* selfStress_ = nullptr;
    QChart* energyChart_;
    QLineSeries* energy_;
    QValueAxis* energyX_;
    QValueAxis* energyY_;
    QBarSet* histogram_;
    QValueAxis* histogramY_;
};

} // namespace app
