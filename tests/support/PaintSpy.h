// PaintSpy: counts the paint events a widget receives and remembers their regions (tests of what
// a repaint covers, e.g. that a moving cursor repaints only its rectangles).
#pragma once

#include <QEvent>
#include <QObject>
#include <QPaintEvent>
#include <QRegion>
#include <QWidget>

namespace testbuild {

class PaintSpy : public QObject {
public:
    explicit PaintSpy(QWidget* watched) { watched->installEventFilter(this); }
    int paints = 0;
    QRegion region;

protected:
    bool eventFilter(QObject*, QEvent* event) override {
        if (event->type() == QEvent::Paint) {
            ++paints;
            region |= static_cast<QPaintEvent*>(event)->region();
        }
        return false;
    }
};

} // namespace testbuild
