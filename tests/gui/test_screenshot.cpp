// The real stewart-designer binary: `--screenshot PNG FILE` on the shipped design writes an image of the main
// window (size as asked, not blank, the 3D region not uniform), and a bad file writes nothing and exits 3
// naming the file. The 3D check needs an X server (the off-screen VTK view); without one it is skipped.

#include "stewart/test/gui_support.h"

#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

using namespace stewart::widgets::testing;

namespace {

QString designer() {
    return QStringLiteral(STEWART_BINARY_DIR "/app/gui/stewart-designer");
}

QString shippedDesign() {
    return QStringLiteral(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json");
}

//! Distinct colours in `rect` of `image`.
int distinctColours(const QImage& image, const QRect& rect) {
    QSet<QRgb> colours;
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

//! Run the designer; QT_QPA_PLATFORM is removed so that --screenshot must choose offscreen itself.
int run(const QStringList& arguments, QByteArray* errors, bool withoutX = false, int timeout_ms = 120000) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    env.remove(QStringLiteral("STEWART_RENDER_MODE"));
    if (withoutX)
        env.remove(QStringLiteral("DISPLAY"));
    process.setProcessEnvironment(env);
    process.start(designer(), arguments);
    if (!process.waitForFinished(timeout_ms))
        return -1;
    if (errors != nullptr)
        *errors = process.readAllStandardError();
    return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
}

} // namespace

class TestScreenshot : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFileInfo::exists(designer()), qPrintable(designer()));
    }

    void screenshotOfTheShippedDesign() {
        const QString png = m_dir.filePath(QStringLiteral("window.png"));
        QStringList arguments{QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
                              QStringLiteral("1400x900")};
        if (QFileInfo::exists(shippedDesign()))
            arguments << shippedDesign();
        QByteArray errors;
        const int status = run(arguments, &errors);
        QVERIFY2(status == 0, errors.constData());
        QImage image(png);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(1400, 900));
        // Not blank: a window full of widgets has many colours.
        QVERIFY(distinctColours(image, image.rect()) > 50);

        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X server: the 3D view is the 'unavailable' label (run ctest under xvfb-run)");
        // The 3D view is the central area between the docks; its middle shows the shaded platform.
        const QRect middle(image.width() / 2 - 60, image.height() / 2 - 100, 120, 200);
        const int colours = distinctColours(image, middle);
        QVERIFY2(colours > 30, qPrintable(QStringLiteral("only %1 colours in the 3D region").arg(colours)));
    }

    void withoutAnXServerEverythingButThreeDWorks() {
        // 1000 px: the window fits a 1000 px screen (its minimum is 997 px since the Design dock's spin boxes
        // are as wide as ten times their slider range needs, not the products of inertia's ±1000 kg·m²).
        const QString png = m_dir.filePath(QStringLiteral("no-x.png"));
        QByteArray errors;
        const int status =
            run({QStringLiteral("--screenshot"), png, QStringLiteral("--size"), QStringLiteral("1000x700")},
                &errors, true);
        QVERIFY2(status == 0, errors.constData());
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1000, 700));
        QVERIFY(distinctColours(image, image.rect()) > 50);
    }

    void badFileWritesNothing() {
        const QString bad = m_dir.filePath(QStringLiteral("bad.stewart.json"));
        QVERIFY(
            writeText(bad, "{ \"format\": \"stewart-designer/design\", \"version\": 1, \"geometry\": [ }\n"));
        const QString png = m_dir.filePath(QStringLiteral("never.png"));
        QByteArray errors;
        QCOMPARE(run({QStringLiteral("--screenshot"), png, bad}, &errors), 3);
        QVERIFY2(errors.contains("bad.stewart.json"), errors.constData());
        QVERIFY(!QFileInfo::exists(png));
    }

    void badUsage() {
        QCOMPARE(run({QStringLiteral("--screenshot"), m_dir.filePath(QStringLiteral("x.png")),
                      QStringLiteral("--size"), QStringLiteral("huge")},
                     nullptr),
                 2);
        QCOMPARE(run({QStringLiteral("--no-such-option")}, nullptr), 2);
        // No display at all: usage errors and an interactive start end cleanly, never in Qt's abort.
        QCOMPARE(run({QStringLiteral("--no-such-option")}, nullptr, true), 2);
        QByteArray errors;
        QCOMPARE(run({}, &errors, true), 1);
        QVERIFY2(errors.contains("no display"), errors.constData());
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestScreenshot)
#include "test_screenshot.moc"
