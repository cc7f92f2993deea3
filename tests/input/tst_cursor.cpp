// tst_cursor: CursorHub (merging pose and buttons by name, calibration, button -> action mapping,
// invalidation releasing actions, rates), CursorCalibration JSON round trip and application,
// the three-marker pose, and record -> replay giving back the same stream.
#include "CursorFixtures.h"

#include <input/CursorHub.h>
#include <input/CursorRecording.h>
#include <input/MarkerPose.h>
#include <input/NatNetCodec.h>
#include <input/NatNetCursorSource.h>

#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <numbers>

using namespace input;

namespace {
/// A source emitting whatever the test hands it, in tracking space.
class TrackingSource : public CursorSource {
public:
    QString sourceName() const override { return QStringLiteral("test tracker"); }
    void send(const CursorState& s) { emit cursorChanged(s); }
};

using cursortest::buttonsOf;
using cursortest::pose;
} // namespace

class TestCursor : public QObject {
    Q_OBJECT
private slots:
    void calibrationJsonRoundTrip() {
        CursorCalibration c = CursorCalibration::optiTrackYUpMetres();
        c.origin = Eigen::Vector3d(0.1, 0.9, -0.2);
        c.tipOffset = Eigen::Vector3d(0, 0, -0.12);
        const QByteArray text = QJsonDocument(c.toJson()).toJson();
        CursorCalibration back;
        QVERIFY(back.fromJson(QJsonDocument::fromJson(text).object()));
        QVERIFY((back.axes - c.axes).cwiseAbs().maxCoeff() < 1e-12);
        QCOMPARE(back.origin, c.origin);
        QCOMPARE(back.scale, c.scale);
        QCOMPARE(back.tipOffset, c.tipOffset);

        QJsonObject bad = c.toJson();
        bad.insert("scale", -1);
        QString error;
        QVERIFY(!back.fromJson(bad, &error));
        QVERIFY(error.contains("scale"));
        bad = c.toJson();
        bad.insert("axes", QJsonObject{{"x", QJsonArray{1, 0, 0}},
                                       {"y", QJsonArray{1, 0, 0}},
                                       {"z", QJsonArray{0, 0, 1}}});
        QVERIFY(!back.fromJson(bad, &error));
        bad.insert("axes", QJsonObject{{"x", QJsonArray{-1, 0, 0}},
                                       {"y", QJsonArray{0, 1, 0}},
                                       {"z", QJsonArray{0, 0, 1}}});
        QVERIFY(!back.fromJson(bad, &error)); // left-handed
        QVERIFY(!back.fromJson(QJsonObject{}, &error));
    }

