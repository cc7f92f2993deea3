// PatternEditorDock: the stringing of the selected stringing or sector — its pattern and
// parameters, with a live 2D diagram of the index pairs (the first sector's holes on top, the
// second's below, one line per string) — and a button that strings two selected sectors.
#pragma once

#include "model/Ids.h"

#include <QDockWidget>
#include <QWidget>

class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace model {
class Document;
}
namespace views {
class SelectionModel;
}

namespace app {

/// Draws the index pairs of one stringing.
class PatternDiagram : public QWidget {
    Q_OBJECT
public:
    explicit PatternDiagram(QWidget* parent = nullptr);
    void setPairs(int fromCount, int toCount, std::vector<std::pair<int, int>> pairs,
                  const QColor& colour);
    int pairCount() const { return int(pairs_.size()); }
    QSize sizeHint() const override { return {260, 150}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    int fromCount_ = 0;
    int toCount_ = 0;
    std::vector<std::pair<int, int>> pairs_;
    QColor colour_;
};

class PatternEditorDock : public QDockWidget {
    Q_OBJECT
public:
    PatternEditorDock(model::Document& document, views::SelectionModel& selection,
                      QWidget* parent = nullptr);
    model::StringingId stringing() const { return current_; }
    PatternDiagram* diagram() const { return diagram_; }
    QComboBox* patternBox() const { return pattern_; }

private:
    void follow();
    void refresh();
    void connectSelectedSectors();

    model::Document& document_;
    views::SelectionModel& selection_;
    model::StringingId current_;
    QLabel* title_;
    QComboBox* pattern_;
    QWidget* parameters_;
    QFormLayout* parameterForm_;
    PatternDiagram* diagram_;
    QPushButton* connect_;
};

} // namespace app
