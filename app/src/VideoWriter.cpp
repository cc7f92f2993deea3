// Video files through FFmpeg (see VideoWriter.h).
#include "VideoWriter.h"

#include <QFile>
#include <QImage>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace app {

namespace {

QString averror(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return QString::fromUtf8(text);
}

bool fail(QString* error, const QString& message) {
    if (error)
        *error = message;
    return false;
}

const AVCodec* chooseEncoder() {
    if (const AVCodec* h264 = avcodec_find_encoder_by_name("libx264"))
        return h264;
    return avcodec_find_encoder_by_name("mpeg4");
}

} // namespace

struct VideoWriter::Private {
    QString path;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    QSize size;
    int frames = 0;
    bool headerWritten = false;

    // Sends `input` (nullptr: flush) and writes every packet the encoder has ready.
    bool encode(AVFrame* input, QString* error) {
        int rc = avcodec_send_frame(codec, input);
        if (rc < 0)
            return fail(error, QStringLiteral("video encoder failed: %1").arg(averror(rc)));
        for (;;) {
            rc = avcodec_receive_packet(codec, packet);
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
                return true;
            if (rc < 0)
                return fail(error, QStringLiteral("video encoder failed: %1").arg(averror(rc)));
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            rc = av_interleaved_write_frame(format, packet);
            av_packet_unref(packet);
            if (rc < 0)
                return fail(error, QStringLiteral("cannot write '%1': %2").arg(path, averror(rc)));
        }
    }

    void release() {
        sws_freeContext(scaler);
        scaler = nullptr;
        av_frame_free(&frame);
        av_packet_free(&packet);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb)
                avio_closep(&format->pb);
            avformat_free_context(format);
            format = nullptr;
        }
        stream = nullptr;
    }
};

VideoWriter::VideoWriter() : d_(new Private) {}

VideoWriter::~VideoWriter() {
    if (d_->format && d_->headerWritten)
        av_write_trailer(d_->format); // a file abandoned half-way stays readable
    d_->release();
}

QString VideoWriter::preferredCodec() {
    const AVCodec* codec = chooseEncoder();
    return codec ? QString::fromLatin1(codec->name) : QString();
}

bool VideoWriter::isOpen() const {
    return d_->codec != nullptr;
}

QString VideoWriter::codecName() const {
    return d_->codec ? QString::fromLatin1(d_->codec->codec->name) : QString();
}

QSize VideoWriter::frameSize() const {
    return d_->size;
}

int VideoWriter::framesWritten() const {
    return d_->frames;
}