    void calibrationApplies() {
        CursorCalibration c = CursorCalibration::optiTrackYUpMetres();
        c.origin = Eigen::Vector3d(1.0, 0.0, 0.0);
        // Tracking (1, 1.2, -0.5) m, Y up  ->  scene (0, 500, 1200) mm, Z up.
        QVERIFY(c.applyToPoint(Eigen::Vector3d(1.0, 1.2, -0.5))
                    .isApprox(Eigen::Vector3d(0, 500, 1200)));
        // Tip offset 0.1 m along the body's x, body turned 90 deg about tracking Y.
        c.tipOffset = Eigen::Vector3d(0.1, 0, 0);
        CursorState s = pose("right hand", Eigen::Vector3d(1.0, 0.0, 0.0));
        s.orientation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY());
        c.apply(s);
        // body x -> tracking -z -> scene +y
        QVERIFY2(s.position.isApprox(Eigen::Vector3d(0, 100, 0), 1e-9),
                 qPrintable(QString::number(s.position.y())));
        // The scene orientation maps scene vectors consistently: body x ends up along scene +y.
        QVERIFY(
            (s.orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-9));
    }

    void hubJoinsPoseAndButtonsByName() {
        CursorHub hub;
        auto* tracker = new TrackingSource;
        auto* buttonsSource = new TrackingSource;
        hub.addSource(tracker);
        hub.addSource(buttonsSource);
        QCOMPARE(hub.sources().size(), 2);
        hub.setCalibration("right hand", CursorCalibration::optiTrackYUpMetres());
        hub.mapButton("right hand", 0x0800, "draw"); // WiiMote A
        hub.mapButton("*", 0x0400, "grasp");         // WiiMote B, any hand
        QSignalSpy updated(&hub, &CursorHub::cursorUpdated);
        QSignalSpy pressed(&hub, &CursorHub::actionPressed);
        QSignalSpy released(&hub, &CursorHub::actionReleased);

        tracker->send(pose("right hand", Eigen::Vector3d(0.0, 1.0, 0.0)));
        buttonsSource->send(buttonsOf("right hand", 0x0800));
        auto s = hub.state("right hand");
        QVERIFY(s && s->valid);
        QVERIFY(s->position.isApprox(Eigen::Vector3d(0, 0, 1000)));
        QCOMPARE(s->buttons, 0x0800u);
        QCOMPARE(pressed.count(), 1);
        QCOMPARE(pressed.at(0).at(1).toString(), QStringLiteral("draw"));
        QCOMPARE(hub.heldActions("right hand"), QStringList{"draw"});

        // Pose updates keep the buttons; buttons keep the pose.
        tracker->send(pose("right hand", Eigen::Vector3d(0.1, 1.0, 0.0)));
        QCOMPARE(hub.state("right hand")->buttons, 0x0800u);
        buttonsSource->send(buttonsOf("right hand", 0x0C00));
        QVERIFY(hub.state("right hand")->position.isApprox(Eigen::Vector3d(100, 0, 1000)));
        QCOMPARE(pressed.count(), 2);
        QCOMPARE(pressed.at(1).at(1).toString(), QStringLiteral("grasp"));

        // Lost tracking: cursor invalid, everything held is released, last good pose kept.
        tracker->send(pose("right hand", Eigen::Vector3d::Zero(), false));
        QVERIFY(!hub.state("right hand")->valid);
        QVERIFY(hub.state("right hand")->position.isApprox(Eigen::Vector3d(100, 0, 1000)));
        QCOMPARE(released.count(), 2);
        QVERIFY(hub.heldActions("right hand").isEmpty());
        // Tracking back with the buttons still down: pressed again.
        tracker->send(pose("right hand", Eigen::Vector3d(0.0, 1.0, 0.0)));
        QCOMPARE(pressed.count(), 4);
        // WiiMote gone: invalid and released even though the pose is tracked.
        buttonsSource->send(buttonsOf("right hand", 0, false));
        QVERIFY(!hub.state("right hand")->valid);
        QCOMPARE(hub.state("right hand")->buttons, 0u);
        QCOMPARE(released.count(), 4);

        QCOMPARE(hub.cursorNames(), QStringList{"right hand"});
        QCOMPARE(hub.updateCount("right hand"), quint64(updated.count()));
        QVERIFY(hub.updateRateHz("right hand") >= 1.0);
        hub.removeSource(tracker);
        QCOMPARE(hub.sources().size(), 1);
    }

    void removedSourceLeavesItsCursorsUntracked() {
        CursorHub hub;
        auto* tracker = new TrackingSource;
        auto* buttonsSource = new TrackingSource;
        hub.addSource(tracker);
        hub.addSource(buttonsSource);
        hub.mapButton("right hand", 0x0800, "draw");
        QSignalSpy released(&hub, &CursorHub::actionReleased);
        tracker->send(pose("right hand", Eigen::Vector3d(0.0, 1.0, 0.0)));
        tracker->send(pose("left hand", Eigen::Vector3d(0.5, 1.0, 0.0)));
        buttonsSource->send(buttonsOf("right hand", 0x0800));
        QCOMPARE(hub.heldActions("right hand"), QStringList{"draw"});
        // The button device goes: the right hand lets go but stays tracked by the other.
        hub.removeSource(buttonsSource);
        QCOMPARE(released.count(), 1);
        QVERIFY(hub.state("right hand")->valid);
        QCOMPARE(hub.state("right hand")->buttons, 0u);
        // The tracker goes: both hands untracked, their last poses kept.
        const Eigen::Vector3d last = hub.state("left hand")->position;
        hub.removeSource(tracker);
        QVERIFY(!hub.state("right hand")->valid);
        QVERIFY(!hub.state("left hand")->valid);
        QCOMPARE(hub.state("left hand")->position, last);
        QVERIFY(hub.sources().isEmpty());
    }

    void nonFinitePoseIsNotAWildCursor() {
        CursorHub hub;
        auto* tracker = new TrackingSource;
        hub.addSource(tracker);
        tracker->send(pose("left hand", Eigen::Vector3d(1, 2, 3)));
        tracker->send(pose("left hand", Eigen::Vector3d(std::nan(""), 2, 3)));
        QVERIFY(!hub.state("left hand")->valid);
        QCOMPARE(hub.state("left hand")->position, Eigen::Vector3d(1, 2, 3));
    }

    void manualSourceIsOneMoreCursor() {
        CursorHub hub;
        auto* mouse = new ManualCursorSource("mouse");
        hub.addSource(mouse);
        hub.setCalibration("mouse",
                           CursorCalibration::optiTrackYUpMetres()); // ignored: scene space
        hub.mapButton("mouse", buttons::Primary, "draw");
        QSignalSpy pressed(&hub, &CursorHub::actionPressed);
        QSignalSpy released(&hub, &CursorHub::actionReleased);
        mouse->setPose(Eigen::Vector3d(10, 20, 30));
        mouse->press(buttons::Primary);
        mouse->release(buttons::Primary);
        QCOMPARE(pressed.count(), 1);
        QCOMPARE(released.count(), 1);
        QCOMPARE(hub.state("mouse")->position, Eigen::Vector3d(10, 20, 30));
    }

    void threeMarkerPose() {
        const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
        const Eigen::Vector3d t(5, -1, 2);
        const Eigen::Vector3d a(0, 0, 0), b(0.1, 0, 0), c(0.03, 0.05, 0);
        const auto local = poseFromThreeMarkers(a, b, c);
        const auto moved = poseFromThreeMarkers(q * a + t, q * b + t, q * c + t);
        QVERIFY(local && moved);
        QVERIFY(local->orientation.isApprox(Eigen::Quaterniond::Identity(), 1e-9) ||
                local->orientation.isApprox(Eigen::Quaterniond(-1, 0, 0, 0), 1e-9));
        QVERIFY(moved->position.isApprox(q * local->position + t, 1e-9));
        QVERIFY((moved->orientation * local->orientation.inverse())
                    .toRotationMatrix()
                    .isApprox(q.toRotationMatrix(), 1e-9));
        QVERIFY(!poseFromThreeMarkers(a, b, Eigen::Vector3d(0.2, 0, 0))); // collinear
        QVERIFY(!poseFromThreeMarkers(a, a, c));                          // coincident
        QVERIFY(!poseFromThreeMarkers(a, b, Eigen::Vector3d(std::nan(""), 0, 0)));
    }

    void natnetFramesBecomeCursors() {
        // Fed datagrams directly (the sockets are covered by tst_input_loopback).
        CursorHub hub;
        auto* optitrack = new NatNetCursorSource;
        hub.addSource(optitrack);
        optitrack->mapRigidBodyId(3, "right hand");
        optitrack->mapMarkerTriangle(10, 11, 12, "left hand");
        natnet::ServerDescription info;
        info.natnetVersion = {3, 1, 0, 0};
        optitrack->client().processDatagram(natnet::encodeServerInfo(info));
        natnet::Frame f;
        natnet::RigidBody rb;
        rb.id = 3;
        rb.position = Eigen::Vector3f(0.5f, 1.0f, 0.0f);
        f.rigidBodies.push_back(rb);
        f.labeledMarkers.push_back({10, Eigen::Vector3f(0, 0, 0), 0.01f, 0, 0});
        f.labeledMarkers.push_back({11, Eigen::Vector3f(0.1f, 0, 0), 0.01f, 0, 0});
        f.labeledMarkers.push_back({12, Eigen::Vector3f(0, 0.1f, 0), 0.01f, 0, 0});
        optitrack->client().processDatagram(natnet::encodeFrame(f, info.natnetVersion));
        QVERIFY(hub.state("right hand") && hub.state("right hand")->valid);
        QVERIFY(hub.state("right hand")->position.isApprox(Eigen::Vector3d(0.5, 1.0, 0.0), 1e-6));
        QVERIFY(hub.state("left hand") && hub.state("left hand")->valid);
        QVERIFY(
            hub.state("left hand")->position.isApprox(Eigen::Vector3d(0.1 / 3, 0.1 / 3, 0), 1e-6));
        // Body and markers gone from the next frame: both cursors invalid, poses kept.
        natnet::Frame empty;
        optitrack->client().processDatagram(natnet::encodeFrame(empty, info.natnetVersion));
        QVERIFY(!hub.state("right hand")->valid);
        QVERIFY(!hub.state("left hand")->valid);
        QVERIFY(hub.state("right hand")->position.isApprox(Eigen::Vector3d(0.5, 1.0, 0.0), 1e-6));
    }

    void recordThenReplayGivesTheSameStream() {
        QTemporaryDir dir;
        const QString path = dir.filePath("session.jsonl");
        std::vector<CursorState> original;
        {
            CursorHub hub;
            auto* right = new ManualCursorSource("right hand");
            auto* left = new ManualCursorSource("left hand");
            hub.addSource(right);
            hub.addSource(left);
            CursorRecorder recorder(&hub);
            QVERIFY(recorder.start(path));
            connect(&hub, &CursorHub::cursorUpdated, this,
                    [&](const QString& n) { original.push_back(*hub.state(n)); });
            for (int i = 0; i < 50; ++i) {
                right->setPose(
                    Eigen::Vector3d(i * 1.1, 0.1 / (i + 1), 1e-7 * i),
                    Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ())));
                if (i % 10 == 0)
                    left->setButtons(quint32(i));
                if (i == 25)
                    left->setValid(false);
                QTest::qWait(1);
            }
            recorder.stop();
            QCOMPARE(recorder.recordedCount(), quint64(original.size()));
        }
        ReplayCursorSource* replay = new ReplayCursorSource;
        QVERIFY(replay->load(path));
        QCOMPARE(replay->skippedLines(), 0);
        QCOMPARE(replay->updates().size(), original.size());
        const qint64 recordedSpanUs =
            replay->updates().back().offsetUs - replay->updates().front().offsetUs;
        QVERIFY(recordedSpanUs > 40'000);

        CursorHub hub;
        hub.addSource(replay);
        std::vector<CursorState> replayed;
        connect(&hub, &CursorHub::cursorUpdated, this,
                [&](const QString& n) { replayed.push_back(*hub.state(n)); });
        QSignalSpy finished(replay, &ReplayCursorSource::finished);
        QElapsedTimer t;
        t.start();
        replay->start(1.0); // recorded pace
        QVERIFY(finished.wait(5000));
        QVERIFY(t.nsecsElapsed() / 1000 >= recordedSpanUs * 9 / 10);
        QCOMPARE(replayed.size(), original.size());
        for (size_t i = 0; i < original.size(); ++i) {
            QCOMPARE(replayed[i].name, original[i].name);
            QCOMPARE(replayed[i].position, original[i].position);
            QCOMPARE(replayed[i].orientation.coeffs(), original[i].orientation.coeffs());
            QCOMPARE(replayed[i].buttons, original[i].buttons);
            QCOMPARE(replayed[i].valid, original[i].valid);
        }
        // As fast as possible (tests): same stream again.
        replayed.clear();
        replay->start(0.0);
        QVERIFY(finished.wait(5000));
        QCOMPARE(replayed.size(), original.size());
        QCOMPARE(replayed.back().position, original.back().position);
    }

    void replayRejectsBadFiles() {
        QTemporaryDir dir;
        QFile f(dir.filePath("bad.jsonl"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a recording\n");
        f.close();
        ReplayCursorSource replay;
        QString error;
        QVERIFY(!replay.load(f.fileName(), &error));
        QVERIFY(!replay.load(dir.filePath("missing.jsonl"), &error));
        QVERIFY(!decodeRecordedUpdate("{\"t\":1,\"name\":\"x\",\"p\":[1,2],\"q\":[1,0,0,0]}"));
        QVERIFY(!decodeRecordedUpdate("{\"t\":1,\"name\":\"x\",\"p\":[1,2,3],\"q\":[0,0,0,0]}"));
    }
};

QTEST_GUILESS_MAIN(TestCursor)
#include "tst_cursor.moc"
