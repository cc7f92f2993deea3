// Offscreen rendering through VTK's X render window (see OffscreenRenderer.h).
#include "views/OffscreenRenderer.h"

#include "RenderPipeline.h"
#include "SceneDecorations.h"
#include "model/Document.h"
#include "views/DocumentScene.h"

#include <memory>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QFileInfo>
#include <QSaveFile>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <vector>

namespace views {

namespace {

bool fail(QString* error, const QString& message) {
    if (error)
        *error = message;
    return false;
}

// One offscreen window with the document's scene, reused for every frame of a turntable.
class OffscreenScene {
public:
    explicit OffscreenScene(const OffscreenRenderRequest& request) : request_(request) {
        window_->SetOffScreenRendering(1);
        window_->SetMultiSamples(request.multiSamples);
        window_->SetAlphaBitPlanes(request.transparentBackground ? 1 : 0);
        window_->SetSize(request.size.width(), request.size.height());
        window_->AddRenderer(renderer_);
        const double ground = request.document ? request.document->scene().groundHeightMm : 0.0;
        detail::addSceneDecorations(renderer_, ground, request.gridAndAxes);
        if (request.transparentBackground) {
            renderer_->GradientBackgroundOff();
            renderer_->SetBackground(1.0, 1.0, 1.0);
            renderer_->SetBackgroundAlpha(0.0);
        }
        if (request.document) {
            scene_ = std::make_unique<DocumentScene>(*request.document, renderer_);
            scene_->prepareFrame();
            haveBounds_ = scene_->bounds(bounds_);
        }
        if (request.camera)
            detail::applyCameraState(renderer_, *request.camera);
        else
            detail::applyCameraPreset(renderer_, request.view, haveBounds_ ? bounds_ : nullptr);
        start_ = detail::cameraState(renderer_);
        samples_ = offscreenSamplesPerPixel(request.quality, request.size);
        detail::PipelineOptions options;
        options.groundZ = ground;
        options.haveBounds = haveBounds_;
        if (haveBounds_)
            std::copy(bounds_, bounds_ + 6, options.bounds);
        options.fxaa = samples_ == 1; // supersampled images need no FXAA
        options.occlusionSamples = 32;
        options.floor = !request.transparentBackground;
        pipeline_.setQuality(request.quality, options);
    }
    ~OffscreenScene() { window_->Finalize(); }

    // Turns the starting camera by `degrees` about the vertical axis through the sculpture's
    // centre (the focal point when the scene is empty).
    void turn(double degrees) {
        CameraState state = start_;
        Eigen::Vector3d pivot = state.focalPoint;
        if (haveBounds_)
            pivot = Eigen::Vector3d((bounds_[0] + bounds_[1]) / 2, (bounds_[2] + bounds_[3]) / 2,
                                    pivot.z());
        const Eigen::AngleAxisd rotation(degrees * std::numbers::pi / 180.0,
                                         Eigen::Vector3d::UnitZ());
        state.position = pivot + rotation * (state.position - pivot);
        state.focalPoint = pivot + rotation * (state.focalPoint - pivot);
        state.viewUp = rotation * state.viewUp;
        detail::applyCameraState(renderer_, state);
    }

