// stringsculpt-cli render --quality and --video (issue #22): each quality renders, a bad one is
// refused with one line; a turntable becomes a video that libavformat opens and counts N frames
// in; bad video paths fail before any rendering with a clear line and leave nothing behind.
#include "CliProcess.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

using clitest::runCli;

namespace {

QString example() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/hyperboloid.sculpt");
}

bool isOneLine(const QString& text) {
    return !text.trimmed().isEmpty() && !text.trimmed().contains(QLatin1Char('\n'));
}

struct VideoFacts {
    bool opened = false;
    int frames = 0; ///< decoded frames of the first video stream
    int width = 0, height = 0;
    QString codec;
};

// Opens the file with libavformat and decodes every frame of its video stream.
VideoFacts readVideo(const QString& path) {
    VideoFacts facts;
    AVFormatContext* format = nullptr;
    const QByteArray name = QFile::encodeName(path);
    if (avformat_open_input(&format, name.constData(), nullptr, nullptr) < 0)
        return facts;
    facts.opened = avformat_find_stream_info(format, nullptr) >= 0;
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (facts.opened && index >= 0) {
        const AVCodecParameters* parameters = format->streams[index]->codecpar;
        facts.width = parameters->width;
        facts.height = parameters->height;
        const AVCodec* decoder = avcodec_find_decoder(parameters->codec_id);
        facts.codec = decoder ? QString::fromLatin1(decoder->name) : QString();
        AVCodecContext* context = decoder ? avcodec_alloc_context3(decoder) : nullptr;
        if (context && avcodec_parameters_to_context(context, parameters) >= 0 &&
            avcodec_open2(context, decoder, nullptr) >= 0) {
            AVPacket* packet = av_packet_alloc();
            AVFrame* frame = av_frame_alloc();
            auto drain = [&] {
                while (avcodec_receive_frame(context, frame) >= 0)
                    ++facts.frames;
            };
            while (av_read_frame(format, packet) >= 0) {
                if (packet->stream_index == index && avcodec_send_packet(context, packet) >= 0)
                    drain();
                av_packet_unref(packet);
            }
            avcodec_send_packet(context, nullptr);
            drain();
            av_frame_free(&frame);
            av_packet_free(&packet);
        }
        avcodec_free_context(&context);
    }
    avformat_close_input(&format);
    return facts;
}

} // namespace

class TestRenderCli : public QObject {
    Q_OBJECT
private slots:
    void everyQualityRenders();
    void badQualityIsRefused();
    void turntableVideo();
    void badVideoTargets_data();
    void badVideoTargets();

private:
    QTemporaryDir tmp_;
};

void TestRenderCli::everyQualityRenders() {
    QImage previous;
    for (const char* quality : {"draft", "edit", "presentation"}) {
        const QString png = tmp_.filePath(QStringLiteral("q_%1.png").arg(QLatin1String(quality)));
        const clitest::Result r =
            runCli({QStringLiteral("render"), example(), QStringLiteral("--out"), png,
                    QStringLiteral("--size"), QStringLiteral("320x200"),
                    QStringLiteral("--quality"), QLatin1String(quality)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QLatin1String(quality)), qPrintable(r.out));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(320, 200));
        QVERIFY(image != previous); // each quality draws differently
        previous = image;
    }
}

void TestRenderCli::badQualityIsRefused() {
    const QString png = tmp_.filePath(QStringLiteral("bad_quality.png"));
    const clitest::Result r = runCli({QStringLiteral("render"), example(), QStringLiteral("--out"),
                                      png, QStringLiteral("--quality"), QStringLiteral("ultra")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    QVERIFY2(r.err.contains(QLatin1String("ultra")) &&
                 r.err.contains(QLatin1String("draft, edit or presentation")),
             qPrintable(r.err));
    QVERIFY(!QFile::exists(png));
}

void TestRenderCli::turntableVideo() {
    const QString png = tmp_.filePath(QStringLiteral("turn.png"));
    const QString video = tmp_.filePath(QStringLiteral("turn.mp4"));
    const clitest::Result r =
        runCli({QStringLiteral("render"), example(), QStringLiteral("--out"), png,
                QStringLiteral("--size"), QStringLiteral("161x121"), QStringLiteral("--quality"),
                QStringLiteral("presentation"), QStringLiteral("--turntable"), QStringLiteral("6"),
                QStringLiteral("--video"), video});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QLatin1String("6 frames")), qPrintable(r.out));
    for (int i = 0; i < 6; ++i) // the PNG frames as before
        QVERIFY(QFile::exists(
            tmp_.filePath(QStringLiteral("turn_%1.png").arg(i, 4, 10, QLatin1Char('0')))));
    QVERIFY(QFileInfo(video).size() > 1000);
    const VideoFacts facts = readVideo(video);
    QVERIFY2(facts.opened, "libavformat cannot open the video");
    QCOMPARE(facts.frames, 6);
    QCOMPARE(QSize(facts.width, facts.height), QSize(160, 120)); // even sides for yuv420p
    QVERIFY2(facts.codec == QLatin1String("h264") || facts.codec == QLatin1String("mpeg4"),
             qPrintable(facts.codec));
}

void TestRenderCli::badVideoTargets_data() {
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("message");
    QTest::newRow("no turntable") << QStringList{QStringLiteral("--video"),
                                                 tmp_.filePath(QStringLiteral("a.mp4"))}
                                  << QStringLiteral("--video needs --turntable");
    QTest::newRow("unwritable") << QStringList{QStringLiteral("--turntable"), QStringLiteral("2"),
                                               QStringLiteral("--video"),
                                               QStringLiteral("/nonexistent/dir/turn.mp4")}
                                << QStringLiteral("cannot write '/nonexistent/dir/turn.mp4'");
    QTest::newRow("unknown container")
        << QStringList{QStringLiteral("--turntable"), QStringLiteral("2"),
                       QStringLiteral("--video"), tmp_.filePath(QStringLiteral("turn.xyz"))}
        << QStringLiteral("unknown video container");
}

void TestRenderCli::badVideoTargets() {
    QFETCH(QStringList, extra);
    QFETCH(QString, message);
    const QString png = tmp_.filePath(QStringLiteral("never.png"));
    const clitest::Result r =
        runCli(QStringList{QStringLiteral("render"), example(), QStringLiteral("--out"), png,
                           QStringLiteral("--size"), QStringLiteral("64x48")} +
               extra);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("never_0000.png")))); // nothing rendered
    QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("turn.xyz"))));
}

QTEST_GUILESS_MAIN(TestRenderCli)
#include "tst_render_cli.moc"