bool VideoWriter::open(const QString& path, QSize size, int fps, QString* error) {
    if (isOpen())
        return fail(error, QStringLiteral("a video is already open"));
    const QSize even(size.width() & ~1, size.height() & ~1);
    if (even.width() < 16 || even.height() < 16 || even.width() > 8192 || even.height() > 8192)
        return fail(error, QStringLiteral("video size %1x%2 is out of range (16..8192 per side)")
                               .arg(size.width())
                               .arg(size.height()));
    if (fps < 1 || fps > 240)
        return fail(error, QStringLiteral("video rate %1 is out of range (1..240 frames per "
                                          "second)")
                               .arg(fps));
    Private& d = *d_;
    d.path = path;
    av_log_set_level(AV_LOG_QUIET); // the reasons are this class's one-line errors
    const QByteArray file = QFile::encodeName(path);
    int rc = avformat_alloc_output_context2(&d.format, nullptr, nullptr, file.constData());
    if (rc < 0 || !d.format) {
        d.format = nullptr;
        return fail(error, QStringLiteral("'%1': unknown video container (use .mp4, .mkv, .mov "
                                          "or .avi)")
                               .arg(path));
    }
    if (!(d.format->oformat->flags & AVFMT_NOFILE)) {
        rc = avio_open(&d.format->pb, file.constData(), AVIO_FLAG_WRITE);
        if (rc < 0) {
            d.release();
            return fail(error, QStringLiteral("cannot write '%1': %2").arg(path, averror(rc)));
        }
    }
    const AVCodec* encoder = chooseEncoder();
    if (!encoder) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("this FFmpeg build has neither the libx264 nor the "
                                          "mpeg4 encoder"));
    }
    d.codec = avcodec_alloc_context3(encoder);
    d.frame = av_frame_alloc();
    d.packet = av_packet_alloc();
    if (!d.codec || !d.frame || !d.packet) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("not enough memory for the video encoder"));
    }
    d.codec->width = even.width();
    d.codec->height = even.height();
    d.codec->time_base = AVRational{1, fps};
    d.codec->framerate = AVRational{fps, 1};
    d.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    d.codec->gop_size = fps;
    if (encoder->id == AV_CODEC_ID_H264) {
        av_opt_set(d.codec->priv_data, "preset", "medium", 0);
        av_opt_set(d.codec->priv_data, "crf", "18", 0);
    } else {
        d.codec->bit_rate = int64_t(even.width()) * even.height() * fps / 4; // ~0.25 bit/px
        d.codec->max_b_frames = 0;
    }
    if (d.format->oformat->flags & AVFMT_GLOBALHEADER)
        d.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    rc = avcodec_open2(d.codec, encoder, nullptr);
    if (rc < 0) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("cannot start the %1 encoder: %2")
                               .arg(QString::fromLatin1(encoder->name), averror(rc)));
    }
    d.stream = avformat_new_stream(d.format, nullptr);
    if (!d.stream || avcodec_parameters_from_context(d.stream->codecpar, d.codec) < 0) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("cannot set up the video stream"));
    }
    d.stream->time_base = d.codec->time_base;
    d.stream->avg_frame_rate = d.codec->framerate;
    rc = avformat_write_header(d.format, nullptr);
    if (rc < 0) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("cannot write '%1': %2").arg(path, averror(rc)));
    }
    d.headerWritten = true;
    d.frame->format = d.codec->pix_fmt;
    d.frame->width = even.width();
    d.frame->height = even.height();
    rc = av_frame_get_buffer(d.frame, 0);
    if (rc < 0) {
        d.release();
        QFile::remove(path);
        return fail(error, QStringLiteral("not enough memory for a %1x%2 video frame")
                               .arg(even.width())
                               .arg(even.height()));
    }
    d.size = even;
    d.frames = 0;
    return true;
}

bool VideoWriter::addFrame(const QImage& image, QString* error) {
    Private& d = *d_;
    if (!d.codec)
        return fail(error, QStringLiteral("no video is open"));
    if (image.isNull())
        return fail(error, QStringLiteral("an empty image cannot be a video frame"));
    const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
    d.scaler = sws_getCachedContext(d.scaler, rgb.width(), rgb.height(), AV_PIX_FMT_RGB24,
                                    d.size.width(), d.size.height(), AV_PIX_FMT_YUV420P,
                                    SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (!d.scaler)
        return fail(error, QStringLiteral("cannot convert a %1x%2 image to the video's format")
                               .arg(rgb.width())
                               .arg(rgb.height()));
    int rc = av_frame_make_writable(d.frame);
    if (rc < 0)
        return fail(error, QStringLiteral("video encoder failed: %1").arg(averror(rc)));
    const uint8_t* source[1] = {rgb.constBits()};
    const int stride[1] = {int(rgb.bytesPerLine())};
    sws_scale(d.scaler, source, stride, 0, rgb.height(), d.frame->data, d.frame->linesize);
    d.frame->pts = d.frames;
    if (!d.encode(d.frame, error))
        return false;
    ++d.frames;
    return true;
}

bool VideoWriter::finish(QString* error) {
    Private& d = *d_;
    if (!d.codec)
        return fail(error, QStringLiteral("no video is open"));
    bool ok = d.encode(nullptr, error);
    const int rc = av_write_trailer(d.format);
    d.headerWritten = false;
    if (ok && rc < 0)
        ok = fail(error, QStringLiteral("cannot write '%1': %2").arg(d.path, averror(rc)));
    d.release();
    return ok;
}

} // namespace app
