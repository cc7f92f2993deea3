// Offscreen rendering from the command line (see RenderCommand.h).
#include "RenderCommand.h"

#include "model/Document.h"
#include "views/OffscreenRenderer.h"

#include <QFileInfo>
#include <QRegularExpression>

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
                return usage(QStringLiteral("--size '%1' is not WIDTHxHEIGHT, e.g. 1280x800").arg(text));
            size = QSize(match.captured(1).toInt(), match.captured(2).toInt());
            if (size.width() < 16 || size.height() < 16 || size.width() > 8192 ||
                size.height() > 8192)
                return usage(QStringLiteral("--size %1 is out of range (16..8192 per side)").arg(text));
        } else if (arg == QLatin1String("--view")) {
            if (!value(&text))
                return usage(QStringLiteral("--view needs iso, front, top or side"));
            const auto preset = views::cameraPresetFromName(text);
            if (!preset)
                return usage(QStringLiteral("unknown view '%1' (use iso, front, top or side)").arg(text));
            view = *preset;
        } else if (arg.startsWith(QLatin1String("--"))) {
            return usage(QStringLiteral("unknown option '%1'").arg(arg));
        } else if (file.isEmpty()) {
            file = arg;
        } else {
            return usage(QStringLiteral("only one FILE can be rendered at a time"));
        }
    }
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
            return usage(QStringLiteral("cannot open '%1': %2%3")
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
    request.document = file.isEmpty() ? nullptr : &document;
    QString error;
    if (!views::renderToPng(request, &error)) {
        err << "stringsculpt-cli render: " << error << "\n";
        return error.startsWith(QLatin1String("cannot write")) ? 2 : 1;
    }
    out << "wrote " << output << " (" << size.width() << "x" << size.height() << ", "
        << views::cameraPresetName(view) << ")\n";
    return 0;
}

} // namespace app::cli
