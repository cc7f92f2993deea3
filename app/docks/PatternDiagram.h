// PatternDiagram: the pattern preview of the Pattern panel — the two sectors unrolled as two rows
// of holes (the first sector on top, the second below) with one line per string. For a drawn
// pattern it is also where the artist draws: click a hole of one row and a hole of the other to
// add or remove that string; press on a hole and drag along the other row to add a run of
// parallel strings. The diagram only reports what was drawn (pairToggled, runDrawn); the panel
// turns that into an undoable edit.
#pragma once

#include <QColor>
#include <QPointF>
#include <QWidget>

#include <utility>
#include <vector>

namespace app {

class PatternDiagram : public QWidget {
    Q_OBJECT
public:
    explicit PatternDiagram(QWidget* parent = nullptr);

    void setPairs(int fromCount, int toCount, std::vector<std::pair<int, int>> pairs,
                  const QColor& colour);
    /// Drawn patterns: clicks and drags draw strings. Otherwise the diagram only shows.
    void setDrawable(bool drawable);
    bool isDrawable() const { return drawable_; }
    int pairCount() const { return int(pairs_.size()); }
    const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }

    /// Row 0 is the first sector (top), row 1 the second (bottom).
    QPointF holeCentre(int row, int index) const;
    /// The hole under `point` as {row, index}, or {-1, -1}.
    std::pair<int, int> holeAt(const QPointF& point) const;
    /// The hole clicked first and waiting for its partner, {-1, -1} when none.
    std::pair<int, int> pendingHole() const { return pending_; }

    QSize sizeHint() const override { return {260, 150}; }

signals:
    /// A hole of each row was clicked: add the string, or remove it when it exists.
    void pairToggled(int from, int to);
    /// A run was dragged: add these strings (from, to), at least two.
    void runDrawn(const std::vector<std::pair<int, int>>& pairs);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    int count(int row) const { return row == 0 ? fromCount_ : toCount_; }
    double rowY(int row) const;
    /// The run from the pressed hole to `end` in the other row: pairs (from, to).
    std::vector<std::pair<int, int>> runTo(std::pair<int, int> end) const;

    int fromCount_ = 0;
    int toCount_ = 0;
    std::vector<std::pair<int, int>> pairs_;
    QColor colour_;
    bool drawable_ = false;
    std::pair<int, int> pending_{-1, -1};
    std::pair<int, int> hover_{-1, -1};
    std::pair<int, int> pressed_{-1, -1};
    std::pair<int, int> runStart_{-1, -1}; // first hole of the other row reached while dragging
    std::pair<int, int> runEnd_{-1, -1};
};

} // namespace app
