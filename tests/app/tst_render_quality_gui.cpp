// Render quality in the editor (issue #22): classroom mode renders at presentation quality while
// the frames keep up, drops to edit quality with a notice on the caption when they do not, and
// gives each view its quality back; File → Export Image… offers the qualities (presentation by
// default) and renders with the one chosen.
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "src/ClassroomMode.h"
#include "src/ExportImageDialog.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

namespace {

QString example(const char* name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + QLatin1String(name);
}

} // namespace

class TestRenderQualityGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }
    void classroomPresentsThenDropsToEdit();
    void exportImageOffersTheQualities();

private:
    QTemporaryDir settings_;
    QTemporaryDir tmp_;
};

void TestRenderQualityGui::classroomPresentsThenDropsToEdit() {
    app::MainWindow window;
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
    views::ViewLayout& layout = window.viewLayout();
    // The editor's views draw at edit quality (FXAA); one is set to draft, to be given back.
    for (views::SceneView* view : layout.views())
        QCOMPARE(view->renderQuality(), views::RenderQuality::Edit);
    layout.views().at(0)->setRenderQuality(views::RenderQuality::Draft);

    app::ClassroomMode& classroom = window.classroom();
    classroom.setFrameBudgetMs(1e9); // any machine keeps up
    classroom.setActive(true);
    views::SceneView* main = layout.views().front();
    QCOMPARE(main->renderQuality(), views::RenderQuality::Presentation);
    QCOMPARE(classroom.quality(), views::RenderQuality::Presentation);
    const quint64 frames = main->frameCount();
    QTRY_VERIFY_WITH_TIMEOUT(main->frameCount() >= frames + 8, 60000); // the turntable turns
    QTest::qWait(600);                                                 // a check of the frame rate
    QCOMPARE(main->renderQuality(), views::RenderQuality::Presentation);
    QVERIFY(classroom.qualityNotice().isEmpty());
    QVERIFY(main->recentFrameMs() > 0.0);

    // A machine too slow for the budget: edit quality, and the caption says so.
    classroom.setFrameBudgetMs(1e-6);
    QTRY_COMPARE_WITH_TIMEOUT(classroom.quality(), views::RenderQuality::Edit, 10000);
    QCOMPARE(main->renderQuality(), views::RenderQuality::Edit);
    const QString notice = classroom.qualityNotice();
    QVERIFY2(notice.contains(QStringLiteral("Edit quality")) &&
                 notice.contains(QStringLiteral("frames a second")) &&
                 notice.contains(QStringLiteral("20")),
             qPrintable(notice));
    QVERIFY(classroom.captionText().contains(notice));
    auto* label = classroom.caption()->findChild<QLabel*>(QStringLiteral("ClassroomQuality"));
    QVERIFY(label && label->isVisible());
    // It stays there (no flicker back and forth) while the mode is on.
    classroom.setFrameBudgetMs(1e9);
    QTest::qWait(1200);
    QCOMPARE(main->renderQuality(), views::RenderQuality::Edit);

    classroom.setActive(false);
    QCOMPARE(layout.views().at(0)->renderQuality(), views::RenderQuality::Draft);
    for (qsizetype i = 1; i < layout.views().size(); ++i)
        QCOMPARE(layout.views().at(i)->renderQuality(), views::RenderQuality::Edit);
    QVERIFY(classroom.qualityNotice().isEmpty());

    // Entering again tries presentation quality again.
    classroom.setActive(true);
    QCOMPARE(main->renderQuality(), views::RenderQuality::Presentation);
    classroom.setActive(false);
}

void TestRenderQualityGui::exportImageOffersTheQualities() {
    app::ExportImageDialog dialog(QSize(400, 300), tmp_.filePath(QStringLiteral("view.png")));
    QComboBox* quality = dialog.qualityBox();
    QVERIFY(quality);
    QCOMPARE(quality->count(), 3);
    QCOMPARE(dialog.settings().quality, views::RenderQuality::Presentation);
    quality->setCurrentIndex(0);
    QCOMPARE(dialog.settings().quality, views::RenderQuality::Draft);

    model::Document document;
    QString error;
    QVERIFY2(document.load(example("hyperboloid.sculpt"), &error), qPrintable(error));
    views::CameraState camera;
    camera.position = Eigen::Vector3d(1500, -2100, 1700);
    camera.focalPoint = Eigen::Vector3d(0, 0, 400);
    app::ExportImageSettings settings;
    settings.size = QSize(240, 160);
    QImage images[2];
    int i = 0;
    for (views::RenderQuality q :
         {views::RenderQuality::Draft, views::RenderQuality::Presentation}) {
        settings.quality = q;
        settings.path = tmp_.filePath(QStringLiteral("export_%1.png").arg(i));
        QVERIFY2(app::exportViewImage(document, camera, settings, &error), qPrintable(error));
        images[i] = QImage(settings.path).convertToFormat(QImage::Format_RGB888);
        QCOMPARE(images[i].size(), settings.size);
        ++i;
    }
    // Presentation draws the floor: the lower part of the image is not the draft's sky and grid.
    int differ = 0;
    for (int y = 100; y < 160; ++y)
        for (int x = 0; x < 240; ++x)
            differ += images[0].pixel(x, y) != images[1].pixel(x, y);
    QVERIFY2(differ > 240 * 60 / 2, qPrintable(QString::number(differ)));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestRenderQualityGui test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_render_quality_gui.moc"
