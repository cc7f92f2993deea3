// stringsculpt-cli's help cannot drift: every command's synopsis (`help NAME`, generated from its
// option table) is the README's, every option the parser accepts is listed by --help and every
// option listed is accepted, usage errors and unloadable files are reported one way with the exit
// codes the docs promise.
#include "AllCommands.h"
#include "CliProcess.h"
#include "Command.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using app::cli::allCommands;
using app::cli::Command;
using app::cli::CommandSpec;
using clitest::runCli;

QString sourceDir() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR");
}

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

QString normalized(const QString& text) {
    return text.simplified();
}

/// "Usage: stringsculpt-cli …" and its continuation lines (indented) from a command's help.
QString usageOf(const QString& help) {
    QStringList lines = help.split('\n');
    QString usage;
    for (int i = 0; i < lines.size(); ++i) {
        if (usage.isEmpty()) {
            if (lines[i].startsWith(QLatin1String("Usage: ")))
                usage = lines[i].mid(7);
        } else if (lines[i].startsWith(' ')) {
            usage += ' ' + lines[i];
        } else {
            break;
        }
    }
    return normalized(usage);
}

/// The README's synopsis block: one entry per line starting "stringsculpt-cli ", continuation lines
/// indented.
QStringList readmeSynopses() {
    const QString readme = readText(sourceDir() + "/README.md");
    const qsizetype begin = readme.indexOf("<!-- cli-synopsis:begin");
    const qsizetype end = readme.indexOf("<!-- cli-synopsis:end");
    if (begin < 0 || end < begin)
        return {};
    QStringList entries;
    for (const QString& line : readme.mid(begin, end - begin).split('\n')) {
        if (line.startsWith(QLatin1String("stringsculpt-cli ")))
            entries << line;
        else if (line.startsWith(' ') && !entries.isEmpty())
            entries.last() += ' ' + line;
    }
    for (QString& e : entries)
        e = normalized(e);
    return entries;
}

/// Every "--word" in the CLI's sources, the README and docs/: the options anyone might think a
/// command takes.
QSet<QString> candidateOptions() {
    QString text = readText(sourceDir() + "/README.md");
    const QDir cli(sourceDir() + "/app/cli");
    for (const QString& f : cli.entryList({"*.cpp", "*.h"}, QDir::Files))
        text += readText(cli.filePath(f));
    const QDir docs(sourceDir() + "/docs");
    for (const QString& f : docs.entryList({"*.md"}, QDir::Files))
        text += readText(docs.filePath(f));
    QSet<QString> names;
    static const QRegularExpression word(QStringLiteral("--([a-z][a-z0-9-]*[a-z0-9])"));
    for (auto it = word.globalMatch(text); it.hasNext();)
        names.insert(it.next().captured(1));
    // What the tables declare (in the .cpp as `.names = {"out"}`, no dashes) counts too.
    for (const Command* c : allCommands())
        for (const app::cli::Option& o : c->spec().options)
            for (const QString& n : o.names)
                names.insert(n);
    return names;
}

/// Options listed in a command's help: "--name" at the start of an option row, and aliases.
QSet<QString> listedOptions(const QString& help) {
    QSet<QString> names;
    const qsizetype options = help.indexOf("\nOptions:\n");
    if (options < 0)
        return names;
    static const QRegularExpression row(QStringLiteral("^  (-[a-z], )?(--[a-z0-9-]+(, )?)+"));
    static const QRegularExpression name(QStringLiteral("--([a-z0-9-]+)"));
    for (const QString& line : help.mid(options).split('\n')) {
        const auto m = row.match(line);
        if (!m.hasMatch())
            continue;
        for (auto it = name.globalMatch(m.captured(0)); it.hasNext();)
            names.insert(it.next().captured(1));
    }
    return names;
}

} // namespace

