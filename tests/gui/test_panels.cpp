// The panels over one DesignDocument: every design slider changes the design and the readouts to what the
// core computes, undo/redo restore them, a slider drag is one undo step, the pose sliders and their range
// control, the joint table, and no "nan"/"inf" on screen at a singular pose.

#include "stewart/io/design_file.h"
#include "stewart/test/gui_support.h"
#include "stewart/widgets/actions/help.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/panels/analysis_panel.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/joints_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/panels/readouts_panel.h"
#include "stewart/widgets/panels/sizing_panel.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QPointer>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSlider>
#include <QTableView>
#include <QToolButton>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <optional>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! The readouts show what the core computes for the document's design and pose.
void verifyReadoutsMatchCore(const DesignDocument& doc, const ReadoutsPanel& readouts) {
    PoseEvaluation e;
    evaluatePose(doc.design(), doc.pose(), e, ConditionMetric::Both);
    for (int i = 0; i < kLegCount; ++i)
        QCOMPARE(readouts.legLengthText(i),
                 ReadoutsPanel::formatLegLength(e.legs.lengths[i], UnitSystem::Engineering));
    QCOMPARE(readouts.detText(), ReadoutsPanel::formatDet(e.det_weighted_jacobian));
    QCOMPARE(readouts.conditionNumber2Text(), ReadoutsPanel::formatConditionNumber(e.conditionNumber2()));
    QCOMPARE(readouts.conditionNumberFrobeniusText(),
             ReadoutsPanel::formatConditionNumber(e.conditionNumberFrobenius()));
    QCOMPARE(readouts.singularValuesText(), ReadoutsPanel::formatSingularValues(e.singular_values));
    const Vector6 stroke = strokeFraction(doc.design(), e.legs);
    for (int i = 0; i < kLegCount; ++i)
        QCOMPARE(readouts.strokeShown(i), stroke[i]);
    std::vector<Violation> violations;
    collectViolations(doc.design(), e.legs, violations);
    QCOMPARE(readouts.reachabilityText().startsWith(QStringLiteral("Reachable")), violations.empty());
}

//! No label anywhere under `root` says nan or inf.
void verifyNoNonFiniteText(QWidget* root) {
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf|infinity)\\b"),
                                        QRegularExpression::CaseInsensitiveOption);
    for (const QLabel* label : root->findChildren<QLabel*>())
        QVERIFY2(!bad.match(label->text()).hasMatch(),
                 qPrintable(label->objectName() + ": " + label->text()));
}

//! A slider position near `current`, inside the slider, `fraction` of the range away.
int nearbyPosition(const QSlider* slider, double fraction) {
    const int span = slider->maximum() - slider->minimum();
    const int delta = std::max(1, static_cast<int>(span * fraction));
    const int up = slider->value() + delta;
    return up <= slider->maximum() ? up : slider->value() - delta;
}

} // namespace

