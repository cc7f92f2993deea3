// Tests of physics/Diagnosis.h and physics/SuggestHooks.h, and of the `check` and `suggest`
// commands that print them (app/cli/CheckCli.cpp, SuggestCli.cpp, compiled in): every cause on a
// small constructed design with its suggestion, the empty scene, an elastic solve that did not
// converge (no figure shown as a result), `suggest` on cannot_hang_as_drawn and on a ring held by
// one hook at its rim (stable afterwards, parts untouched to 1e-9 mm), and `suggest` refusing the
// twisting tower with the twist cause.
#include "CheckCli.h"
#include "DocumentScenes.h"
#include "SuggestCli.h"

#include <physics/Diagnosis.h>
#include <physics/DocumentPhysics.h>
#include <physics/SuggestHooks.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <memory>

using namespace docscenes;
using physics::ProblemCause;

namespace {

struct Run {
    int code = -1;
    QString out;
    QString err;
};

Run cli(int (*command)(const QStringList&, QTextStream&, QTextStream&), const QStringList& args) {
    Run r;
    QTextStream out(&r.out), err(&r.err);
    r.code = command(args, out, err);
    out.flush();
    err.flush();
    return r;
}

std::unique_ptr<model::Document> documentOf(model::DocumentData data) {
    auto d = std::make_unique<model::Document>();
    d->reset(std::move(data));
    return d;
}

struct Diagnosed {
    physics::AdapterMap map;
    physics::Scene scene;
    physics::DocumentVerdict verdict;
    physics::Diagnosis diagnosis;
};

Diagnosed diagnoseStatic(const model::Document& d) {
    Diagnosed r;
    r.scene = physics::sceneFromDocument(d, {}, &r.map);
    r.verdict = physics::reportStatic(d, r.map, r.scene, physics::analyse(r.scene));
    r.diagnosis = physics::diagnose(d, r.map, r.scene, r.verdict);
    return r;
}

const physics::Problem* find(const physics::Diagnosis& d, ProblemCause cause) {
    const auto it = std::find_if(d.problems.begin(), d.problems.end(),
                                 [&](const physics::Problem& p) { return p.cause == cause; });
    return it == d.problems.end() ? nullptr : &*it;
}

QString describe(const physics::Diagnosis& d) {
    QStringList s{d.headline};
    for (const physics::Problem& p : d.problems)
        s << physics::causeId(p.cause) + ": " + p.text;
    return s.join('\n');
}

QString example(const QString& name) {
    return sourceDir() + "/resources/examples/" + name;
}

/// A horizontal ring (Ø 300 mm at z 600) held by one vertical hook tied at its rim: it tips.
model::DocumentData ringOnOneRimHook() {
    model::DocumentData d;
    d.hoops.push_back(ring(1, "Tipping ring", 300, 6, {0, 0, 600}));
    d.hooks.push_back(hook(2, "Rim hook", model::HoopId(1), {150, 0, 900}, {150, 0, 0}, 300));
    d.nextId = 3;
    return d;
}

/// The two rings of twoRings() strung `shifted 3`: every string leans the same way.
model::DocumentData twistingPair() {
    model::DocumentData d = twoRings(12);
    d.stringings[0].pattern.name = "shifted";
    d.stringings[0].pattern.parameters = {{"k", 3}};
    return d;
}

/// Every part's pose, sector, stringing identical to 1e-9 mm (suggest changes hooks only).
void comparePartsAndStrings(const model::Document& before, const model::Document& after) {
    QCOMPARE(after.hoops().size(), before.hoops().size());
    for (size_t i = 0; i < before.hoops().size(); ++i) {
        const model::Hoop& a = before.hoops()[i];
        const model::Hoop& b = after.hoops()[i];
        QCOMPARE(b.id, a.id);
        QVERIFY((b.pose.position - a.pose.position).norm() <= 1e-9);
        QVERIFY((b.pose.rotation.coeffs() - a.pose.rotation.coeffs()).norm() <= 1e-12);
        QVERIFY((after.hoopTransform(b.id).matrix() - before.hoopTransform(a.id).matrix()).norm() <=
                1e-9);
    }
    QCOMPARE(after.sectors().size(), before.sectors().size());
    QCOMPARE(after.stringings().size(), before.stringings().size());
    for (size_t i = 0; i < before.stringings().size(); ++i) {
        const auto& sa = before.strings(before.stringings()[i].id);
        const auto& sb = after.strings(after.stringings()[i].id);
        QCOMPARE(sb.size(), sa.size());
        for (size_t k = 0; k < sa.size(); ++k) {
            QVERIFY((sb[k].a - sa[k].a).norm() <= 1e-9);
            QVERIFY((sb[k].b - sa[k].b).norm() <= 1e-9);
        }
    }
}

} // namespace

