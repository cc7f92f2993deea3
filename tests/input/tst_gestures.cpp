// tst_gestures: what starts and ends a stroke besides a device button, and how tracked bodies
// become cursors — the dwell and pinch detectors on positions and time, CursorHub's held
// actions (a key, a toggle, a gesture holding "trigger"), the three-point calibration and "set
// origin here", the simulator's scripted button events through the NatNet devices section, and
// bodies 7 and 8 assigned by Motive name driving two cursors over loopback NatNet.
#include "CursorFixtures.h"
#include "NatNetTestSetup.h"

#include <input/CursorCalibration.h>
#include <input/CursorHub.h>
#include <input/Gestures.h>
#include <input/NatNetCodec.h>
#include <input/NatNetCursorSource.h>
#include <input/NatNetSimScript.h>
#include <input/NatNetSimulator.h>
#include <input/WiiMoteProtocol.h>

#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace input;

namespace {
constexpr qint64 kMs = 1000; // µs

} // namespace

class TestGestures : public QObject {
    Q_OBJECT
private slots:
    void dwellStartsAndEndsAStroke() {
        DwellDetector dwell({10.0, 0.5}); // 10 mm for 0.5 s
        qint64 t = 0;
        // Moving: 5 mm per 20 ms never dwells.
        for (int i = 0; i < 50; ++i, t += 20 * kMs)
            QCOMPARE(dwell.update(Eigen::Vector3d(5.0 * i, 0, 0), t), DwellDetector::Edge::None);
        // Still within 3 mm jitter: pressed once 0.5 s after the still period began.
        const Eigen::Vector3d rest(250, 0, 0);
        const qint64 restStart = t;
        DwellDetector::Edge edge = DwellDetector::Edge::None;
        while (edge == DwellDetector::Edge::None && t < restStart + 2000 * kMs) {
            t += 10 * kMs;
            edge = dwell.update(rest + Eigen::Vector3d(3.0 * std::sin(t * 1e-4), 0, 0), t);
        }
        QCOMPARE(edge, DwellDetector::Edge::Pressed);
        QVERIFY(t - restStart >= 500 * kMs && t - restStart <= 520 * kMs);
        QVERIFY(dwell.isPressed());
        // Staying still longer does not release: the hand must move away first.
        for (int i = 0; i < 100; ++i, t += 10 * kMs)
            QCOMPARE(dwell.update(rest, t), DwellDetector::Edge::None);
        // Draw (move), then hold still again: released.
        for (int i = 1; i <= 30; ++i, t += 10 * kMs)
            QCOMPARE(dwell.update(rest + Eigen::Vector3d(0, 4.0 * i, 0), t),
                     DwellDetector::Edge::None);
        const Eigen::Vector3d end = rest + Eigen::Vector3d(0, 120, 0);
        edge = DwellDetector::Edge::None;
        const qint64 endStart = t;
        while (edge == DwellDetector::Edge::None && t < endStart + 2000 * kMs) {
            t += 10 * kMs;
            edge = dwell.update(end, t);
        }
        QCOMPARE(edge, DwellDetector::Edge::Released);
        QVERIFY(!dwell.isPressed());
        // Lost tracking while pressed releases.
        for (int i = 0; i < 100; ++i, t += 10 * kMs)
            dwell.update(end + Eigen::Vector3d(i * 20.0, 0, 0), t);
        for (int i = 0; i < 60; ++i, t += 10 * kMs)
            dwell.update(Eigen::Vector3d(0, 0, 0), t);
        QVERIFY(dwell.isPressed());
        QCOMPARE(dwell.update(Eigen::Vector3d::Zero(), t, false), DwellDetector::Edge::Released);
        // Bad settings are refused and change nothing.
        QVERIFY(!dwell.setSettings({0.0, 1.0}));
        QVERIFY(!dwell.setSettings({5.0, std::nan("")}));
        QCOMPARE(dwell.settings().radiusMm, 10.0);
    }

