// The physics panel (see PhysicsDock.h).
#include "PhysicsDock.h"

#include "SelfStressPlot.h"

#include "app/EditorSession.h"
#include "model/Document.h"
#include "views/Selection.h"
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
#include <QTextDocument>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QValueAxis>

namespace app {

namespace {
constexpr int kHistogramBins = 10; // utilisation t / breaking load in tenths; the last: >= 0.9

/// Text that wraps at the panel's width instead of widening the page: the label may shrink.
QLabel* wrapping(QLabel* label) {
    label->setWordWrap(true);
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    label->setMinimumWidth(1);
    return label;
}
} // namespace

PhysicsDock::PhysicsDock(EditorSession& session, views::ViewLayout& layout, QWidget* parent)
    : QDockWidget(tr("Physics"), parent), session_(session), document_(session.document()),
      layout_(layout) {
    // The panel top to bottom: the verdict, the simulation controls, the problems, the parts table,
    // the details, the options, the charts; then what it observes and what its buttons do.
    setObjectName(QStringLiteral("PhysicsDock"));
    // The headline and Simulate come first: on a 1024×768 screen both are visible without
    // scrolling.
    auto* page = new QWidget(this);
    auto* column = new QVBoxLayout(page);
    buildVerdict(page, column);
    buildControls(page, column);
    column->addWidget(problems_);
    buildPartsTable(page, column);
    buildDetails(page, column);
    buildOptions(page, column);
    column->addWidget(buildCharts(page), 1);
    // In a scroll area that scrolls only up and down: a short window keeps the panel usable, and
    // nothing hides behind a horizontal scroll bar.
    scroll_ = new QScrollArea(this);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll_->setWidget(page);
    setWidget(scroll_);

    followSession();
    wireControls();
    updateButtons();
    if (session_.hasVerdict())
        showVerdict();
}

void PhysicsDock::buildVerdict(QWidget* page, QVBoxLayout* column) {
    verdictLabel_ = wrapping(new QLabel(tr("Checking…"), page));
    verdictLabel_->setObjectName(QStringLiteral("PhysicsVerdict"));
    QFont big = verdictLabel_->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    verdictLabel_->setFont(big);
    column->addWidget(verdictLabel_);
    problems_ = wrapping(new QLabel(page));
    problems_->setObjectName(QStringLiteral("PhysicsProblems"));
    problems_->setTextFormat(Qt::RichText);
    problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
}

void PhysicsDock::buildPartsTable(QWidget* page, QVBoxLayout* column) {
    parts_ = new QTreeWidget(page);
    parts_->setObjectName(QStringLiteral("PhysicsHoops"));
    parts_->setHeaderLabels(
        {tr("Part"), tr("Status"), tr("Sag (mm)"), tr("Turn (°)"), tr("Unbalanced (N)")});
    parts_->setRootIsDecorated(false);
    parts_->setMinimumHeight(90);
    parts_->setMaximumHeight(180);
    parts_->setToolTip(
        tr("Parts sorted by how far each is from holding; click one to select and frame it"));
    parts_->header()->setStretchLastSection(false);
    parts_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < 5; ++c)
        parts_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    connect(parts_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        partActivated(item->data(0, Qt::UserRole).toULongLong());
    });
    connect(parts_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
        partActivated(item->data(0, Qt::UserRole).toULongLong());
    });
    column->addWidget(parts_);
}