class TestDiagnosis : public QObject {
    Q_OBJECT
private slots:
    void causeIdsAreStable() {
        QCOMPARE(physics::causeId(ProblemCause::NotHeld), QString("not_held"));
        QCOMPARE(physics::causeId(ProblemCause::Twist), QString("twist"));
        QCOMPARE(physics::causeId(ProblemCause::MustTurn), QString("must_turn"));
        QCOMPARE(physics::causeId(ProblemCause::Overloaded), QString("overloaded"));
        QCOMPARE(physics::causeId(ProblemCause::SlackStrings), QString("slack_strings"));
        QCOMPARE(physics::causeId(ProblemCause::Touching), QString("touching"));
        QCOMPARE(physics::causeId(ProblemCause::ElasticNotConverged),
                 QString("elastic_not_converged"));
        QCOMPARE(physics::causeId(ProblemCause::EmptyScene), QString("empty_scene"));
    }

    void stableDesignHasAStableHeadline() {
        const auto d = documentOf(stableHangingPair());
        const Diagnosed r = diagnoseStatic(*d);
        QVERIFY(r.diagnosis.stable);
        QVERIFY2(r.diagnosis.headline.startsWith("Stable: it hangs as drawn — 2 parts"),
                 qPrintable(r.diagnosis.headline));
        QVERIFY(r.diagnosis.headline.contains(" mm"));
        QVERIFY(std::none_of(r.diagnosis.problems.begin(), r.diagnosis.problems.end(),
                             [](const physics::Problem& p) { return p.blocking; }));
        QCOMPARE(r.diagnosis.partsByDistance.size(), size_t(2));
        for (const physics::PartDistance& p : r.diagnosis.partsByDistance) {
            QCOMPARE(p.status, QString("holds"));
            QVERIFY(p.displacementMm.has_value());
        }
    }

    void notHeld() {
        const auto d = documentOf(twoRings(12, false));
        const Diagnosed r = diagnoseStatic(*d);
        QVERIFY(!r.diagnosis.stable);
        const physics::Problem& p = r.diagnosis.problems.front();
        QCOMPARE(p.cause, ProblemCause::NotHeld);
        QVERIFY(p.blocking);
        QCOMPARE(p.partNames, QStringList{"Bottom ring"});
        QCOMPARE(p.parts.front(), model::HoopId(2));
        QVERIFY2(p.text.contains("no string or hook leads from it") && p.text.contains(" N)"),
                 qPrintable(p.text));
        // A ring's centre of mass is in its opening: hooks around it, not one above it.
        QVERIFY2(p.suggestion.contains("Hang Bottom ring from points around the vertical"),
                 qPrintable(p.suggestion));
        QVERIFY(p.suggestion.contains("stringsculpt-cli suggest"));
        QVERIFY2(r.diagnosis.headline == "Unstable: Bottom ring is not held by anything",
                 qPrintable(r.diagnosis.headline));
        // Farthest from holding first.
        QCOMPARE(r.diagnosis.partsByDistance.front().name, QString("Bottom ring"));
        QCOMPARE(r.diagnosis.partsByDistance.front().status, QString("not held"));
        QCOMPARE(r.diagnosis.partsByDistance.back().status, QString("holds"));
    }