    QImage grab(QString* error) {
        const int w = request_.size.width(), h = request_.size.height();
        const int channels = request_.transparentBackground ? 4 : 3;
        const size_t count = size_t(w) * size_t(h) * size_t(channels);
        vtkNew<vtkUnsignedCharArray> pixels;
        const int side = int(std::lround(std::sqrt(double(samples_))));
        std::vector<quint32> sum;
        vtkCamera* camera = renderer_->GetActiveCamera();
        if (scene_)
            scene_->prepareFrame();
        for (int sy = 0; sy < side; ++sy)
            for (int sx = 0; sx < side; ++sx) {
                if (side > 1) // shift the image by a fraction of a pixel (viewport units: 2/size)
                    camera->SetWindowCenter(2.0 * ((sx + 0.5) / side - 0.5) / w,
                                            2.0 * ((sy + 0.5) / side - 0.5) / h);
                window_->Render();
                if (channels == 4)
                    window_->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels, 0);
                else
                    window_->GetPixelData(0, 0, w - 1, h - 1, 0, pixels, 0);
                if (size_t(pixels->GetNumberOfValues()) != count) {
                    camera->SetWindowCenter(0.0, 0.0);
                    fail(error,
                         QStringLiteral("rendering failed: the render window returned no %1x%2 "
                                        "image (the OpenGL driver may not support that size)")
                             .arg(w)
                             .arg(h));
                    return {};
                }
                if (side == 1)
                    break;
                if (sum.empty())
                    sum.assign(count, 0);
                const unsigned char* p = pixels->GetPointer(0);
                for (size_t i = 0; i < count; ++i)
                    sum[i] += p[i];
            }
        camera->SetWindowCenter(0.0, 0.0);
        QImage result(w, h, channels == 4 ? QImage::Format_RGBA8888 : QImage::Format_RGB888);
        if (result.isNull()) {
            fail(error, QStringLiteral("not enough memory for a %1x%2 image").arg(w).arg(h));
            return {};
        }
        const qsizetype rowBytes = qsizetype(w) * channels;
        const quint32 n = quint32(side * side);
        for (int y = 0; y < h; ++y) { // VTK's rows run bottom-up
            uchar* row = result.scanLine(h - 1 - y);
            if (sum.empty()) {
                std::memcpy(row, pixels->GetPointer(y * rowBytes), size_t(rowBytes));
                continue;
            }
            const quint32* from = sum.data() + size_t(y) * size_t(rowBytes);
            for (qsizetype i = 0; i < rowBytes; ++i)
                row[i] = uchar((from[i] + n / 2) / n);
        }
        return result;
    }

private:
    const OffscreenRenderRequest& request_;
    vtkNew<vtkRenderWindow> window_;
    vtkNew<vtkRenderer> renderer_;
    detail::RenderPipeline pipeline_{renderer_};
    int samples_ = 1;
    std::unique_ptr<DocumentScene> scene_;
    double bounds_[6] = {};
    bool haveBounds_ = false;
    CameraState start_;
};

bool checkRequest(const OffscreenRenderRequest& request, QString* error) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        return fail(error,
                    QStringLiteral("no X display to render with (DISPLAY is not set); run under "
                                   "xvfb-run or from a desktop session"));
    if (request.size.width() < 16 || request.size.height() < 16 ||
        request.size.width() > kMaxOffscreenSide || request.size.height() > kMaxOffscreenSide)
        return fail(error, QStringLiteral("image size %1x%2 is out of range (16..%3 per side)")
                               .arg(request.size.width())
                               .arg(request.size.height())
                               .arg(kMaxOffscreenSide));
    if (request.turntableFrames < 0 || request.turntableFrames > 3600)
        return fail(error, QStringLiteral("turntable frame count %1 is out of range (1..3600)")
                               .arg(request.turntableFrames));
    if (request.camera) {
        const CameraState& c = *request.camera;
        const bool finite = c.position.allFinite() && c.focalPoint.allFinite() &&
                            c.viewUp.allFinite() && std::isfinite(c.viewAngleDeg) &&
                            std::isfinite(c.parallelScale);
        if (!finite || (c.position - c.focalPoint).norm() <= 0.0 || c.viewUp.norm() <= 0.0)
            return fail(error, QStringLiteral("the camera to render with is not valid"));
    }
    return true;
}

bool writePng(const QImage& image, const QString& path, QString* error) {
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write '%1': %2").arg(path, out.errorString()));
    if (!image.save(&out, "PNG"))
        return fail(error, QStringLiteral("cannot encode PNG for '%1'").arg(path));
    if (!out.commit())
        return fail(error, QStringLiteral("cannot write '%1': %2").arg(path, out.errorString()));
    return true;
}

} // namespace

QString turntableFrameName(const QString& outputPng, int index, int count) {
    const int digits = std::max(4, int(QString::number(std::max(count - 1, 0)).size()));
    QString base = outputPng;
    if (base.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        base.chop(4);
    return QStringLiteral("%1_%2.png").arg(base).arg(index, digits, 10, QLatin1Char('0'));
}

int offscreenSamplesPerPixel(RenderQuality quality, QSize size) {
    constexpr double kSampleBudget = 64.0e6;
    const double pixels = std::max(1.0, double(size.width()) * double(size.height()));
    int side = int(std::lround(std::sqrt(double(exportSamplesPerPixel(quality)))));
    while (side > 1 && side * side * pixels > kSampleBudget)
        --side;
    return std::max(1, side * side);
}

QImage renderToImage(const OffscreenRenderRequest& request, QString* error) {
    if (!checkRequest(request, error))
        return {};
    OffscreenScene scene(request);
    return scene.grab(error);
}

bool renderToPng(const OffscreenRenderRequest& request, QString* error,
                 const RenderProgress& progress, const RenderedFrameSink& sink) {
    if (!checkRequest(request, error))
        return false;
    const int frames = std::max(1, request.turntableFrames);
    auto nameOf = [&](int i) {
        return request.turntableFrames > 0 ? turntableFrameName(request.outputPng, i, frames)
                                           : request.outputPng;
    };
    // Open the first output before any rendering work, so an unwritable path fails fast.
    {
        QSaveFile probe(nameOf(0));
        if (!probe.open(QIODevice::WriteOnly))
            return fail(
                error, QStringLiteral("cannot write '%1': %2").arg(nameOf(0), probe.errorString()));
        probe.cancelWriting();
    }
    OffscreenScene scene(request);
    for (int i = 0; i < frames; ++i) {
        if (request.turntableFrames > 0)
            scene.turn(360.0 * i / frames);
        const QImage image = scene.grab(error);
        if (image.isNull())
            return false;
        if (!writePng(image, nameOf(i), error))
            return false;
        if (sink && !sink(i, image, error))
            return false;
        if (progress && !progress(i + 1, frames))
            return fail(error,
                        QStringLiteral("cancelled after %1 of %2 images").arg(i + 1).arg(frames));
    }
    return true;
}

} // namespace views
