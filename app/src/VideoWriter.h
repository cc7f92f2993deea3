// VideoWriter: a sequence of images into a video file through FFmpeg's libraries (libavformat,
// libavcodec, libswscale, libavutil; private: no FFmpeg header leaves VideoWriter.cpp). H.264
// (libx264, yuv420p) when the libavcodec build has it — Debian 12's does —, else MPEG-4 Part 2
// ("mpeg4"). The container follows the file's extension (.mp4, .mkv, .mov, .avi). Used by
// `stringsculpt-cli render --turntable N --video OUT.mp4`.
#pragma once

#include <QSize>
#include <QString>

#include <memory>

class QImage;

namespace app {

class VideoWriter {
public:
    VideoWriter();
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Creates `path` for frames of `size` (odd sides are rounded down to even, as yuv420p needs)
    /// at `fps` frames per second. False with a one-line reason (unknown container, unwritable
    /// path, no encoder); nothing is left behind then.
    bool open(const QString& path, QSize size, int fps, QString* error);
    /// Encodes one frame (any QImage format and size; scaled to the video's size).
    bool addFrame(const QImage& image, QString* error);
    /// Flushes the encoder and writes the file's index. False with a reason.
    bool finish(QString* error);

    bool isOpen() const;
    /// The encoder in use ("libx264" or "mpeg4"); empty before open().
    QString codecName() const;
    QSize frameSize() const;
    int framesWritten() const;

    /// The encoder open() would choose.
    static QString preferredCodec();

private:
    struct Private;
    std::unique_ptr<Private> d_;
};

} // namespace app