    void twist() {
        const auto d = documentOf(twistingPair());
        const Diagnosed r = diagnoseStatic(*d);
        QVERIFY(!r.diagnosis.stable);
        const physics::Problem* p = find(r.diagnosis, ProblemCause::Twist);
        QVERIFY2(p, qPrintable(describe(r.diagnosis)));
        QCOMPARE(r.diagnosis.problems.front().cause, ProblemCause::Twist);
        QVERIFY(p->partNames.contains("Bottom ring"));
        QCOMPARE(p->strings.size(), size_t(1));
        QCOMPARE(p->strings.front().name, QString("Drop"));
        QCOMPARE(p->strings.front().count, 12);
        QVERIFY2(p->suggestion.contains("shifted 3 → self_reversible 3") &&
                     p->suggestion.contains("shifted_mirror 3"),
                 qPrintable(p->suggestion));
        QVERIFY2(r.diagnosis.headline.contains("untwists"), qPrintable(r.diagnosis.headline));
        QVERIFY(std::abs(physics::stringingLean(r.map, r.scene, model::StringingId(5))) > 0.99);
        // Both rulings at once cancel: no twist, it hangs.
        model::DocumentData crossed = twistingPair();
        crossed.stringings[0].pattern.name = "self_reversible";
        crossed.stringings[0].pattern.parameters = {{"k", 3}};
        const auto c = documentOf(crossed);
        const Diagnosed rc = diagnoseStatic(*c);
        QVERIFY2(rc.diagnosis.stable, qPrintable(describe(rc.diagnosis)));
        QVERIFY(std::abs(physics::stringingLean(rc.map, rc.scene, model::StringingId(5))) < 1e-6);
    }

    void mustTurnSuggestsAHookAboveTheCentreOfMass() {
        model::DocumentData data = oneHook();
        data.hooks[0].localPoint = Vec3(100, 0, 0); // tied at the side (world (100, 0, 500))
        data.hooks[0].position = Vec3(100, 0, 800);
        const auto d = documentOf(data);
        const Diagnosed r = diagnoseStatic(*d);
        const physics::Problem& p = r.diagnosis.problems.front();
        QCOMPARE(p.cause, ProblemCause::MustTurn);
        QCOMPARE(p.partNames, QStringList{"Pendant"});
        QCOMPARE(p.hookNames, QStringList{"Hook"});
        QVERIFY2(p.text.contains("cannot hang as drawn") && p.text.contains("% of its weight"),
                 qPrintable(p.text));
        // The upright ring's top lies on the vertical through its centre of mass (0, 0, 500).
        QVERIFY2(p.suggestion.contains("straight above its centre of mass (0.0, 0.0, 500.0) mm"),
                 qPrintable(p.suggestion));
        QVERIFY2(p.suggestion.contains("a vertical hook at (0.0, 0.0, "), qPrintable(p.suggestion));
        double off = -1.0;
        const Eigen::Vector3d tie = physics::surfacePointNearestVertical(
            *d, model::HoopId(1), {0, 0, 500}, Vec3::UnitZ(), &off);
        QVERIFY(off < 1.0);
        QVERIFY(tie.z() > 600.0); // the top of the tube, above the centreline
        QVERIFY2(r.diagnosis.headline.startsWith("Unstable: Pendant must swing or tip to hang"),
                 qPrintable(r.diagnosis.headline));
    }

    void overloaded() {
        model::DocumentData data = stableHangingPair();
        data.stringings[0].material.breakingLoadN = 0.01;
        const auto d = documentOf(data);
        const Diagnosed r = diagnoseStatic(*d);
        const physics::Problem* p = find(r.diagnosis, ProblemCause::Overloaded);
        QVERIFY2(p, qPrintable(describe(r.diagnosis)));
        QCOMPARE(p->strings.front().name, QString("Vertical strings"));
        QCOMPARE(p->strings.front().count, 24);
        QCOMPARE(p->strings.front().indices.size(), size_t(24));
        QVERIFY2(p->text.contains("reach their breaking load") && p->text.contains("0.0 N"),
                 qPrintable(p->text));
        QVERIFY2(p->suggestion.contains("rated for at least"), qPrintable(p->suggestion));
    }

    void slackStringsAreAdvice() {
        const auto d = documentOf(cannotHangAsDrawn());
        const Diagnosed r = diagnoseStatic(*d);
        const physics::Problem* p = find(r.diagnosis, ProblemCause::SlackStrings);
        QVERIFY2(p, qPrintable(describe(r.diagnosis)));
        QVERIFY(!p->blocking);
        QCOMPARE(p->strings.front().name, QString("Sideways"));
        QVERIFY(p->strings.front().count > 0);
        QVERIFY(p->text.contains("carry nothing"));
        QVERIFY(!p->suggestion.isEmpty());
        // Advice comes after what makes it unstable.
        QVERIFY(r.diagnosis.problems.front().blocking);
        QCOMPARE(r.diagnosis.problems.front().cause, ProblemCause::MustTurn);
    }

