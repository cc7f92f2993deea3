// Build sheets (model/BuildSheet.h): holes, string lengths, the stretched-length correction, the
// threading order (Euler trails, every string once, fewest threads) for every registered pattern,
// hook strings and the totals per colour.
#include "TestDocuments.h"

#include <model/BuildSheet.h>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <set>

using namespace model;

namespace {

/// Checks the threading of one stringing: every string exactly once, consecutive strings of a trail
/// share the hole, each step is its string walked one way or the other, runs join on one hoop.
void checkThreading(const Document& doc, const BuildSheet& sheet, const BuildSheetStringing& st) {
    const StringingThreading& th = st.threading;
    std::vector<int> visits(st.strings.size(), 0);
    for (const ThreadPath& p : th.paths) {
        QVERIFY(!p.steps.empty());
        for (size_t k = 0; k < p.steps.size(); ++k) {
            const ThreadStep& step = p.steps[k];
            QVERIFY(step.string >= 0 && step.string < int(st.strings.size()));
            ++visits[step.string];
            const BuildSheetString& s = st.strings[step.string];
            QVERIFY((step.enter == s.a && step.exit == s.b) ||
                    (step.enter == s.b && step.exit == s.a));
            if (k > 0)
                QVERIFY(p.steps[k - 1].exit == step.enter);
        }
    }
    for (int v : visits)
        QCOMPARE(v, 1);

    // Fewest trails: per connected component max(1, odd-degree holes / 2).
    std::map<std::pair<quint64, int>, int> degree;
    std::map<std::pair<quint64, int>, std::pair<quint64, int>> parent;
    std::function<std::pair<quint64, int>(std::pair<quint64, int>)> find =
        [&](std::pair<quint64, int> v) {
            if (!parent.count(v))
                parent[v] = v;
            return parent[v] == v ? v : parent[v] = find(parent[v]);
        };
    for (const BuildSheetString& s : st.strings) {
        const auto a = std::make_pair(s.a.sector.value, s.a.index);
        const auto b = std::make_pair(s.b.sector.value, s.b.index);
        ++degree[a];
        ++degree[b];
        parent[find(a)] = find(b);
    }
    std::map<std::pair<quint64, int>, int> odd;
    std::set<std::pair<quint64, int>> components;
    for (const auto& [v, d] : degree) {
        components.insert(find(v));
        if (d % 2)
            ++odd[find(v)];
    }
    int expected = 0;
    for (const auto& c : components)
        expected += std::max(1, odd[c] / 2);
    QCOMPARE(int(th.paths.size()), expected);

    // Threads use every trail once; each run joins two holes of one hoop, with the right length.
    std::vector<int> used(th.paths.size(), 0);
    for (const Thread& t : th.threads) {
        QCOMPARE(t.runsMm.size() + 1, t.paths.size());
        double strings = 0.0, runs = 0.0;
        for (size_t k = 0; k < t.paths.size(); ++k) {
            ++used[t.paths[k]];
            for (const ThreadStep& step : th.paths[t.paths[k]].steps)
                strings += st.strings[step.string].unstretchedLengthMm;
            if (k + 1 < t.paths.size()) {
                const HoleRef from = th.paths[t.paths[k]].steps.back().exit;
                const HoleRef to = th.paths[t.paths[k + 1]].steps.front().enter;
                const BuildSheetHole* a = sheet.hole(from);
                const BuildSheetHole* b = sheet.hole(to);
                QVERIFY(a && b);
                QCOMPARE(a->hoop, b->hoop);
                const BuildSheetHoop* hoop = sheet.hoop(a->hoop);
                QVERIFY(std::abs(t.runsMm[k] - hoopRunLength(a->arcLengthMm, b->arcLengthMm,
                                                             hoop->lengthMm, hoop->closed)) < 1e-9);
                runs += t.runsMm[k];
            }
        }
        QVERIFY(std::abs(t.stringsMm - strings) < 1e-6);
        QVERIFY(std::abs(t.runMm - runs) < 1e-6);
        QVERIFY(std::abs(t.lengthMm - (strings + runs + 2 * sheet.knotAllowanceMm)) < 1e-6);
    }
    for (int u : used)
        QCOMPARE(u, 1);
    Q_UNUSED(doc);
}

} // namespace

