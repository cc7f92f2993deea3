// SelfStressPlot: see SelfStressPlot.h. The numbers come from physics/SelfStressSweep.h.
#include "SelfStressPlot.h"

#include "physics/SelfStressSweep.h"
#include "views/Selection.h"

#include <model/Document.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <QValueAxis>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace app {

namespace {
constexpr int kSamples = 91;
constexpr double kFloor = 1e-12; // log axis: exact zeros are drawn here
} // namespace

SelfStressPlot::SelfStressPlot(model::Document& document, const views::SelectionModel* selection,
                               QWidget* parent)
    : QWidget(parent), document_(document), selection_(selection) {
    setObjectName(QStringLiteral("SelfStressPlot"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    parameter_ = new QComboBox(this);
    parameter_->setObjectName(QStringLiteral("SelfStressParameter"));
    parameter_->addItem(tr("Prism twist"));
    parameter_->addItem(tr("Selected part: turn about Z"));
    parameter_->addItem(tr("Selected part: turn about X"));
    parameter_->addItem(tr("Selected part: turn about Y"));
    parameter_->addItem(tr("Selected part: move along X"));
    parameter_->addItem(tr("Selected part: move along Y"));
    parameter_->addItem(tr("Selected part: move along Z"));
    parameter_->setToolTip(tr("What to vary: the twist of a Kenner prism (a demonstration), or the "
                              "selected part's pose"));
    struts_ = new QSpinBox(this);
    struts_->setRange(3, 12);
    struts_->setValue(3);
    struts_->setSuffix(tr(" struts"));
    struts_->setToolTip(
        tr("The prism's number of struts: its self-stress appears at a twist of 90° + 180°/n"));
    plotButton_ = new QPushButton(tr("Plot"), this);
    plotButton_->setObjectName(QStringLiteral("SelfStressPlotButton"));
    plotButton_->setToolTip(tr("Compute the smallest singular value along the parameter"));
    parameter_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    parameter_->setMinimumWidth(80);
    grid->addWidget(parameter_, 0, 0, 1, 2);
    grid->addWidget(struts_, 1, 0);
    grid->addWidget(plotButton_, 1, 1);
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    note_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    grid->addWidget(note_, 2, 0, 1, 2);

    chart_ = new QChart;
    chart_->setTitle(tr("How near a self-stress"));
    chart_->legend()->hide();
    series_ = new QLineSeries(chart_);
    tolerance_ = new QLineSeries(chart_);
    QPen dashed(Qt::red);
    dashed.setStyle(Qt::DashLine);
    tolerance_->setPen(dashed);
    chart_->addSeries(series_);
    chart_->addSeries(tolerance_);
    x_ = new QValueAxis(chart_);
    x_->setTitleText(tr("twist (°)"));
    x_->setLabelFormat(QStringLiteral("%.0f"));
    // log10 on a plain axis: short labels ("-6") that stay readable in a narrow panel.
    y_ = new QValueAxis(chart_);
    y_->setTitleText(tr("log₁₀ ratio"));
    y_->setLabelFormat(QStringLiteral("%.0f"));
    // Until the first plot: the prism's twist range and twelve decades, with whole-number ticks.
    x_->setRange(110.0, 190.0);
    x_->setTickCount(5);
    y_->setRange(-12.0, 0.0);
    y_->setTickCount(5);
    chart_->addAxis(x_, Qt::AlignBottom);
    chart_->addAxis(y_, Qt::AlignLeft);
    for (QLineSeries* s : {series_, tolerance_}) {
        s->attachAxis(x_);
        s->attachAxis(y_);
    }
    auto* view = new QChartView(chart_, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(200);
    grid->addWidget(view, 3, 0, 1, 2);

    connect(plotButton_, &QPushButton::clicked, this, &SelfStressPlot::plot);
    connect(parameter_, &QComboBox::currentIndexChanged, this,
            [this](int index) { struts_->setEnabled(index == 0); });
}

void SelfStressPlot::setParameter(int index) {
    parameter_->setCurrentIndex(index);
}
void SelfStressPlot::setStruts(int struts) {
    struts_->setValue(struts);
}

void SelfStressPlot::plot() {
    const int which = parameter_->currentIndex();
    physics::SelfStressSweep sweep;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    if (which == 0) {
        const int n = struts_->value();
        const double at = 90.0 + 180.0 / n;
        sweep = physics::sweepPrismTwist(n, at - 40.0, std::min(at + 40.0, 179.0), kSamples);
        x_->setTitleText(tr("twist (°)"));
        note_->setText(tr("A prism of %1 struts has a self-stress only at a twist of %2°, where "
                          "the curve dips "
                          "below the red line.")
                           .arg(n)
                           .arg(at, 0, 'f', 1));
    } else {
        const model::HoopId part = selection_ ? selection_->currentHoop() : model::HoopId();
        const bool turn = which <= 3;
        const physics::PoseParameter parameter =
            std::array{
                physics::PoseParameter::TurnZ, physics::PoseParameter::TurnX,
                physics::PoseParameter::TurnY, physics::PoseParameter::MoveX,
                physics::PoseParameter::MoveY, physics::PoseParameter::MoveZ}[static_cast<size_t>(
                which - 1)];
        if (document_.hoop(part))
            sweep = physics::sweepPartPose(document_, part, parameter, turn ? -30.0 : -30.0, 30.0,
                                           kSamples);
        x_->setTitleText(turn ? tr("turn from where it is (°)") : tr("move from where it is (mm)"));
        if (!document_.hoop(part))
            note_->setText(tr("Select a part (a hoop or strut) first."));
        else if (sweep.points.empty())
            note_->setText(tr("The selected part is joined to no other part by strings."));
        else
            note_->setText(tr(
                "Where the curve dips below the red line the part's group has one more self-stress "
                "(or mechanism)."));
    }
    QApplication::restoreOverrideCursor();
    QList<QPointF> points;
    double low = 0.0;
    for (const physics::SweepPoint& p : sweep.points) {
        const double v = std::log10(std::max(p.smallestSingularValue, kFloor));
        points << QPointF(p.parameter, v);
        low = std::min(low, v);
    }
    series_->replace(points);
    if (!points.isEmpty()) {
        x_->setRange(points.front().x(), points.back().x());
        const double tol = std::log10(std::max(sweep.tolerance, kFloor));
        tolerance_->replace({QPointF(points.front().x(), tol), QPointF(points.back().x(), tol)});
        const double bottom = std::floor(std::min(low, tol)) - 1.0;
        y_->setRange(bottom, 0.0);
        // Whole decades only: as many ticks as divide the range evenly, 2 to 7.
        int ticks = 2;
        for (int t = 7; t > 2; --t)
            if (int(-bottom) % (t - 1) == 0) {
                ticks = t;
                break;
            }
        y_->setTickCount(ticks);
    } else {
        tolerance_->clear();
    }
}

QList<QPointF> SelfStressPlot::curve() const {
    return series_->points();
}

double SelfStressPlot::minimumAt() const {
    const QList<QPointF> points = series_->points();
    if (points.isEmpty())
        return std::numeric_limits<double>::quiet_NaN();
    return std::min_element(points.begin(), points.end(),
                            [](const QPointF& a, const QPointF& b) { return a.y() < b.y(); })
        ->x();
}

} // namespace app