void PhysicsDock::buildDetails(QWidget* page, QVBoxLayout* column) {
    detailsButton_ = new QToolButton(page);
    detailsButton_->setObjectName(QStringLiteral("PhysicsDetailsButton"));
    detailsButton_->setText(tr("Details"));
    detailsButton_->setCheckable(true);
    detailsButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    detailsButton_->setArrowType(Qt::RightArrow);
    detailsButton_->setToolTip(
        tr("Every figure and reason behind the verdict (as `stringsculpt-cli check` prints them)"));
    column->addWidget(detailsButton_);
    figures_ = wrapping(new QLabel(page));
    figures_->setObjectName(QStringLiteral("PhysicsDetails"));
    figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    figures_->hide();
    column->addWidget(figures_);
    connect(detailsButton_, &QToolButton::toggled, this, [this](bool on) {
        figures_->setVisible(on);
        detailsButton_->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
}

void PhysicsDock::buildOptions(QWidget* page, QVBoxLayout* column) {
    auto* options = new QVBoxLayout;
    live_ = new QCheckBox(tr("Check while editing"), page);
    live_->setChecked(session_.liveCheck());
    live_->setToolTip(
        tr("Re-run the static equilibrium analysis in the background after every edit"));
    colourByTension_ = new QCheckBox(tr("Colour strings by tension"), page);
    colourByTension_->setChecked(true);
    colourByTension_->setToolTip(
        tr("Blue: no load · yellow: half the breaking load · red: at or over it · grey: slack"));
    options->addWidget(live_);
    options->addWidget(colourByTension_);
    column->addLayout(options);
}

void PhysicsDock::buildControls(QWidget* page, QVBoxLayout* column) {
    auto* controls = new QGridLayout;
    simulate_ = new QPushButton(tr("Simulate"), page);
    simulate_->setObjectName(QStringLiteral("PhysicsSimulate"));
    simulate_->setToolTip(tr("Hang the sculpture in a Bullet simulation and watch it settle"));
    pause_ = new QPushButton(tr("Pause"), page);
    pause_->setObjectName(QStringLiteral("PhysicsPause"));
    step_ = new QPushButton(tr("Step"), page);
    step_->setObjectName(QStringLiteral("PhysicsStep"));
    reset_ = new QPushButton(tr("Reset"), page);
    reset_->setObjectName(QStringLiteral("PhysicsReset"));
    reset_->setToolTip(tr("Back to the designed pose"));
    cancel_ = new QPushButton(tr("Stop"), page);
    cancel_->setObjectName(QStringLiteral("PhysicsStop"));
    int slot = 0;
    for (QPushButton* b : {simulate_, pause_, step_, reset_, cancel_}) {
        b->setMinimumWidth(40);
        b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        controls->addWidget(b, slot / 3, slot % 3);
        ++slot;
    }
    column->addLayout(controls);
    simTime_ = wrapping(new QLabel(page));
    simTime_->setObjectName(QStringLiteral("PhysicsSimTime"));
    column->addWidget(simTime_);
}

QWidget* PhysicsDock::buildCharts(QWidget* page) {
    auto* splitter = new QSplitter(Qt::Vertical, page);
    // Charts in a narrow panel: small label fonts and few ticks keep the axis labels whole.
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    energyChart_ = new QChart;
    energyChart_->setTitle(tr("Kinetic energy"));
    energyChart_->legend()->hide();
    energyChart_->setMargins(QMargins(2, 2, 2, 2));
    energy_ = new QLineSeries(energyChart_);
    energyChart_->addSeries(energy_);
    energyX_ = new QValueAxis(energyChart_);
    energyX_->setTitleText(tr("s"));
    energyY_ = new QValueAxis(energyChart_);
    energyY_->setTitleText(tr("mJ"));
    for (QValueAxis* axis : {energyX_, energyY_}) {
        axis->setLabelsFont(small);
        axis->setTitleFont(small);
        axis->setTickCount(3);
        axis->setLabelFormat(QStringLiteral("%.3g"));
    }
    energyChart_->addAxis(energyX_, Qt::AlignBottom);
    energyChart_->addAxis(energyY_, Qt::AlignLeft);
    energy_->attachAxis(energyX_);
    energy_->attachAxis(energyY_);
    auto* energyView = new QChartView(energyChart_, splitter);
    energyView->setRenderHint(QPainter::Antialiasing);
    energyView->setMinimumHeight(170);

    auto* histogramChart = new QChart;
    histogramChart->setTitle(tr("Strings by tension / breaking load"));
    histogramChart->setToolTip(
        tr("How many strings carry each tenth of their breaking load; 9 is 90 % or more"));
    histogramChart->legend()->hide();
    histogramChart->setMargins(QMargins(2, 2, 2, 2));
    histogram_ = new QBarSet(tr("strings"));
    for (int i = 0; i < kHistogramBins; ++i)
        *histogram_ << 0;
    auto* bars = new QBarSeries(histogramChart);
    bars->append(histogram_);
    histogramChart->addSeries(bars);
    auto* categories = new QBarCategoryAxis(histogramChart);
    for (int i = 0; i < kHistogramBins; ++i)
        categories->append(QString::number(i)); // one character each: they fit a narrow panel
    categories->setLabelsFont(small);
    categories->setTitleText(tr("tenths of the breaking load"));
    categories->setTitleFont(small);
    histogramY_ = new QValueAxis(histogramChart);
    histogramY_->setLabelsFont(small);
    histogramY_->setLabelFormat(QStringLiteral("%d"));
    histogramY_->setTickCount(3);
    histogramChart->addAxis(categories, Qt::AlignBottom);
    histogramChart->addAxis(histogramY_, Qt::AlignLeft);
    bars->attachAxis(categories);
    bars->attachAxis(histogramY_);
    auto* histogramView = new QChartView(histogramChart, splitter);
    histogramView->setMinimumHeight(170);
    selfStress_ = new SelfStressPlot(document_, &session_.selection(), splitter);
    // The plots take the panel's width, whatever it is (they would otherwise widen the page).
    splitter->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
    splitter->setMinimumWidth(120);
    return splitter;
}

void PhysicsDock::followSession() {
    connect(&session_, &EditorSession::verdictChanged, this, &PhysicsDock::showVerdict);
    connect(&session_, &EditorSession::simulationStarted, this, [this] {
        energy_->clear();
        verdictLabel_->setText(tr("Simulating…"));
        verdictLabel_->setStyleSheet(QString());
    });
    // The parts table follows the document at once: an erased part leaves it before the next check.
    connect(&document_, &model::Document::hoopRemoved, this, [this](model::HoopId id) {
        for (int i = parts_->topLevelItemCount() - 1; i >= 0; --i)
            if (parts_->topLevelItem(i)->data(0, Qt::UserRole).toULongLong() == id.value)
                delete parts_->takeTopLevelItem(i);
    });
    connect(&document_, &model::Document::hoopAppearanceChanged, this, [this](model::HoopId id) {
        const model::Hoop* hoop = document_.hoop(id);
        for (int i = 0; hoop && i < parts_->topLevelItemCount(); ++i)
            if (parts_->topLevelItem(i)->data(0, Qt::UserRole).toULongLong() == id.value &&
                !hoop->name.isEmpty())
                parts_->topLevelItem(i)->setText(0, hoop->name);
    });
    // Another document (open, revert, new): nothing of the previous one's verdict stays.
    connect(&session_, &EditorSession::verdictCleared, this, [this] {
        stopAnimation();
        parts_->clear();
        verdictLabel_->setText(tr("Checking…"));
        verdictLabel_->setStyleSheet(QString());
        problems_->clear();
        problems_->hide();
        figures_->clear();
        energy_->clear();
        updateHistogram(physics::DocumentVerdict());
        layout_.clearStringTensions();
        updateButtons();
    });
    physics::PhysicsRunner& runner = session_.physics();
    connect(&runner, &physics::PhysicsRunner::simulationFrame, this, &PhysicsDock::showFrame);
    connect(&runner, &physics::PhysicsRunner::simulationStateChanged, this,
            &PhysicsDock::updateButtons);
    connect(&runner, &physics::PhysicsRunner::simulationCancelled, this,
            [this] { stopAnimation(); });
}

void PhysicsDock::wireControls() {
    connect(live_, &QCheckBox::toggled, this, [this](bool on) { session_.setLiveCheck(on); });
    connect(colourByTension_, &QCheckBox::toggled, this, [this](bool on) {
        if (!on)
            layout_.clearStringTensions();
        else if (session_.hasVerdict())
            showVerdict();
    });
    connect(simulate_, &QPushButton::clicked, this, &PhysicsDock::startSimulation);
    connect(pause_, &QPushButton::clicked, this, [this] {
        physics::PhysicsRunner& r = session_.physics();
        if (r.simulationState() == physics::PhysicsRunner::SimulationState::Paused)
            r.resume();
        else
            r.pause();
    });
    connect(step_, &QPushButton::clicked, this, [this] { session_.physics().step(); });
    connect(reset_, &QPushButton::clicked, this, [this] {
        session_.physics().reset();
        energy_->clear();
    });
    connect(cancel_, &QPushButton::clicked, this, [this] { session_.physics().cancel(); });
}

PhysicsDock::~PhysicsDock() = default;

physics::PhysicsRunner& PhysicsDock::runner() {
    return session_.physics();
}
const physics::DocumentVerdict& PhysicsDock::verdict() const {
    return session_.verdict();
}
bool PhysicsDock::hasVerdict() const {
    return session_.hasVerdict();
}

void PhysicsDock::setLiveCheck(bool on) {
    live_->setChecked(on);
    session_.setLiveCheck(on);
}

void PhysicsDock::startSimulation() {
    session_.startSimulation();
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
                          .arg(frame.contacts.empty()
                                   ? QString()
                                   : tr(" · %n contact(s)", nullptr, int(frame.contacts.size())))
                          .arg(frame.diverged ? tr(" · DIVERGED") : QString()));
}

QString PhysicsDock::verdictText() const {
    return verdictLabel_->text();
}
QString PhysicsDock::problemsText() const {
    QTextDocument doc;
    doc.setHtml(problems_->text());
    return doc.toPlainText();
}
QString PhysicsDock::detailsText() const {
    return figures_->text();
}
QString PhysicsDock::simulationTimeText() const {
    return simTime_->text();
}
int PhysicsDock::energySamples() const {
    return energy_->count();
}

void PhysicsDock::showVerdict() {
    const physics::DocumentVerdict& verdict = session_.verdict();
    const physics::Diagnosis& diagnosis = session_.diagnosis();
    const bool simulated = verdict.simulated;
    // The headline: the diagnosis' one line, or the state when the diagnosis is not of this
    // verdict.
    QString headline = diagnosis.headline;
    if (headline.isEmpty())
        headline = verdict.stable ? tr("Stable") : tr("Unstable");
    if (simulated && !diagnosis.empty)
        headline += tr(" (simulated)");
    verdictLabel_->setText(headline);
    verdictLabel_->setStyleSheet(diagnosis.empty  ? QString()
                                 : !verdict.valid ? QStringLiteral("color: #a05000;")
                                 : verdict.stable ? QStringLiteral("color: #1d7a2e;")
                                                  : QStringLiteral("color: #b3261e;"));
    // The three most important problems, each with its cause and a fix.
    QStringList items;
    int shown = 0;
    for (const physics::Problem& p : diagnosis.problems) {
        if (shown == 3)
            break;
        ++shown;
        QString item = QStringLiteral("<p style='margin:0 0 6px 0'><b>%1.</b> %2")
                           .arg(shown)
                           .arg(p.text.toHtmlEscaped());
        if (!p.suggestion.isEmpty())
            item +=
                QStringLiteral("<br/><i>%1</i> %2").arg(tr("Fix:"), p.suggestion.toHtmlEscaped());
        items << item + QStringLiteral("</p>");
    }
    if (int(diagnosis.problems.size()) > shown)
        items << QStringLiteral("<p style='margin:0'>%1</p>")
                     .arg(tr("… and %n more (Details)", nullptr,
                             int(diagnosis.problems.size()) - shown)
                              .toHtmlEscaped());
    problems_->setText(items.join(QString()));
    problems_->setVisible(!items.isEmpty());

    // Details: every figure and reason.
    QStringList lines;
    const physics::StaticAnalysis& statics = verdict.statics;
    for (const QString& r : verdict.reasons)
        lines << QStringLiteral("• ") + r;
    if (statics.prestressed)
        lines << (verdict.canHangAsDesigned
                      ? tr("Prestressed; it would also hang as drawn without the prestress")
                      : tr("Prestressed: the pretension holds it as drawn (slack strings alone "
                           "could not)"));
    else if (!diagnosis.empty)
        lines << tr("Can hang as drawn: %1").arg(verdict.canHangAsDesigned ? tr("yes") : tr("no"));
    if (statics.selfStressStates > 0)
        lines << tr("%n self-stress state(s)%1 · smallest singular value %2", nullptr,
                    statics.selfStressStates)
                     .arg(statics.tensegrityPrestressEvaluated
                              ? (statics.tensegrityPrestress
                                     ? tr(", one with every string in tension (a tensegrity)")
                                     : tr(", none with every string in tension"))
                              : QString())
                     .arg(statics.smallestSingularValue, 0, 'g', 2);
    for (const QString& line : verdict.standing)
        lines << line;
    // No figure from a solve that did not converge is shown as a result.
    if (diagnosis.elasticFiguresValid || simulated)
        lines << tr("Largest sag %1 mm, turn %2°")
                     .arg(verdict.maxDisplacementMm, 0, 'f', 1)
                     .arg(verdict.maxRotationDeg, 0, 'f', 1);
    else if (statics.elastic.solved && !statics.elastic.converged)
        lines << tr(
            "The elastic solve did not converge in %n iteration(s): no sag or tension figures",
            nullptr, statics.elastic.iterations);
    if (diagnosis.elasticFiguresValid || simulated || !statics.elastic.solved)
        lines << tr("Peak string tension %1 N · %2 of %3 strings slack")
                     .arg(verdict.peakTensionN, 0, 'f', 2)
                     .arg(verdict.slackStrings)
                     .arg(verdict.stringCount);
    for (const physics::StringingReport& s : verdict.stringings)
        if (s.utilisation >= 0.5)
            lines << tr("“%1”: peak %2 N = %3 % of the breaking load")
                         .arg(s.name)
                         .arg(s.peakTensionN, 0, 'f', 1)
                         .arg(100 * s.utilisation, 0, 'f', 0);
    if (!verdict.contacts.empty())
        lines << tr("%n hoop contact(s)", nullptr, int(verdict.contacts.size()));
    if (simulated)
        lines << (verdict.diverged ? tr("The simulation diverged")
                  : verdict.settled
                      ? tr("Settled after %1 s").arg(verdict.timeToSettle, 0, 'f', 2)
                      : tr("Did not settle within %1 s").arg(verdict.simulatedSeconds, 0, 'f', 1));
    else if (!diagnosis.empty)
        lines << tr("Static analysis took %1 ms").arg(verdict.staticMilliseconds, 0, 'f', 1);
    for (const QString& w : verdict.warnings)
        lines << QStringLiteral("⚠ ") + w;
    figures_->setText(lines.join(QLatin1Char('\n')));

    showParts();
    updateHistogram(verdict);
    if (colourByTension_->isChecked())
        for (const physics::StringingReport& s : verdict.stringings)
            layout_.setStringTensions(s.id, s.tensionsN);
}

void PhysicsDock::showParts() {
    const physics::Diagnosis& diagnosis = session_.diagnosis();
    parts_->clear();
    auto figure = [](const std::optional<double>& v, int decimals) {
        return v ? QString::number(*v, 'f', decimals) : QStringLiteral("–");
    };
    for (const physics::PartDistance& p : diagnosis.partsByDistance) {
        if (!document_.hoop(p.id))
            continue; // erased since the check
        auto* item = new QTreeWidgetItem(parts_);
        item->setText(0, p.name);
        item->setData(0, Qt::UserRole, QVariant::fromValue<qulonglong>(p.id.value));
        item->setText(1, p.status);
        item->setText(2, figure(p.displacementMm, 2));
        item->setText(3, figure(p.rotationDeg, 2));
        item->setText(4, QString::number(p.residualN, 'f', 3));
        if (!p.holds)
            for (int c = 0; c < 2; ++c)
                item->setForeground(c, QColor(0xb3, 0x26, 0x1e));
        item->setToolTip(0, p.holds ? tr("Holds as drawn")
                                    : tr("%1: %2 % of its weight unbalanced")
                                          .arg(p.status)
                                          .arg(100.0 * p.residualFraction, 0, 'f', 1));
    }
}

void PhysicsDock::partActivated(quint64 hoopId) {
    const model::HoopId id(hoopId);
    const model::Hoop* hoop = document_.hoop(id);
    if (!hoop)
        return;
    session_.selection().select(views::SelectionItem::hoop(id));
    // Frame it: the box of its surface, in every view.
    const sweep::TriangleMesh& mesh = document_.solid(id).mesh();
    const Eigen::Isometry3d t = document_.hoopTransform(id);
    Eigen::AlignedBox3d box;
    for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3)
        box.extend(
            t * Eigen::Vector3d(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]));
    layout_.frameBox(box);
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
    const State state = session_.physics().simulationState();
    const bool active = state == State::Running || state == State::Paused;
    simulate_->setText(state == State::Idle ? tr("Simulate") : tr("Restart"));
    pause_->setEnabled(active);
    pause_->setText(state == State::Paused ? tr("Resume") : tr("Pause"));
    step_->setEnabled(active || state == State::Finished);
    reset_->setEnabled(state != State::Idle);
    cancel_->setEnabled(state != State::Idle);
}

} // namespace app
