// The Components dock (widgets/components): one table per catalogue kind with the core's verdicts (the
// core's componentVerdicts is the oracle), the "hide entries that fail" filter, and choosing an actuator:
// the struts change as applyChoice says, it is one undo step, and the Dynamics dock's run of the design
// before goes stale while a new run shows the new struts' modes. The ranking (the core's rankCandidates is
// the oracle): the summary line on top, the rows in its order, one scannable line per requirement, and row
// heights that follow the dock's width.

#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/ranking.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/dynamics/modes.h"
#include "stewart/widgets/components/components_panel.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/window/main_window.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using catalogue::Kind;

class TestComponentsPanel : public QObject {
    Q_OBJECT

private slots:
    void tablesShowTheCoresVerdicts() {
        DesignDocument doc;
        ComponentsPanel panel(&doc);
        QVERIFY(panel.catalogue().errors.empty());
        const auto oracle = catalogue::componentVerdicts(doc.design(), panel.catalogue());
        QCOMPARE(panel.verdicts().size(), oracle.size());
        size_t total = 0;
        for (const Kind kind : enumValues<Kind>()) {
            QTableWidget* t = panel.table(kind);
            total += static_cast<size_t>(t->rowCount());
            for (int r = 0; r < t->rowCount(); ++r) {
                const std::string id = t->item(r, 1)->text().toStdString();
                for (const auto& v : oracle)
                    if (v.entry->kind == kind && v.entry->id == id)
                        QVERIFY(
                            t->item(r, 0)->text().startsWith(QString::fromUtf8(enumName(v.level).data())));
            }
        }
        QCOMPARE(total, oracle.size());
        // The filter hides exactly the failing rows.
        panel.hideFailingBox()->setChecked(true);
        for (const Kind kind : enumValues<Kind>()) {
            QTableWidget* t = panel.table(kind);
            for (int r = 0; r < t->rowCount(); ++r)
                QCOMPARE(t->isRowHidden(r), t->item(r, 0)->text().startsWith(QStringLiteral("fail")));
        }
    }