class TestCliHelp : public QObject {
    Q_OBJECT
private slots:
    void everyCommandHasHelp();
    void readmeSynopsisIsTheGeneratedOne();
    void helpListsEveryOptionParsed();
    void usageErrorsAreOneWay();
    void unloadableFilesAreReportedOneWay();
    void failuresAreReportedOneWay();

private:
    QTemporaryDir tmp_;
};

void TestCliHelp::everyCommandHasHelp() {
    const clitest::Result overall = runCli({"--help"});
    QCOMPARE(overall.exitCode, 0);
    QVERIFY(!allCommands().empty());
    for (const Command* c : allCommands()) {
        const CommandSpec& spec = c->spec();
        const clitest::Result help = runCli({"help", spec.name});
        QVERIFY2(help.exitCode == 0, qPrintable(spec.name + ": " + help.err));
        QVERIFY(help.err.isEmpty());
        // The same text either way, and the synopsis is the table's.
        const clitest::Result dashed = runCli({spec.name, "--help"});
        QCOMPARE(dashed.exitCode, 0);
        QCOMPARE(dashed.out, help.out);
        QCOMPARE(usageOf(help.out), "stringsculpt-cli " + app::cli::synopsis(spec));
        QVERIFY2(help.out.contains("Exit status: "), qPrintable(spec.name));
        // The overall help lists it with the same synopsis (wrapped) and its summary.
        QVERIFY2(normalized(overall.out).contains(app::cli::synopsis(spec)), qPrintable(spec.name));
        QVERIFY2(normalized(overall.out).contains(normalized(spec.summary)), qPrintable(spec.name));
        // No help line is wider than 100 columns.
        for (const QString& line : help.out.split('\n'))
            QVERIFY2(line.size() <= 100, qPrintable(spec.name + ": " + line));
    }
    QCOMPARE(runCli({"help", "frobnicate"}).exitCode, 2);
}

void TestCliHelp::readmeSynopsisIsTheGeneratedOne() {
    QStringList generated;
    for (const Command* c : allCommands())
        generated << usageOf(runCli({"help", c->spec().name}).out);
    const QStringList readme = readmeSynopses();
    QVERIFY2(!readme.isEmpty(), "README.md has no <!-- cli-synopsis:begin --> block");
    for (int i = 0; i < std::max(readme.size(), generated.size()); ++i)
        QCOMPARE(readme.value(i), generated.value(i)); // regenerate with: stringsculpt-cli help X
}

void TestCliHelp::helpListsEveryOptionParsed() {
    const QSet<QString> candidates = candidateOptions();
    QVERIFY(candidates.contains("timeout")); // natnet-listen's, once parsed but not listed
    for (const Command* c : allCommands()) {
        const CommandSpec& spec = c->spec();
        const QString help = runCli({"help", spec.name}).out;
        const QSet<QString> listed = listedOptions(help);
        QVERIFY2(listed.contains("help"), qPrintable(spec.name));
        for (const QString& name : candidates) {
            app::cli::ParsedArguments parsed;
            QString why;
            const bool ok = app::cli::parseArguments(spec, {"--" + name, "1"}, &parsed, &why);
            const bool accepted = ok || !why.startsWith(QLatin1String("unknown option"));
            QVERIFY2(accepted == listed.contains(name),
                     qPrintable(QStringLiteral("%1 --%2: %3 by the parser, %4 by --help")
                                    .arg(spec.name, name, accepted ? "accepted" : "refused",
                                         listed.contains(name) ? "listed" : "not listed")));
        }
        // Every option's value name is in its help row too.
        for (const app::cli::Option& o : spec.options)
            if (!o.valueName.isEmpty())
                QVERIFY2(help.contains("--" + o.name() + " " + o.valueName) ||
                             help.contains(", --" + o.names.last() + " " + o.valueName),
                         qPrintable(spec.name + " --" + o.name()));
    }
}

