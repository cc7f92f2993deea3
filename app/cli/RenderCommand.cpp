// Offscreen rendering from the command line (see RenderCommand.h).
#include "RenderCommand.h"

#include "model/Document.h"
#include "views/OffscreenRenderer.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace app::cli {

int runRenderCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    QString file;
    QString output;
    QSize size(1280, 800);
    views::CameraPreset view = views::CameraPreset::Iso;
    auto usage = [&err](const QString& message) {
        err << "stringsculpt-cli render: " << message << "\n";
        return 2;
    };
    int width = 0; // from --width / --height, overriding --size's sides
    int height = 0;
    bool transparent = false;
    bool grid = true;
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
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        auto value = [&](QString* target) {
            if (i + 1 >= args.size())
                return false;
            *target = args[++i];
            return true;
        };
        QString text;
        if (arg == QLatin1String("--out")) {
            if (!value(&output))
                return usage(QStringLiteral("--out needs a PNG path"));
        } else if (arg == QLatin1String("--size")) {
            if (!value(&text))
                return usage(QStringLiteral("--size needs WIDTHxHEIGHT, e.g. 1280x800"));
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
        } else if (arg == QLatin1String("--width") || arg == QLatin1String("--height")) {
            int* target = arg == QLatin1String("--width") ? &width : &height;
            if (!value(&text) || !parseInt(text, 16, maxSide, target))
                return usage(
                    QStringLiteral("%1 needs a number of pixels from 16 to %2 (8K is 7680x4320)")
                        .arg(arg)
                        .arg(maxSide));
        } else if (arg == QLatin1String("--transparent")) {
            transparent = true;
        } else if (arg == QLatin1String("--no-grid")) {
            grid = false;
        } else if (arg == QLatin1String("--turntable")) {
            if (!value(&text) || !parseInt(text, 1, 3600, &turntable))
                return usage(QStringLiteral("--turntable needs a number of images from 1 to 3600"));
        } else if (arg == QLatin1String("--view")) {
            if (!value(&text))
                return usage(QStringLiteral("--view needs iso, front, top or side"));
            const auto preset = views::cameraPresetFromName(text);
            if (!preset)
                return usage(
                    QStringLiteral("unknown view '%1' (use iso, front, top or side)").arg(text));
            view = *preset;
        } else if (arg.startsWith(QLatin1String("--"))) {
            return usage(QStringLiteral("unknown option '%1'").arg(arg));
        } else if (file.isEmpty()) {
            file = arg;
        } else {
            return usage(QStringLiteral("only one FILE can be rendered at a time"));
        }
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
    if (output.isEmpty())
        return usage(QStringLiteral("--out PNG is required"));
    if (!output.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        return usage(QStringLiteral("--out '%1' must end in .png").arg(output));
    model::Document document;
    if (!file.isEmpty()) {
        const QFileInfo info(file);
        if (!info.exists())
            return usage(QStringLiteral("cannot open '%1': no such file").arg(file));
        if (!info.isReadable() || info.isDir())
            return usage(QStringLiteral("cannot open '%1': not a readable file").arg(file));
        QString problems;
        if (!document.load(file, &problems)) {
            const QStringList lines = problems.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            return usage(
                QStringLiteral("cannot open '%1': %2%3")
                    .arg(file, lines.value(0),
                         lines.size() > 1
                             ? QStringLiteral(" (and %1 more; see stringsculpt-cli validate)")
                                   .arg(lines.size() - 1)
                             : QString()));
        }
    }

    views::OffscreenRenderRequest request;
    request.outputPng = output;
    request.size = size;
    request.view = view;
    request.transparentBackground = transparent;
    request.gridAndAxes = grid;
    request.turntableFrames = turntable;
    request.document = file.isEmpty() ? nullptr : &document;
    QString error;
    if (!views::renderToPng(request, &error)) {
        err << "stringsculpt-cli render: " << error << "\n";
        return error.startsWith(QLatin1String("cannot write")) ? 2 : 1;
    }
    if (turntable > 0)
        out << "wrote " << turntable << " images "
            << views::turntableFrameName(output, 0, turntable) << " .. "
            << views::turntableFrameName(output, turntable - 1, turntable) << " (" << size.width()
            << "x" << size.height() << ", " << views::cameraPresetName(view) << ", turning "
            << QString::number(360.0 / turntable, 'g', 4) << " degrees each)\n";
    else
        out << "wrote " << output << " (" << size.width() << "x" << size.height() << ", "
            << views::cameraPresetName(view) << (transparent ? ", transparent" : "") << ")\n";
    return 0;
}

} // namespace app::cli
