// stringsculpt-cli as a user runs it: exit codes, one-line errors, and a real offscreen render.
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Result {
    int exitCode = -1;
    QString out;
    QString err;
};

Result runCli(const QStringList& args) {
    QProcess process;
    process.start(qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt-cli"),
                  args);
    if (!process.waitForFinished(120000)) {
        process.kill();
        return {};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2,
            QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

bool isOneLine(const QString& text) { return text.trimmed().count(QLatin1Char('\n')) == 0; }

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void versionAndHelp();
    void unknownCommandIsUsageError();
    void rendersEmptySceneToPng();
    void renderViewsDiffer();
    void rendersAnExampleFile();
    void infoAndValidateOnExamples();
    void renderRejectsBadInput_data();
    void renderRejectsBadInput();

private:
    QTemporaryDir tmp_;
};

void TestCli::versionAndHelp() {
    Result r = runCli({QStringLiteral("--version")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.startsWith(QStringLiteral("stringsculpt-cli ")));
    QVERIFY(r.out.contains(QRegularExpression(QStringLiteral("\\d+\\.\\d+\\.\\d+"))));
    r = runCli({QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains(QStringLiteral("render [FILE] --out PNG")));
    r = runCli({});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains(QStringLiteral("Usage")));
}

void TestCli::unknownCommandIsUsageError() {
    const Result r = runCli({QStringLiteral("frobnicate")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(isOneLine(r.err));
    QVERIFY(r.err.contains(QStringLiteral("unknown command 'frobnicate'")));
}

void TestCli::rendersEmptySceneToPng() {
    const QString png = tmp_.filePath(QStringLiteral("empty.png"));
    const Result r = runCli({QStringLiteral("render"), QStringLiteral("--out"), png,
                             QStringLiteral("--size"), QStringLiteral("320x200")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QImage image(png);
    QCOMPARE(image.size(), QSize(320, 200));
    // The ground grid and the axes are drawn: the image is not one flat colour.
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 50, "the render looks empty");
}

void TestCli::renderViewsDiffer() {
    const QString top = tmp_.filePath(QStringLiteral("top.png"));
    const QString front = tmp_.filePath(QStringLiteral("front.png"));
    QCOMPARE(runCli({QStringLiteral("render"), QStringLiteral("--out"), top, QStringLiteral("--size"),
                     QStringLiteral("160x120"), QStringLiteral("--view"), QStringLiteral("top")})
                 .exitCode,
             0);
    QCOMPARE(runCli({QStringLiteral("render"), QStringLiteral("--out"), front,
                     QStringLiteral("--size"), QStringLiteral("160x120"), QStringLiteral("--view"),
                     QStringLiteral("front")})
                 .exitCode,
             0);
    QVERIFY(QImage(top) != QImage(front));
}

void TestCli::rendersAnExampleFile() {
    const QString example = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                            QStringLiteral("/resources/examples/hyperboloid.sculpt");
    const QString png = tmp_.filePath(QStringLiteral("example.png"));
    const QString empty = tmp_.filePath(QStringLiteral("empty-front.png"));
    const Result r = runCli({QStringLiteral("render"), example, QStringLiteral("--out"), png,
                             QStringLiteral("--size"), QStringLiteral("320x240"),
                             QStringLiteral("--view"), QStringLiteral("front")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(runCli({QStringLiteral("render"), QStringLiteral("--out"), empty, QStringLiteral("--size"),
                     QStringLiteral("320x240"), QStringLiteral("--view"), QStringLiteral("front")})
                 .exitCode,
             0);
    // The sculpture's strings (red in this example) are in the picture and not in the empty scene.
    auto reddish = [](const QImage& image) {
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                if (qRed(p) > 150 && qGreen(p) < 110 && qBlue(p) < 130)
                    ++n;
            }
        return n;
    };
    QVERIFY(reddish(QImage(png)) > 200);
    QCOMPARE(reddish(QImage(empty)), 0);

    // A file that is not a sculpture is refused with one line and exit 2.
    const QString bad = tmp_.filePath(QStringLiteral("bad.sculpt"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ not json");
    f.close();
    const Result b = runCli({QStringLiteral("render"), bad, QStringLiteral("--out"), png});
    QCOMPARE(b.exitCode, 2);
    QVERIFY(isOneLine(b.err));
}

void TestCli::infoAndValidateOnExamples() {
    const QString dir = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + QStringLiteral("/resources/examples/");
    Result r = runCli({QStringLiteral("info"), dir + QStringLiteral("hyperboloid.sculpt"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject info = QJsonDocument::fromJson(r.out.toUtf8()).object();
    for (const char* key : {"hoops", "sectors", "stringings", "strings", "hooks", "total_string_length_mm", "bounds_mm"})
        QVERIFY2(info.contains(QLatin1String(key)), key);
    QCOMPARE(info.value(QStringLiteral("hoops")).toInt(), 2);
    r = runCli({QStringLiteral("validate"), dir + QStringLiteral("large.sculpt")});
    QCOMPARE(r.exitCode, 0);
    r = runCli({QStringLiteral("validate"), QStringLiteral("/nonexistent.sculpt")});
    QCOMPARE(r.exitCode, 2);
}

void TestCli::renderRejectsBadInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QString ok = tmp_.filePath(QStringLiteral("x.png"));
    QTest::newRow("missing file") << QStringList{QStringLiteral("render"), QStringLiteral("/nonexistent/a.sculpt"),
                                                 QStringLiteral("--out"), ok}
                                  << QStringLiteral("no such file");
    QTest::newRow("no --out") << QStringList{QStringLiteral("render")} << QStringLiteral("--out PNG is required");
    QTest::newRow("wrong extension") << QStringList{QStringLiteral("render"), QStringLiteral("--out"),
                                                    tmp_.filePath(QStringLiteral("x.jpg"))}
                                     << QStringLiteral("must end in .png");
    QTest::newRow("unwritable output") << QStringList{QStringLiteral("render"), QStringLiteral("--out"),
                                                      QStringLiteral("/nonexistent-dir/x.png")}
                                       << QStringLiteral("cannot write");
    QTest::newRow("bad size") << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                                             QStringLiteral("--size"), QStringLiteral("big")}
                              << QStringLiteral("not WIDTHxHEIGHT");
    QTest::newRow("huge size") << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                                              QStringLiteral("--size"), QStringLiteral("99999x10")}
                               << QStringLiteral("out of range");
    QTest::newRow("bad view") << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                                             QStringLiteral("--view"), QStringLiteral("diagonal")}
                              << QStringLiteral("unknown view");
    QTest::newRow("unknown option") << QStringList{QStringLiteral("render"), QStringLiteral("--frobnicate")}
                                    << QStringLiteral("unknown option");
}

void TestCli::renderRejectsBadInput() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
