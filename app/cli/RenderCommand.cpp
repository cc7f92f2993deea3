// Offscreen rendering from the command line (see RenderCommand.h).
#include "RenderCommand.h"

#include "ViewsCommandSpecs.h"

#include "VideoWriter.h"
#include "model/Document.h"
#include "views/OffscreenRenderer.h"
#include "views/RenderQuality.h"

#include <QFile>

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace app::cli {

static_assert(kRenderMaxSide == views::kMaxOffscreenSide,
              "render's option table names the offscreen renderer's largest side");

const CommandSpec& RenderCommand::spec() const {
    return renderCommandSpec();
}

ExitCode RenderCommand::run(const Invocation& in) const {
    const QString& file = in.positional();
    const QString output = in.value("out");
    QSize size(1280, 800);
    views::CameraPreset view = views::CameraPreset::Iso;
    auto usage = [&in](const QString& message) { return in.fail(ExitCode::Usage, message); };
    int width = 0; // from --width / --height, overriding --size's sides
    int height = 0;
    const bool transparent = in.isSet("transparent");
    const bool grid = !in.isSet("no-grid");
    int turntable = 0;
    auto parseInt = [](const QString& text, int low, int high, int* target) {
        bool ok = false;
        const int v = text.toInt(&ok);
        if (!ok || v < low || v > high)
            return false;
        *target = v;
        return true;
    };
    const int maxSide = views::kMaxOffscreenSide;
    if (in.isSet("size")) {
        const QString text = in.value("size");
        static const QRegularExpression pattern(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
        const auto match = pattern.match(text);
        if (!match.hasMatch())
            return usage(
                QStringLiteral("--size '%1' is not WIDTHxHEIGHT, e.g. 1280x800").arg(text));
        size = QSize(match.captured(1).toInt(), match.captured(2).toInt());
        if (size.width() < 16 || size.height() < 16 || size.width() > maxSide ||
            size.height() > maxSide)
            return usage(QStringLiteral("--size %1 is out of range (16..%2 per side)")
                             .arg(text)
                             .arg(maxSide));
    }
    for (const char* name : {"width", "height"}) {
        int* target = qstrcmp(name, "width") == 0 ? &width : &height;
        if (in.isSet(name) && !parseInt(in.value(name), 16, maxSide, target))
            return usage(QStringLiteral("--%1 needs a number of pixels from 16 to %2 (8K is "
                                        "7680x4320)")
                             .arg(QLatin1String(name))
                             .arg(maxSide));
    }
    if (in.isSet("turntable") && !parseInt(in.value("turntable"), 1, 3600, &turntable))
        return usage(QStringLiteral("--turntable needs a number of images from 1 to 3600"));
    views::RenderQuality quality = views::RenderQuality::Edit;
    if (in.isSet("quality")) {
        const auto named = views::renderQualityFromName(in.value("quality"));
        if (!named)
            return usage(QStringLiteral("unknown quality '%1' (use draft, edit or presentation)")
                             .arg(in.value("quality")));
        quality = *named;
    }
    const QString video = in.isSet("video") ? in.value("video") : QString();
    if (in.isSet("video") && turntable == 0)
        return usage(QStringLiteral("--video needs --turntable N (the images of the video)"));
    if (in.isSet("video") && video.isEmpty())
        return usage(QStringLiteral("--video needs a file name, e.g. turn.mp4"));
    if (in.isSet("view")) {
        const auto preset = views::cameraPresetFromName(in.value("view"));
        if (!preset)
            return usage(QStringLiteral("unknown view '%1' (use iso, front, top or side)")
                             .arg(in.value("view")));
        view = *preset;
    }
    // One side given: the other follows --size's aspect ratio (1280x800 unless given).
    if (width > 0 && height == 0)
        height =
            std::clamp(int(std::lround(double(width) * size.height() / size.width())), 16, maxSide);
    else if (height > 0 && width == 0)
        width = std::clamp(int(std::lround(double(height) * size.width() / size.height())), 16,
                           maxSide);
    if (width > 0)
        size = QSize(width, height);
    if (!output.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        return usage(QStringLiteral("--out '%1' must end in .png").arg(output));
    model::Document document;
    if (!file.isEmpty() && !loadOrReport(document, file, in.err()))
        return ExitCode::BadInput;

    views::OffscreenRenderRequest request;
    request.outputPng = output;
    request.size = size;
    request.view = view;
    request.transparentBackground = transparent;
    request.gridAndAxes = grid;
    request.turntableFrames = turntable;
    request.quality = quality;
    request.document = file.isEmpty() ? nullptr : &document;
    QString error;
    // The video is opened before any rendering, so a bad path fails fast (exit 2).
    app::VideoWriter writer;
    if (!video.isEmpty() && !writer.open(video, size, 25, &error))
        return in.fail(ExitCode::BadInput, error);
    views::RenderedFrameSink sink;
    if (writer.isOpen())
        sink = [&writer](int, const QImage& image, QString* why) {
            return writer.addFrame(image, why);
        };
    const bool rendered = views::renderToPng(request, &error, {}, sink);
    const QString codec = writer.codecName();
    if (writer.isOpen()) {
        QString videoError;
        const bool finished = writer.finish(&videoError);
        if (!rendered || !finished) {
            QFile::remove(video); // no half a video
            if (rendered)
                error = videoError;
        }
    }
    if (!rendered || !error.isEmpty())
        return in.fail(error.startsWith(QLatin1String("cannot write")) ? ExitCode::BadInput
                                                                       : ExitCode::Failed,
                       error);
    QTextStream& out = in.out();
    if (turntable > 0)
        out << "wrote " << turntable << " images "
            << views::turntableFrameName(output, 0, turntable) << " .. "
            << views::turntableFrameName(output, turntable - 1, turntable) << " (" << size.width()
            << "x" << size.height() << ", " << views::cameraPresetName(view) << ", turning "
            << QString::number(360.0 / turntable, 'g', 4) << " degrees each, "
            << views::renderQualityName(quality) << ")\n";
    else
        out << "wrote " << output << " (" << size.width() << "x" << size.height() << ", "
            << views::cameraPresetName(view) << (transparent ? ", transparent" : "") << ", "
            << views::renderQualityName(quality) << ")\n";
    if (writer.framesWritten() > 0)
        out << "wrote " << video << " (" << writer.framesWritten() << " frames, "
            << writer.frameSize().width() << "x" << writer.frameSize().height() << ", 25 fps, "
            << codec << ")\n";
    return ExitCode::Ok;
}

} // namespace app::cli
