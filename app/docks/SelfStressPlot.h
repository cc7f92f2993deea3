// SelfStressPlot: the Physics panel's teaching view — the smallest singular value of the
// equilibrium matrix (how near the design is to a self-stress) against one parameter: the twist of
// a Kenner prism of n struts (the classroom demonstration: the self-stress appears at
// 90° + 180°/n), or a turn or move of the selected part from where it is. Log scale, with the
// tolerance a self-stress is counted below drawn across (log10 on a plain axis).
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

QT_BEGIN_NAMESPACE
class QChart;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace model {
class Document;
}
namespace views {
class SelectionModel;
}

namespace app {

class SelfStressPlot : public QWidget {
    Q_OBJECT
public:
    SelfStressPlot(model::Document& document, const views::SelectionModel* selection,
                   QWidget* parent = nullptr);

    /// Computes and draws the curve for the chosen parameter (the Plot button).
    void plot();
    /// The curve drawn last: (parameter, log10 σ_min / σ_max) pairs.
    QList<QPointF> curve() const;
    /// Where the curve is lowest (degrees or mm), NaN when nothing is drawn.
    double minimumAt() const;
    void setParameter(int index); ///< 0: prism twist, 1–3: turn about z/x/y, 4–6: move along x/y/z
    void setStruts(int struts);

private:
    model::Document& document_;
    const views::SelectionModel* selection_;
    QComboBox* parameter_;
    QSpinBox* struts_;
    QPushButton* plotButton_;
    QLabel* note_;
    QChart* chart_;
    QLineSeries* series_;
    QLineSeries* tolerance_;
    QValueAxis* x_;
    QValueAxis* y_;
};

} // namespace app