class TestBuildSheet : public QObject {
    Q_OBJECT
private slots:
    void holesMatchSectors() {
        Document doc;
        testbuild::stackedRings(doc);
        const BuildSheet sheet = makeBuildSheet(doc);
        int expected = 0;
        for (const Sector& s : doc.sectors())
            expected += s.anchorCount;
        QCOMPARE(sheet.holeCount(), expected);
        QCOMPARE(int(sheet.hoops.size()), int(doc.hoops().size()));
        for (const BuildSheetHoop& h : sheet.hoops) {
            QVERIFY(std::abs(h.lengthMm - doc.solid(h.id).length()) < 1e-9);
            for (const BuildSheetHole& hole : h.holes) {
                QCOMPARE(hole.hoop, h.id);
                QVERIFY(hole.arcLengthMm >= 0.0 && hole.arcLengthMm <= h.lengthMm);
                const auto& world = doc.anchorPoints(hole.sector);
                const auto& local = doc.localAnchorPoints(hole.sector);
                QVERIFY((hole.world - world[hole.index]).norm() < 1e-12);
                QVERIFY((hole.local - local[hole.index]).norm() < 1e-12);
                QCOMPARE(hole.sideDeg, doc.sector(hole.sector)->sideDeg);
                // The arc length names the hole: the solid at (s, side) is the hole.
                const Vec3 p =
                    doc.solid(h.id)
                        .evaluate(hole.arcLengthMm, hole.sideDeg * std::numbers::pi / 180.0)
                        .position;
                QVERIFY2((p - hole.local).norm() < 1e-6,
                         qPrintable(QString::number((p - hole.local).norm())));
            }
        }
    }