    void pinchOfTwoBodies() {
        PinchDetector pinch({40.0, 60.0});
        const Eigen::Vector3d a(0, 0, 1000);
        QCOMPARE(pinch.update(a, true, a + Eigen::Vector3d(100, 0, 0), true),
                 PinchDetector::Edge::None);
        QCOMPARE(pinch.update(a, true, a + Eigen::Vector3d(39, 0, 0), true),
                 PinchDetector::Edge::Pressed);
        QVERIFY(pinch.isPressed());
        // Hysteresis: 50 mm still pressed, beyond 60 mm released.
        QCOMPARE(pinch.update(a, true, a + Eigen::Vector3d(0, 50, 0), true),
                 PinchDetector::Edge::None);
        QCOMPARE(pinch.update(a, true, a + Eigen::Vector3d(0, 61, 0), true),
                 PinchDetector::Edge::Released);
        // Either body untracked: released, never pressed.
        QCOMPARE(pinch.update(a, true, a, true), PinchDetector::Edge::Pressed);
        QCOMPARE(pinch.update(a, true, a, false), PinchDetector::Edge::Released);
        QCOMPARE(pinch.update(a, false, a, true), PinchDetector::Edge::None);
        const Eigen::Vector3d nan(std::nan(""), 0, 0);
        QCOMPARE(pinch.update(nan, true, a, true), PinchDetector::Edge::None);
        QVERIFY(!pinch.setSettings({50.0, 40.0}));
        QVERIFY(!pinch.setSettings({-1.0, 40.0}));
    }

    void heldActionsFromTriggers() {
        CursorHub hub;
        QSignalSpy pressed(&hub, &CursorHub::actionPressed);
        QSignalSpy released(&hub, &CursorHub::actionReleased);
        // Nothing known about the cursor yet: a key cannot start a gesture.
        hub.setActionHeld("right hand", "trigger", "key", true);
        QCOMPARE(pressed.count(), 0);
        hub.submit(cursortest::pose("right hand", {0, 0, 1000}), CursorSource::Space::Scene);
        hub.setActionHeld("right hand", "trigger", "key", true);
        QCOMPARE(pressed.count(), 1);
        QCOMPARE(pressed[0][1].toString(), QStringLiteral("trigger"));
        QVERIFY(hub.heldActions("right hand").contains("trigger"));
        // A second holder: released only when both let go.
        hub.setActionHeld("right hand", "trigger", "toggle", true);
        hub.setActionHeld("right hand", "trigger", "key", false);
        QCOMPARE(released.count(), 0);
        QVERIFY(hub.isActionHeldBy("right hand", "trigger", "toggle"));
        hub.setActionHeld("right hand", "trigger", "toggle", false);
        QCOMPARE(released.count(), 1);
        // Held across pose updates; lost tracking releases it and drops the hold.
        hub.setActionHeld("right hand", "trigger", "dwell", true);
        hub.submit(cursortest::pose("right hand", {5, 0, 1000}), CursorSource::Space::Scene);
        QCOMPARE(pressed.count(), 2);
        hub.submit(cursortest::pose("right hand", {5, 0, 1000}, false), CursorSource::Space::Scene);
        QCOMPARE(released.count(), 2);
        hub.submit(cursortest::pose("right hand", {5, 0, 1000}), CursorSource::Space::Scene);
        QCOMPARE(pressed.count(), 2); // not pressed again by itself
        QVERIFY(!hub.isActionHeldBy("right hand", "trigger", "dwell"));
    }

