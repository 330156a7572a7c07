// The window on a small screen and the mouse wheel over the docks (issue 22): on a 1280 × 720 screen (Qt's
// offscreen platform configured with one such screen, see main) the main window and its dialogs open inside
// the available geometry; the wheel over an unfocused slider, spin box or combo box in a scrolled dock
// scrolls the dock and leaves the design alone (no edit, no undo step, title unmarked), and edits it once the
// field has the focus.

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/screen_fit.h"
#include "stewart/widgets/panels/wheel_guard.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! The available geometry of the screen the test configures [px].
constexpr QSize kScreen{1280, 720};

//! One notch of the wheel (down) over the middle of `widget`, as a mouse sends it.
void wheelOver(QWidget* widget, int notches = 1) {
    const QPointF local(widget->width() / 2.0, widget->height() / 2.0);
    for (int i = 0; i < notches; ++i) {
        QWheelEvent event(local, widget->mapToGlobal(local), QPoint(), QPoint(0, -120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(widget, &event);
    }
}

//! The scroll area whose viewport holds `widget`.
QScrollArea* scrollAreaOf(QWidget* widget) {
    for (QWidget* w = widget->parentWidget(); w != nullptr; w = w->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(w))
            return area;
    return nullptr;
}

} // namespace

class TestWindowFit : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_settings.isValid());
        useTemporarySettings(m_settings);
        QCOMPARE(QGuiApplication::primaryScreen()->availableGeometry().size(), kScreen);
    }

    void init() { QSettings().clear(); }

    // The rule alone: shrunk to the screen less the frame, never below what the layout needs.
    void fittedSizeRule() {
        const QRect screen(QPoint(0, 0), kScreen);
        QCOMPARE(fittedSize(QSize(1500, 950), screen, QSize(8, 40)), QSize(1272, 680));
        QCOMPARE(fittedSize(QSize(1000, 600), screen, QSize(8, 40)), QSize(1000, 600));
        QCOMPARE(fittedSize(QSize(1500, 950), screen, QSize(8, 40), QSize(1300, 500)), QSize(1300, 680));
        QCOMPARE(fittedSize(QSize(1500, 950), QRect(), QSize(8, 40)), QSize(1500, 950));
    }

    // First run (no remembered geometry) and without settings: the window, status bar included, is on the
    // screen; so are the Optimise dialog (its Close button) and the guide.
    void theWindowAndItsDialogsFitTheScreen() {
        for (const bool settings : {false, true}) {
            MainWindow::Options options;
            options.use_settings = settings;
            options.render_mode = RenderMode::Unavailable;
            MainWindow window(options);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            const QRect available = window.screen()->availableGeometry();
            QVERIFY2(available.contains(window.frameGeometry()),
                     qPrintable(QStringLiteral("window %1×%2 at %3,%4 on %5×%6")
                                    .arg(window.frameGeometry().width())
                                    .arg(window.frameGeometry().height())
                                    .arg(window.frameGeometry().x())
                                    .arg(window.frameGeometry().y())
                                    .arg(available.width())
                                    .arg(available.height())));
            QVERIFY(fitsScreen(&window));
            QVERIFY(window.width() > 1000); // it still uses the screen
            window.findChild<QAction*>(QStringLiteral("actionOptimise"))->trigger();
            auto* optimise = window.findChild<QDialog*>(QStringLiteral("optimiseDialog"));
            QVERIFY(optimise != nullptr);
            QVERIFY(QTest::qWaitForWindowExposed(optimise));
            QVERIFY2(available.contains(optimise->frameGeometry()),
                     qPrintable(QStringLiteral("optimise dialog %1×%2 at %3,%4")
                                    .arg(optimise->frameGeometry().width())
                                    .arg(optimise->frameGeometry().height())
                                    .arg(optimise->frameGeometry().x())
                                    .arg(optimise->frameGeometry().y())));
            optimise->close();
            window.findChild<QAction*>(QStringLiteral("actionUserGuide"))->trigger();
            auto* guide = window.findChild<QDialog*>(QStringLiteral("userGuide"));
            QVERIFY(guide != nullptr);
            QVERIFY(QTest::qWaitForWindowExposed(guide));
            QVERIFY(available.contains(guide->frameGeometry()));
            guide->close();
            window.document()->undoStack()->clear();
            QVERIFY(window.close());
        }
    }

    // The control: an unguarded spin box in a scroll area is edited by the wheel (what the guard prevents),
    // so the checks below can see an edit.
    void anUnguardedSpinBoxTakesTheWheel() {
        QScrollArea area;
        auto* content = new QWidget;
        auto* layout = new QVBoxLayout(content);
        auto* box = new QSpinBox;
        box->setRange(0, 100);
        box->setValue(50);
        layout->addWidget(box);
        layout->addSpacing(2000);
        area.setWidget(content);
        area.setWidgetResizable(true);
        QVERIFY(showExposed(area, QSize(300, 200)));
        wheelOver(box);
        QVERIFY(box->value() != 50);
        QCOMPARE(area.verticalScrollBar()->value(), 0);
    }

    // Over the Design dock and over the Dynamics dock's parameter rows: unfocused fields pass the wheel to
    // the dock, which scrolls; the design, the undo stack and the title are untouched. Focused, they edit.
    void theWheelScrollsTheDocksAndEditsOnlyFocusedFields() {
        MainWindow::Options options;
        options.use_settings = false;
        options.render_mode = RenderMode::Unavailable;
        MainWindow window(options);
        QVERIFY(showExposed(window, QSize(1280, 720)));
        QApplication::setActiveWindow(&window);
        QVERIFY(QTest::qWaitForWindowActive(&window));
        // Every value field of every dock takes the focus by click or Tab only, never by the wheel.
        for (QDockWidget* dock : window.findChildren<QDockWidget*>())
            for (QWidget* w : dock->findChildren<QWidget*>())
                if (WheelGuard::isValueWidget(w))
                    QVERIFY2(w->focusPolicy() != Qt::WheelFocus,
                             qPrintable(dock->objectName() + QLatin1Char(' ') + w->objectName()));

        auto* dynamics = window.findChild<DynamicsPanel*>();
        QVERIFY(dynamics != nullptr);
        DesignPanel* design = window.designPanel();
        struct Case {
            const char* dock;
            std::vector<QWidget*> fields;
        };
        window.findChild<QDockWidget*>(QStringLiteral("dynamicsDock"))->raise();
        dynamics->sections()->setCurrentIndex(1);
        QCoreApplication::processEvents();
        DesignPanel* rows = dynamics->parameters();
        const std::vector<Case> cases{
            {"designDock", {design->spinBox("base_radius"), design->slider("home_height")}},
            {"dynamicsDock", {rows->spinBox("control_kd"), rows->slider("strut_stiffness")}}};
        for (const Case& c : cases) {
            window.findChild<QDockWidget*>(QLatin1String(c.dock))->raise();
            QCoreApplication::processEvents();
            for (QWidget* field : c.fields) {
                QVERIFY2(field != nullptr && field->isVisible() && field->isEnabled(), c.dock);
                QScrollArea* area = scrollAreaOf(field);
                QVERIFY2(area != nullptr, c.dock);
                QScrollBar* bar = area->verticalScrollBar();
                QVERIFY2(bar->maximum() > 0, c.dock); // the dock has something to scroll
                bar->setValue(0);
                window.setFocus();
                field->clearFocus();
                QVERIFY(!field->hasFocus());
                const std::string before = serializeDesign(window.document()->designFile());
                const int steps = window.document()->undoStack()->index();
                const int scrolled = bar->value();
                wheelOver(field, 3);
                QCOMPARE(serializeDesign(window.document()->designFile()), before);
                QCOMPARE(window.document()->undoStack()->index(), steps);
                QVERIFY(!window.isWindowModified());
                QVERIFY2(bar->value() > scrolled, c.dock); // the dock scrolled instead

                // With the focus the wheel edits the value (one undo step per notch).
                bar->setValue(0);
                QApplication::setActiveWindow(&window);
                field->setFocus(Qt::TabFocusReason);
                QTRY_VERIFY2(field->hasFocus(),
                             qPrintable(QLatin1String(c.dock) + QLatin1Char(' ') + field->objectName()));
                const int atFocus = bar->value();
                wheelOver(field);
                QVERIFY2(serializeDesign(window.document()->designFile()) != before, c.dock);
                QVERIFY(window.document()->undoStack()->index() > steps);
                QCOMPARE(bar->value(), atFocus);
                window.document()->undoStack()->undo();
                QCOMPARE(serializeDesign(window.document()->designFile()), before);
            }
        }
        window.document()->undoStack()->clear();
    }

private:
    QTemporaryDir m_settings;
};

int main(int argc, char** argv) {
    // One 1280 × 720 screen (the offscreen platform's configuration file), with window frames.
    QTemporaryDir dir;
    const QString config = dir.filePath(QStringLiteral("screens.json"));
    QFile file(config);
    if (!file.open(QIODevice::WriteOnly))
        return 2;
    file.write(
        QStringLiteral("{ \"windowFrameMargins\": true, \"screens\": [ { \"name\": \"small\", \"x\": 0, "
                       "\"y\": 0, \"width\": %1, \"height\": %2, \"logicalDpi\": 96, \"dpr\": 1 } ] }")
            .arg(kScreen.width())
            .arg(kScreen.height())
            .toUtf8());
    file.close();
    qputenv("QT_QPA_PLATFORM", QByteArray("offscreen:configfile=") + QFile::encodeName(config));
    qputenv("STEWART_RENDER_MODE", "unavailable");
    QApplication app(argc, argv);
    TestWindowFit test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_window_fit.moc"
