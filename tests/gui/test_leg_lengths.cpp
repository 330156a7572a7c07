// The pose panel's "Leg lengths" mode (widgets/panels/leg_length_panel.cpp): leg-length sliders drive the
// platform through the forward kinematics with the assembly mode kept, every assembly mode is listed and
// selectable, and a drive towards a singularity stops and says so. Oracle: the core's inverse kinematics
// (the pose reached must have the lengths asked for) and the fold of test_forward's continuation test.

#include "stewart/kinematics/forward.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/leg_length_panel.h"
#include "stewart/widgets/panels/pose_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QtTest>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <numbers>

using namespace stewart;
using namespace stewart::widgets;

namespace {

double maxDifference(const Vector6& a, const Vector6& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

double poseDifference(const Pose& a, const Pose& b) {
    double d = 0.0;
    for (int k = 0; k < 6; ++k)
        d = std::max(d, std::abs(a[k] - b[k]));
    return d;
}

Vector6 lengthsAt(const DesignDocument& doc) {
    return legLengths(doc.design(), doc.pose());
}

void verifyNoNonFiniteText(QWidget* root) {
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf)\\b"),
                                        QRegularExpression::CaseInsensitiveOption);
    for (const QLabel* label : root->findChildren<QLabel*>())
        QVERIFY2(!bad.match(label->text()).hasMatch(),
                 qPrintable(label->objectName() + ": " + label->text()));
    for (const QTableWidget* table : root->findChildren<QTableWidget*>())
        for (int r = 0; r < table->rowCount(); ++r)
            for (int c = 0; c < table->columnCount(); ++c)
                if (const QTableWidgetItem* item = table->item(r, c))
                    QVERIFY2(!bad.match(item->text()).hasMatch(), qPrintable(item->text()));
}

//! A pose on one side of the fold at the tabletop design's singular pose rz = 90° (test_forward's
//! continuationReportsSingularity): start q0 = q* ⊕ 0.02 v and the lengths 2ℓ(q*) − ℓ(q0) beyond the fold.
struct Fold {
    Pose start;
    Vector6 beyond;
};
Fold foldOf(const Design& d) {
    Pose singular = d.homePose();
    singular.rz = std::numbers::pi / 2;
    PoseEvaluation e;
    evaluatePose(d, singular, e);
    Eigen::JacobiSVD<Matrix6> svd(e.jacobian, Eigen::ComputeFullV);
    const Vector6 v = svd.matrixV().col(5);
    const double eps = 0.02;
    const Matrix3 R =
        Eigen::AngleAxisd(eps * v.tail<3>().norm(), v.tail<3>().normalized()).toRotationMatrix() *
        singular.rotation();
    const Pose start = poseFromRotation(singular.translation() + eps * v.head<3>(), R);
    return {start, 2.0 * legLengths(d, singular) - legLengths(d, start)};
}

} // namespace