    void touchingFromTheSimulation() {
        const auto d = documentOf(twoRings(12, false)); // the bottom ring falls to the ground
        physics::VerdictOptions options;
        options.settle.maxSeconds = 2.0;
        physics::AdapterMap map;
        const physics::Scene scene = physics::sceneFromDocument(*d, {}, &map);
        const physics::DocumentVerdict v =
            physics::reportVerdict(*d, map, scene, physics::checkStability(scene, options));
        const physics::Diagnosis diagnosis = physics::diagnose(*d, map, scene, v);
        const physics::Problem* p = find(diagnosis, ProblemCause::Touching);
        QVERIFY2(p, qPrintable(describe(diagnosis)));
        QVERIFY(!p->blocking);
        QVERIFY(p->partNames.contains("Bottom ring"));
        QVERIFY2(p->text.contains("ground"), qPrintable(p->text));
        QVERIFY(!p->suggestion.isEmpty());
        QCOMPARE(diagnosis.problems.front().cause, ProblemCause::NotHeld);
    }

    void emptyScene() {
        model::Document empty;
        const physics::DocumentVerdict v = physics::analyseDocument(empty);
        QVERIFY(v.empty);
        QVERIFY(!v.stable);
        QVERIFY(v.valid);
        const Diagnosed r = diagnoseStatic(empty);
        QVERIFY(r.diagnosis.empty);
        QVERIFY(!r.diagnosis.stable);
        QCOMPARE(r.diagnosis.headline, QString("Nothing to check: the scene is empty"));
        QCOMPARE(r.diagnosis.problems.front().cause, ProblemCause::EmptyScene);

        QTemporaryDir dir;
        const QString file = dir.filePath("empty.sculpt");
        QVERIFY(empty.save(file));
        const Run text = cli(runCheckCommand, {file});
        QCOMPARE(text.code, 0);
        QCOMPARE(text.out, QString("Nothing to check: the scene is empty\n"));
        QVERIFY(!text.out.contains("STABLE"));
        const Run json = cli(runCheckCommand, {file, "--json"});
        const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
        QCOMPARE(o["empty"].toBool(), true);
        QCOMPARE(o["stable"].toBool(), false);
        QCOMPARE(o["headline"].toString(), QString("Nothing to check: the scene is empty"));
        const Run suggest = cli(runSuggestCommand, {file, "--out", dir.filePath("out.sculpt")});
        QCOMPARE(suggest.code, 1);
        QVERIFY(!QFile::exists(dir.filePath("out.sculpt")));
    }

    void unconvergedElasticIsNotShownAsAResult() {
        model::Document tower;
        QVERIFY(tower.load(example("unstable_twisting_tower.sculpt")));
        const Diagnosed r = diagnoseStatic(tower);
        QVERIFY(r.verdict.statics.elastic.solved);
        QVERIFY(!r.verdict.statics.elastic.converged);
        QVERIFY(!r.verdict.elasticConverged);
        QVERIFY(!r.diagnosis.elasticFiguresValid);
        const physics::Problem* p = find(r.diagnosis, ProblemCause::ElasticNotConverged);
        QVERIFY(p);
        QVERIFY2(p->text.contains("did not converge") && p->text.contains("Newton iteration") &&
                     p->text.contains(
                         QString("after %1 iterations").arg(r.verdict.statics.elastic.iterations)),
                 qPrintable(p->text));
        for (const physics::PartDistance& d : r.diagnosis.partsByDistance) {
            QVERIFY(!d.displacementMm.has_value());
            QVERIFY(!d.rotationDeg.has_value());
        }
        double peakDesign = 0.0;
        for (const physics::CableStatic& c : r.verdict.statics.cables)
            peakDesign = std::max(peakDesign, c.designTension);
        QVERIFY(std::abs(r.verdict.peakTensionN - peakDesign) <=
                1e-12); // the NNLS tensions, not the unconverged ones
        for (const physics::HoopReport& h : r.verdict.hoops)
            QCOMPARE(h.staticDisplacementMm, 0.0);
        QVERIFY(!r.diagnosis.headline.contains("°")); // no turn figure from the unconverged poses

        const Run text = cli(runCheckCommand, {example("unstable_twisting_tower.sculpt")});
        QCOMPARE(text.code, 1);
        QVERIFY(text.out.contains("static sag - (the elastic solve did not converge)"));
        QVERIFY(!text.out.contains(QRegularExpression("static sag [0-9]")));
        const Run json =
            cli(runCheckCommand, {example("unstable_twisting_tower.sculpt"), "--json"});
        const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
        QVERIFY(o["hoops"].toArray().first().toObject()["static_displacement_mm"].isNull());
        QVERIFY(o["static"].toObject()["max_displacement_mm"].isNull());
        QCOMPARE(o["elastic_figures_valid"].toBool(), false);
    }

