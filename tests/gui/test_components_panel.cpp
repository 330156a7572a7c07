// The Components dock (widgets/components): one table per catalogue kind with the core's verdicts (the
// core's componentVerdicts is the oracle), the "hide entries that fail" filter, and choosing an actuator:
// the struts change as applyChoice says, it is one undo step, and the Dynamics dock's run of the design
// before goes stale while a new run shows the new struts' modes.

#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/dynamics/modes.h"
#include "stewart/widgets/components_panel.h"
#include "stewart/widgets/design_document.h"
#include "stewart/widgets/dynamics_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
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
        DynamicsPanel dynamics(&doc);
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
};

QTEST_MAIN(TestComponentsPanel)
#include "test_components_panel.moc"