    void choosingAnActuatorChangesTheStrutsAndTheDynamics() {
        DesignDocument doc;
        ComponentsPanel panel(&doc);
        DisplayUnits units;
        DynamicsPanel dynamics(&doc, units);
        dynamics.durationBox()->setValue(2.0); // ms
        QSignalSpy finished(&dynamics, &DynamicsPanel::runFinished);
        dynamics.runButton()->click();
        QVERIFY(finished.wait(300000));
        QVERIFY(!dynamics.isStale());
        const Design before = doc.design();
        const int steps = doc.undoStack()->count();

        // Choose through the table: select the row, click Choose.
        panel.tabs()->setCurrentIndex(static_cast<int>(Kind::Actuators));
        QTableWidget* t = panel.table(Kind::Actuators);
        int row = -1;
        for (int r = 0; r < t->rowCount(); ++r)
            if (t->item(r, 1)->text() == QStringLiteral("piezodrive-sa050510"))
                row = r;
        QVERIFY(row >= 0);
        t->setCurrentCell(row, 1);
        panel.chooseButton()->click();

        const auto oracle = catalogue::applyChoice(
            before, *panel.catalogue().find(Kind::Actuators, "piezodrive-sa050510"), panel.catalogue());
        QVERIFY(oracle.ok());
        QCOMPARE(doc.design().struts.stiffness, oracle.value->design.struts.stiffness);
        QCOMPARE(doc.design().struts.stiffness, 108e6);
        QCOMPARE(doc.design().struts.force_max, 900.0);
        QCOMPARE(doc.design().components.at("actuators").id, std::string("piezodrive-sa050510"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(t->item(row, 0)->text().contains(QStringLiteral("chosen")));
        // The dynamics: the old run is stale, the open-loop modes are those of the new struts.
        QVERIFY(dynamics.isStale());
        const auto modes = [](const Design& d) {
            return dynamics::naturalModes(dynamics::linearise(d, d.homePose())).frequencies;
        };
        QVERIFY(modes(doc.design()).minCoeff() > modes(before).minCoeff() * 1.5); // k 26 → 108 N/µm
        dynamics.runButton()->click();
        QVERIFY(finished.wait(300000));
        QVERIFY(!dynamics.isStale());
        QVERIFY(dynamics.lastRun() && dynamics.lastRun()->modes);
        QCOMPARE(dynamics.lastRun()->modes->frequencies.minCoeff(), modes(doc.design()).minCoeff());

        // One undo step restores the design.
        doc.undoStack()->undo();
        QCOMPARE(doc.design().struts.stiffness, before.struts.stiffness);
        QVERIFY(doc.design().components.empty());
    }

    void jointAngleOverTheWorkspace() {
        // Checked, the joints are judged against the core's maximum over the full reachable workspace,
        // computed off the GUI thread; unchecked, against the travel box's corners again.
        DesignDocument doc;
        ComponentsPanel panel(&doc);
        QVERIFY(!panel.figures().joint_angle_workspace);
        const double corners = panel.figures().joint_angle;
        QSignalSpy shown(&panel, &ComponentsPanel::verdictsShown);
        panel.jointAngleWorkspaceBox()->setChecked(true);
        QVERIFY(panel.isComputing());
        QVERIFY(shown.wait(60000));
        QVERIFY(!panel.isComputing());
        catalogue::VerdictSettings settings;
        settings.joint_angle_workspace = workspace::WorkspaceKind::Full;
        const auto oracle = catalogue::designFigures(doc.design(), settings);
        QCOMPARE(panel.figures().joint_angle_workspace, settings.joint_angle_workspace);
        QCOMPARE(panel.figures().joint_angle, oracle.joint_angle);
        QVERIFY(oracle.joint_angle > corners);
        QTableWidget* t = panel.table(Kind::Joints);
        QVERIFY(t->rowCount() > 0);
        for (int r = 0; r < t->rowCount(); ++r)
            QVERIFY2(t->item(r, 3)->text().contains(QStringLiteral("over the reachable full workspace")),
                     qPrintable(t->item(r, 3)->text()));
        for (const auto& v : panel.verdicts())
            for (const auto& reason : v.reasons)
                if (reason.check == "joint_angle")
                    QCOMPARE(reason.requirement, 1.1 * oracle.joint_angle);
        // A design change while checked is judged in the background again.
        Design lower = doc.design();
        lower.limits.leg_length_min -= 0.01;
        QVERIFY(doc.setDesign(lower, QStringLiteral("lower")).empty());
        QVERIFY(shown.wait(60000));
        QCOMPARE(panel.figures().joint_angle, catalogue::designFigures(lower, settings).joint_angle);
        panel.jointAngleWorkspaceBox()->setChecked(false);
        QVERIFY(!panel.isComputing());
        QVERIFY(!panel.figures().joint_angle_workspace);
        QCOMPARE(panel.figures().joint_angle, catalogue::designFigures(lower).joint_angle);
        QVERIFY(t->item(0, 3)->text().contains(QStringLiteral("over the travel box's 64 corners")));
    }

    void summaryOnTopAndRowsInRankedOrder() {
        DesignDocument doc; // the study's tabletop design
        ComponentsPanel panel(&doc);
        const auto oracle = catalogue::componentVerdicts(doc.design(), panel.catalogue());
        for (const Kind kind : enumValues<Kind>()) {
            const catalogue::Ranking k = catalogue::rankCandidates(oracle, kind);
            panel.tabs()->setCurrentIndex(static_cast<int>(kind));
            QCOMPARE(panel.rankingSummaryLabel()->text(), QString::fromStdString(k.summary));
            QTableWidget* t = panel.table(kind);
            QCOMPARE(t->rowCount(), static_cast<int>(k.candidates.size()));
            for (int r = 0; r < t->rowCount(); ++r)
                QCOMPARE(t->item(r, 1)->text(),
                         QString::fromStdString(k.candidates[static_cast<size_t>(r)].verdict->entry->id));
        }
        panel.tabs()->setCurrentIndex(static_cast<int>(Kind::Actuators));
        const QString summary = panel.rankingSummaryLabel()->text();
        QVERIFY2(summary.startsWith(
                     QStringLiteral("No actuator in the catalogue meets every requirement; closest: ")),
                 qPrintable(summary));
        QVERIFY2(panel.adviceLabel()->text().contains(QStringLiteral("relax stroke")),
                 qPrintable(panel.adviceLabel()->text()));
        // One line per requirement, each starting with its mark, with the offered and needed figures.
        QTableWidget* t = panel.table(Kind::Actuators);
        for (int r = 0; r < t->rowCount(); ++r) {
            const QStringList lines = t->item(r, 3)->text().split(QLatin1Char('\n'));
            const std::string id = t->item(r, 1)->text().toStdString();
            const catalogue::Verdict* v = nullptr;
            for (const auto& x : oracle)
                if (x.entry->id == id)
                    v = &x;
            QVERIFY(v);
            for (size_t i = 0; i < v->reasons.size(); ++i) {
                const QString line = lines[static_cast<int>(i)];
                QCOMPARE(line, QString::fromStdString(catalogue::formatReasonLine(v->reasons[i])));
                QVERIFY2(QRegularExpression(QStringLiteral("^[✓~?✗–] ")).match(line).hasMatch(),
                         qPrintable(line));
            }
        }
        // The stack's stroke line: offered, needed and how far it misses, with units.
        for (int r = 0; r < t->rowCount(); ++r)
            if (t->item(r, 1)->text() == QStringLiteral("piezodrive-sa070742"))
                QVERIFY2(t->item(r, 3)->text().contains(QStringLiteral(
                             "✗ stroke: 70 µm offered, 989.2 µm needed ((1 + m_s) s_req): ×14.13 short")),
                         qPrintable(t->item(r, 3)->text()));
    }

    void rowHeightsFollowTheWidth() {
        DesignDocument doc;
        ComponentsPanel panel(&doc);
        panel.resize(520, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTest::qWait(50);
        QTableWidget* t = panel.table(Kind::Actuators);
        auto heights = [&] {
            std::vector<int> h;
            for (int r = 0; r < t->rowCount(); ++r)
                h.push_back(t->rowHeight(r));
            return h;
        };
        auto fitted = [&] {
            // What the contents need at the current width (the oracle): resize, read, and put back.
            const std::vector<int> shown = heights();
            t->resizeRowsToContents();
            const std::vector<int> need = heights();
            for (int r = 0; r < t->rowCount(); ++r)
                t->setRowHeight(r, shown[static_cast<size_t>(r)]);
            return need;
        };
        const std::vector<int> narrow = heights();
        QCOMPARE(narrow, fitted());
        panel.resize(1500, 700); // the dock widened
        QTest::qWait(50);
        const std::vector<int> wide = heights();
        QCOMPARE(wide, fitted());
        int total_narrow = 0, total_wide = 0;
        for (size_t r = 0; r < wide.size(); ++r) {
            total_narrow += narrow[r];
            total_wide += wide[r];
        }
        QVERIFY2(total_wide < total_narrow,
                 qPrintable(QStringLiteral("%1 vs %2").arg(total_wide).arg(total_narrow)));
        panel.resize(520, 700); // and narrowed again
        QTest::qWait(50);
        QCOMPARE(heights(), narrow);
    }

    void screenshotsAt1280x720() {
        // For a person to look at (STEWART_TEST_SCREENSHOTS=DIR): the main window at 1280×720 with the
        // Components dock raised, at its default width and widened to 900 px.
        const QString dir = qEnvironmentVariable("STEWART_TEST_SCREENSHOTS");
        if (dir.isEmpty())
            QSKIP("STEWART_TEST_SCREENSHOTS not set");
        MainWindow::Options options;
        options.use_settings = false;
        MainWindow window(options);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* panel = window.findChild<ComponentsPanel*>();
        QVERIFY(panel);
        QWidget* dock = panel;
        while (dock && !qobject_cast<QDockWidget*>(dock))
            dock = dock->parentWidget();
        QVERIFY(dock);
        dock->show();
        dock->raise();
        QTest::qWait(200);
        QVERIFY(window.grab().save(dir + QStringLiteral("/components-default.png")));
        window.resizeDocks({qobject_cast<QDockWidget*>(dock)}, {900}, Qt::Horizontal);
        QTest::qWait(200);
        QVERIFY(window.grab().save(dir + QStringLiteral("/components-wide.png")));
        QVERIFY(panel->grab().save(dir + QStringLiteral("/components-panel-wide.png")));
    }

    void extraCatalogueFolderShowsUp() {
        // stewart-designer --catalogue DIR: the main window's Components dock loads DIR too.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile file(dir.filePath(QStringLiteral("mine.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        // (An ordinary string: moc does not read raw string literals.)
        file.write("{\"format\": \"stewart-designer/catalogue\", \"version\": 1, \"kind\": \"joints\", "
                   "\"sources\": {\"bench\": {\"document\": \"our bench test\", \"publisher\": \"us\", "
                   "\"url\": \"https://example.org\"}}, "
                   "\"entries\": [{\"id\": \"my-flexure\", \"name\": \"Our own flexure\", "
                   "\"technology\": \"flexure\", \"level\": \"example\", "
                   "\"source\": {\"ref\": \"bench\", \"where\": \"run 3\"}, "
                   "\"angle_max\": {\"value\": 20, \"unit\": \"deg\"}}]}");
        file.close();
        MainWindow::Options options;
        options.use_settings = false;
        options.catalogue_folders = {dir.path().toStdString()};
        MainWindow window(options);
        auto* panel = window.findChild<ComponentsPanel*>();
        QVERIFY(panel);
        QVERIFY2(panel->catalogue().errors.empty(), qPrintable(formatProblems(panel->catalogue().errors)));
        const catalogue::Entry* entry = panel->catalogue().find(Kind::Joints, "my-flexure");
        QVERIFY(entry);
        QCOMPARE(entry->catalogue, dir.path().toStdString());
        QTableWidget* t = panel->table(Kind::Joints);
        int row = -1;
        for (int r = 0; r < t->rowCount(); ++r)
            if (t->item(r, 1)->text() == QStringLiteral("my-flexure"))
                row = r;
        QVERIFY(row >= 0);
        QVERIFY(t->item(row, 0)->text().startsWith(QStringLiteral("fail"))); // 20° < 1.1 θ_req
        // Without the folder it is not there.
        MainWindow::Options plain;
        plain.use_settings = false;
        MainWindow without(plain);
        QVERIFY(!without.findChild<ComponentsPanel*>()->catalogue().find(Kind::Joints, "my-flexure"));
        // The folder list of --catalogue: ':'-separated, empty parts skipped.
        QCOMPARE(catalogue::catalogueFolderList("a::b:").size(), size_t(2));
        QCOMPARE(catalogue::catalogueFolderList("").size(), size_t(0));
    }
};

QTEST_MAIN(TestComponentsPanel)
#include "test_components_panel.moc"
