#include "stewart/widgets/panels/sizing_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include "stewart/report/requirement_checks.h"

#include <QFontDatabase>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <optional>

namespace stewart::widgets {

namespace {

using Figure = SizingPanel::Figure;

//! `dimension`'s unit in `system` (the decimals are unused: figures show 4 significant digits).
DisplayUnit unitOf(Dimension dimension, UnitSystem system) {
    const ShownUnit unit = shownUnit(dimension, system);
    return {toQString(unit.symbol), unit.scale};
}

QString trSpec(std::string_view text) {
    // The specs' texts are literals of the core (null-terminated).
    return SizingPanel::tr(text.data());
}

} // namespace

QString SizingPanel::format(Figure figure, const SizingReport& report, UnitSystem system) {
    const DisplayUnit unit = unitOf(sizingFigureSpec(figure).dimension, system);
    const std::optional<double> value = sizingFigureValue(figure, report);
    const QString number =
        formatOptional(value ? std::optional(*value * unit.scale) : std::nullopt, tr("— (singular pose)"), 4);
    return value ? QStringLiteral("%1 %2").arg(number, unit.symbol) : number;
}

std::vector<SizingPanel::Check> SizingPanel::requirementChecks(const Design& design, const Pose& pose,
                                                               const SizingReport& report,
                                                               UnitSystem system) {
    // Over the 64 corners of the travel box about the pose: the smallest margin to each limit (the core's).
    const TravelBoxMargins margins = travelBoxMargins(design, pose);
    // Label, tooltip and the dimension of the margin from the core's kRequirementChecks.
    auto check = [system](report::RequirementCheck which, double margin) {
        const report::RequirementCheckSpec& spec = report::requirementCheckSpec(which);
        const DisplayUnit unit{toQString(shownUnit(spec.dimension, system).symbol),
                               shownUnit(spec.dimension, system).scale,
                               shownDecimals(spec.dimension, system, 3)};
        Check c{trSpec(spec.label), margin >= 0.0, margin, {}, trSpec(spec.description)};
        c.text = (c.pass ? tr("pass, margin %1") : tr("FAIL, short by %1"))
                     .arg(formatQuantity(std::abs(margin), unit));
        return c;
    };
    std::vector<Check> out;
    out.push_back(check(report::RequirementCheck::TravelBoxLegLengths, margins.leg_length_margin));
    out.push_back(check(report::RequirementCheck::TravelBoxJointAngles, margins.joint_angle_margin));
    if (margins.clearance_margin)
        out.push_back(check(report::RequirementCheck::TravelBoxClearance, *margins.clearance_margin));
    const report::RequirementCheckSpec& exist =
        report::requirementCheckSpec(report::RequirementCheck::ActuatorForcesExist);
    Check forces{
        trSpec(exist.label), report.actuator_force_peak.has_value(), 0.0, {}, trSpec(exist.description)};
    forces.text = forces.pass ? tr("pass") : tr("FAIL: singular pose");
    out.push_back(forces);
    return out;
}

SizingPanel::SizingPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(&units) {
    build();
    connect(m_units, &DisplayUnits::changed, this, &SizingPanel::refresh);
}

UnitSystem SizingPanel::system() const {
    return m_units->system();
}

void SizingPanel::build() {
    setObjectName(QStringLiteral("sizingPanel"));
    auto* layout = new QVBoxLayout(this);
    m_note = new QLabel(this);
    m_note->setObjectName(QStringLiteral("sizingNote"));
    m_note->setWordWrap(true);
    layout->addWidget(m_note);
    QGroupBox* group = nullptr;
    QGridLayout* grid = nullptr;
    std::string_view section;
    for (const SizingFigureSpec& row : kSizingFigures) {
        if (group == nullptr || section != row.group) {
            section = row.group;
            group = new QGroupBox(trSpec(row.group), this);
            grid = new QGridLayout(group);
            grid->setColumnStretch(0, 1);
            layout->addWidget(group);
        }
        const QString tip = trSpec(row.description);
        auto* label = new QLabel(trSpec(row.label), group);
        label->setToolTip(tip);
        auto* value = new QLabel(group);
        value->setObjectName(QStringLiteral("sizing%1").arg(static_cast<int>(row.figure)));
        value->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        value->setToolTip(tip);
        const int r = grid->rowCount();
        grid->addWidget(label, r, 0);
        grid->addWidget(value, r, 1);
        m_values.push_back(value);
    }
    auto* checks = new QGroupBox(tr("Requirements check"), this);
    auto* checksLayout = new QVBoxLayout(checks);
    m_summary = new QLabel(checks);
    m_summary->setObjectName(QStringLiteral("requirementsSummary"));
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setWordWrap(true);
    checksLayout->addWidget(m_summary);
    layout->addWidget(checks);
    layout->addStretch(1);
    connect(m_document, &DesignDocument::evaluationChanged, this, &SizingPanel::refresh);
    refresh();
}

QString SizingPanel::figureText(Figure figure) const {
    return m_values[static_cast<std::size_t>(figure)]->text();
}

void SizingPanel::refresh() {
    m_report = sizeActuators(m_document->design(), m_document->pose());
    const UnitSystem units = system();
    for (const SizingFigureSpec& row : kSizingFigures)
        m_values[static_cast<std::size_t>(row.figure)]->setText(format(row.figure, m_report, units));
    m_checks = requirementChecks(m_document->design(), m_document->pose(), m_report, units);
    QStringList lines;
    QStringList tips;
    for (const Check& c : m_checks) {
        lines << QStringLiteral("<span style=\"color:%1\">%2</span> %3: %4")
                     .arg(c.pass ? QStringLiteral("#2e7d32") : QStringLiteral("#c62828"),
                          c.pass ? QStringLiteral("✔") : QStringLiteral("✘"), c.name.toHtmlEscaped(),
                          c.text.toHtmlEscaped());
        tips << c.name + QStringLiteral(": ") + c.tooltip;
    }
    m_summary->setText(lines.join(QStringLiteral("<br>")));
    m_summary->setToolTip(tips.join(QStringLiteral("\n")));
    const bool home = m_document->poseOffset() == Pose{};
    m_note->setText(home ? tr("At the home pose, as in the study's Table 1. Hover a figure for how it is "
                              "computed.")
                         : tr("At the current pose (the study's Table 1 is at the home pose: Edit > Home "
                              "pose)."));
}

} // namespace stewart::widgets