    void checkTextAndJson() {
        const Run text = cli(runCheckCommand, {example("cannot_hang_as_drawn.sculpt")});
        QCOMPARE(text.code, 1);
        const QStringList lines = text.out.split('\n');
        QVERIFY2(lines[0].startsWith("UNSTABLE: Side ring must swing or tip to hang"),
                 qPrintable(lines[0]));
        QVERIFY(lines[1].startsWith("Problems ("));
        QVERIFY2(lines[2].contains("1. [must_turn]"), qPrintable(lines[2]));
        QVERIFY(lines[3].contains("Suggestion: "));
        QVERIFY(text.out.contains(
            "Parts by distance from holding (2):\n  Side ring: cannot hang as drawn"));

        const Run json = cli(runCheckCommand, {example("cannot_hang_as_drawn.sculpt"), "--json"});
        const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
        QCOMPARE(
            o["headline"].toString(),
            QString(
                "Unstable: Side ring must swing or tip to hang (residual 100.0 % of its weight)"));
        const QJsonArray problems = o["problems"].toArray();
        QVERIFY(!problems.isEmpty());
        const QJsonObject first = problems.first().toObject();
        for (const char* key : {"cause", "text", "parts", "strings", "hooks", "suggestion"})
            QVERIFY2(first.contains(key), key);
        QCOMPARE(first["cause"].toString(), QString("must_turn"));
        QCOMPARE(first["parts"].toArray().first().toObject()["name"].toString(),
                 QString("Side ring"));
        const QJsonArray parts = o["parts_by_distance"].toArray();
        QCOMPARE(parts.size(), 2);
        QCOMPARE(parts.first().toObject()["name"].toString(), QString("Side ring"));
        QVERIFY(parts.first().toObject()["residual_fraction"].toDouble() > 0.99);
        QVERIFY(o.contains("reasons") && o.contains("hoops") &&
                o.contains("static")); // the old keys stay
    }

