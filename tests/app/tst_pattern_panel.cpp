// The Pattern panel with patterns an artist makes (issue #21), in a real window with real mouse
// events: a stringing turned into a drawn pattern, three strings drawn by clicking a hole in each
// row and one undone, a run dragged along the other row, a drawn string removed by clicking it
// again, a pair edited in the table, a formula refused at its character with nothing changed and
// then applied, its declared parameter as a spin box, and the pattern library (save, pick,
// export, import). The preview is checked on its pixels.
#include "Builders.h"
#include "app/MainWindow.h"
#include "docks/PatternDiagram.h"
#include "docks/PatternEditorDock.h"
#include "model/Document.h"
#include "model/PatternLibrary.h"
#include "model/SculptFile.h"
#include "src/Docks.h"
#include "src/Edits.h"
#include "views/Selection.h"

#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

namespace {

QByteArray bytes(const model::Document& document) {
    return model::SculptFile::write(document.data());
}

std::vector<model::AnchorPair> pairsOf(const model::Document& d, model::StringingId id) {
    return d.stringing(id)->pattern.pairs;
}

} // namespace

class TestPatternPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(library_.isValid());
        qputenv("STRINGSCULPT_PATTERN_DIR", library_.path().toUtf8());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void init() {
        window_ = std::make_unique<app::MainWindow>();
        window_->resize(1280, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        model::Document& d = window_->document();
        const model::HoopId a = testbuild::addRing(d, 300, {0, 0, 0});
        const model::HoopId b = testbuild::addRing(d, 300, {0, 0, 250});
        from_ = testbuild::addSector(d, a, 8);
        to_ = testbuild::addSector(d, b, 8);
        stringing_ = testbuild::addStringing(d, from_, to_);
        window_->selection().select(views::SelectionItem::stringing(stringing_));
        dock_ = window_->docks().patternEditor();
        dock_->show();
        dock_->raise();
        QTRY_VERIFY(dock_->diagram()->isVisible());
        QCOMPARE(dock_->stringing(), stringing_);
    }
    void cleanup() {
        window_->document().undoStack().setClean(); // no "save changes?" prompt
        window_.reset();
    }

    void drawThreePairsAndUndoOne() {
        model::Document& d = window_->document();
        choose(QStringLiteral("drawn"));
        QCOMPARE(d.stringing(stringing_)->pattern.kind, model::PatternKind::Drawn);
        QCOMPARE(int(pairsOf(d, stringing_).size()), 8); // the same strings, now drawn
        QVERIFY(dock_->diagram()->isDrawable());
        dock_->clearPairs();
        QCOMPARE(int(pairsOf(d, stringing_).size()), 0);
        const int undoBase = d.undoStack().index();

        clickPair(1, 3);
        clickPair(2, 5);
        clickPair(6, 0);
        const std::vector<model::AnchorPair> three{{1, 3}, {2, 5}, {6, 0}};
        QCOMPARE(pairsOf(d, stringing_), three);
        QCOMPARE(d.anchorPairs(stringing_), three);    // strung as drawn
        QCOMPARE(d.undoStack().index(), undoBase + 3); // one undo step per pair
        QCOMPARE(d.undoStack().text(d.undoStack().index() - 1), QStringLiteral("Add string 6 → 0"));
        QCOMPARE(dock_->pairTable()->model()->rowCount(), 3);
        QCOMPARE(dock_->diagram()->pairCount(), 3);

        d.undoStack().undo();
        const std::vector<model::AnchorPair> two{{1, 3}, {2, 5}};
        QCOMPARE(pairsOf(d, stringing_), two);
        QCOMPARE(dock_->pairTable()->model()->rowCount(), 2);
        QCOMPARE(dock_->diagram()->pairCount(), 2);

        // The preview draws the string from hole 1 of the top row to hole 3 of the bottom row.
        const QImage image = dock_->diagram()->grab().toImage();
        const QPointF mid =
            (dock_->diagram()->holeCentre(0, 1) + dock_->diagram()->holeCentre(1, 3)) / 2.0;
        const QColor base = dock_->diagram()->palette().base().color();
        const double ratio = image.devicePixelRatio();
        QVERIFY(image.pixelColor((mid * ratio).toPoint()) != base);
        const QPointF empty =
            (dock_->diagram()->holeCentre(0, 7) + dock_->diagram()->holeCentre(1, 7)) / 2.0;
        QCOMPARE(image.pixelColor((empty * ratio).toPoint()), base);

        // Clicking a drawn string's two holes again removes it.
        clickPair(1, 3);
        const std::vector<model::AnchorPair> one{{2, 5}};
        QCOMPARE(pairsOf(d, stringing_), one);
        QCOMPARE(d.undoStack().text(d.undoStack().index() - 1),
                 QStringLiteral("Remove string 1 → 3"));

        // A drawn pattern survives save and load byte for byte.
        const QByteArray saved = bytes(d);
        QVERIFY(saved.contains("\"pairs\""));
        const model::SculptFile::ReadResult loaded = model::SculptFile::read(saved);
        QVERIFY2(loaded.ok, qPrintable(loaded.errors.join(QLatin1Char('\n'))));
        QCOMPARE(model::SculptFile::write(loaded.data), saved);
    }

    void dragARunAndEditTheTable() {
        model::Document& d = window_->document();
        choose(QStringLiteral("drawn"));
        dock_->clearPairs();
        app::PatternDiagram* diagram = dock_->diagram();
        const int before = d.undoStack().index();
        // Press on hole 2 of the top row, drag into the bottom row at hole 4 and along to hole 6.
        send(QEvent::MouseButtonPress, diagram->holeCentre(0, 2), Qt::LeftButton);
        for (int j = 4; j <= 6; ++j)
            send(QEvent::MouseMove, diagram->holeCentre(1, j), Qt::NoButton);
        send(QEvent::MouseButtonRelease, diagram->holeCentre(1, 6), Qt::LeftButton);
        const std::vector<model::AnchorPair> run{{2, 4}, {3, 5}, {4, 6}};
        QCOMPARE(pairsOf(d, stringing_), run);
        QCOMPARE(d.undoStack().index(), before + 1); // the run is one step

        // The table edits a pair: the second string now ends at hole 0.
        QAbstractItemModel* table = dock_->pairTable()->model();
        QCOMPARE(table->rowCount(), 3);
        QVERIFY(table->setData(table->index(1, 1), 0, Qt::EditRole));
        QTRY_COMPARE(pairsOf(d, stringing_)[1], (model::AnchorPair{3, 0}));
        QCOMPARE(d.undoStack().index(), before + 2);
        // A hole beyond the sector is refused, nothing changes.
        QVERIFY(table->setData(table->index(0, 0), 99, Qt::EditRole));
        QTest::qWait(20);
        QCOMPARE(pairsOf(d, stringing_)[0], (model::AnchorPair{2, 4}));
        QCOMPARE(d.undoStack().index(), before + 2);
    }

    void formulaRefusedAtItsCharacterThenApplied() {
        model::Document& d = window_->document();
        choose(QStringLiteral("formula"));
        QCOMPARE(d.stringing(stringing_)->pattern.kind, model::PatternKind::Formula);
        // basic written as its formula gives the same strings
        QCOMPARE(int(d.anchorPairs(stringing_).size()), 8);
        QVERIFY(dock_->formulaEdit()->isVisible());

        const QByteArray before = bytes(d);
        const int steps = d.undoStack().index();
        dock_->formulaEdit()->setPlainText(QStringLiteral("j = (i + 2 * ) mod n"));
        QTest::mouseClick(dock_->applyFormulaButton(), Qt::LeftButton);
        QVERIFY(dock_->formulaError()->text().contains(QStringLiteral("column")));
        QCOMPARE(bytes(d), before); // nothing changed
        QCOMPARE(d.undoStack().index(), steps);
        const QList<QTextEdit::ExtraSelection> marks = dock_->formulaEdit()->extraSelections();
        QCOMPARE(marks.size(), 1);
        QVERIFY(marks.front().cursor.selectionStart() >= 10); // at the missing operand
        QVERIFY(marks.front().cursor.selectionStart() <= 13);

        // An index outside the second sector is refused too.
        dock_->formulaEdit()->setPlainText(QStringLiteral("j = i + 5"));
        QVERIFY(!dock_->applyFormula());
        QVERIFY(!dock_->formulaError()->text().isEmpty());
        QCOMPARE(bytes(d), before);

        dock_->formulaEdit()->setPlainText(QStringLiteral("j = (i + k) mod n, k = 2 in [0, n)"));
        dock_->formulaEdit()->setFocus();
        QTest::keyClick(dock_->formulaEdit(), Qt::Key_Return, Qt::ControlModifier);
        QTRY_COMPARE(d.stringing(stringing_)->pattern.formula,
                     QStringLiteral("j = (i + k) mod n, k = 2 in [0, n)"));
        QVERIFY(dock_->formulaError()->text().isEmpty());
        QCOMPARE(d.anchorPairs(stringing_).front(), (model::AnchorPair{0, 2}));
        QCOMPARE(d.undoStack().index(), steps + 1);

        // The declared parameter is a spin box with the range for these sectors.
        QSpinBox* k = nullptr;
        QTRY_VERIFY((k = visibleSpinBox()) != nullptr); // shown by the layout on the next turn
        QCOMPARE(k->minimum(), 0);
        QCOMPARE(k->maximum(), 7);
        QCOMPARE(k->value(), 2);
        k->setValue(3);
        QCOMPARE(d.anchorPairs(stringing_).front(), (model::AnchorPair{0, 3}));
        d.undoStack().undo();
        QCOMPARE(d.anchorPairs(stringing_).front(), (model::AnchorPair{0, 2}));
        // With this formula the second sector cannot lose holes: j = (i + k) mod n points at
        // holes up to 7. The edit is refused with the reason; nothing changes.
        QString problem;
        QVERIFY(!app::edits::setSectorHoles(d, to_, 6, &problem));
        QVERIFY2(problem.contains(QStringLiteral("hole")), qPrintable(problem));
        QCOMPARE(d.sector(to_)->anchorCount, 8);
        d.undoStack().undo(); // back to `basic` written as its formula
        QCOMPARE(dock_->formulaEdit()->toPlainText(), d.stringing(stringing_)->pattern.formula);
    }

    void libraryKeepsAndSharesPatterns() {
        model::Document& d = window_->document();
        choose(QStringLiteral("formula"));
        dock_->formulaEdit()->setPlainText(QStringLiteral("j = (3 * i + 1) mod m"));
        QVERIFY(dock_->applyFormula());
        QString error;
        QVERIFY2(
            dock_->saveToLibrary(QStringLiteral("triple step"), QStringLiteral("3i+1"), &error),
            qPrintable(error));
        QCOMPARE(d.stringing(stringing_)->pattern.name, QStringLiteral("triple step"));
        model::PatternLibrary library(library_.path());
        const QList<model::LibraryPattern> entries = library.entries();
        QVERIFY(std::any_of(entries.begin(), entries.end(), [](const model::LibraryPattern& e) {
            return e.name == QLatin1String("triple step");
        }));
        const int item = dock_->patternBox()->findData(QStringLiteral("library:triple step"));
        QVERIFY(item >= 0);
        QCOMPARE(dock_->patternBox()->currentIndex(), item);

        // Another stringing picks it from the library.
        const model::HoopId c = testbuild::addRing(d, 300, {0, 0, 500});
        const model::SectorId third = testbuild::addSector(d, c, 8);
        const model::StringingId other = testbuild::addStringing(d, to_, third);
        window_->selection().select(views::SelectionItem::stringing(other));
        QCOMPARE(dock_->stringing(), other);
        choose(QStringLiteral("library:triple step"));
        QCOMPARE(d.stringing(other)->pattern.formula, QStringLiteral("j = (3 * i + 1) mod m"));
        QCOMPARE(d.anchorPairs(other), d.anchorPairs(stringing_));

        // Export, then import into a fresh library: the same pattern.
        QTemporaryDir elsewhere; // a file to share, outside the library
        QVERIFY(elsewhere.isValid());
        const QString file = elsewhere.filePath(QStringLiteral("shared.pattern.json"));
        QVERIFY2(dock_->exportPattern(file, &error), qPrintable(error));
        QVERIFY(library.remove(QStringLiteral("triple step"), &error));
        choose(QStringLiteral("builtin:reversed"));
        QCOMPARE(d.stringing(other)->pattern.kind, model::PatternKind::BuiltIn);
        QVERIFY2(dock_->importPattern(file, &error), qPrintable(error));
        QCOMPARE(d.stringing(other)->pattern.formula, QStringLiteral("j = (3 * i + 1) mod m"));
        QVERIFY(dock_->patternBox()->findData(QStringLiteral("library:triple step")) >= 0);
        // A broken pattern file is refused with a message, nothing changes.
        const QString broken = elsewhere.filePath(QStringLiteral("broken.json"));
        QFile out(broken);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write("{\"format\": \"stringsculpt-pattern\", \"formula\": 12}");
        out.close();
        const QByteArray before = bytes(d);
        error.clear();
        QVERIFY(!dock_->importPattern(broken, &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(bytes(d), before);
    }

private:
    void choose(const QString& data) {
        QComboBox* box = dock_->patternBox();
        const int index = box->findData(data);
        QVERIFY2(index >= 0, qPrintable(data));
        box->setCurrentIndex(index);
        emit box->activated(index);
    }
    QSpinBox* visibleSpinBox() const {
        for (QSpinBox* box : dock_->findChildren<QSpinBox*>())
            if (box->isVisible())
                return box;
        return nullptr;
    }
    void clickPair(int from, int to) {
        app::PatternDiagram* diagram = dock_->diagram();
        QTest::mouseClick(diagram, Qt::LeftButton, {}, diagram->holeCentre(0, from).toPoint());
        QCOMPARE(diagram->pendingHole(), (std::pair{0, from}));
        QTest::mouseClick(diagram, Qt::LeftButton, {}, diagram->holeCentre(1, to).toPoint());
        QCOMPARE(diagram->pendingHole(), (std::pair{-1, -1}));
    }
    void send(QEvent::Type type, const QPointF& at, Qt::MouseButton button) {
        app::PatternDiagram* diagram = dock_->diagram();
        const Qt::MouseButtons held =
            type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(Qt::LeftButton);
        QMouseEvent event(type, at, diagram->mapToGlobal(at), button, held, Qt::NoModifier);
        QApplication::sendEvent(diagram, &event);
    }

    QTemporaryDir library_;
    QTemporaryDir settings_;
    std::unique_ptr<app::MainWindow> window_;
    app::PatternEditorDock* dock_ = nullptr;
    model::SectorId from_;
    model::SectorId to_;
    model::StringingId stringing_;
};

QTEST_MAIN(TestPatternPanel)
#include "tst_pattern_panel.moc"