class TestPanels : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_doc = new DesignDocument;
        m_design = new DesignPanel(m_doc, {.groups = {}, .show_name = true, .units = &m_units});
        m_pose = new PosePanel(m_doc, m_units);
        m_readouts = new ReadoutsPanel(m_doc, m_units);
        m_joints = new JointsPanel(m_doc, m_units);
    }
    void cleanup() {
        delete m_joints;
        delete m_readouts;
        delete m_pose;
        delete m_design;
        delete m_doc;
    }

    void everyParameterHasASlider() {
        for (const ParameterSpec& spec : designParameters()) {
            // Booleans are check boxes, choices combo boxes; every other row a slider and a spin box.
            if (spec.type == ParameterType::Boolean) {
                QVERIFY2(m_design->checkBox(spec.name) != nullptr, spec.name.data());
                QVERIFY(m_design->slider(spec.name) == nullptr);
                continue;
            }
            if (spec.type == ParameterType::Choice) {
                QVERIFY2(m_design->comboBox(spec.name) != nullptr, spec.name.data());
                QCOMPARE(m_design->comboBox(spec.name)->count(), static_cast<int>(spec.choices.size()));
                continue;
            }
            QCOMPARE(m_design->presentBox(spec.name) != nullptr, spec.optional);
            QVERIFY2(m_design->slider(spec.name) != nullptr, spec.name.data());
            QDoubleSpinBox* spin = m_design->spinBox(spec.name);
            QVERIFY(spin != nullptr);
            // Engineering units from the table.
            QCOMPARE(spin->suffix(), QStringLiteral(" ") + toQString(spec.display_unit));
            QVERIFY(std::abs(spin->value() - spec.get(m_doc->design()) * spec.display_scale) <=
                    std::pow(10.0, -spin->decimals()));
        }
    }

    // Boolean, choice and optional rows of the parameter table (the controller's and the struts' rows) each
    // have their control, which edits the design and undoes.
    void typedRowsHaveTheirControls() {
        int booleans = 0, choices = 0, optionals = 0;
        for (const ParameterSpec& spec : designParameters()) {
            if (spec.type == ParameterType::Boolean) {
                ++booleans;
                QCheckBox* box = m_design->checkBox(spec.name);
                const double before = spec.get(m_doc->design());
                box->setChecked(before == 0.0);
                QCOMPARE(spec.get(m_doc->design()), before == 0.0 ? 1.0 : 0.0);
                m_doc->undoStack()->undo();
                QCOMPARE(spec.get(m_doc->design()), before);
                QCOMPARE(box->isChecked(), before != 0.0);
            } else if (spec.type == ParameterType::Choice) {
                ++choices;
                QComboBox* combo = m_design->comboBox(spec.name);
                const int before = static_cast<int>(spec.get(m_doc->design()));
                QCOMPARE(combo->currentIndex(), before);
                const int other = (before + 1) % combo->count();
                combo->setCurrentIndex(other);
                QCOMPARE(spec.get(m_doc->design()), static_cast<double>(other));
                QCOMPARE(toQString(choiceName(spec, spec.get(m_doc->design()))), combo->currentText());
                m_doc->undoStack()->undo();
                QCOMPARE(combo->currentIndex(), before);
            }
            if (spec.optional) {
                ++optionals;
                QCheckBox* present = m_design->presentBox(spec.name);
                const bool was = isPresent(spec, m_doc->design());
                QCOMPARE(present->isChecked(), was);
                present->setChecked(!was);
                QCOMPARE(isPresent(spec, m_doc->design()), !was);
                QCOMPARE(m_design->slider(spec.name)->isEnabled(), !was);
                present->setChecked(was);
                QCOMPARE(isPresent(spec, m_doc->design()), was);
                QCOMPARE(m_doc->undoStack()->count(), 2);
                m_doc->undoStack()->undo();
                m_doc->undoStack()->undo();
            }
        }
        QVERIFY(booleans >= 1 && choices >= 1 && optionals >= 1);
        QVERIFY(!m_doc->isModified());
    }

    void eachSliderChangesDesignAndReadouts() {
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
        const std::string original = serializeDesign(m_doc->designFile());
        std::vector<std::string> states{original};
        for (const ParameterSpec& spec : designParameters()) {
            QSlider* slider = m_design->slider(spec.name);
            if (slider == nullptr || !isPresent(spec, m_doc->design()))
                continue; // check boxes, combo boxes and absent rows: typedRowsHaveTheirControls
            QVERIFY(slider->isEnabled());
            const int position = nearbyPosition(slider, 0.03);
            const double expected = m_design->sliderValue(spec.name, position);
            const QString before = m_readouts->legLengthText(0);
            slider->setValue(position);
            QVERIFY2(std::abs(spec.get(m_doc->design()) - expected) <=
                         1e-12 * std::max(1.0, std::abs(expected)),
                     spec.name.data());
            QVERIFY(std::abs(m_design->spinBox(spec.name)->value() - expected * spec.display_scale) <=
                    std::pow(10.0, -m_design->spinBox(spec.name)->decimals()));
            verifyReadoutsMatchCore(*m_doc, *m_readouts);
            if (spec.name == "base_radius" || spec.name == "home_height")
                QVERIFY(m_readouts->legLengthText(0) != before);
            states.push_back(serializeDesign(m_doc->designFile()));
        }
        QVERIFY(m_doc->isModified());
        const int steps = static_cast<int>(states.size()) - 1;
        QCOMPARE(m_doc->undoStack()->count(), steps);
        for (int i = steps; i > 0; --i) {
            m_doc->undoStack()->undo();
            QCOMPARE(serializeDesign(m_doc->designFile()), states[static_cast<std::size_t>(i - 1)]);
            verifyReadoutsMatchCore(*m_doc, *m_readouts);
        }
        QVERIFY(!m_doc->isModified());
        for (int i = 1; i <= steps; ++i) {
            m_doc->undoStack()->redo();
            QCOMPARE(serializeDesign(m_doc->designFile()), states[static_cast<std::size_t>(i)]);
        }
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
    }

    void spinBoxSetsTheValueInDisplayUnits() {
        QDoubleSpinBox* spin = m_design->spinBox("platform_radius");
        spin->setValue(180.0); // mm
        QCOMPARE(m_doc->design().symmetric.platform_radius, 0.18);
        QCOMPARE(m_design->slider("platform_radius")->value(),
                 static_cast<int>(std::lround((0.18 - findParameter("platform_radius")->slider_minimum) /
                                              (m_design->sliderValue("platform_radius", 1) -
                                               m_design->sliderValue("platform_radius", 0)))));
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
    }

    void refusedValueIsReportedAndUndone() {
        QSignalSpy problems(m_design, &DesignPanel::problemReported);
        // Shortest leg above the longest: the core's validate refuses it.
        QVERIFY(!m_doc->setParameter(*findParameter("leg_length_max"), 0.5));
        m_design->spinBox("leg_length_min")->setValue(800.0);
        QCOMPARE(problems.count(), 1);
        QCOMPARE(m_doc->design().limits.leg_length_min, tabletopDesign().limits.leg_length_min);
        QCOMPARE(m_design->spinBox("leg_length_min")->value(), tabletopDesign().limits.leg_length_min * 1e3);
    }

    void aDragIsOneUndoStep() {
        QSlider* slider = m_design->slider("base_radius");
        const double before = m_doc->design().symmetric.base_radius;
        const int start = slider->value();
        slider->setSliderDown(true); // emits sliderPressed
        for (int i = 1; i <= 10; ++i)
            slider->setValue(start + 3 * i);
        slider->setSliderDown(false); // emits sliderReleased
        QCOMPARE(m_doc->undoStack()->count(), 1);
        QCOMPARE(m_doc->design().symmetric.base_radius, m_design->sliderValue("base_radius", start + 30));
        // A second drag is a second step; keyboard steps (slider not down) one each.
        slider->setSliderDown(true);
        slider->setValue(start + 40);
        slider->setValue(start + 50);
        slider->setSliderDown(false);
        slider->setValue(start + 51);
        slider->setValue(start + 52);
        QCOMPARE(m_doc->undoStack()->count(), 4);
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        QCOMPARE(slider->value(), start + 30);
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->design().symmetric.base_radius, before);
        QCOMPARE(slider->value(), start);
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
    }

    void poseSlidersMoveThePlatform() {
        for (int k = 0; k < 6; ++k) {
            QSlider* slider = m_pose->slider(k);
            const QString before = m_readouts->legLengthText(0) + m_readouts->legLengthText(3);
            slider->setSliderDown(true);
            slider->setValue(100);
            slider->setValue(300);
            slider->setSliderDown(false);
            QCOMPARE(m_doc->poseOffset()[k], m_pose->sliderValue(k, 300));
            QVERIFY(m_doc->poseOffset()[k] != 0.0);
            QVERIFY(m_readouts->legLengthText(0) + m_readouts->legLengthText(3) != before);
            verifyReadoutsMatchCore(*m_doc, *m_readouts);
        }
        QCOMPARE(m_doc->undoStack()->count(), 6); // one per drag
        QVERIFY(!m_doc->isModified());            // the pose is not saved in the design
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->poseOffset().rz, 0.0);
        QCOMPARE(m_pose->slider(5)->value(), 0);
        m_pose->goHome();
        QCOMPARE(m_doc->pose(), m_doc->design().homePose());
        for (int k = 0; k < 6; ++k)
            QCOMPARE(m_pose->slider(k)->value(), 0);
    }

    void rangeControlCoversTheStudyTravel() {
        m_pose->setRangePreset(0); // ±20 µm, ±1.5 mrad
        QCOMPARE(m_pose->spinBox(0)->suffix(), QStringLiteral(" µm"));
        QCOMPARE(m_pose->spinBox(3)->suffix(), QStringLiteral(" mrad"));
        m_pose->slider(0)->setValue(PosePanel::kHalfPositions);
        QCOMPARE(m_doc->poseOffset().x, 20e-6);
        QCOMPARE(m_pose->spinBox(0)->value(), 20.0);
        m_pose->slider(4)->setValue(-PosePanel::kHalfPositions);
        QCOMPARE(m_doc->poseOffset().ry, -1.5e-3);
        QCOMPARE(m_pose->spinBox(4)->value(), -1.5);
        verifyReadoutsMatchCore(*m_doc, *m_readouts);

        // Spin boxes take any value; "centre" re-centres the sliders on it.
        m_pose->spinBox(1)->setValue(500.0); // µm
        QCOMPARE(m_doc->poseOffset().y, 500e-6);
        QCOMPARE(m_pose->slider(1)->value(), PosePanel::kHalfPositions); // pinned at the end
        m_pose->centreRanges();
        QCOMPARE(m_pose->slider(1)->value(), 0);
        m_pose->slider(1)->setValue(PosePanel::kHalfPositions / 2);
        QVERIFY(std::abs(m_doc->poseOffset().y - 510e-6) < 1e-15);

        m_pose->setRangePreset(PosePanel::kDefaultRangePreset);
        QCOMPARE(m_pose->spinBox(0)->suffix(), QStringLiteral(" mm"));
        QCOMPARE(m_pose->spinBox(3)->suffix(), QStringLiteral(" deg"));
        QVERIFY(std::abs(m_pose->spinBox(0)->value() - 0.02) < 1e-9);
    }

    void violationsNameLegLimitAndAmount() {
        // Lift the platform until the legs are longer than allowed.
        QVERIFY(!m_doc->setParameter(*findParameter("leg_length_max"), 0.37));
        m_doc->setPoseCoordinate(2, 0.03);
        QVERIFY(!m_doc->violations().empty());
        QVERIFY(m_readouts->reachabilityText().startsWith(QStringLiteral("Not reachable")));
        const QString text = m_readouts->violationsText();
        const Violation& v = m_doc->violations().front();
        QVERIFY2(text.contains(QStringLiteral("Leg %1").arg(v.leg)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("leg_length_max")), qPrintable(text));
        QVERIFY2(text.contains(formatQuantity(v.value - v.bound, millimetres(UnitSystem::Engineering, 3))),
                 qPrintable(text));
        QVERIFY(m_readouts->strokeShown(v.leg - 1) > 1.0);
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
    }

    void interferingLegsAreNamedAndRed() {
        // The shipped design's neighbouring legs are 10 mm apart at their joints: a 10.5 mm leg diameter
        // makes every leg interfere with two others, which the readouts name and the 3D view marks red.
        const ParameterSpec* diameter = findParameter("leg_diameter");
        QVERIFY(diameter != nullptr);
        QVERIFY(!m_doc->setParameter(*diameter, 0.0105));
        QCOMPARE(m_doc->violations().size(), size_t(6));
        QVERIFY(m_readouts->reachabilityText().startsWith(QStringLiteral("Not reachable")));
        const QString text = m_readouts->violationsText();
        const Violation& v = m_doc->violations().front();
        QVERIFY2(text.contains(QStringLiteral("Legs %1 and %2").arg(v.leg).arg(v.other_leg)),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("leg_diameter")), qPrintable(text));
        QVERIFY2(text.contains(formatQuantity(0.0005, millimetres(UnitSystem::Engineering, 3))),
                 qPrintable(text)); // 10.5 − 10 mm
        for (bool red : m_doc->violatedLegs())
            QVERIFY(red);
        verifyNoNonFiniteText(m_readouts);
        QVERIFY(!m_doc->setParameter(*diameter, 0.0));
        QVERIFY(m_doc->violations().empty());
    }

    void singularPoseSaysSo() {
        // All legs in the base plane: J' has no z column, the pose is singular.
        m_doc->setPoseCoordinate(2, -m_doc->design().home_height);
        QVERIFY(m_doc->evaluation().singular);
        QVERIFY(!m_doc->evaluation().conditionNumber2().has_value());
        QVERIFY(m_readouts->conditionNumber2Text().contains(QStringLiteral("does not exist")));
        QVERIFY(m_readouts->conditionNumberFrobeniusText().contains(QStringLiteral("does not exist")));
        QVERIFY(!m_readouts->findChild<QLabel*>(QStringLiteral("singularNote"))->isHidden());
        verifyNoNonFiniteText(m_readouts);
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
        m_doc->goHome();
        QVERIFY(m_readouts->findChild<QLabel*>(QStringLiteral("singularNote"))->isHidden());
        verifyNoNonFiniteText(m_readouts);
    }

    // A design slider shows a window around the value, fine enough to drag, and a drag
    // after a release goes further; typed values stay exact.
    void designSlidersGiveFineControl() {
        m_design->resize(370, 900);
        QVERIFY(showExposed(*m_design));
        for (const ParameterSpec& spec : designParameters()) {
            QSlider* slider = m_design->slider(spec.name);
            if (slider == nullptr)
                continue; // a check box or a combo box
            const double value = spec.get(m_doc->design());
            const double perPixel = (m_design->sliderValue(spec.name, slider->maximum()) -
                                     m_design->sliderValue(spec.name, slider->minimum())) /
                                    std::max(1, slider->width());
            // 1 % of the value or 0.1 % of the table's range per pixel, or half the table's step (finer
            // than the step is no finer control).
            const double bound =
                std::max({0.01 * std::abs(value), 0.001 * (spec.slider_maximum - spec.slider_minimum),
                          0.5 * spec.step});
            QVERIFY2(perPixel <= bound, qPrintable(QStringLiteral("%1: %2 per pixel, bound %3")
                                                       .arg(toQString(spec.name))
                                                       .arg(perPixel)
                                                       .arg(bound)));
            if (spec.name == "base_radius" || spec.name == "platform_radius")
                qInfo("%s: %.3f mm per pixel over a %d px slider", spec.name.data(), perPixel * 1e3,
                      slider->width());
            // The handle stands where the value is.
            QVERIFY(std::abs(m_design->sliderValue(spec.name, slider->value()) - value) <=
                    0.5 * (m_design->sliderValue(spec.name, 1) - m_design->sliderValue(spec.name, 0)) +
                        1e-15);
        }
        // Platform radius 150 mm: three drags to the right end each go further, by a fine step rather than
        // a leap across the range; each drag is one undo step.
        QSlider* slider = m_design->slider("platform_radius");
        double last = m_doc->design().symmetric.platform_radius;
        for (int drag = 0; drag < 3; ++drag) {
            slider->setSliderDown(true);
            slider->setValue(slider->maximum());
            slider->setSliderDown(false);
            const double now = m_doc->design().symmetric.platform_radius;
            QVERIFY(now > last);
            QVERIFY(now < 1.5 * last + 1e-12); // a fine step, not a leap across the range
            last = now;
        }
        QCOMPARE(m_doc->undoStack()->count(), 3);
        // A typed value is kept exactly, whatever the slider's grid.
        m_design->spinBox("platform_radius")->setValue(151.2345);
        QCOMPARE(m_doc->design().symmetric.platform_radius, 151.2345 / 1e3);
    }

    // Enter on a spin box that shows a rounded value (h = √3 r_a =
    // 259.8076… mm shown as 259.8 mm) changes nothing and adds no undo step.
    void committingAShownValueChangesNothing() {
        QVERIFY(showExposed(*m_design));
        const std::string before = serializeDesign(m_doc->designFile());
        for (const ParameterSpec& spec : designParameters()) {
            QDoubleSpinBox* spin = m_design->spinBox(spec.name);
            if (spin == nullptr || !spin->isEnabled())
                continue;
            spin->setFocus();
            QTest::keyClick(spin, Qt::Key_Return);
            spin->clearFocus();
        }
        QCOMPARE(serializeDesign(m_doc->designFile()), before);
        QCOMPARE(m_doc->undoStack()->count(), 0);
        QVERIFY(m_design->spinBox("home_height")->text().startsWith(QStringLiteral("259.8")));
    }

    // The slider columns line up across group boxes.
    void sliderColumnsLineUp() {
        m_design->resize(370, 900);
        QVERIFY(showExposed(*m_design));
        std::optional<int> left;
        std::optional<int> right;
        for (const ParameterSpec& spec : designParameters()) {
            const QSlider* slider = m_design->slider(spec.name);
            if (slider == nullptr)
                continue;
            const QPoint origin = slider->mapTo(m_design, QPoint(0, 0));
            if (!left) {
                left = origin.x();
                right = origin.x() + slider->width();
            }
            QCOMPARE(origin.x(), *left);
            QCOMPARE(origin.x() + slider->width(), *right);
        }
    }

    // Committing an unchanged Joints cell keeps the stored coordinate bit for bit and adds
    // no undo step; a typed value is kept as typed.
    void jointCellRoundTripIsExact() {
        m_doc->setGeometryKind(GeometryKind::General);
        const int steps = m_doc->undoStack()->count();
        const std::string before = serializeDesign(m_doc->designFile());
        auto* view = m_joints->findChild<QTableView*>(QStringLiteral("jointTable"));
        QVERIFY(view != nullptr);
        m_joints->resize(400, 500);
        QVERIFY(showExposed(*m_joints));
        for (int row = 0; row < 12; ++row)
            for (int column = 0; column < 3; ++column) {
                const QModelIndex index = m_joints->model()->index(row, column);
                view->setCurrentIndex(index);
                view->edit(index);
                QPointer<QDoubleSpinBox> editor = view->findChild<QDoubleSpinBox*>();
                QVERIFY(editor != nullptr);
                QTest::keyClick(editor, Qt::Key_Return); // commit what the editor shows
                QTRY_VERIFY(editor.isNull() || !editor->isVisible());
                QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
            }
        QCOMPARE(serializeDesign(m_doc->designFile()), before);
        QCOMPARE(m_doc->undoStack()->count(), steps);
        // The shipped design's coordinates have more digits than the three shown.
        const double stored = m_doc->design().platform_joints(0, 0) * 1e3;
        QVERIFY(std::abs(stored * 1e3 - std::round(stored * 1e3)) > 1e-6);
        QVERIFY(m_joints->model()->setData(m_joints->model()->index(6, 0), -299.958333));
        QCOMPARE(m_doc->design().platform_joints(0, 0), -299.958333 / 1e3);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);
    }

    // The stroke bar's percentage is in one colour: wholly on the fill or wholly off it.
    void strokeTextNeverStraddlesTheFillEdge() {
        QVERIFY(showExposed(*m_readouts));
        auto* bar = m_readouts->findChild<QWidget*>(QStringLiteral("strokeBar1"));
        QVERIFY(bar != nullptr);
        for (const int width : {80, 120, 200}) {
            bar->resize(width, bar->height());
            for (int percent = -10; percent <= 120; ++percent) {
                QVERIFY(QMetaObject::invokeMethod(bar, "setFraction", Q_ARG(double, percent / 100.0)));
                const QRectF text = bar->property("textRect").toRectF();
                const QRectF fill = bar->property("fillRect").toRectF();
                const bool inside = text.left() >= fill.left() && text.right() <= fill.right();
                const bool outside = fill.width() == 0 || text.left() >= fill.right();
                const bool boxed = bar->property("textBoxed").toBool(); // on a box of its own colour
                QVERIFY2(inside || outside || boxed,
                         qPrintable(QStringLiteral("%1 px, %2 %: text %3..%4, fill to %5")
                                        .arg(width)
                                        .arg(percent)
                                        .arg(text.left())
                                        .arg(text.right())
                                        .arg(fill.right())));
                QVERIFY(text.left() >= 0 && text.right() <= width);
            }
        }
    }

    // The Sizing panel is the study's Table 1, live, from the core's sizeActuators.
    void sizingPanelShowsTable1Live() {
        SizingPanel sizing(m_doc, m_units);
        using F = SizingPanel::Figure;
        // The study's numbers (docs/design-study-notes.md): net force 100 π² N, torque 15 π² N m, ratio
        // 0.15 m, peak actuator force 0.88 kN (box model, force requirement).
        const double pi2 = std::numbers::pi * std::numbers::pi;
        QCOMPARE(sizing.figureText(F::NetForcePeak), QStringLiteral("%1 N").arg(formatNumber(100 * pi2, 4)));
        QCOMPARE(sizing.figureText(F::NetTorquePeak),
                 QStringLiteral("%1 N m").arg(formatNumber(15 * pi2, 4)));
        QCOMPARE(sizing.figureText(F::TorqueToForceRatio), QStringLiteral("150.0 mm"));
        QVERIFY(std::abs(sizing.report().actuator_force_peak->force_box - 880.0) < 1.0);
        QCOMPARE(sizing.figureText(F::ForceBox), QStringLiteral("880.6 N"));
        auto verifyMatchesCore = [&] {
            const SizingReport expected = sizeActuators(m_doc->design(), m_doc->pose());
            for (int f = 0; f <= static_cast<int>(F::LegSpeedPeak); ++f) {
                QCOMPARE(sizing.figureText(static_cast<F>(f)),
                         SizingPanel::format(static_cast<F>(f), expected, UnitSystem::Engineering));
                QVERIFY(!sizing.figureText(static_cast<F>(f)).contains(QStringLiteral("nan")));
            }
        };
        verifyMatchesCore();
        // Twice the mass: twice the net force and the force requirement's actuator force.
        m_design->spinBox("payload_mass")->setValue(10.0);
        QCOMPARE(sizing.figureText(F::NetForcePeak), QStringLiteral("%1 N").arg(formatNumber(200 * pi2, 4)));
        verifyMatchesCore();
        m_doc->setPoseCoordinate(0, 0.01);
        verifyMatchesCore();
        QVERIFY(sizing.findChild<QLabel*>(QStringLiteral("sizingNote"))
                    ->text()
                    .contains(QStringLiteral("current")));
        // Every figure has a tooltip.
        for (const QLabel* label : sizing.findChildren<QLabel*>())
            if (label->objectName().startsWith(QStringLiteral("sizing")) &&
                label->objectName() != QStringLiteral("sizingNote") &&
                label->objectName() != QStringLiteral("sizingPanel"))
                QVERIFY2(!label->toolTip().isEmpty(), qPrintable(label->objectName()));
    }

    // The requirements summary, pass/fail with the margin, against the core's leg stroke.
    void requirementsSummary() {
        SizingPanel sizing(m_doc, m_units);
        const Design& d = m_doc->design();
        const Vector6 home = legLengths(d, d.homePose());
        const double homeMargin =
            std::min(d.limits.leg_length_max - home.maxCoeff(), home.minCoeff() - d.limits.leg_length_min);
        const double stroke = sizing.report().leg_stroke; // the largest change over the travel box
        const auto& checks = sizing.checks();
        QVERIFY(checks.size() >= 3);
        QVERIFY(checks[0].pass);
        QVERIFY(checks[0].margin <= homeMargin && checks[0].margin >= homeMargin - stroke);
        QVERIFY(checks[1].pass); // 44.2° at home against 0.9 rad
        QVERIFY(checks.back().pass);
        const QString shown = sizing.findChild<QLabel*>(QStringLiteral("requirementsSummary"))->text();
        QVERIFY(shown.contains(QStringLiteral("pass, margin")));
        // A longest-leg limit inside the travel box: fails, short by what the box needs beyond it.
        QVERIFY(!m_doc->setParameter(*findParameter("leg_length_max"), home.maxCoeff() + 0.25 * stroke));
        const auto& failed = sizing.checks();
        QVERIFY(!failed[0].pass);
        QVERIFY(failed[0].margin < 0 && failed[0].margin >= -stroke);
        QVERIFY(sizing.findChild<QLabel*>(QStringLiteral("requirementsSummary"))
                    ->text()
                    .contains(QStringLiteral("FAIL")));
    }

    // Workspace volumes, DI and GCI in the GUI, in the background, the same numbers as the core's
    // (same options and seed), coarse first; a change marks them out of date.
    void analysisPanelComputesInTheBackground() {
        AnalysisPanel analysis(m_doc, m_units);
        QSignalSpy computed(&analysis, &AnalysisPanel::computed);
        analysis.findChild<QComboBox*>(QStringLiteral("analysisTolerance"))->setCurrentIndex(0); // 2 %
        analysis.compute();
        QVERIFY(analysis.isRunning());
        QVERIFY(computed.wait(600000));
        QVERIFY(!analysis.isRunning());
        const auto& f = analysis.figures();
        QVERIFY(f && f->position && f->orientation && f->dexterity);
        QCOMPARE(f->tolerance, 0.02);
        workspace::WorkspaceOptions options;
        options.pose = m_doc->pose();
        options.tolerance = 0.02;
        const auto core = workspace::reachableWorkspace(m_doc->design(), options);
        QVERIFY(core.ok());
        QCOMPARE(f->position->volume, core.value->volume);
        QVERIFY(f->position->volume_error <= 0.02 * f->position->volume);
        workspace::DexterityOptions d;
        d.pose = m_doc->pose();
        d.half_ranges = analysis.halfRanges();
        d.tolerance = 0.02;
        const auto dex = workspace::dexterity(m_doc->design(), d);
        QVERIFY(dex.ok());
        QCOMPARE(f->dexterity->dexterity_index, dex.value->dexterity_index);
        QVERIFY(analysis.resultText().contains(QStringLiteral("cm³")));
        QVERIFY(analysis.resultText().contains(QStringLiteral("Dexterity index")));
        verifyNoNonFiniteText(&analysis);
        m_doc->setPoseCoordinate(0, 0.002);
        QVERIFY(analysis.findChild<QLabel*>(QStringLiteral("analysisState"))
                    ->text()
                    .contains(QStringLiteral("out of date")));
    }

    // A singular pose: the actuator forces do not exist, and the panel says so instead of showing a number.
    void sizingPanelAtASingularPose() {
        SizingPanel sizing(m_doc, m_units);
        // Base and platform joints on one plane: z = 0 puts every leg in the base plane (singular).
        m_doc->setPoseCoordinate(2, -m_doc->design().home_height);
        QVERIFY(!sizing.report().actuator_force_peak.has_value());
        QVERIFY(sizing.figureText(SizingPanel::Figure::ForceBox).contains(QStringLiteral("singular")));
        verifyNoNonFiniteText(&sizing);
    }

    void jointTable() {
        JointTableModel* model = m_joints->model();
        QAbstractItemModelTester tester(model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(model->rowCount(), 12);
        QCOMPARE(model->columnCount(), 3);
        QCOMPARE(model->headerData(0, Qt::Vertical).toString(), QStringLiteral("b1"));
        QCOMPARE(model->headerData(6, Qt::Vertical).toString(), QStringLiteral("a1"));
        const QModelIndex b3y = model->index(2, 1);
        QCOMPARE(model->data(b3y, Qt::EditRole).toDouble(), m_doc->design().base_joints(1, 2) * 1e3);
        QVERIFY(!(model->flags(b3y) & Qt::ItemIsEditable)); // symmetric
        QVERIFY(!model->setData(b3y, 10.0));

        // The table follows the design parameters.
        QSignalSpy changed(model, &QAbstractItemModel::dataChanged);
        QVERIFY(!m_doc->setParameter(*findParameter("base_radius"), 0.4));
        QVERIFY(changed.count() >= 1);
        QCOMPARE(model->data(b3y, Qt::EditRole).toDouble(), m_doc->design().base_joints(1, 2) * 1e3);

        m_joints->kindBox()->setCurrentIndex(1);
        emit m_joints->kindBox()->activated(1);
        QCOMPARE(m_doc->design().kind, GeometryKind::General);
        QVERIFY(model->flags(b3y) & Qt::ItemIsEditable);
        QVERIFY(!m_design->slider("base_radius")->isEnabled()); // symmetric-only rows off
        QVERIFY(m_design->slider("home_height")->isEnabled());
        QVERIFY(model->setData(b3y, 123.0));
        QCOMPARE(m_doc->design().base_joints(1, 2), 0.123);
        verifyReadoutsMatchCore(*m_doc, *m_readouts);
        m_doc->undoStack()->undo();
        QVERIFY(std::abs(model->data(b3y, Qt::EditRole).toDouble() - 123.0) > 1e-6);

        // A refused edit reports the core's problem.
        QSignalSpy problems(m_joints, &JointsPanel::problemReported);
        const QModelIndex a1x = model->index(6, 0);
        const QModelIndex a1y = model->index(6, 1);
        QVERIFY(model->setData(a1x, model->data(model->index(7, 0), Qt::EditRole)));
        QVERIFY(!model->setData(a1y, model->data(model->index(7, 1), Qt::EditRole)));
        QCOMPARE(problems.count(), 1);
    }

    // View > Units > SI: the range presets say their ranges in the units the spin boxes then show (m, rad),
    // as the user guide says, and go back with the units; the preset chosen is kept.
    void rangePresetsFollowTheUnits() {
        QComboBox* range = m_pose->rangeBox();
        QCOMPARE(range->count(), int(PosePanel::rangePresets().size()));
        QCOMPARE(range->itemText(0), QStringLiteral("±20 µm, ±1.5 mrad (study travel)"));
        QCOMPARE(range->itemText(PosePanel::kDefaultRangePreset), QStringLiteral("±50 mm, ±10 deg"));
        m_pose->setRangePreset(0);
        m_units.setSystem(UnitSystem::SI);
        QCOMPARE(range->itemText(0), QStringLiteral("±2e-05 m, ±0.0015 rad (study travel)"));
        QCOMPARE(range->itemText(1), QStringLiteral("±0.0002 m, ±0.015 rad"));
        QCOMPARE(range->itemText(PosePanel::kDefaultRangePreset), QStringLiteral("±0.05 m, ±0.174533 rad"));
        QVERIFY2(range->toolTip().startsWith(QStringLiteral("±2e-05 m, ±0.0015 rad (study travel): ")),
                 qPrintable(range->toolTip())); // the combo elides its text in a narrow dock
        const QRegularExpression engineering(QStringLiteral("µm|mm|mrad|deg"));
        for (int k = 0; k < range->count(); ++k)
            QVERIFY2(!range->itemText(k).contains(engineering), qPrintable(range->itemText(k)));
        // Each label says the range the sliders span, in the spin boxes' unit.
        for (int k = 0; k < range->count(); ++k) {
            m_pose->setRangePreset(k);
            const PosePanel::RangePreset& preset = PosePanel::rangePresets()[static_cast<std::size_t>(k)];
            QVERIFY(m_pose->spinBox(0)->suffix().endsWith(QStringLiteral(" m")));
            QVERIFY(m_pose->spinBox(3)->suffix().endsWith(QStringLiteral(" rad")));
            QVERIFY(range->itemText(k).startsWith(
                QStringLiteral("±%1 m").arg(QString::number(preset.linear_range, 'g', 6))));
        }
        m_pose->setRangePreset(0);
        QCOMPARE(m_pose->rangePreset(), 0);
        m_units.setSystem(UnitSystem::Engineering);
        QCOMPARE(range->itemText(0), QStringLiteral("±20 µm, ±1.5 mrad (study travel)"));
        QCOMPARE(m_pose->rangePreset(), 0);
        QCOMPARE(m_pose->spinBox(0)->suffix(), QStringLiteral(" µm"));
        m_pose->setRangePreset(PosePanel::kDefaultRangePreset);
    }

    // A general design has no r_b, r_a, α_b, α_a: their disabled fields show "—", not the values of the
    // symmetric design it was made from; back to symmetric, they show the design's values again.
    void generalDesignShowsNoSymmetricValues() {
        const std::vector<std::string> symmetricOnly{"base_radius", "platform_radius", "base_half_angle",
                                                     "platform_half_angle"};
        for (const std::string& name : symmetricOnly) {
            QVERIFY(findParameter(name)->symmetric_only);
            QVERIFY(m_design->spinBox(name)->text() != QStringLiteral("—"));
        }
        m_joints->kindBox()->setCurrentIndex(1);
        emit m_joints->kindBox()->activated(1);
        QCOMPARE(m_doc->design().kind, GeometryKind::General);
        const double radius = m_doc->design().symmetric.base_radius;
        const int steps = m_doc->undoStack()->count();
        for (const std::string& name : symmetricOnly) {
            QDoubleSpinBox* spin = m_design->spinBox(name);
            QVERIFY(!spin->isEnabled());
            QCOMPARE(spin->text(), QStringLiteral("—"));
            QVERIFY2(spin->toolTip().contains(QStringLiteral("general design")), qPrintable(spin->toolTip()));
        }
        QVERIFY(m_design->spinBox("home_height")->isEnabled());
        QVERIFY(m_design->spinBox("home_height")->text() != QStringLiteral("—"));
        // Blank is only shown: nothing was written into the design, and a unit switch keeps it blank.
        QCOMPARE(m_doc->design().symmetric.base_radius, radius);
        m_units.setSystem(UnitSystem::SI);
        QCOMPARE(m_design->spinBox("base_radius")->text(), QStringLiteral("—"));
        m_units.setSystem(UnitSystem::Engineering);
        QCOMPARE(m_doc->undoStack()->count(), steps);
        while (m_doc->undoStack()->canUndo())
            m_doc->undoStack()->undo();
        QCOMPARE(m_doc->design().kind, GeometryKind::Symmetric);
        QVERIFY(m_design->spinBox("base_radius")->isEnabled());
        QCOMPARE(m_design->spinBox("base_radius")->value(), radius * 1e3);
        QVERIFY(m_design->spinBox("base_radius")->text().startsWith(QStringLiteral("300")));
    }

    // The user guide (F1) names the formats the workspace map's Export menu offers, all of them and no other.
    void guideNamesTheMapsExportFormats() {
        HeatmapPanel map(m_doc, m_units);
        auto* button = map.findChild<QToolButton*>(QStringLiteral("heatmapExport"));
        QVERIFY(button && button->menu());
        const QStringList known{QStringLiteral("PNG"), QStringLiteral("CSV"), QStringLiteral("SVG"),
                                QStringLiteral("PDF"), QStringLiteral("DXF"), QStringLiteral("JSON")};
        QStringList offered;
        for (const QAction* action : button->menu()->actions())
            if (!action->isSeparator())
                offered << action->text().section(QLatin1Char(' '), 0, 0);
        QVERIFY(offered.size() >= 1);
        for (const QString& format : offered)
            QVERIFY2(known.contains(format), qPrintable(format));
        const QString guide = userGuideMarkdown();
        QVERIFY(!guide.isEmpty());
        const qsizetype start = guide.indexOf(QStringLiteral("- **Workspace map**"));
        QVERIFY(start >= 0);
        const qsizetype end = guide.indexOf(QStringLiteral("\n- **"), start + 1);
        const QString paragraph = guide.mid(start, end < 0 ? -1 : end - start);
        for (const QString& format : known)
            QVERIFY2(paragraph.contains(format) == offered.contains(format),
                     qPrintable(QStringLiteral("%1: offered %2, in the guide's paragraph %3\n%4")
                                    .arg(format)
                                    .arg(offered.contains(format))
                                    .arg(paragraph.contains(format))
                                    .arg(paragraph)));
    }

private:
    DisplayUnits m_units; //!< engineering units, as the panels' tests expect
    DesignDocument* m_doc = nullptr;
    DesignPanel* m_design = nullptr;
    PosePanel* m_pose = nullptr;
    ReadoutsPanel* m_readouts = nullptr;
    JointsPanel* m_joints = nullptr;
};

QTEST_MAIN(TestPanels)
#include "test_panels.moc"
