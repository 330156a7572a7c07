#include "stewart/widgets/panels/readouts_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include "stroke_bar.h"

#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace stewart::widgets {

namespace {

QLabel* valueLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

QLabel* headerLabel(const QString& text, const QString& tip, QWidget* parent) {
    auto* label = new QLabel(text, parent);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    label->setToolTip(tip);
    return label;
}

//! Restyling re-polishes the widget: skip it on every slider step when nothing changes.
void setStyleSheetIfChanged(QWidget* widget, const QString& style) {
    if (widget->styleSheet() != style)
        widget->setStyleSheet(style);
}

} // namespace

ReadoutsPanel::ReadoutsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(units) {
    auto* layout = new QVBoxLayout(this);

    auto* poseGroup = new QGroupBox(tr("Pose q (absolute, in the base frame)"), this);
    auto* poseLayout = new QVBoxLayout(poseGroup);
    m_pose = valueLabel(poseGroup, QStringLiteral("poseReadout"));
    poseLayout->addWidget(m_pose);
    layout->addWidget(poseGroup);

    layout->addWidget(buildLegsGroup());

    auto* jGroup = new QGroupBox(tr("Weighted Jacobian J'"), this);
    auto* form = new QFormLayout(jGroup);
    m_det = valueLabel(jGroup, QStringLiteral("detWeightedJacobian"));
    m_kappa2 = valueLabel(jGroup, QStringLiteral("conditionNumber2"));
    m_kappaF = valueLabel(jGroup, QStringLiteral("conditionNumberFrobenius"));
    m_sigma = valueLabel(jGroup, QStringLiteral("singularValues"));
    m_sigma->setWordWrap(true);
    auto addRow = [&](const QString& name, const QString& tip, QLabel* value) {
        auto* label = new QLabel(name, jGroup);
        label->setToolTip(tip);
        value->setToolTip(tip);
        form->addRow(label, value);
    };
    addRow(tr("|det J'|"), tr("det_weighted_jacobian: |det J'| = |det J| / w³ (unitless)."), m_det);
    addRow(tr("condition_number_2"), tr("κ₂ = σ_max / σ_min ≥ 1: the 2-norm condition number of J'."),
           m_kappa2);
    addRow(tr("condition_number_frobenius"),
           tr("κ_F = ‖J'‖_F · ‖J'⁻¹‖_F ≥ 6: the study's condition number (Frobenius norm)."), m_kappaF);
    addRow(tr("singular values σ"), tr("Singular values of J', largest first (unitless)."), m_sigma);
    m_singular =
        new QLabel(tr("Singular pose: J' has no inverse, so neither condition number exists."), jGroup);
    m_singular->setObjectName(QStringLiteral("singularNote"));
    m_singular->setWordWrap(true);
    m_singular->setStyleSheet(QStringLiteral("color: #c02020; font-weight: bold;"));
    form->addRow(m_singular);
    layout->addWidget(jGroup);

    auto* rGroup = new QGroupBox(tr("Reachability"), this);
    auto* rLayout = new QVBoxLayout(rGroup);
    m_reachable = new QLabel(rGroup);
    m_reachable->setObjectName(QStringLiteral("reachability"));
    m_violations = new QLabel(rGroup);
    m_violations->setObjectName(QStringLiteral("violations"));
    m_violations->setWordWrap(true);
    m_violations->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rLayout->addWidget(m_reachable);
    rLayout->addWidget(m_violations);
    layout->addWidget(rGroup);
    layout->addStretch(1);

    connect(m_document, &DesignDocument::evaluationChanged, this, &ReadoutsPanel::refresh);
    connect(&m_units, &DisplayUnits::changed, this, &ReadoutsPanel::refresh);
    refresh();
}

QGroupBox* ReadoutsPanel::buildLegsGroup() {
    auto* legGroup = new QGroupBox(tr("Legs"), this);
    auto* legs = new QGridLayout(legGroup);
    legs->setColumnStretch(2, 1);
    legs->addWidget(headerLabel(tr("Leg"), tr("Leg i joins base joint b_i to platform joint a_i."), legGroup),
                    0, 0);
    legs->addWidget(headerLabel(tr("Length ℓ"), tr("ℓ_i = |R a_i + t − b_i|"), legGroup), 0, 1);
    legs->addWidget(
        headerLabel(
            tr("Stroke"), // short: the column fits a 1280-px window (the tooltip says what it is)
            tr("Where the leg stands between the shortest (0 %) and the longest (100 %) allowed length."),
            legGroup),
        0, 2);
    legs->addWidget(headerLabel(tr("∠ base"),
                                tr("Angle between the leg and the base normal at its base joint."), legGroup),
                    0, 3);
    legs->addWidget(headerLabel(tr("∠ platform"),
                                tr("Angle between the leg and the platform normal at its platform joint."),
                                legGroup),
                    0, 4);
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        legs->addWidget(new QLabel(QString::number(i + 1), legGroup), i + 1, 0, Qt::AlignCenter);
        m_lengths[k] = valueLabel(legGroup, QStringLiteral("legLength%1").arg(i + 1));
        m_strokes[k] = new StrokeBar(legGroup);
        m_strokes[k]->setObjectName(QStringLiteral("strokeBar%1").arg(i + 1));
        m_baseAngles[k] = valueLabel(legGroup, QStringLiteral("baseJointAngle%1").arg(i + 1));
        m_platformAngles[k] = valueLabel(legGroup, QStringLiteral("platformJointAngle%1").arg(i + 1));
        legs->addWidget(m_lengths[k], i + 1, 1, Qt::AlignRight);
        legs->addWidget(m_strokes[k], i + 1, 2);
        legs->addWidget(m_baseAngles[k], i + 1, 3, Qt::AlignRight);
        legs->addWidget(m_platformAngles[k], i + 1, 4, Qt::AlignRight);
    }
    return legGroup;
}