    void reverseAndWrappingSectors() {
        Document doc;
        const HoopId a =
            testbuild::push<AddHoopCommand>(doc, testbuild::smallRing(300, {0, 0, 0}))->hoopId();
        Sector s;
        s.hoop = a;
        s.anchorCount = 10;
        s.start = 0.8;
        s.end = 0.3; // wraps past the datum
        s.direction = SectorDirection::Reverse;
        s.sideDeg = 45.0;
        testbuild::push<AddSectorCommand>(doc, s);
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.holeCount(), 10);
        const BuildSheetHoop& h = sheet.hoops.front();
        QCOMPARE(h.sectors.front().startMm, 0.8 * h.lengthMm);
        QVERIFY(std::abs(h.sectors.front().endMm - 0.3 * h.lengthMm) < 1e-9);
        // Reverse: hole 0 sits in the last cell, at 0.8 + 9.5/10 * 0.5 = 1.275 -> 0.275.
        QVERIFY(std::abs(h.holes.front().arcLengthMm - 0.275 * h.lengthMm) < 1e-9);
        QVERIFY(std::abs(h.holes.back().arcLengthMm - 0.825 * h.lengthMm) < 1e-9);
        for (const BuildSheetHole& hole : h.holes) {
            const Vec3 p = doc.solid(a).evaluate(hole.arcLengthMm, std::numbers::pi / 4).position;
            QVERIFY((p - hole.local).norm() < 1e-6);
        }
    }

    void designLengthIsHoleDistance() {
        Document doc;
        testbuild::stackedRings(doc);
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.stringCount(), doc.stringCount());
        for (const BuildSheetStringing& st : sheet.stringings) {
            QCOMPARE(st.strings.size(), doc.strings(st.id).size());
            for (const BuildSheetString& s : st.strings) {
                const Vec3 a = doc.anchorPoints(s.a.sector)[s.a.index];
                const Vec3 b = doc.anchorPoints(s.b.sector)[s.b.index];
                QVERIFY(std::abs(s.designLengthMm - (a - b).norm()) < 1e-9);
                QVERIFY(std::abs(s.designLengthMm - doc.strings(st.id)[s.index].length) < 1e-9);
                QVERIFY(!s.hasTension);
                QCOMPARE(s.unstretchedLengthMm, s.designLengthMm);
                QVERIFY(std::abs(s.cutLengthMm - (s.designLengthMm + 2 * kDefaultKnotAllowanceMm)) <
                        1e-9);
            }
        }
    }

    void stretchCorrection() {
        // L / (1 + T / EA): 1000 mm under 20 N with EA = 2000 N is cut from 1000 / 1.01.
        QVERIFY(std::abs(unstretchedLength(1000.0, 20.0, 2000.0) - 1000.0 / 1.01) < 1e-12);
        QCOMPARE(unstretchedLength(1000.0, 0.0, 2000.0), 1000.0);
        QCOMPARE(unstretchedLength(1000.0, -3.0, 2000.0), 1000.0); // slack: no correction
        QCOMPARE(unstretchedLength(1000.0, 5.0, 0.0), 1000.0);
        QCOMPARE(unstretchedLength(1000.0, std::nan(""), 2000.0), 1000.0);

        Document doc;
        const testbuild::Sample sample = testbuild::stackedRings(doc);
        BuildSheetOptions options;
        options.knotAllowanceMm = 25.0;
        const StringingId id = sample.stringings[0];
        std::vector<double> tensions(doc.strings(id).size());
        for (size_t k = 0; k < tensions.size(); ++k)
            tensions[k] = 2.0 * k;
        options.tensionsN.insert(id, tensions);
        options.hookTensionsN.insert(sample.hooks[0], 7.5);
        const BuildSheet sheet = makeBuildSheet(doc, options);
        QVERIFY(sheet.withTensions);
        QCOMPARE(sheet.knotAllowanceMm, 25.0);
        const double ea = doc.stringing(id)->material.stiffnessEaN;
        for (const BuildSheetString& s : sheet.stringings[0].strings) {
            QVERIFY(s.hasTension);
            QCOMPARE(s.tensionN, tensions[s.index]);
            const double expected = s.designLengthMm / (1.0 + s.tensionN / ea) + 2 * 25.0;
            QVERIFY(std::abs(s.cutLengthMm - expected) < 1e-9);
            if (s.index > 0)
                QVERIFY(s.cutLengthMm < s.designLengthMm + 50.0);
        }
        for (const BuildSheetString& s : sheet.stringings[1].strings)
            QVERIFY(!s.hasTension);
        QVERIFY(sheet.hooks[0].hasTension);
        QCOMPARE(sheet.hooks[0].tensionN, 7.5);
        QVERIFY(!sheet.hooks[1].hasTension);

        options.knotAllowanceMm = -4.0; // clamped
        QCOMPARE(makeBuildSheet(doc, options).knotAllowanceMm, 0.0);
    }

    void hookStrings() {
        Document doc;
        const testbuild::Sample sample = testbuild::stackedRings(doc);
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.hooks.size(), sample.hooks.size());
        for (const BuildSheetHookString& h : sheet.hooks) {
            const Hook* hook = doc.hook(h.id);
            QCOMPARE(h.documentLengthMm, hook->lengthMm);
            QVERIFY(std::abs(h.designDistanceMm -
                             (hook->position - doc.hookAttachmentPoint(h.id)).norm()) < 1e-9);
            QCOMPARE(h.cutLengthMm, hook->lengthMm + 2 * kDefaultKnotAllowanceMm);
        }
    }

    void pretensionShortensTheCut() {
        Document doc;
        const testbuild::Sample sample = testbuild::stackedRings(doc);
        Stringing st = *doc.stringing(sample.stringings[0]);
        st.material.pretensionN = 20.0; // EA 2000 N: 1 % stretch
        doc.undoStack().push(new EditStringMaterialCommand(doc, st.id, st.material));
        Hook hook = *doc.hook(sample.hooks[0]);
        hook.pretensionN = 20.0; // hook strings: EA kHookStringEaN (2000 N)
        doc.undoStack().push(new EditHookCommand(doc, hook));
        const BuildSheet sheet = makeBuildSheet(doc);
        for (const BuildSheetStringing& s : sheet.stringings) {
            const bool prestressed = s.id == st.id;
            for (const BuildSheetString& string : s.strings) {
                const double expected =
                    prestressed ? string.designLengthMm / 1.01 : string.designLengthMm;
                QVERIFY(std::abs(string.unstretchedLengthMm - expected) < 1e-9);
                QCOMPARE(string.hasTension, prestressed);
                QVERIFY(std::abs(string.cutLengthMm - (expected + 2 * kDefaultKnotAllowanceMm)) <
                        1e-9);
            }
        }
        for (const BuildSheetHookString& h : sheet.hooks) {
            const double length = doc.hook(h.id)->lengthMm;
            const double expected =
                h.id == hook.id ? length / (1.0 + 20.0 / kHookStringEaN) : length;
            QVERIFY(std::abs(h.cutLengthMm - (expected + 2 * kDefaultKnotAllowanceMm)) < 1e-9);
        }
    }

    void hoopRuns() {
        QCOMPARE(hoopRunLength(10.0, 990.0, 1000.0, true), 20.0);   // the short way round the seam
        QCOMPARE(hoopRunLength(10.0, 990.0, 1000.0, false), 980.0); // an open hoop has no way round
        QCOMPARE(hoopRunLength(300.0, 100.0, 1000.0, true), 200.0);
        QCOMPARE(hoopRunLength(0.0, 1000.0, 1000.0, true), 0.0);
    }

    void eulerTrailsOfSmallGraphs() {
        // A path 0-1-2-3: one trail. A star with 4 leaves: 4 odd vertices -> 2 trails.
        // Two separate edges: 2 trails. A triangle: one closed trail.
        QCOMPARE(eulerTrails(4, {{0, 1}, {1, 2}, {2, 3}}).size(), size_t(1));
        QCOMPARE(eulerTrails(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}).size(), size_t(2));
        QCOMPARE(eulerTrails(4, {{0, 1}, {2, 3}}).size(), size_t(2));
        const auto triangle = eulerTrails(3, {{0, 1}, {1, 2}, {2, 0}});
        QCOMPARE(triangle.size(), size_t(1));
        QCOMPARE(triangle[0].size(), size_t(3));
        QVERIFY(eulerTrails(0, {}).empty());
        QVERIFY(eulerTrails(2, {{0, 5}}).empty()); // bad vertex: nothing, no crash
    }

    void threadingEveryPattern_data() {
        QTest::addColumn<QString>("pattern");
        QTest::addColumn<int>("fromCount");
        QTest::addColumn<int>("toCount");
        for (const QString& name : PatternRegistry::instance().names())
            for (auto [n, m] :
                 {std::pair{12, 12}, std::pair{7, 7}, std::pair{8, 5}, std::pair{3, 9}})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2x%3").arg(name).arg(n).arg(m)))
                    << name << n << m;
    }

    void threadingEveryPattern() {
        QFETCH(QString, pattern);
        QFETCH(int, fromCount);
        QFETCH(int, toCount);
        Document doc;
        const HoopId a =
            testbuild::push<AddHoopCommand>(doc, testbuild::smallRing(300, {0, 0, 500}))->hoopId();
        const HoopId b =
            testbuild::push<AddHoopCommand>(doc, testbuild::smallRing(200, {0, 0, 200}))->hoopId();
        const SectorId sa = testbuild::addSector(doc, a, fromCount);
        const SectorId sb = testbuild::addSector(doc, b, toCount, 0.1, 0.6);
        testbuild::addStringing(doc, sa, sb, pattern);
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.stringings.size(), size_t(1));
        QVERIFY(!sheet.stringings[0].strings.empty());
        checkThreading(doc, sheet, sheet.stringings[0]);
        // Two hoops: every trail ends on one of them, so the trails join into one thread.
        QCOMPARE(sheet.stringings[0].threading.threads.size(), size_t(1));
    }

    void zigzagIsOneTrail() {
        Document doc;
        const HoopId a =
            testbuild::push<AddHoopCommand>(doc, testbuild::smallRing(300, {0, 0, 500}))->hoopId();
        const HoopId b =
            testbuild::push<AddHoopCommand>(doc, testbuild::smallRing(300, {0, 0, 200}))->hoopId();
        testbuild::addStringing(doc, testbuild::addSector(doc, a, 10),
                                testbuild::addSector(doc, b, 10), "zigzag");
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.stringings[0].threading.paths.size(), size_t(1));
        QCOMPARE(sheet.stringings[0].threading.paths[0].steps.size(), size_t(19));
        QCOMPARE(sheet.stringings[0].threading.threads[0].runMm, 0.0);
        // basic: N separate strings -> N trails, joined by N-1 runs of one hole spacing each.
        Document basic;
        const HoopId c =
            testbuild::push<AddHoopCommand>(basic, testbuild::smallRing(300, {0, 0, 500}))
                ->hoopId();
        const HoopId d =
            testbuild::push<AddHoopCommand>(basic, testbuild::smallRing(300, {0, 0, 200}))
                ->hoopId();
        testbuild::addStringing(basic, testbuild::addSector(basic, c, 10),
                                testbuild::addSector(basic, d, 10), "basic");
        const BuildSheet b2 = makeBuildSheet(basic);
        const StringingThreading& th = b2.stringings[0].threading;
        QCOMPARE(th.paths.size(), size_t(10));
        QCOMPARE(th.threads.size(), size_t(1));
        const double spacing = b2.hoops[0].lengthMm / 10;
        for (double run : th.threads[0].runsMm)
            QVERIFY(std::abs(run - spacing) < 1e-6);
        checkThreading(basic, b2, b2.stringings[0]);
    }

    void sampleAndExamplesThreading() {
        QStringList files{QString()};
        const QDir examples(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                            "/resources/examples");
        for (const QString& f : examples.entryList({"*.sculpt"}, QDir::Files, QDir::Name))
            files << examples.filePath(f);
        for (const QString& file : files) {
            Document doc;
            if (file.isEmpty())
                testbuild::stackedRings(doc);
            else
                QVERIFY2(doc.load(file), qPrintable(file));
            const BuildSheet sheet = makeBuildSheet(doc);
            for (const BuildSheetStringing& st : sheet.stringings) {
                checkThreading(doc, sheet, st);
                if (QTest::currentTestFailed())
                    qWarning() << "in" << file << st.name;
            }
        }
    }

    void totalsAddUp() {
        Document doc;
        const testbuild::Sample sample = testbuild::stackedRings(doc);
        // Give the second stringing the first one's colour, and add a third in another colour.
        Stringing second = *doc.stringing(sample.stringings[1]);
        second.colour = doc.stringing(sample.stringings[0])->colour;
        testbuild::push<EditStringingCommand>(doc, second);
        Stringing third;
        third.from = sample.sectors[0];
        third.to = sample.sectors[3];
        third.colour = QColor("#ff8800");
        testbuild::push<AddStringingCommand>(doc, third);
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.totals.size(), size_t(2));
        int strings = 0;
        double cut = 0.0, design = 0.0, threaded = 0.0;
        for (const ColourTotal& t : sheet.totals) {
            strings += t.strings;
            cut += t.cutLengthMm;
            design += t.designLengthMm;
            threaded += t.threadedLengthMm;
            double c = 0.0, thr = 0.0, run = 0.0;
            int n = 0, paths = 0, threads = 0;
            for (const BuildSheetStringing& st : sheet.stringings) {
                if (st.colour != t.colour)
                    continue;
                n += int(st.strings.size());
                for (const BuildSheetString& s : st.strings)
                    c += s.cutLengthMm;
                paths += int(st.threading.paths.size());
                threads += int(st.threading.threads.size());
                for (const Thread& th : st.threading.threads) {
                    thr += th.lengthMm;
                    run += th.runMm;
                }
            }
            QCOMPARE(t.strings, n);
            QVERIFY(std::abs(t.cutLengthMm - c) < 1e-6);
            QVERIFY(std::abs(t.threadedLengthMm - thr) < 1e-6);
            QVERIFY(std::abs(t.runLengthMm - run) < 1e-6);
            QCOMPARE(t.paths, paths);
            QCOMPARE(t.threads, threads);
            // Every string cut alone: its design length plus two knots.
            QVERIFY(std::abs(t.cutLengthMm -
                             (t.designLengthMm + t.strings * 2 * sheet.knotAllowanceMm)) < 1e-6);
        }
        QCOMPARE(sheet.totals[0].stringings, 2);
        QCOMPARE(strings, doc.stringCount());
        QVERIFY(std::abs(design - doc.totalStringLength()) < 1e-6);
        QVERIFY(cut > design);
        QVERIFY(threaded > 0.0);
    }

    void emptyDocument() {
        Document doc;
        const BuildSheet sheet = makeBuildSheet(doc);
        QCOMPARE(sheet.holeCount(), 0);
        QCOMPARE(sheet.stringCount(), 0);
        QVERIFY(sheet.totals.empty());
    }
};

QTEST_GUILESS_MAIN(TestBuildSheet)
#include "tst_buildsheet.moc"
