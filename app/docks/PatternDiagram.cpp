// The pattern preview and drawing surface (see PatternDiagram.h).
#include "PatternDiagram.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace app {

namespace {
constexpr double kMargin = 16.0;
constexpr double kRowInset = 24.0;
constexpr double kHitRadius = 9.0; // px around a hole that still picks it
} // namespace

PatternDiagram::PatternDiagram(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
    setObjectName(QStringLiteral("PatternDiagram"));
    setMouseTracking(true);
}

void PatternDiagram::setPairs(int fromCount, int toCount, std::vector<std::pair<int, int>> pairs,
                              const QColor& colour) {
    if (fromCount != fromCount_ || toCount != toCount_)
        pending_ = hover_ = pressed_ = runStart_ = runEnd_ = {-1, -1};
    fromCount_ = fromCount;
    toCount_ = toCount;
    pairs_ = std::move(pairs);
    colour_ = colour;
    update();
}

void PatternDiagram::setDrawable(bool drawable) {
    if (drawable_ == drawable)
        return;
    drawable_ = drawable;
    pending_ = hover_ = pressed_ = runStart_ = runEnd_ = {-1, -1};
    setCursor(drawable ? Qt::CrossCursor : Qt::ArrowCursor);
    setToolTip(drawable ? tr("Click a hole in each row to add or remove a string; press on a hole "
                             "and drag along the other row to add a run of strings")
                        : QString());
    update();
}

double PatternDiagram::rowY(int row) const {
    return row == 0 ? kRowInset : height() - kRowInset;
}

QPointF PatternDiagram::holeCentre(int row, int index) const {
    const int n = count(row);
    const double x = n <= 1 ? width() / 2.0 : kMargin + (width() - 2 * kMargin) * index / (n - 1.0);
    return {x, rowY(row)};
}

std::pair<int, int> PatternDiagram::holeAt(const QPointF& point) const {
    for (int row = 0; row < 2; ++row) {
        const int n = count(row);
        if (n <= 0 || std::abs(point.y() - rowY(row)) > kHitRadius)
            continue;
        int index = 0;
        if (n > 1) {
            const double step = (width() - 2 * kMargin) / (n - 1.0);
            index = int(std::lround((point.x() - kMargin) / step));
            index = std::clamp(index, 0, n - 1);
        }
        const double slack = std::max(kHitRadius, 0.5 * (width() - 2 * kMargin) / std::max(1, n));
        if (std::abs(holeCentre(row, index).x() - point.x()) <= slack)
            return {row, index};
    }
    return {-1, -1};
}

std::vector<std::pair<int, int>> PatternDiagram::runTo(std::pair<int, int> end) const {
    std::vector<std::pair<int, int>> run;
    if (pressed_.first < 0 || runStart_.first < 0 || end.first != runStart_.first)
        return run;
    const int steps = std::abs(end.second - runStart_.second);
    const int sign = end.second >= runStart_.second ? 1 : -1;
    const int pressedRow = pressed_.first;
    for (int t = 0; t <= steps; ++t) {
        const int own = pressed_.second + sign * t;
        const int other = runStart_.second + sign * t;
        if (own < 0 || own >= count(pressedRow) || other < 0 || other >= count(1 - pressedRow))
            break;
        run.emplace_back(pressedRow == 0 ? own : other, pressedRow == 0 ? other : own);
    }
    return run;
}

void PatternDiagram::mousePressEvent(QMouseEvent* event) {
    if (!drawable_ || event->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(event);
    pressed_ = holeAt(event->position());
    runStart_ = runEnd_ = {-1, -1};
    update();
}

void PatternDiagram::mouseMoveEvent(QMouseEvent* event) {
    const std::pair<int, int> hole = drawable_ ? holeAt(event->position()) : std::pair{-1, -1};
    if (hole != hover_) {
        hover_ = hole;
        update();
    }
    if (!drawable_ || pressed_.first < 0 || !(event->buttons() & Qt::LeftButton))
        return;
    if (hole.first == 1 - pressed_.first) {
        if (runStart_.first < 0)
            runStart_ = hole;
        runEnd_ = hole;
        update();
    }
}

void PatternDiagram::mouseReleaseEvent(QMouseEvent* event) {
    if (!drawable_ || event->button() != Qt::LeftButton)
        return QWidget::mouseReleaseEvent(event);
    const std::pair<int, int> pressed = pressed_;
    const std::vector<std::pair<int, int>> run = runTo(runEnd_);
    pressed_ = runStart_ = runEnd_ = {-1, -1};
    update();
    if (run.size() >= 2) {
        pending_ = {-1, -1};
        emit runDrawn(run);
        return;
    }
    if (run.size() == 1) {
        pending_ = {-1, -1};
        emit pairToggled(run.front().first, run.front().second);
        return;
    }
    // A click: the first hole waits for a partner in the other row.
    const std::pair<int, int> released = holeAt(event->position());
    if (pressed.first < 0 || released != pressed) {
        pending_ = {-1, -1};
        return;
    }
    if (pending_.first >= 0 && pending_.first != pressed.first) {
        const int from = pending_.first == 0 ? pending_.second : pressed.second;
        const int to = pending_.first == 0 ? pressed.second : pending_.second;
        pending_ = {-1, -1};
        emit pairToggled(from, to);
        return;
    }
    pending_ = pending_ == pressed ? std::pair{-1, -1} : pressed;
}

void PatternDiagram::leaveEvent(QEvent* event) {
    hover_ = {-1, -1};
    update();
    QWidget::leaveEvent(event);
}

void PatternDiagram::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    if (fromCount_ <= 0 || toCount_ <= 0) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Select a stringing or one of its sectors to see its pattern"));
        return;
    }
    const double top = rowY(0);
    const double bottom = rowY(1);
    QColor line = colour_.lightness() > 200 ? QColor(90, 90, 110) : colour_;
    line.setAlpha(170);
    p.setPen(QPen(line, 1.2));
    for (const auto& [a, b] : pairs_)
        p.drawLine(holeCentre(0, a), holeCentre(1, b));
    // The run being dragged, dashed.
    if (runEnd_.first >= 0) {
        QPen pen(palette().color(QPalette::Highlight), 1.6, Qt::DashLine);
        p.setPen(pen);
        for (const auto& [a, b] : runTo(runEnd_))
            p.drawLine(holeCentre(0, a), holeCentre(1, b));
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(40, 40, 50));
    for (int row = 0; row < 2; ++row)
        for (int i = 0; i < count(row); ++i)
            p.drawEllipse(holeCentre(row, i), 2.5, 2.5);
    if (drawable_) {
        p.setBrush(Qt::NoBrush);
        for (const auto& [hole, width] :
             {std::pair{hover_, 1.2}, std::pair{pressed_, 2.0}, std::pair{pending_, 2.4}}) {
            if (hole.first < 0)
                continue;
            p.setPen(QPen(palette().color(QPalette::Highlight), width));
            p.drawEllipse(holeCentre(hole.first, hole.second), 5.5, 5.5);
        }
    }
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(0, 0, width(), top - 6), Qt::AlignCenter,
               tr("first sector: %1 holes").arg(fromCount_));
    p.drawText(QRectF(0, bottom + 6, width(), 18), Qt::AlignCenter,
               tr("second sector: %1 holes · %2 strings").arg(toCount_).arg(pairs_.size()));
}

} // namespace app
