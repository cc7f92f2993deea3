// The physics panel (see PhysicsDock.h).
#include "PhysicsDock.h"

#include "SelfStressPlot.h"

#include "model/Document.h"
#include "views/ViewLayout.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QValueAxis>

namespace app {

namespace {
constexpr int kHistogramBins = 10; // utilisation t / breaking load in tenths; the last bin is >= 0.9
}

PhysicsDock::PhysicsDock(model::Document& document, views::ViewLayout& layout, QWidget* parent,
                         const views::SelectionModel* selection)
    : QDockWidget(tr("Physics"), parent), document_(document), layout_(layout) {
    setObjectName(QStringLiteral("PhysicsDock"));
    auto* page = new QWidget(this);
    auto* column = new QVBoxLayout(page);

    verdictLabel_ = new QLabel(tr("Checking…"), page);
    verdictLabel_->setObjectName(QStringLiteral("PhysicsVerdict"));
    verdictLabel_->setWordWrap(true);
    QFont big = verdictLabel_->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    verdictLabel_->setFont(big);
    column->addWidget(verdictLabel_);
    figures_ = new QLabel(page);
    figures_->setWordWrap(true);
    figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(figures_);

    auto* options = new QVBoxLayout;
    live_ = new QCheckBox(tr("Check while editing"), page);
    live_->setChecked(true);
    live_->setToolTip(tr("Re-run the static equilibrium analysis in the background after every edit"));
    colourByTension_ = new QCheckBox(tr("Colour strings by tension"), page);
    colourByTension_->setChecked(true);
    colourByTension_->setToolTip(tr("Blue: no load · yellow: half the breaking load · red: at or over it · grey: slack"));
    options->addWidget(live_);
    options->addWidget(colourByTension_);
    column->addLayout(options);

    auto* controls = new QGridLayout;
    simulate_ = new QPushButton(tr("Simulate"), page);
    simulate_->setToolTip(tr("Hang the sculpture in a Bullet simulation and watch it settle"));
    pause_ = new QPushButton(tr("Pause"), page);
    step_ = new QPushButton(tr("Step"), page);
    reset_ = new QPushButton(tr("Reset"), page);
    reset_->setToolTip(tr("Back to the designed pose"));
    cancel_ = new QPushButton(tr("Stop"), page);
    int slot = 0;
    for (QPushButton* b : {simulate_, pause_, step_, reset_, cancel_}) {
        controls->addWidget(b, slot / 3, slot % 3);
        ++slot;
    }
    column->addLayout(controls);
    simTime_ = new QLabel(page);
    column->addWidget(simTime_);

    auto* splitter = new QSplitter(Qt::Vertical, page);
    hoops_ = new QTreeWidget(splitter);
    hoops_->setObjectName(QStringLiteral("PhysicsHoops"));
    hoops_->setHeaderLabels({tr("Hoop"), tr("Sag (mm)"), tr("Turn (°)"), tr("Unbalanced (N)")});
    hoops_->setRootIsDecorated(false);
    hoops_->setMinimumHeight(60);
    hoops_->header()->setStretchLastSection(false);
    hoops_->header()->setSectionResizeMode(0, QHeaderView::Stretch);

    energyChart_ = new QChart;
    energyChart_->setTitle(tr("Kinetic energy"));
    energyChart_->legend()->hide();
    energy_ = new QLineSeries(energyChart_);
    energyChart_->addSeries(energy_);
    energyX_ = new QValueAxis(energyChart_);
    energyX_->setTitleText(tr("s"));
    energyY_ = new QValueAxis(energyChart_);
    energyY_->setTitleText(tr("mJ"));
    energyChart_->addAxis(energyX_, Qt::AlignBottom);
    energyChart_->addAxis(energyY_, Qt::AlignLeft);
    energy_->attachAxis(energyX_);
    energy_->attachAxis(energyY_);
    auto* energyView = new QChartView(energyChart_, splitter);
    energyView->setRenderHint(QPainter::Antialiasing);
    energyView->setMinimumHeight(90);

    auto* histogramChart = new QChart;
    histogramChart->setTitle(tr("Strings by tension / breaking load"));
    histogramChart->legend()->hide();
    histogram_ = new QBarSet(tr("strings"));
    for (int i = 0; i < kHistogramBins; ++i)
        *histogram_ << 0;
    auto* bars = new QBarSeries(histogramChart);
    bars->append(histogram_);
    histogramChart->addSeries(bars);
    auto* categories = new QBarCategoryAxis(histogramChart);
    for (int i = 0; i < kHistogramBins; ++i)
        categories->append(i + 1 < kHistogramBins ? QStringLiteral("%1").arg(i * 10) : QStringLiteral("≥90%"));
    histogramY_ = new QValueAxis(histogramChart);
    histogramChart->addAxis(categories, Qt::AlignBottom);
    histogramChart->addAxis(histogramY_, Qt::AlignLeft);
    bars->attachAxis(categories);
    bars->attachAxis(histogramY_);
    auto* histogramView = new QChartView(histogramChart, splitter);
    histogramView->setMinimumHeight(90);
    selfStress_ = new SelfStressPlot(document_, selection, splitter);
    column->addWidget(splitter, 1);
    // In a scroll area: a short window keeps its size and the panel scrolls.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(page);
    setWidget(scroll);

    debounce_ = new QTimer(this);
    debounce_->setSingleShot(true);
    debounce_->setInterval(150);
    connect(debounce_, &QTimer::timeout, this, [this] {
        if (live_->isChecked())
            runner_.requestStaticAnalysis(document_);
    });
    // Every edit schedules a check; a burst of edits (a drag) leads to one.
    using model::Document;
    for (auto signal : {&Document::hoopAdded, &Document::hoopRemoved, &Document::hoopGeometryChanged,
                        &Document::hoopPoseChanged, &Document::hoopMaterialChanged})
        connect(&document_, signal, this, &PhysicsDock::scheduleStaticCheck);
    for (auto signal : {&Document::stringingAdded, &Document::stringingRemoved, &Document::stringingChanged})
        connect(&document_, signal, this, &PhysicsDock::scheduleStaticCheck);
    for (auto signal : {&Document::hookAdded, &Document::hookRemoved, &Document::hookChanged})
        connect(&document_, signal, this, &PhysicsDock::scheduleStaticCheck);
    connect(&document_, &Document::sceneChanged, this, &PhysicsDock::scheduleStaticCheck);
    connect(&document_, &Document::documentReset, this, [this] {
        stopAnimation();
        scheduleStaticCheck();
    });

    connect(&runner_, &physics::PhysicsRunner::staticAnalysisReady, this,
            [this](const physics::StaticResult& result) {
                if (runner_.simulationState() == physics::PhysicsRunner::SimulationState::Idle)
                    showVerdict(result.verdict, false);
            });
    connect(&runner_, &physics::PhysicsRunner::simulationFrame, this, &PhysicsDock::showFrame);
    connect(&runner_, &physics::PhysicsRunner::simulationFinished, this,
            [this](const physics::SimulationResult& result) { showVerdict(result.verdict, true); });
    connect(&runner_, &physics::PhysicsRunner::simulationStateChanged, this, &PhysicsDock::updateButtons);
    connect(&runner_, &physics::PhysicsRunner::simulationCancelled, this, [this] { stopAnimation(); });

    connect(live_, &QCheckBox::toggled, this, &PhysicsDock::setLiveCheck);
    connect(colourByTension_, &QCheckBox::toggled, this, [this](bool on) {
        if (!on)
            layout_.clearStringTensions();
        else if (hasVerdict_)
            showVerdict(verdict_, verdict_.simulated);
    });
    connect(simulate_, &QPushButton::clicked, this, &PhysicsDock::startSimulation);
    connect(pause_, &QPushButton::clicked, this, [this] {
        if (runner_.simulationState() == physics::PhysicsRunner::SimulationState::Paused)
            runner_.resume();
        else
            runner_.pause();
    });
    connect(step_, &QPushButton::clicked, this, [this] { runner_.step(); });
    connect(reset_, &QPushButton::clicked, this, [this] {
        runner_.reset();
        energy_->clear();
    });
    connect(cancel_, &QPushButton::clicked, this, [this] { runner_.cancel(); });
    updateButtons();
    scheduleStaticCheck();
}

PhysicsDock::~PhysicsDock() = default;

void PhysicsDock::setLiveCheck(bool on) {
    live_->setChecked(on);
    if (on)
        scheduleStaticCheck();
}

void PhysicsDock::scheduleStaticCheck() {
    if (live_->isChecked())
        debounce_->start();
}

void PhysicsDock::startSimulation() {
    energy_->clear();
    physics::SimulationRunOptions options;
    options.verdict.settle.maxSeconds = 20.0;
    runner_.startSimulation(document_, options);
    verdictLabel_->setText(tr("Simulating…"));
    verdictLabel_->setStyleSheet(QString());
}

void PhysicsDock::stopAnimation() {
    layout_.setPoseOverrides({});
    simTime_->clear();
}

void PhysicsDock::showFrame(const physics::SimulationFrame& frame) {
    std::vector<std::pair<model::HoopId, Eigen::Isometry3d>> deltas;
    for (size_t i = 0; i < frame.hoops.size() && i < frame.deltas.size(); ++i)
        deltas.emplace_back(frame.hoops[i], frame.deltas[i]);
    layout_.setPoseOverrides(deltas);
    const double mJ = frame.kineticEnergy * 1000.0;
    energy_->append(frame.time, mJ);
    energyX_->setRange(0.0, std::max(1.0, frame.time));
    energyY_->setRange(0.0, std::max(energyY_->max(), mJ * 1.1 + 1e-6));
    simTime_->setText(tr("t = %1 s · kinetic energy %2 mJ%3%4")
                          .arg(frame.time, 0, 'f', 2)
                          .arg(mJ, 0, 'g', 3)
                          .arg(frame.contacts.empty() ? QString() : tr(" · %n contact(s)", nullptr, int(frame.contacts.size())))
                          .arg(frame.diverged ? tr(" · DIVERGED") : QString()));
}

QString PhysicsDock::verdictText() const { return verdictLabel_->text(); }
int PhysicsDock::energySamples() const { return energy_->count(); }

void PhysicsDock::showVerdict(const physics::DocumentVerdict& verdict, bool simulated) {
    verdict_ = verdict;
    hasVerdict_ = true;
    if (!verdict.valid) {
        verdictLabel_->setText(tr("Cannot check: %1").arg(verdict.reasons.join(QStringLiteral("; "))));
        verdictLabel_->setStyleSheet(QStringLiteral("color: #a05000;"));
    } else if (verdict.stable) {
        // Say how it holds: from hooks, on the ground, or both.
        const bool stands = !verdict.standing.isEmpty(), hangs = !verdict.hooks.empty();
        const QString how = stands && hangs ? tr("Stable — it holds as drawn")
                            : stands        ? tr("Stable — it stands as drawn")
                                            : tr("Stable — it hangs as drawn");
        verdictLabel_->setText(simulated ? tr("Stable (simulated)") : how);
        verdictLabel_->setStyleSheet(QStringLiteral("color: #1d7a2e;"));
    } else {
        verdictLabel_->setText(tr("Unstable: %1").arg(verdict.reasons.join(QStringLiteral("; "))));
        verdictLabel_->setStyleSheet(QStringLiteral("color: #b3261e;"));
    }
    QStringList lines;
    const physics::StaticAnalysis& statics = verdict.statics;
    if (statics.prestressed)
        lines << (verdict.canHangAsDesigned ? tr("Prestressed; it would also hang as drawn without the prestress")
                                            : tr("Prestressed: the pretension holds it as drawn (slack strings alone could not)"));
    else
        lines << tr("Can hang as drawn: %1").arg(verdict.canHangAsDesigned ? tr("yes") : tr("no"));
    if (statics.selfStressStates > 0)
        lines << tr("%n self-stress state(s)%1 · smallest singular value %2", nullptr, statics.selfStressStates)
                     .arg(statics.tensegrityPrestressEvaluated
                              ? (statics.tensegrityPrestress ? tr(", one with every string in tension (a tensegrity)")
                                                             : tr(", none with every string in tension"))
                              : QString())
                     .arg(statics.smallestSingularValue, 0, 'g', 2);
    for (const QString& line : verdict.standing)
        lines << line;
    lines << tr("Largest sag %1 mm, turn %2°").arg(verdict.maxDisplacementMm, 0, 'f', 1).arg(verdict.maxRotationDeg, 0, 'f', 1);
    lines << tr("Peak string tension %1 N · %2 of %3 strings slack")
                 .arg(verdict.peakTensionN, 0, 'f', 2)
                 .arg(verdict.slackStrings)
                 .arg(verdict.stringCount);
    for (const physics::StringingReport& s : verdict.stringings)
        if (s.utilisation >= 0.5)
            lines << tr("“%1”: peak %2 N = %3 % of the breaking load").arg(s.name).arg(s.peakTensionN, 0, 'f', 1).arg(100 * s.utilisation, 0, 'f', 0);
    if (!verdict.contacts.empty())
        lines << tr("%n hoop contact(s)", nullptr, int(verdict.contacts.size()));
    if (simulated)
        lines << (verdict.diverged ? tr("The simulation diverged")
                                   : verdict.settled ? tr("Settled after %1 s").arg(verdict.timeToSettle, 0, 'f', 2)
                                                     : tr("Did not settle within %1 s").arg(verdict.simulatedSeconds, 0, 'f', 1));
    else
        lines << tr("Static analysis took %1 ms").arg(verdict.staticMilliseconds, 0, 'f', 1);
    for (const QString& w : verdict.warnings)
        lines << QStringLiteral("⚠ ") + w;
    figures_->setText(lines.join(QLatin1Char('\n')));

    hoops_->clear();
    for (const physics::HoopReport& h : verdict.hoops) {
        auto* item = new QTreeWidgetItem(hoops_);
        item->setText(0, h.name);
        item->setText(1, QString::number(h.displacementMm, 'f', 2));
        item->setText(2, QString::number(h.rotationDeg, 'f', 2));
        item->setText(3, QString::number(h.residualN, 'f', 3));
        if (!h.hangsAsDesigned && !h.heldByPrestress)
            item->setForeground(0, QColor(0xb3, 0x26, 0x1e));
        if (h.heldByPrestress)
            item->setToolTip(0, tr("Held as drawn by the strings' prestress"));
        if (!h.connectedToWorld)
            item->setToolTip(0, tr("Not connected to any hook"));
    }
    updateHistogram(verdict);
    if (colourByTension_->isChecked())
        for (const physics::StringingReport& s : verdict.stringings)
            layout_.setStringTensions(s.id, s.tensionsN);
}

void PhysicsDock::updateHistogram(const physics::DocumentVerdict& verdict) {
    std::vector<int> bins(kHistogramBins, 0);
    for (const physics::StringingReport& s : verdict.stringings) {
        const double breaking = std::max(1e-9, s.breakingLoadN);
        for (double t : s.tensionsN)
            ++bins[size_t(std::clamp(int(t / breaking * kHistogramBins), 0, kHistogramBins - 1))];
    }
    int top = 1;
    for (int i = 0; i < kHistogramBins; ++i) {
        histogram_->replace(i, bins[size_t(i)]);
        top = std::max(top, bins[size_t(i)]);
    }
    histogramY_->setRange(0, top);
}

void PhysicsDock::updateButtons() {
    using State = physics::PhysicsRunner::SimulationState;
    const State state = runner_.simulationState();
    const bool active = state == State::Running || state == State::Paused;
    simulate_->setText(state == State::Idle ? tr("Simulate") : tr("Restart"));
    pause_->setEnabled(active);
    pause_->setText(state == State::Paused ? tr("Resume") : tr("Pause"));
    step_->setEnabled(active || state == State::Finished);
    reset_->setEnabled(state != State::Idle);
    cancel_->setEnabled(state != State::Idle);
}

} // namespace app
