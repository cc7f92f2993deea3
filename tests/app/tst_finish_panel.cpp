// tst_finish_panel: the Properties panel's Finish field (issue #22, materials) for hoops and
// stringings: the finishes that suit the object, each with a swatch and a tooltip; choosing one is
// one undo step named after the field; undo and redo put the document and the field back; tinted
// swatches follow the object's colour.
#include "Builders.h"
#include "docks/PropertiesDock.h"
#include "model/Document.h"
#include "model/Finishes.h"
#include "model/commands/HoopCommands.h"
#include "views/Selection.h"

#include <QApplication>
#include <QComboBox>
#include <QtTest>

namespace {

QColor swatchCentre(const QComboBox* combo, int index) {
    const QImage image = combo->itemIcon(index).pixmap(18, 18).toImage();
    return image.pixelColor(image.width() / 2, image.height() / 2);
}

QStringList ids(const QComboBox* combo) {
    QStringList out;
    for (int i = 0; i < combo->count(); ++i)
        out << combo->itemData(i).toString();
    return out;
}

} // namespace

class TestFinishPanel : public QObject {
    Q_OBJECT
private slots:
    void hoopFinishIsOneUndoStep() {
        model::Document d;
        model::Hoop ring = testbuild::circle(200, {0, 0, 300});
        ring.name = QStringLiteral("Ring 2");
        const model::HoopId hoop = testbuild::addHoop(d, ring);
        views::SelectionModel selection;
        app::PropertiesDock dock(d, selection);
        dock.show();
        selection.select(views::SelectionItem::hoop(hoop));
        auto* combo = qobject_cast<QComboBox*>(dock.field(QStringLiteral("Finish")));
        QVERIFY(combo);
        QCOMPARE(ids(combo), (QStringList{"", "brass", "steel", "painted_wood", "acrylic"}));
        QCOMPARE(combo->itemText(1), QStringLiteral("Brass"));
        QCOMPARE(combo->currentIndex(), 0);
        QVERIFY(!combo->toolTip().isEmpty());
        for (int i = 0; i < combo->count(); ++i) {
            QVERIFY(!combo->itemIcon(i).isNull());
            QVERIFY(!combo->itemData(i, Qt::ToolTipRole).toString().isEmpty());
        }
        // The swatches say what the finish is: brass yellow, steel grey.
        const QColor brass = swatchCentre(combo, 1), steel = swatchCentre(combo, 2);
        QVERIFY2(brass.hsvSaturationF() > 0.3 && brass.red() > brass.blue() + 40,
                 qPrintable(brass.name()));
        QVERIFY2(steel.hsvSaturationF() < 0.15, qPrintable(steel.name()));

        const int steps = d.undoStack().count();
        combo->setFocus();
        QTest::keyClick(combo, Qt::Key_Down); // the user picks the next entry: Brass
        QCOMPARE(d.hoop(hoop)->finish, QStringLiteral("brass"));
        QCOMPARE(d.undoStack().count(), steps + 1);
        QCOMPARE(d.undoStack().text(steps), QStringLiteral("Set Finish of 'Ring 2' to Brass"));
        QCOMPARE(combo->currentIndex(), 1);

        d.undoStack().undo();
        QCOMPARE(d.hoop(hoop)->finish, QString());
        QCOMPARE(combo->currentIndex(), 0); // the field follows the document
        d.undoStack().redo();
        QCOMPARE(d.hoop(hoop)->finish, QStringLiteral("brass"));
        QCOMPARE(combo->currentData().toString(), QStringLiteral("brass"));

        // Choosing what is already set pushes nothing.
        emit combo->activated(combo->currentIndex());
        QCOMPARE(d.undoStack().count(), steps + 1);
    }

    void tintedSwatchesFollowTheColour() {
        model::Document d;
        const model::HoopId hoop = testbuild::addHoop(d, testbuild::circle(200));
        views::SelectionModel selection;
        app::PropertiesDock dock(d, selection);
        selection.select(views::SelectionItem::hoop(hoop));
        auto* combo = qobject_cast<QComboBox*>(dock.field(QStringLiteral("Finish")));
        QVERIFY(combo);
        const int wood = combo->findData(QStringLiteral("painted_wood"));
        const int brass = combo->findData(QStringLiteral("brass"));
        const QColor brassBefore = swatchCentre(combo, brass);
        testbuild::pushValid<model::RecolourHoopCommand>(d, hoop, QColor(20, 60, 220));
        const QColor painted = swatchCentre(combo, wood);
        QVERIFY2(painted.blue() > painted.red() + 80, qPrintable(painted.name())); // blue paint
        QCOMPARE(swatchCentre(combo, brass), brassBefore); // a metal keeps its own colour
    }

    void stringingFinish() {
        model::Document d;
        const model::HoopId a = testbuild::addRing(d, 300, {0, 0, 500});
        const model::HoopId b = testbuild::addRing(d, 200, {0, 0, 300});
        const model::StringingId strings = testbuild::addStringing(
            d, testbuild::addSector(d, a, 12), testbuild::addSector(d, b, 12));
        views::SelectionModel selection;
        app::PropertiesDock dock(d, selection);
        selection.select(views::SelectionItem::stringing(strings));
        auto* combo = qobject_cast<QComboBox*>(dock.field(QStringLiteral("Finish")));
        QVERIFY(combo);
        QCOMPARE(ids(combo), (QStringList{"", "brass", "steel", "nylon", "cotton"}));
        const int steps = d.undoStack().count();
        const int cotton = combo->findData(QStringLiteral("cotton"));
        combo->setCurrentIndex(cotton);
        emit combo->activated(cotton);
        QCOMPARE(d.stringing(strings)->finish, QStringLiteral("cotton"));
        QCOMPARE(d.undoStack().count(), steps + 1);
        QVERIFY2(d.undoStack().text(steps).startsWith(QStringLiteral("Set Finish of")),
                 qPrintable(d.undoStack().text(steps)));
        d.undoStack().undo();
        QCOMPARE(d.stringing(strings)->finish, QString());
        QCOMPARE(combo->currentIndex(), 0);
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    TestFinishPanel test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_finish_panel.moc"
