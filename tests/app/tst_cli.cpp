// stringsculpt-cli as a user runs it: exit codes, one-line errors, and a real offscreen render.
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "CliProcess.h"

namespace {

using clitest::Result;
using clitest::runCli;

bool isOneLine(const QString& text) {
    return text.trimmed().count(QLatin1Char('\n')) == 0;
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void versionAndHelp();
    void unknownCommandIsUsageError();
    void rendersEmptySceneToPng();
    void renderViewsDiffer();
    void rendersAnExampleFile();
    void rendersLargeTransparentAndTurntableImages();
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
    QCOMPARE(
        runCli({QStringLiteral("render"), QStringLiteral("--out"), top, QStringLiteral("--size"),
                QStringLiteral("160x120"), QStringLiteral("--view"), QStringLiteral("top")})
            .exitCode,
        0);
    QCOMPARE(
        runCli({QStringLiteral("render"), QStringLiteral("--out"), front, QStringLiteral("--size"),
                QStringLiteral("160x120"), QStringLiteral("--view"), QStringLiteral("front")})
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
    QCOMPARE(
        runCli({QStringLiteral("render"), QStringLiteral("--out"), empty, QStringLiteral("--size"),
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

void TestCli::rendersLargeTransparentAndTurntableImages() {
    const QString example = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                            QStringLiteral("/resources/examples/hyperboloid.sculpt");
    // 8K UHD.
    const QString big = tmp_.filePath(QStringLiteral("8k.png"));
    Result r = runCli({QStringLiteral("render"), example, QStringLiteral("--out"), big,
                       QStringLiteral("--width"), QStringLiteral("7680"),
                       QStringLiteral("--height"), QStringLiteral("4320")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(QImage(big).size(), QSize(7680, 4320));
    // One side given: the other keeps the default 16:10 aspect.
    const QString wide = tmp_.filePath(QStringLiteral("w.png"));
    r = runCli({QStringLiteral("render"), example, QStringLiteral("--out"), wide,
                QStringLiteral("--width"), QStringLiteral("640")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(QImage(wide).size(), QSize(640, 400));

    // Transparent: nothing drawn is alpha 0, the sculpture is opaque.
    const QString clear = tmp_.filePath(QStringLiteral("clear.png"));
    r = runCli({QStringLiteral("render"), example, QStringLiteral("--out"), clear,
                QStringLiteral("--size"), QStringLiteral("320x240"),
                QStringLiteral("--transparent"), QStringLiteral("--no-grid")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QImage image = QImage(clear).convertToFormat(QImage::Format_ARGB32);
    QVERIFY(image.hasAlphaChannel());
    QCOMPARE(qAlpha(image.pixel(0, 0)), 0);
    QCOMPARE(qAlpha(image.pixel(319, 239)), 0);
    int opaque = 0, clearPixels = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const int a = qAlpha(image.pixel(x, y));
            opaque += a == 255;
            clearPixels += a == 0;
        }
    QVERIFY2(opaque > 500, qPrintable(QString::number(opaque)));
    QVERIFY2(clearPixels > image.width() * image.height() / 2,
             qPrintable(QString::number(clearPixels)));

    // Turntable: N images, turning about the vertical axis; the first is the plain view.
    const QString turn = tmp_.filePath(QStringLiteral("turn.png"));
    r = runCli({QStringLiteral("render"), example, QStringLiteral("--out"), turn,
                QStringLiteral("--size"), QStringLiteral("160x120"), QStringLiteral("--turntable"),
                QStringLiteral("4")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QList<QImage> frames;
    for (int i = 0; i < 4; ++i) {
        const QString name =
            tmp_.filePath(QStringLiteral("turn_%1.png").arg(i, 4, 10, QLatin1Char('0')));
        QVERIFY2(QFile::exists(name), qPrintable(name));
        frames << QImage(name);
        QCOMPARE(frames.last().size(), QSize(160, 120));
    }
    QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("turn_0004.png"))));
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            QVERIFY2(frames[i] != frames[j],
                     qPrintable(QStringLiteral("frames %1 and %2 are equal").arg(i).arg(j)));
    const QString plain = tmp_.filePath(QStringLiteral("plain.png"));
    QCOMPARE(runCli({QStringLiteral("render"), example, QStringLiteral("--out"), plain,
                     QStringLiteral("--size"), QStringLiteral("160x120")})
                 .exitCode,
             0);
    QCOMPARE(QImage(plain).convertToFormat(QImage::Format_RGB888),
             frames[0].convertToFormat(QImage::Format_RGB888));
}

void TestCli::infoAndValidateOnExamples() {
    const QString dir =
        qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + QStringLiteral("/resources/examples/");
    Result r = runCli({QStringLiteral("info"), dir + QStringLiteral("hyperboloid.sculpt"),
                       QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject info = QJsonDocument::fromJson(r.out.toUtf8()).object();
    for (const char* key : {"hoops", "sectors", "stringings", "strings", "hooks",
                            "total_string_length_mm", "bounds_mm"})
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
    QTest::newRow("missing file") << QStringList{QStringLiteral("render"),
                                                 QStringLiteral("/nonexistent/a.sculpt"),
                                                 QStringLiteral("--out"), ok}
                                  << QStringLiteral("no such file");
    QTest::newRow("no --out") << QStringList{QStringLiteral("render")}
                              << QStringLiteral("--out PNG is required");
    QTest::newRow("wrong extension")
        << QStringList{QStringLiteral("render"), QStringLiteral("--out"),
                       tmp_.filePath(QStringLiteral("x.jpg"))}
        << QStringLiteral("must end in .png");
    QTest::newRow("unwritable output")
        << QStringList{QStringLiteral("render"), QStringLiteral("--out"),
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
    QTest::newRow("width too large")
        << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                       QStringLiteral("--width"), QStringLiteral("9000")}
        << QStringLiteral("from 16 to 8192");
    QTest::newRow("height not a number")
        << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                       QStringLiteral("--height"), QStringLiteral("tall")}
        << QStringLiteral("--height needs");
    QTest::newRow("no turntable frames")
        << QStringList{QStringLiteral("render"), QStringLiteral("--out"), ok,
                       QStringLiteral("--turntable"), QStringLiteral("0")}
        << QStringLiteral("--turntable needs");
    QTest::newRow("unknown option")
        << QStringList{QStringLiteral("render"), QStringLiteral("--frobnicate")}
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