    void suggestFixesCannotHangAsDrawn() {
        QTemporaryDir dir;
        const QString out = dir.filePath("fixed.sculpt");
        const Run r = cli(runSuggestCommand,
                          {example("cannot_hang_as_drawn.sculpt"), "--out", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["ok"].toBool(), true);
        QCOMPARE(o["written"].toBool(), true);
        QVERIFY(o["new_hooks"].toInt() >= 1 && o["new_hooks"].toInt() <= 3);
        const Run check = cli(runCheckCommand, {out});
        QVERIFY2(check.code == 0 && check.out.startsWith("STABLE: "), qPrintable(check.out));
        model::Document before, after;
        QVERIFY(before.load(example("cannot_hang_as_drawn.sculpt")));
        QVERIFY(after.load(out));
        comparePartsAndStrings(before, after);
        const physics::DocumentVerdict v = physics::analyseDocument(after);
        for (const physics::HoopReport& h : v.hoops)
            QVERIFY2(h.residualFraction <= 1e-6, qPrintable(h.name));
        // The new hooks hang straight down from above the sculpture.
        for (const model::Hook& h : after.hooks()) {
            if (before.hook(h.id))
                continue;
            const Vec3 tie = after.hookAttachmentPoint(h.id);
            QVERIFY((h.position - tie).head<2>().norm() <= 1e-9);
            QVERIFY(h.position.z() >= before.bounds().max().z());
            QVERIFY(std::abs(h.lengthMm - (h.position - tie).norm()) <= 1e-9);
        }
    }

    void suggestFixesARingOnOneRimHook() {
        const auto d = documentOf(ringOnOneRimHook());
        QVERIFY(!physics::analyseDocument(*d).staticStable);
        const physics::SuggestHooksResult s = physics::suggestHooks(*d);
        QVERIFY2(s.ok, qPrintable(s.message + "\n" + s.causeText));
        QVERIFY(s.changed);
        QVERIFY(s.newHooks >= 1 && s.newHooks <= 3);
        QVERIFY(s.after.stable);

        QTemporaryDir dir;
        const QString in = dir.filePath("one_hook.sculpt"), out = dir.filePath("fixed.sculpt");
        QVERIFY(d->save(in));
        const Run r = cli(runSuggestCommand, {in, "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.startsWith("FIXED: "), qPrintable(r.out));
        const Run check = cli(runCheckCommand, {out});
        QVERIFY2(check.code == 0, qPrintable(check.out));
        model::Document after;
        QVERIFY(after.load(out));
        comparePartsAndStrings(*d, after);
        // Too few new hooks allowed: refused, nothing written.
        const QString none = dir.filePath("none.sculpt");
        const Run refused = cli(runSuggestCommand, {in, "--out", none, "--max-new-hooks", "0"});
        QCOMPARE(refused.code, 1);
        QVERIFY(!QFile::exists(none));
        QVERIFY2(refused.out.contains("--max-new-hooks"), qPrintable(refused.out));
    }

    void suggestMovesASlackHookRatherThanAddingOne() {
        model::DocumentData data = oneHook();
        data.hooks[0].localPoint = Vec3(100, 0, 0);
        data.hooks[0].position = Vec3(100, 0, 800);
        const auto d = documentOf(data);
        const physics::SuggestHooksResult s = physics::suggestHooks(*d);
        QVERIFY2(s.ok, qPrintable(s.message));
        QCOMPARE(s.newHooks, 0);
        QCOMPARE(s.changes.size(), size_t(1));
        QCOMPARE(s.changes.front().kind, physics::HookChange::Kind::Moved);
        QCOMPARE(s.changes.front().after.id, model::HookId(2));
        QVERIFY(std::abs(s.changes.front().after.position.x()) < 1e-6); // above the centre of mass
    }

    void suggestRefusesTheTwistingTower() {
        QTemporaryDir dir;
        const QString out = dir.filePath("tower.sculpt");
        const Run r =
            cli(runSuggestCommand, {example("unstable_twisting_tower.sculpt"), "--out", out});
        QCOMPARE(r.code, 1);
        QVERIFY(!QFile::exists(out));
        QVERIFY2(r.out.startsWith("CANNOT FIX WITH HOOKS: "), qPrintable(r.out));
        QVERIFY(r.out.contains("Cause: twist\n"));
        QVERIFY(r.out.contains("self_reversible"));
        QVERIFY(r.out.contains("was not written"));
        const Run j = cli(runSuggestCommand,
                          {example("unstable_twisting_tower.sculpt"), "--out", out, "--json"});
        QCOMPARE(j.code, 1);
        const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
        QCOMPARE(o["cause"].toString(), QString("twist"));
        QCOMPARE(o["written"].toBool(), false);
        QVERIFY(o["suggestion"].toString().contains("shifted_mirror"));
        // The small twisting pair too.
        const auto pair = documentOf(twistingPair());
        const physics::SuggestHooksResult s = physics::suggestHooks(*pair);
        QVERIFY(!s.ok);
        QCOMPARE(s.cause, std::optional<ProblemCause>(ProblemCause::Twist));
    }

    void suggestLeavesAStableDesignAlone() {
        QTemporaryDir dir;
        const QString out = dir.filePath("same.sculpt");
        const Run r = cli(runSuggestCommand, {example("stable_hanging_pair.sculpt"), "--out", out});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("UNCHANGED: "));
        QFile a(example("stable_hanging_pair.sculpt")), b(out);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(b.readAll(), a.readAll());
    }

    void suggestUsage() {
        QCOMPARE(cli(runSuggestCommand, {example("stable_hanging_pair.sculpt")}).code, 2);
        QCOMPARE(cli(runSuggestCommand, {}).code, 2);
        const Run bad = cli(runSuggestCommand, {example("stable_hanging_pair.sculpt"), "--out",
                                                "x.sculpt", "--max-new-hooks", "-1"});
        QCOMPARE(bad.code, 2);
        QCOMPARE(bad.err.count('\n'), 1);
        const Run missing =
            cli(runSuggestCommand, {example("no_such.sculpt"), "--out", "x.sculpt"});
        QCOMPARE(missing.code, 2);
        QCOMPARE(missing.err.count('\n'), 1);
    }
};

QTEST_GUILESS_MAIN(TestDiagnosis)
#include "tst_diagnosis.moc"