    void threePointCalibrationMapsAKnownFrame() {
        // A known scene frame in Motive's space (metres, Y up): the scene origin at
        // (0.4, 0.05, -0.3), its x axis turned 30° about Y, z along tracking +Y.
        const double a = 30.0 * std::numbers::pi / 180.0;
        const Eigen::Vector3d o(0.4, 0.05, -0.3);
        const Eigen::Vector3d ex(std::cos(a), 0, -std::sin(a));
        const Eigen::Vector3d ez(0, 1, 0);
        const Eigen::Vector3d ey = ez.cross(ex);
        CursorCalibration base = CursorCalibration::optiTrackYUpMetres();
        base.tipOffset = Eigen::Vector3d(0, 0, -0.1);
        // The hand touched the origin, a point 0.5 m along +x and one on the +y side (not on the
        // y axis itself).
        const auto c =
            CursorCalibration::fromThreePoints(o, o + 0.5 * ex, o + 0.2 * ex + 0.3 * ey, base);
        QVERIFY(c);
        QCOMPARE(c->scale, 1000.0);
        QCOMPARE(c->tipOffset, base.tipOffset);
        // Points of the known frame land on their scene coordinates within 0.1 mm.
        const Eigen::Vector3d scenePoints[] = {
            {0, 0, 0}, {500, 0, 0}, {0, 300, 0}, {120, -80, 950}, {-1500, 2000, 30}};
        for (const Eigen::Vector3d& s : scenePoints) {
            const Eigen::Vector3d tracking = o + (s.x() * ex + s.y() * ey + s.z() * ez) / 1000.0;
            const Eigen::Vector3d got = c->applyToPoint(tracking);
            QVERIFY2((got - s).norm() < 0.1,
                     qPrintable(QStringLiteral("%1 %2 %3").arg(got.x()).arg(got.y()).arg(got.z())));
            QVERIFY((c->toTracking(got) - tracking).norm() < 1e-9);
        }
        // A body whose frame is the tracking frame turned like the scene frame is identity in
        // the scene; its tip (0.1 m along its -z) lands 100 mm below the body.
        CursorState state = cursortest::pose("right hand", o);
        Eigen::Matrix3d frame;
        frame.col(0) = ex;
        frame.col(1) = ey;
        frame.col(2) = ez;
        state.orientation = Eigen::Quaterniond(frame);
        c->apply(state);
        QVERIFY(state.orientation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
        QVERIFY((state.position - Eigen::Vector3d(0, 0, -100)).norm() < 0.1);
        // Bad points: refused with a reason.
        QString why;
        QVERIFY(!CursorCalibration::fromThreePoints(o, o, o + ey, base, &why));
        QVERIFY(why.contains("coincide"));
        QVERIFY(!CursorCalibration::fromThreePoints(o, o + ex, o + 2 * ex, base, &why));
        QVERIFY(why.contains("line"));
        QVERIFY(!CursorCalibration::fromThreePoints(o, o + ex, Eigen::Vector3d(std::nan(""), 0, 0),
                                                    base, &why));
        // Set origin here: the current tip becomes scene 0, scale and axes kept.
        const CursorCalibration moved = base.withOrigin(Eigen::Vector3d(1, 2, 3));
        QVERIFY(moved.applyToPoint(Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
        QCOMPARE(moved.axes, base.axes);
        QCOMPARE(moved.scale, base.scale);
    }

    void scriptedButtonsTravelAsNatNetDevices() {
        QString error;
        const auto script = NatNetSimScript::fromJson(
            R"({"rigidBodies": [{"id": 7, "name": "Hand_R", "circle": {"radius": 0.1}}],
                "events": [{"t": 1.0, "body": "Hand_R", "button": "A", "state": "down"},
                           {"t": 1.5, "body": 7, "button": "trigger", "state": "down"},
                           {"t": 2.0, "body": 7, "button": "A", "state": "up"}]})",
            &error);
        QVERIFY2(script, qPrintable(error));
        QCOMPARE(script->buttonsAt(7, 0.5), 0u);
        QCOMPARE(script->buttonsAt(7, 1.2), quint32(wiimote::A));
        QCOMPARE(script->buttonsAt(7, 1.7), quint32(wiimote::A | wiimote::B));
        QCOMPARE(script->buttonsAt(7, 3.0), quint32(wiimote::B));
        // Encoded and decoded in every version with a devices section: channel k = bit k.
        for (const char* v : {"2.11", "3.1", "4.1", "4.2"}) {
            const natnet::Version version = natnet::Version::fromString(v);
            const auto f = natnet::decodeFrame(
                natnet::splitPacket(natnet::encodeFrame(script->frameAt(1.7, 3), version))->payload,
                version);
            QVERIFY2(f, v);
            QCOMPARE(int(f->devices.size()), 1);
            QCOMPARE(f->devices[0].id, 7);
            quint32 mask = 0;
            for (size_t k = 0; k < f->devices[0].channels.size(); ++k)
                mask |= f->devices[0].channels[k] > 0.5f ? 1u << k : 0u;
            QCOMPARE(mask, quint32(wiimote::A | wiimote::B));
        }
        // Bad events are refused with a reason.
        for (const char* bad :
             {R"({"rigidBodies": [{"id": 1, "circle": {}}], "events": [{"t": 1, "body": 2,
                  "button": "A", "state": "down"}]})",
              R"({"rigidBodies": [{"id": 1, "circle": {}}], "events": [{"t": 1, "body": 1,
                  "button": "Z", "state": "down"}]})",
              R"({"rigidBodies": [{"id": 1, "circle": {}}], "events": [{"t": -1, "body": 1,
                  "button": "A", "state": "down"}]})",
              R"({"rigidBodies": [{"id": 1, "circle": {}}], "events": [{"t": 1, "body": 1,
                  "button": "A", "state": "sideways"}]})",
              R"({"rigidBodies": [{"id": 1, "circle": {}}], "events": {"t": 1}})"}) {
            QString why;
            QVERIFY2(!NatNetSimScript::fromJson(bad, &why), bad);
            QVERIFY(!why.isEmpty());
        }
    }

    void bodiesSevenAndEightByNameDriveTwoCursors() {
        // Motive names the bodies; their ids are 7 and 8, not 1 and 2. Hand_R's A button is
        // scripted down from 0.3 s on.
        QString error;
        const auto script = NatNetSimScript::fromJson(
            R"({"rigidBodies": [
                  {"id": 7, "name": "Hand_R", "circle": {"center": [0.3, 1.0, 0], "radius": 0.1}},
                  {"id": 8, "name": "Hand_L", "circle": {"center": [-0.3, 1.0, 0], "radius": 0.1}},
                  {"id": 9, "name": "Wand", "circle": {"center": [0, 0.5, 0], "radius": 0.05}}],
                "events": [{"t": 0.3, "body": "Hand_R", "button": "A", "state": "down"}]})",
            &error);
        QVERIFY2(script, qPrintable(error));
        NatNetSimulator sim;
        NatNetSimulator::Options options = natnettest::simOptions(natnet::Version{4, 1, 0, 0});
        options.script = *script;
        options.appName = QStringLiteral("Motive");
        QVERIFY2(sim.start(options, &error), qPrintable(error));

        CursorHub hub;
        auto* source = new NatNetCursorSource;
        // By name; the ids given are wrong on purpose: the name wins when Motive defines it.
        source->assignBody("right hand", {"Hand_R", 1});
        source->assignBody("left hand", {"Hand_L", 2});
        source->assignBody("head", {"Head", 3}); // not streamed
        hub.addSource(source);
        for (const char* hand : {"right hand", "left hand"})
            hub.setCalibration(hand, CursorCalibration::optiTrackYUpMetres());
        hub.mapButton("*", wiimote::A, "draw");
        QSignalSpy draws(&hub, &CursorHub::actionPressed);
        NatNetClient::Options client;
        client.commandPort = sim.commandPort();
        QVERIFY(source->client().start(client));
        QTRY_VERIFY_WITH_TIMEOUT(hub.state("right hand") && hub.state("right hand")->valid &&
                                     hub.state("left hand") && hub.state("left hand")->valid,
                                 10000);
        QCOMPARE(source->client().server().appName, QStringLiteral("Motive"));
        QCOMPARE(source->resolvedId("right hand"), 7);
        QCOMPARE(source->resolvedId("left hand"), 8);
        // Right hand around (300, 0, 1000) mm, left around (-300, 0, 1000).
        QVERIFY(std::abs(std::hypot(hub.state("right hand")->position.x() - 300.0,
                                    hub.state("right hand")->position.y()) -
                         100.0) < 0.01);
        QVERIFY(std::abs(std::hypot(hub.state("left hand")->position.x() + 300.0,
                                    hub.state("left hand")->position.y()) -
                         100.0) < 0.01);
        // The scripted button presses "draw" on the right hand only.
        QTRY_VERIFY_WITH_TIMEOUT(draws.count() >= 1, 5000);
        QCOMPARE(draws[0][0].toString(), QStringLiteral("right hand"));
        QCOMPARE(draws[0][1].toString(), QStringLiteral("draw"));
        QVERIFY(hub.heldActions("left hand").isEmpty());
        // Every streamed body is listed, with its name, id, tracking and rate.
        QTRY_VERIFY_WITH_TIMEOUT(source->bodies().size() == 3 && source->bodies()[0].rateHz > 50,
                                 5000);
        const auto bodies = source->bodies();
        QCOMPARE(bodies[0].id, 7);
        QCOMPARE(bodies[0].name, QStringLiteral("Hand_R"));
        QCOMPARE(bodies[0].cursor, QStringLiteral("right hand"));
        QVERIFY(bodies[0].tracked);
        QCOMPARE(bodies[1].cursor, QStringLiteral("left hand"));
        QCOMPARE(bodies[2].name, QStringLiteral("Wand"));
        QVERIFY(bodies[2].cursor.isEmpty());
        // The head's body is absent, and says so.
        QCOMPARE(source->cursorProblem("head"), QStringLiteral("body 'Head' not in the stream"));
        QVERIFY(source->cursorProblem("right hand").isEmpty());
        // Reassigned by id: the right hand follows body 9.
        source->assignBody("right hand", {"", 9});
        QTRY_VERIFY_WITH_TIMEOUT(hub.state("right hand") &&
                                     std::abs(std::hypot(hub.state("right hand")->position.x(),
                                                         hub.state("right hand")->position.y()) -
                                              50.0) < 0.01,
                                 5000);
        // A name Motive does not define falls back to the id.
        source->assignBody("right hand", {"Nobody", 9});
        QCOMPARE(source->resolvedId("right hand"), 9);
        QVERIFY(source->cursorProblem("right hand").isEmpty());
        source->assignBody("right hand", {"Nobody", 42});
        QCOMPARE(source->cursorProblem("right hand"),
                 QStringLiteral("body 'Nobody' not in the stream"));
        source->client().stop();
    }
};

QTEST_GUILESS_MAIN(TestGestures)
#include "tst_gestures.moc"