void TestCliHelp::usageErrorsAreOneWay() {
    for (const Command* c : allCommands()) {
        const QString name = c->spec().name;
        const clitest::Result r = runCli({name, "--no-such-option"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.trimmed().count('\n') == 0, qPrintable(r.err));
        QVERIFY2(r.err.startsWith("usage: stringsculpt-cli " + name + " "), qPrintable(r.err));
        QVERIFY2(r.err.contains("unknown option '--no-such-option'"), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }
    // Given twice, a missing value: usage errors as well.
    clitest::Result r = runCli({"info", "a.sculpt", "--json", "--json"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--json is given twice"), qPrintable(r.err));
    r = runCli({"check", "a.sculpt", "--simulate"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith("usage: stringsculpt-cli check"), qPrintable(r.err));
    r = runCli({"tensegrity", "--standing", "--hanging", "--out", tmp_.filePath("t.sculpt")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("cannot be given together"), qPrintable(r.err));
    QVERIFY(!QFile::exists(tmp_.filePath("t.sculpt")));
    // An argument with control characters is quoted with escapes: the reason stays one line (a
    // fuzz_cli finding: "unexpected argument 'pt<newline>-json'" came out as two lines).
    r = runCli({"info", "a.sculpt", "pt\n\t-json"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.trimmed().count('\n') == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains("unexpected argument 'pt\\n\\t-json' (one FILE at a time)"),
             qPrintable(r.err));
    r = runCli({"check", "a\nb.sculpt"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.trimmed().count('\n') == 0 && r.err.startsWith("a\\nb.sculpt: cannot open"),
             qPrintable(r.err));
}

void TestCliHelp::unloadableFilesAreReportedOneWay() {
    const QString missing = tmp_.filePath("missing.sculpt");
    const QString broken = tmp_.filePath("broken.sculpt");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ not json");
    f.close();
    const QList<QStringList> commands = {
        {"info"},
        {"validate"},
        {"check"},
        {"suggest", "--out", tmp_.filePath("s.sculpt")},
        {"formfind", "--out", tmp_.filePath("f.sculpt")},
        {"buildsheet", "--out", tmp_.filePath("sheet")},
        {"export", "--out", tmp_.filePath("e.obj")},
        {"render", "--out", tmp_.filePath("r.png")},
    };
    for (const QStringList& command : commands) {
        QStringList args = command;
        args.insert(1, missing);
        clitest::Result r = runCli(args);
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err, missing + ": cannot open: no such file\n");
        if (command.first() == "validate")
            continue; // lists every problem of a broken file: that is its job
        args[1] = broken;
        r = runCli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith(broken + ": cannot open: "), qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);
    }
    const clitest::Result into = runCli({"import", sourceDir() + "/README.md", "--into", missing,
                                         "--out", tmp_.filePath("i.sculpt")});
    QCOMPARE(into.exitCode, 2);
    QCOMPARE(into.err, missing + ": cannot open: no such file\n");
    for (const QString& written :
         QDir(tmp_.path()).entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot))
        QVERIFY2(written == "broken.sculpt", qPrintable(written + " was written"));
}

void TestCliHelp::failuresAreReportedOneWay() {
    // The work failed (exit 1): "stringsculpt-cli COMMAND: …", one line.
    const QString nowhere = tmp_.filePath("no/such/folder/");
    const QString example = sourceDir() + "/resources/examples/hyperboloid.sculpt";
    const QList<QStringList> commands = {
        {"tensegrity", "--out", nowhere + "t.sculpt"},
        {"export", example, "--out", nowhere + "e.stl"},
        {"natnet-listen", "--server", "127.0.0.1", "--port", "9", "--timeout", "0.2"},
    };
    for (const QStringList& args : commands) {
        const clitest::Result r = runCli(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith("stringsculpt-cli " + args.first() + ": "), qPrintable(r.err));
        QVERIFY2(r.err.count('\n') == 1, qPrintable(r.err));
    }
}

QTEST_GUILESS_MAIN(TestCliHelp)
#include "tst_cli_help.moc"