QString ReadoutsPanel::formatLegLength(double metres, UnitSystem system) {
    return formatQuantity(metres, millimetres(system, 4));
}
QString ReadoutsPanel::formatJointAngle(double radians, UnitSystem system) {
    return formatQuantity(radians, degrees(system, 2));
}
QString ReadoutsPanel::formatDet(double det) {
    return formatNumber(std::abs(det), 5);
}

QString ReadoutsPanel::formatConditionNumber(const std::optional<double>& kappa) {
    return formatOptional(kappa, tr("does not exist (singular)"), 5);
}

QString ReadoutsPanel::formatSingularValues(const Vector6& sigma) {
    QStringList parts;
    for (int i = 0; i < 6; ++i)
        parts << formatNumber(sigma[i], 4);
    return parts.join(QStringLiteral(", "));
}

void ReadoutsPanel::refresh() {
    const UnitSystem system = m_units.system();
    const PoseEvaluation& e = m_document->evaluation();
    const Pose q = m_document->pose();
    m_pose->setText(QStringLiteral("x %1   y %2   z %3\nrx %4   ry %5   rz %6")
                        .arg(formatQuantity(q.x, millimetres(system)),
                             formatQuantity(q.y, millimetres(system)),
                             formatQuantity(q.z, millimetres(system)), formatQuantity(q.rx, degrees(system)),
                             formatQuantity(q.ry, degrees(system)), formatQuantity(q.rz, degrees(system))));

    const Vector6& stroke = m_document->strokeFractions();
    const std::array<bool, 6> violated = m_document->violatedLegs();
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        m_lengths[k]->setText(formatLegLength(e.legs.lengths[i], system));
        setStyleSheetIfChanged(m_lengths[k], violated[k] ? QStringLiteral("color: #c02020;") : QString());
        m_strokes[k]->setFraction(stroke[i]);
        m_baseAngles[k]->setText(formatJointAngle(e.legs.base_joint_angles[i], system));
        m_platformAngles[k]->setText(formatJointAngle(e.legs.platform_joint_angles[i], system));
    }

    m_det->setText(formatDet(e.det_weighted_jacobian));
    m_kappa2->setText(formatConditionNumber(e.conditionNumber2()));
    m_kappaF->setText(formatConditionNumber(e.conditionNumberFrobenius()));
    m_sigma->setText(formatSingularValues(e.singular_values));
    m_singular->setVisible(e.singular);

    const auto& violations = m_document->violations();
    if (violations.empty()) {
        m_reachable->setText(tr("Reachable: every limit is met."));
        setStyleSheetIfChanged(m_reachable, QStringLiteral("color: #207030; font-weight: bold;"));
        m_violations->clear();
        m_violations->hide();
    } else {
        m_reachable->setText(violations.size() == 1
                                 ? tr("Not reachable: 1 limit violated.")
                                 : tr("Not reachable: %1 limits violated.").arg(violations.size()));
        setStyleSheetIfChanged(m_reachable, QStringLiteral("color: #c02020; font-weight: bold;"));
        QStringList lines;
        for (const Violation& v : violations)
            lines << describeViolation(v, system);
        m_violations->setText(lines.join(QLatin1Char('\n')));
        m_violations->show();
    }
}

QString ReadoutsPanel::legLengthText(int leg) const {
    return m_lengths[static_cast<std::size_t>(leg)]->text();
}
QString ReadoutsPanel::detText() const {
    return m_det->text();
}
QString ReadoutsPanel::conditionNumber2Text() const {
    return m_kappa2->text();
}
QString ReadoutsPanel::conditionNumberFrobeniusText() const {
    return m_kappaF->text();
}
QString ReadoutsPanel::singularValuesText() const {
    return m_sigma->text();
}
QString ReadoutsPanel::reachabilityText() const {
    return m_reachable->text();
}
QString ReadoutsPanel::violationsText() const {
    return m_violations->text();
}
double ReadoutsPanel::strokeShown(int leg) const {
    return m_strokes[static_cast<std::size_t>(leg)]->fraction();
}

} // namespace stewart::widgets
