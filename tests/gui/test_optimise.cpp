// The Optimise geometry dialog (widgets/optimise): its rows are the core's variable names; a run off the GUI
// thread gives the core's own result (optimise called directly with the same problem is the oracle), plots
// the best score live, can be cancelled keeping the best design so far, refuses bad bounds naming them, and
// Apply replaces the design as ONE undo step that Undo reverts; the main window's Edit menu opens it.

#include "stewart/test/gui_support.h"

#include "stewart/model/parameters.h"
#include "stewart/optimisation/optimiser.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/optimise/optimise_dialog.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QChartView>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace stewart;
using namespace stewart::optimisation;
using namespace stewart::widgets;

class TestOptimiseDialog : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_doc = new DesignDocument;
        m_units.setSystem(UnitSystem::Engineering);
        m_dialog = new OptimiseDialog(m_doc, m_units);
    }
    void cleanup() {
        delete m_dialog;
        delete m_doc;
    }

    void rowsAreTheCoresVariables() {
        const auto names = variableNames(m_doc->design(), false);
        auto* table = m_dialog->findChild<QTableWidget*>(QStringLiteral("optimiseVariables"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), int(names.size()));
        QCOMPARE(table->item(0, 0)->text().toStdString(), names.front());
        QVERIFY(!m_dialog->setVariable(QStringLiteral("no_such_parameter"), true));
    }

    // Every value the dialog shows is in the window's units and follows View > Units while it is open; the
    // bounds reach the core in SI, exactly as they were set (a switch to SI and back rounds nothing).
    void valuesFollowTheDisplayUnits() {
        auto* table = m_dialog->findChild<QTableWidget*>(QStringLiteral("optimiseVariables"));
        auto* constraints = m_dialog->findChild<QTableWidget*>(QStringLiteral("optimiseConstraints"));
        QVERIFY(table && constraints);
        auto rowOf = [table](const QString& name) {
            for (int row = 0; row < table->rowCount(); ++row)
                if (table->item(row, 0)->text() == name)
                    return row;
            return -1;
        };
        const int radius = rowOf(QStringLiteral("base_radius"));
        const int angle = rowOf(QStringLiteral("base_half_angle"));
        QVERIFY(radius >= 0 && angle >= 0);
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_radius"), true, 0.25, 0.35));
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_half_angle"), true, -0.1, 0.2));
        m_dialog->setObjective(ObjectiveKind::DetWeightedJacobian, 1.0);
        m_dialog->setConstraint(ConstraintKind::JointSpacing, true, 0.012);
        // Engineering: mm and deg, the joint spacing in mm.
        QCOMPARE(table->item(radius, 1)->text(), QStringLiteral("250"));
        QCOMPARE(table->item(radius, 2)->text(), QStringLiteral("350"));
        QCOMPARE(table->item(radius, 3)->text(), QStringLiteral("mm"));
        QCOMPARE(table->item(angle, 3)->text(), QStringLiteral("deg"));
        QVERIFY(std::abs(table->item(angle, 2)->text().toDouble() - 0.2 * 180.0 / std::numbers::pi) < 1e-9);
        const int spacing = static_cast<int>(ConstraintKind::JointSpacing);
        QCOMPARE(constraints->item(spacing, 1)->text(), QStringLiteral("12"));
        QVERIFY(constraints->item(spacing, 2)->text().contains(QStringLiteral("[mm]")));
        const auto engineering = m_dialog->problem();
        QVERIFY(engineering.ok());

        // SI, live: m and rad.
        m_units.setSystem(UnitSystem::SI);
        QCOMPARE(table->item(radius, 1)->text(), QStringLiteral("0.25"));
        QCOMPARE(table->item(radius, 3)->text(), QStringLiteral("m"));
        QCOMPARE(table->item(angle, 2)->text(), QStringLiteral("0.2"));
        QCOMPARE(table->item(angle, 3)->text(), QStringLiteral("rad"));
        QCOMPARE(constraints->item(spacing, 1)->text(), QStringLiteral("0.012"));
        QVERIFY(constraints->item(spacing, 2)->text().contains(QStringLiteral("[m]")));
        const auto si = m_dialog->problem();
        QVERIFY(si.ok());
        for (std::size_t k = 0; k < engineering.value->variables.size(); ++k) {
            QCOMPARE(si.value->variables[k].minimum, engineering.value->variables[k].minimum);
            QCOMPARE(si.value->variables[k].maximum, engineering.value->variables[k].maximum);
        }
        QCOMPARE(si.value->constraints.front().parameter, 0.012);

        // A bound typed in the units shown is read in them.
        table->item(radius, 2)->setText(QStringLiteral("0.4"));
        m_units.setSystem(UnitSystem::Engineering);
        QCOMPARE(table->item(radius, 2)->text(), QStringLiteral("400"));
        table->item(radius, 1)->setText(QStringLiteral("260"));
        const auto typed = m_dialog->problem();
        QVERIFY(typed.ok());
        QCOMPARE(typed.value->variables.front().name, std::string("base_radius"));
        QCOMPARE(typed.value->variables.front().minimum, 0.26);
        QCOMPARE(typed.value->variables.front().maximum, 0.4);
        QCOMPARE(typed.value->variables[1].maximum, 0.2); // untouched: exactly as set
    }

    void badBoundsAreRefusedNamingThem() {
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_radius"), true, -1.0, 0.5));
        m_dialog->setObjective(ObjectiveKind::DetWeightedJacobian, 1.0);
        const auto p = m_dialog->problem();
        QVERIFY(!p.ok());
        QCOMPARE(p.problems.front().path, std::string("base_radius"));
        m_dialog->runButton()->click();
        QVERIFY(!m_dialog->isRunning());
        QVERIFY2(m_dialog->statusLabel()->text().contains(QStringLiteral("minimum -1 m")),
                 qPrintable(m_dialog->statusLabel()->text()));
    }

    void runGivesTheCoresResultAndApplyIsOneUndoStep() {
        // The study's problem at the shipped height: r_b = 2 r_a, α_a + α_b = 0.
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_radius"), true, 0.02, 2.0));
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_half_angle"), true, -0.9, 0.9));
        m_dialog->setObjective(ObjectiveKind::DetWeightedJacobian, 1.0);
        m_dialog->setConstraint(ConstraintKind::Travel, true, 0.05);
        m_dialog->budgetBox()->setValue(0.0); // evaluation budget only: the same run as below
        m_dialog->evaluationsBox()->setValue(2000);
        const auto p = m_dialog->problem();
        QVERIFY(p.ok());
        QSignalSpy finished(m_dialog, &OptimiseDialog::runFinished);
        const Design before = m_doc->design();
        m_dialog->runButton()->click();
        QVERIFY(m_dialog->cancelButton()->isEnabled());
        QVERIFY(finished.wait(300000));
        QVERIFY(m_dialog->result().has_value());
        OptimisationOptions o;
        o.time_budget = 0.0;
        o.max_evaluations = 2000;
        const OptimisationResult direct = optimise(*p.value, o);
        const OptimisationResult& shown = *m_dialog->result();
        QCOMPARE(shown.score, direct.score);
        QCOMPARE(shown.design.symmetric.base_radius, direct.design.symmetric.base_radius);
        QVERIFY(shown.feasible);
        QVERIFY(m_dialog->plottedPoints() > 1);
        // The live plot ticks at 1-2-5 values like every plot (not Qt Charts' evenly split range).
        auto* chart = m_dialog->findChild<QChartView*>(QStringLiteral("optimiseChart"));
        QVERIFY(chart != nullptr);
        for (QAbstractAxis* axis : chart->chart()->axes()) {
            auto* value = qobject_cast<QValueAxis*>(axis);
            QVERIFY(value != nullptr);
            QCOMPARE(value->tickType(), QValueAxis::TicksDynamic);
            const double step = value->tickInterval();
            const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
            QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                         std::abs(mantissa - 5) < 1e-9,
                     qPrintable(QStringLiteral("%1: interval %2").arg(value->titleText()).arg(step)));
            const double k = value->tickAnchor() / step;
            QVERIFY2(std::abs(k - std::round(k)) < 1e-6, qPrintable(value->titleText()));
        }
        QVERIFY(m_dialog->comparisonTable()->rowCount() >= int(std::size(kObjectiveKindNames)));
        // The before/after table is in the display units, and follows a switch.
        QTableWidget* comparison = m_dialog->comparisonTable();
        QCOMPARE(comparison->item(0, 0)->text(), QStringLiteral("base_radius"));
        QVERIFY2(comparison->item(0, 1)->text() == QStringLiteral("300.000 mm"),
                 qPrintable(comparison->item(0, 1)->text()));
        QVERIFY(comparison->item(1, 1)->text().endsWith(QStringLiteral(" deg")));
        m_units.setSystem(UnitSystem::SI);
        QCOMPARE(comparison->item(0, 1)->text(), QStringLiteral("0.300000 m"));
        QVERIFY(comparison->item(1, 1)->text().endsWith(QStringLiteral(" rad")));
        m_units.setSystem(UnitSystem::Engineering);
        QVERIFY(m_dialog->applyButton()->isEnabled());
        QCOMPARE(m_doc->undoStack()->count(), 0);
        m_dialog->applyButton()->click();
        QCOMPARE(m_doc->undoStack()->count(), 1); // ONE step for every parameter changed
        QCOMPARE(m_doc->design().symmetric.base_radius, shown.design.symmetric.base_radius);
        QCOMPARE(m_doc->design().symmetric.base_half_angle, shown.design.symmetric.base_half_angle);
        QVERIFY(m_doc->design().symmetric.base_radius != before.symmetric.base_radius);
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->design().symmetric.base_radius, before.symmetric.base_radius);
        QCOMPARE(m_doc->design().symmetric.base_half_angle, before.symmetric.base_half_angle);
    }

    void applyRefusesAfterAnEdit() {
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_radius"), true, 0.02, 2.0));
        m_dialog->setObjective(ObjectiveKind::DetWeightedJacobian, 1.0);
        m_dialog->budgetBox()->setValue(0.0);
        m_dialog->evaluationsBox()->setValue(300);
        QSignalSpy finished(m_dialog, &OptimiseDialog::runFinished);
        m_dialog->runButton()->click();
        QVERIFY(finished.wait(300000));
        QVERIFY(!m_doc->setParameter(*findParameter("payload_mass"), 6.0)); // an edit after the run started
        const Design edited = m_doc->design();
        m_dialog->applyButton()->click();
        QCOMPARE(m_doc->undoStack()->count(), 1); // only the edit
        QCOMPARE(m_doc->design().symmetric.base_radius, edited.symmetric.base_radius);
        QVERIFY(m_dialog->statusLabel()->text().contains(QStringLiteral("edited after the run started")));
    }

    void cancelKeepsTheBestSoFar() {
        QVERIFY(m_dialog->setVariable(QStringLiteral("base_radius"), true, 0.15, 0.45));
        QVERIFY(m_dialog->setVariable(QStringLiteral("platform_radius"), true, 0.08, 0.25));
        QVERIFY(m_dialog->setVariable(QStringLiteral("home_height"), true, 0.15, 0.40));
        m_dialog->setObjective(ObjectiveKind::GlobalConditioningIndex, 1.0);
        m_dialog->setConstraint(ConstraintKind::Travel, true, 0.05);
        m_dialog->budgetBox()->setValue(0.0);
        m_dialog->evaluationsBox()->setValue(1000000); // far more than the test waits for
        QSignalSpy finished(m_dialog, &OptimiseDialog::runFinished);
        m_dialog->runButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(m_dialog->plottedPoints() >= 3, 300000);
        m_dialog->cancelButton()->click();
        QVERIFY(finished.wait(300000));
        QVERIFY(m_dialog->result().has_value());
        const OptimisationResult& r = *m_dialog->result();
        QVERIFY(r.cancelled);
        QVERIFY(r.evaluations < 1000000);
        QVERIFY(r.score >= r.initial_score); // the start was feasible: the best so far is at least as good
        QVERIFY(m_dialog->statusLabel()->text().contains(QStringLiteral("cancelled")));
        QVERIFY(!m_dialog->isRunning());
    }

    void editMenuOpensTheDialog() {
        QTemporaryDir settings;
        stewart::widgets::testing::useTemporarySettings(settings);
        MainWindow window;
        auto* action = window.findChild<QAction*>(QStringLiteral("actionOptimise"));
        QVERIFY(action);
        action->trigger();
        auto* dialog = window.findChild<OptimiseDialog*>();
        QVERIFY(dialog && dialog->isVisible());
        action->trigger();
        QCOMPARE(window.findChildren<OptimiseDialog*>().size(), 1); // the same dialog again
    }

    // Pictures to look at, not checked: the window at 1280 × 720 with a general design under SI (Design and
    // Pose docks) and the Optimise dialog over it, engineering and SI.
    void picturesAtCommonSize() {
        QTemporaryDir settings;
        stewart::widgets::testing::useTemporarySettings(settings);
        MainWindow window;
        window.setPrompter(std::make_unique<stewart::widgets::testing::ScriptedPrompter>());
        QVERIFY(window.files()->openFile(
            QStringLiteral(STEWART_SOURCE_DIR "/tests/data/designs/general.stewart.json"), false));
        QVERIFY(stewart::widgets::testing::showExposed(window, QSize(1280, 720)));
        window.posePanel()->setRangePreset(0);
        auto* action = window.findChild<QAction*>(QStringLiteral("actionOptimise"));
        for (const UnitSystem system : {UnitSystem::Engineering, UnitSystem::SI}) {
            window.displayUnits()->setSystem(system);
            QCoreApplication::processEvents();
            const QString name = toQString(enumName(system));
            const QString windowPath =
                QDir::temp().filePath(QStringLiteral("stewart-h3-window-%1.png").arg(name));
            QVERIFY(window.grab().save(windowPath));
            action->trigger();
            auto* dialog = window.findChild<OptimiseDialog*>();
            QVERIFY(dialog && dialog->isVisible());
            dialog->setVariable(QStringLiteral("home_height"), true);
            QCoreApplication::processEvents();
            const QString dialogPath =
                QDir::temp().filePath(QStringLiteral("stewart-h3-optimise-%1.png").arg(name));
            QVERIFY(dialog->grab().save(dialogPath));
            qInfo("pictures: %s %s", qPrintable(windowPath), qPrintable(dialogPath));
        }
        window.displayUnits()->setSystem(UnitSystem::Engineering);
    }

private:
    DisplayUnits m_units;
    DesignDocument* m_doc = nullptr;
    OptimiseDialog* m_dialog = nullptr;
};

QTEST_MAIN(TestOptimiseDialog)
#include "test_optimise.moc"
