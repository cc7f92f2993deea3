// Pin hooks hold a point in every direction; rope hooks only pull. A hoop whose only support is a
// hook below it falls on a rope and stands on a pin, carrying its weight m·g into the pin.
#include "Builders.h"
#include "physics/DocumentPhysics.h"

#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>

#include <QtTest>

namespace {

struct Setup {
    model::Document document;
    model::HoopId hoop;
    model::HookId hook;
};

void build(Setup& s, model::HookKind kind) {
    model::Hoop hoop = testbuild::circle(300, {0, 0, 500});
    hoop.name = QStringLiteral("Ring");
    hoop.shape.profile.width = hoop.shape.profile.height = 8;
    s.hoop = testbuild::addHoop(s.document, hoop);
    // The centre of mass of a ring is its centre: support the ring there, from below.
    s.hook = testbuild::addHook(s.document,
                                testbuild::hook(s.hoop, {0, 0, 300}, model::Vec3::Zero(), 200,
                                                QStringLiteral("Post"), kind)); // below the ring
}

} // namespace

class TestPinHooks : public QObject {
    Q_OBJECT
private slots:
    void ropeBelowCannotHoldPinBelowCan() {
        Setup rope;
        build(rope, model::HookKind::Rope);
        const physics::DocumentVerdict ropeVerdict = physics::analyseDocument(rope.document);
        QVERIFY(!ropeVerdict.canHangAsDesigned);
        QVERIFY(!ropeVerdict.stable);

        Setup pin;
        build(pin, model::HookKind::Pin);
        physics::AdapterMap map;
        const physics::Scene scene = physics::sceneFromDocument(pin.document, {}, &map);
        QCOMPARE(int(scene.cables.size()), 6); // three opposed pairs
        const physics::DocumentVerdict verdict = physics::analyseDocument(pin.document);
        QVERIFY2(verdict.canHangAsDesigned, qPrintable(verdict.reasons.join(QStringLiteral("; "))));
        QVERIFY2(verdict.stable, qPrintable(verdict.reasons.join(QStringLiteral("; "))));
        // The pin carries the ring's weight.
        const double mass =
            pin.document.solid(pin.hoop)
                .massProperties(pin.document.hoop(pin.hoop)->densityGPerCm3 / 1000.0)
                .mass;
        const double weight = mass * 1e-3 * 9.81;
        QCOMPARE(int(verdict.hooks.size()), 1);
        QVERIFY2(
            std::abs(verdict.hooks.front().tensionN - weight) < 1e-3 * weight + 1e-6,
            qPrintable(QStringLiteral("%1 vs %2").arg(verdict.hooks.front().tensionN).arg(weight)));
        QVERIFY(verdict.maxDisplacementMm < 0.1);

        // The Bullet simulation agrees: it stands still on the pin (and falls from the rope).
        physics::VerdictOptions options;
        options.settle.maxSeconds = 1.0;
        const physics::DocumentVerdict simulated =
            physics::checkDocument(pin.document, {}, options);
        QVERIFY2(simulated.stable, qPrintable(simulated.reasons.join(QStringLiteral("; "))));
        QVERIFY(!simulated.diverged);
        QVERIFY(simulated.maxDisplacementMm < 1.0);
        QVERIFY(!physics::checkDocument(rope.document, {}, options).stable);
    }
};

QTEST_APPLESS_MAIN(TestPinHooks)
#include "tst_pin_hooks.moc"