class TestLegLengths : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_doc = new DesignDocument;
        m_pose = new PosePanel(m_doc, m_units);
        m_pose->setDrive(PosePanel::Drive::LegLengths);
        m_legs = m_pose->legLengthPanel();
    }
    void cleanup() {
        delete m_pose;
        delete m_doc;
    }

    void driveChoiceShowsTheLegLengthPage() {
        QCOMPARE(m_pose->driveBox()->currentText(), QStringLiteral("Leg lengths"));
        QCOMPARE(m_pose->drive(), PosePanel::Drive::LegLengths);
        m_pose->setDrive(PosePanel::Drive::Pose);
        QCOMPARE(m_pose->driveBox()->currentIndex(), 0);
        // The spin boxes show the current lengths in mm.
        const Vector6 home = lengthsAt(*m_doc);
        for (int leg = 0; leg < 6; ++leg) {
            QCOMPARE(m_legs->spinBox(leg)->suffix(), QStringLiteral(" mm"));
            QVERIFY(std::abs(m_legs->spinBox(leg)->value() - home[leg] * 1e3) <=
                    std::pow(10.0, -m_legs->spinBox(leg)->decimals()));
            QCOMPARE(m_legs->slider(leg)->value(), 0); // centred on the home lengths
        }
    }

    void typedLengthDrivesThePlatform() {
        const Vector6 home = lengthsAt(*m_doc);
        for (int leg = 0; leg < 6; ++leg) {
            Vector6 want = lengthsAt(*m_doc);
            want[leg] += (leg % 2 == 0 ? 2e-3 : -1.5e-3);
            m_legs->spinBox(leg)->setValue(want[leg] * 1e3);
            // The spin box holds the typed value rounded to its decimals; the pose has exactly that length.
            want[leg] = m_legs->spinBox(leg)->value() * 1e-3;
            QVERIFY2(maxDifference(lengthsAt(*m_doc), want) < 1e-9,
                     qPrintable(QStringLiteral("leg %1: off by %2 m")
                                    .arg(leg + 1)
                                    .arg(maxDifference(lengthsAt(*m_doc), want))));
            QVERIFY(m_legs->warningLabel()->isHidden());
        }
        QCOMPARE(m_doc->undoStack()->count(), 6);
        QVERIFY(!m_doc->isModified()); // the pose is not part of the design file
        while (m_doc->undoStack()->canUndo())
            m_doc->undoStack()->undo();
        QCOMPARE(m_doc->pose(), m_doc->design().homePose());
        QVERIFY(maxDifference(lengthsAt(*m_doc), home) == 0.0);
    }

    void dragKeepsTheModeAndIsOneUndoStep() {
        const Pose home = m_doc->pose();
        QSlider* slider = m_legs->slider(2);
        slider->setSliderDown(true);
        for (int position : {50, 200, 400, 250})
            slider->setValue(position);
        Vector6 want = legLengths(m_doc->design(), home);
        want[2] = m_legs->sliderValue(2, 250);
        QVERIFY(maxDifference(lengthsAt(*m_doc), want) < 1e-9);
        QVERIFY(poseDifference(m_doc->pose(), home) > 1e-4);
        slider->setValue(0);
        slider->setSliderDown(false);
        // Back at the home lengths on the same assembly mode: the home pose again.
        QVERIFY2(poseDifference(m_doc->pose(), home) < 1e-9,
                 qPrintable(QString::number(poseDifference(m_doc->pose(), home))));
        QVERIFY(m_doc->undoStack()->count() <= 1);
        // A second drag is its own step.
        slider->setSliderDown(true);
        slider->setValue(-300);
        slider->setSliderDown(false);
        const int steps = m_doc->undoStack()->count();
        QVERIFY(steps >= 1 && steps <= 2);
        m_doc->undoStack()->undo();
        QVERIFY(poseDifference(m_doc->pose(), home) < 1e-9);
    }

    void everyAssemblyModeIsListedAndSelectable() {
        // A pose away from home, so the modes are not symmetric copies of each other.
        m_legs->driveTo(lengthsAt(*m_doc) + Vector6(3e-3, -2e-3, 1e-3, 0.0, 2.5e-3, -1e-3));
        const Vector6 lengths = lengthsAt(*m_doc);
        const Pose current = m_doc->pose();
        QSignalSpy updated(m_legs, &LegLengthPanel::modesUpdated);
        m_legs->refreshModes();
        QVERIFY(m_legs->modesPending());
        QVERIFY(updated.wait(120000));
        const std::vector<AssemblyMode>& modes = m_legs->modes();
        QVERIFY(!modes.empty());
        QVERIFY(modes.size() <= 40);
        QCOMPARE(m_legs->modesTable()->rowCount(), static_cast<int>(modes.size()));
        for (const AssemblyMode& mode : modes)
            QVERIFY(maxDifference(legLengths(m_doc->design(), mode.pose), lengths) < 1e-9);
        const int row = m_legs->currentModeRow();
        QVERIFY2(row >= 0, "the current pose is not among the listed modes");
        QVERIFY(m_legs->modesTable()->item(row, 0)->text().contains(QStringLiteral("current")));
        QVERIFY(m_legs->modesSummary()->text().contains(QStringLiteral("%1 real").arg(modes.size())));
        verifyNoNonFiniteText(m_legs);
        if (modes.size() < 2)
            QSKIP("only one real mode for these lengths");
        const int other = row == 0 ? 1 : 0;
        m_legs->selectMode(other);
        QVERIFY(poseDifference(m_doc->pose(), modes[static_cast<std::size_t>(other)].pose) < 1e-12);
        QVERIFY(maxDifference(lengthsAt(*m_doc), lengths) < 1e-9); // same lengths, another mode
        QCOMPARE(m_legs->currentModeRow(), other);
        QVERIFY(!m_legs->modesPending()); // same lengths: nothing to recompute
        m_doc->undoStack()->undo();
        QVERIFY(poseDifference(m_doc->pose(), current) < 1e-12);
        QCOMPARE(m_legs->currentModeRow(), row);
    }

    // The GUI's table and `stewart-cli fk --all` number the assembly modes alike (the core's one order,
    // docs/forward-kinematics.md): at the home lengths the modes come in mirror pairs with the same z, which
    // the GUI (lengths from the inverse kinematics of its pose) and the CLI (lengths as typed) numbered
    // oppositely. Both the GUI's exact lengths and the lengths as its spin boxes show them (what a user
    // types).
    void guiAndCliNumberTheModesAlike() {
        QSignalSpy updated(m_legs, &LegLengthPanel::modesUpdated);
        m_legs->refreshModes();
        if (m_legs->modesPending())
            QVERIFY(updated.wait(120000));
        const std::vector<AssemblyMode>& modes = m_legs->modes();
        QVERIFY(modes.size() >= 2);
        const Vector6 exact = lengthsAt(*m_doc);
        Vector6 shown;
        for (int leg = 0; leg < 6; ++leg)
            shown[leg] = m_legs->spinBox(leg)->value() * 1e-3;
        int mirrorPairs = 0;
        for (std::size_t k = 1; k < modes.size(); ++k)
            mirrorPairs += std::abs(modes[k].pose.z - modes[k - 1].pose.z) < 1e-9 &&
                           modes[k].det_jacobian_sign == modes[k - 1].det_jacobian_sign;
        QVERIFY2(mirrorPairs >= 1, "the home lengths have mirror-image modes");
        for (const auto& [lengths, tolerance] : {std::pair{exact, 1e-9}, std::pair{shown, 1e-4}}) {
            QStringList values;
            for (int leg = 0; leg < 6; ++leg)
                values << QString::number(lengths[leg], 'g', 17);
            QProcess cli;
            cli.start(QStringLiteral(STEWART_BINARY_DIR "/app/stewart-cli"),
                      {QStringLiteral("fk"),
                       QStringLiteral(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json"),
                       QStringLiteral("--lengths"), values.join(QLatin1Char(',')), QStringLiteral("--all"),
                       QStringLiteral("--json")});
            QVERIFY(cli.waitForFinished(120000));
            QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
            const QJsonArray solutions = QJsonDocument::fromJson(cli.readAllStandardOutput())
                                             .object()
                                             .value(QStringLiteral("solutions"))
                                             .toArray();
            QCOMPARE(solutions.size(), static_cast<qsizetype>(modes.size()));
            for (std::size_t k = 0; k < modes.size(); ++k) {
                const QJsonArray pose =
                    solutions[static_cast<qsizetype>(k)].toObject().value(QStringLiteral("pose")).toArray();
                QCOMPARE(pose.size(), 6);
                for (int c = 0; c < 6; ++c)
                    QVERIFY2(std::abs(pose[c].toDouble() - modes[k].pose[c]) < tolerance,
                             qPrintable(QStringLiteral("mode %1, coordinate %2: GUI %3, CLI %4")
                                            .arg(k + 1)
                                            .arg(c)
                                            .arg(modes[k].pose[c])
                                            .arg(pose[c].toDouble())));
            }
        }
        // The table shows them in that order: mode 1's y is the larger of its mirror pair.
        QTableWidget* table = m_legs->modesTable();
        QCOMPARE(table->rowCount(), static_cast<int>(modes.size()));
        QCOMPARE(table->item(0, 2)->text(), QString::number(modes[0].pose.y * 1e3, 'f', 2));
    }

    void driveStopsBeforeASingularityAndSaysSo() {
        const Fold fold = foldOf(m_doc->design());
        Pose offset = fold.start;
        offset.z -= m_doc->design().home_height;
        m_doc->setPoseOffset(offset, QStringLiteral("to the fold"));
        const Vector6 startLengths = lengthsAt(*m_doc);
        const DesignDocument::LegDrive drive = m_legs->driveTo(fold.beyond);
        QCOMPARE(drive.status, ContinuationStatus::ApproachedSingularity);
        QVERIFY(drive.reached > 0.4 && drive.reached < 0.5); // the fold is half way
        QVERIFY(!m_legs->warningLabel()->isHidden());
        QVERIFY2(m_legs->warningLabel()->text().contains(QStringLiteral("Stopped before a singularity")),
                 qPrintable(m_legs->warningLabel()->text()));
        QVERIFY(isFinite(m_doc->pose()));
        QVERIFY(maxDifference(lengthsAt(*m_doc), fold.beyond) > 1e-6); // it did not get there
        QVERIFY(m_doc->evaluation().conditionNumber2().value_or(1e300) > LegLengthPanel::kWarningCondition);
        verifyNoNonFiniteText(m_legs);
        // Back the way it came: the same assembly mode, the start pose again.
        QCOMPARE(m_legs->driveTo(startLengths).status, ContinuationStatus::Completed);
        QVERIFY(poseDifference(m_doc->pose(), fold.start) < 1e-8);
    }

    void badLengthsMoveNothing() {
        const Pose before = m_doc->pose();
        Vector6 bad = lengthsAt(*m_doc);
        bad[1] = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(m_legs->driveTo(bad).status, ContinuationStatus::InvalidPath);
        bad[1] = -0.3;
        QCOMPARE(m_legs->driveTo(bad).status, ContinuationStatus::InvalidPath);
        QCOMPARE(m_doc->pose(), before);
        QCOMPARE(m_doc->undoStack()->count(), 0);
        QVERIFY(m_legs->warningLabel()->text().contains(QStringLiteral("greater than 0 mm")));
        verifyNoNonFiniteText(m_legs);
    }

    void rangeControlSetsTheLegSliderSpan() {
        m_pose->setRangePreset(0); // ±20 µm
        QVERIFY(std::abs(m_legs->sliderValue(0, LegLengthPanel::kHalfPositions) - m_legs->sliderValue(0, 0) -
                         20e-6) < 1e-15);
        QCOMPARE(m_legs->spinBox(0)->decimals(), 4);
        m_pose->setRangePreset(PosePanel::kDefaultRangePreset);
        QVERIFY(std::abs(m_legs->sliderValue(0, LegLengthPanel::kHalfPositions) - m_legs->sliderValue(0, 0) -
                         50e-3) < 1e-15);
    }

private:
    DisplayUnits m_units;
    DesignDocument* m_doc = nullptr;
    PosePanel* m_pose = nullptr;
    LegLengthPanel* m_legs = nullptr;
};

QTEST_MAIN(TestLegLengths)
#include "test_leg_lengths.moc"
