// The 3D view behind a file dialog (issue 22, item 10): with a file dialog open over the main window, and
// after it closes, the X server shows the scene, not a white rectangle. Needs an X server (xcb platform, the
// software 3D view, RenderMode::Offscreen); skipped without DISPLAY. The pixels are read back from the
// server (QScreen::grabWindow of the root window), so what is checked is what the user sees.

#include "stewart/test/gui_support.h"

#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/window/main_window.h"

#include <QSlider>

#include <QFileDialog>
#include <QPainter>
#include <QScreen>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! The fraction of near-white pixels in `image` (each channel ≥ 245) [0, 1].
double whiteFraction(const QImage& image) {
    if (image.isNull() || image.width() == 0 || image.height() == 0)
        return 1.0;
    qint64 white = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (qRed(p) >= 245 && qGreen(p) >= 245 && qBlue(p) >= 245)
                ++white;
        }
    return static_cast<double>(white) / (static_cast<double>(image.width()) * image.height());
}

//! What the X server shows of `widget` (its on-screen pixels).
QImage onScreen(QWidget* widget) {
    const QPoint origin = widget->mapToGlobal(QPoint(0, 0));
    return widget->screen()
        ->grabWindow(0, origin.x(), origin.y(), widget->width(), widget->height())
        .toImage();
}

} // namespace

class TestViewBehindDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        if (qEnvironmentVariableIsEmpty("DISPLAY") || QGuiApplication::platformName() != QLatin1String("xcb"))
            QSKIP("needs an X server (run inside xvfb-run)");
        QVERIFY(m_settings.isValid());
        useTemporarySettings(m_settings);
    }

    void theSceneStaysBehindAFileDialog_data() {
        QTest::addColumn<RenderMode>("mode");
        QTest::newRow("software view") << RenderMode::Offscreen;
        QTest::newRow("OpenGL widget") << RenderMode::Interactive;
    }

    void theSceneStaysBehindAFileDialog() {
        QFETCH(RenderMode, mode);
        MainWindow::Options options;
        options.use_settings = false;
        options.render_mode = mode;
        MainWindow window(options);
        QSignalSpy frames(window.platformView(), &PlatformView::frameRendered);
        QVERIFY(showExposed(window, QSize(1280, 720)));
        QTRY_VERIFY(!frames.isEmpty());
        QTest::qWait(300);
        PlatformView* view = window.platformView();
        const double before = whiteFraction(onScreen(view));
        qInfo("before the dialog: %.3f of the view white", before);
        QVERIFY(before < 0.2);

        QFileDialog dialog(&window, QStringLiteral("Export"));
        dialog.setOption(QFileDialog::DontUseNativeDialog);
        dialog.resize(500, 350);
        double during = 1.0;
        double uncovered = 1.0;
        QTimer::singleShot(800, &dialog, [&] {
            // The scene changes while the dialog is up (a pose edit, a replay): the view renders behind it.
            window.posePanel()->slider(0)->setValue(window.posePanel()->slider(0)->value() + 40);
            QTest::qWait(400);
            // The part of the view the dialog leaves free (its left and right thirds at least).
            const QImage shown = onScreen(view);
            const QRect covered(dialog.frameGeometry().topLeft() - view->mapToGlobal(QPoint(0, 0)),
                                dialog.frameGeometry().size());
            QImage free = shown.copy();
            QPainter(&free).fillRect(covered, Qt::black);
            during = whiteFraction(shown);
            uncovered = whiteFraction(free);
            shown.save(
                QStringLiteral(STEWART_BINARY_DIR "/view-behind-dialog-%1.png").arg(static_cast<int>(mode)));
            dialog.reject();
        });
        dialog.exec();
        qInfo("with the dialog open: %.3f of the view white (%.3f outside the dialog)", during, uncovered);
        QTest::qWait(300);
        const double after = whiteFraction(onScreen(view));
        qInfo("after the dialog: %.3f of the view white", after);
        QVERIFY(uncovered < 0.2);
        QVERIFY(after < 0.2);
    }

private:
    QTemporaryDir m_settings;
};

QTEST_MAIN(TestViewBehindDialog)
#include "test_view_behind_dialog.moc"
