// PatternEditorDock: the stringing of the selected stringing or sector — its pattern, built in,
// written as a formula or drawn by hand, with its parameters, a live preview of the index pairs
// (PatternDiagram: the first sector's holes on top, the second's below, one line per string),
// the editable pair table of a drawn pattern, the pattern library (save, pick, import, export)
// and a button that strings two selected sectors. Every change is one undo step.
#pragma once

#include "model/Ids.h"
#include "model/Types.h"

#include <QDockWidget>
#include <QWidget>

#include <memory>

class QAbstractItemModel;
class QComboBox;
class QFormLayout;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableView;
class QToolButton;

namespace model {
class Document;
class PatternLibrary;
} // namespace model
namespace views {
class SelectionModel;
}

namespace app {

class PatternDiagram;
class DrawnPairsModel;

class PatternEditorDock : public QDockWidget {
    Q_OBJECT
public:
    /// libraryDirectory: the pattern library's folder; empty = PatternLibrary::defaultDirectory().
    PatternEditorDock(model::Document& document, views::SelectionModel& selection,
                      QWidget* parent = nullptr, const QString& libraryDirectory = {});
    ~PatternEditorDock() override;

    model::StringingId stringing() const { return current_; }
    PatternDiagram* diagram() const { return diagram_; }
    QComboBox* patternBox() const { return pattern_; }
    QPlainTextEdit* formulaEdit() const { return formula_; }
    QPushButton* applyFormulaButton() const { return applyFormula_; }
    QLabel* formulaError() const { return formulaError_; }
    QTableView* pairTable() const { return table_; }
    QPushButton* connectButton() const { return connect_; }
    model::PatternLibrary& library() const { return *library_; }

    /// Applies the formula text as the stringing's pattern; false (nothing changes, the error is
    /// shown at its character) when it does not parse or fails for these sectors.
    bool applyFormula();
    /// Saves the stringing's pattern in the library under `name`; false with *error.
    bool saveToLibrary(const QString& name, const QString& description, QString* error);
    /// Writes the stringing's pattern to a pattern file / reads one into the library and applies
    /// it to the stringing.
    bool exportPattern(const QString& path, QString* error);
    bool importPattern(const QString& path, QString* error);
    /// Removes the selected rows of the pair table (one undo step).
    void removeSelectedPairs();
    /// Removes every drawn string (one undo step).
    void clearPairs();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void follow();
    void refresh();
    void rebuildPatternBox();
    void choosePattern(int index);
    void connectSelectedSectors();
    void togglePair(int from, int to);
    void addRun(const std::vector<std::pair<int, int>>& run);
    void setPair(int row, int from, int to);
    bool pushSpec(const model::PatternSpec& spec, const QString& text);
    void showFormulaError(const QString& message, int position);
    void saveToLibraryInteractive();
    void importInteractive();
    void exportInteractive();
    void removeFromLibraryInteractive();

    model::Document& document_;
    views::SelectionModel& selection_;
    std::unique_ptr<model::PatternLibrary> library_;
    model::StringingId current_;
    model::StringingId formulaFor_; // the stringing whose formula the editor shows
    QString formulaShown_;          // the document's formula last put into the editor
    QLabel* title_;
    QComboBox* pattern_;
    QToolButton* libraryButton_;
    QWidget* parameters_;
    QFormLayout* parameterForm_;
    QWidget* formulaPanel_;
    QPlainTextEdit* formula_;
    QLabel* formulaError_;
    QPushButton* applyFormula_;
    PatternDiagram* diagram_;
    QLabel* status_;
    QWidget* drawnPanel_;
    QTableView* table_;
    DrawnPairsModel* pairsModel_;
    QPushButton* connect_;
};

} // namespace app
