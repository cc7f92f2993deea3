// Hooks of the two kinds in .sculpt files: a pin is saved as "kind": "pin", a rope writes nothing
// (older files read unchanged), anything else is an error naming the JSON path.
#include "TestDocuments.h"

#include <QtTest>

class TestHookKind : public QObject {
    Q_OBJECT
private slots:
    void pinRoundTripsAndRopeIsTheDefault() {
        model::Document d;
        const testbuild::Sample sample = testbuild::stackedRings(d);
        model::Hook hook = *d.hook(sample.hooks.front());
        QCOMPARE(hook.kind, model::HookKind::Rope);
        const QByteArray ropes = testdocs::bytes(d);
        QVERIFY(!ropes.contains("\"kind\": \"pin\""));
        hook.kind = model::HookKind::Pin;
        d.undoStack().push(new model::EditHookCommand(d, hook));
        const QByteArray pinned = testdocs::bytes(d);
        QVERIFY(pinned.contains("\"kind\": \"pin\""));
        const auto read = model::SculptFile::read(pinned);
        QVERIFY(read.ok);
        QCOMPARE(read.data.hooks.front().kind, model::HookKind::Pin);
        QCOMPARE(model::SculptFile::write(read.data), pinned);
        d.undoStack().undo();
        QCOMPARE(testdocs::bytes(d), ropes);
    }

    void unknownKindIsAnError() {
        model::Document d;
        testbuild::stackedRings(d);
        QByteArray bytes = testdocs::bytes(d);
        bytes.replace("\"length_mm\":", "\"kind\": \"nail\", \"length_mm\":");
        const auto read = model::SculptFile::read(bytes);
        QVERIFY(!read.ok);
        QVERIFY2(read.errors.join(QLatin1Char('\n')).contains(QStringLiteral("hooks[0].kind")),
                 qPrintable(read.errors.join(QLatin1Char('\n'))));
    }
};

QTEST_APPLESS_MAIN(TestHookKind)
#include "tst_hook_kind.moc"
