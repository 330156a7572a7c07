#include "stewart/widgets/optimise/optimise_dialog.h"

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/panels/chart_ticks.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/screen_fit.h"

#include <QChart>
#include <QChartView>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace stewart::widgets {

using namespace stewart::optimisation;

namespace {

enum VariableColumn { kVaryColumn, kMinimumColumn, kMaximumColumn, kUnitColumn };

QTableWidgetItem* checkItem(const QString& text, bool checked) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    return item;
}

QTableWidgetItem* readOnly(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

//! A full-precision number for an editable cell.
QString exact(double v) {
    return QString::number(v, 'g', 12);
}

std::optional<double> cellNumber(const QTableWidgetItem* item) {
    if (!item)
        return std::nullopt;
    bool ok = false;
    const double v = item->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

//! An editable cell holding `si_value` shown in `unit`; the SI value is kept with it, so a cell the user
//! leaves alone gives back exactly what was put in (a bound at the edge of a row's range stays inside it).
void setQuantityCell(QTableWidgetItem* item, double si_value, const DisplayUnit& unit) {
    item->setText(exact(si_value * unit.scale));
    item->setData(Qt::UserRole, si_value);
}

//! The SI value of a cell written in `unit`: the kept value while its text is unchanged, else the text
//! read in `unit`; nullopt when the text is not a finite number.
std::optional<double> cellQuantity(const QTableWidgetItem* item, const DisplayUnit& unit) {
    if (!item)
        return std::nullopt;
    const QVariant kept = item->data(Qt::UserRole);
    if (kept.isValid() && item->text() == exact(kept.toDouble() * unit.scale))
        return kept.toDouble();
    const auto shown = cellNumber(item);
    if (!shown)
        return std::nullopt;
    return *shown / unit.scale;
}

//! The unit a figure stored in `si_unit` is shown in under `system` (a unit the table does not have as is).
DisplayUnit shownUnitOf(std::string_view si_unit, UnitSystem system) {
    if (const auto dimension = dimensionOfSiUnit(si_unit))
        return displayUnit(*dimension, system, unitSpec(*dimension).decimals);
    return {toQString(si_unit), 1.0, 3};
}

//! "12.3456 mm": six significant digits in `unit` (a before/after comparison shows small changes).
QString figureText(double si_value, const DisplayUnit& unit) {
    const QString number = formatNumber(si_value * unit.scale, 6);
    return unit.symbol.isEmpty() ? number : QStringLiteral("%1 %2").arg(number, unit.symbol);
}

//! Every objective the optimiser knows, weight 1: the figures of merit of the before/after table.
std::vector<ObjectiveTerm> allObjectives() {
    std::vector<ObjectiveTerm> all;
    for (const ObjectiveKind kind : kObjectiveKinds)
        all.push_back({kind, 1.0});
    return all;
}

//! The unit of a constraint's parameter: a length for the joint spacing, else a ratio.
DisplayUnit constraintUnit(ConstraintKind kind, UnitSystem system) {
    if (kind == ConstraintKind::JointSpacing)
        return millimetres(system, 3);
    return {QString(), 1.0, 3};
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
    auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(false);
    t->horizontalHeader()->setStretchLastSection(true);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    return t;
}

} // namespace

OptimiseDialog::OptimiseDialog(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QDialog(parent), m_document(document), m_units(units), m_cellSystem(units.system()),
      m_runner(JobRunner::WhenSuperseded::Finish) {
    setObjectName(QStringLiteral("optimiseDialog"));
    setWindowTitle(tr("Optimise geometry"));
    auto* layout = new QVBoxLayout(this);

    auto* tables = new QHBoxLayout;
    auto* vars = new QGroupBox(tr("Variables (bounds in the units shown, View > Units)"), this);
    auto* varsLayout = new QVBoxLayout(vars);
    m_variables = makeTable({tr("Vary"), tr("Minimum"), tr("Maximum"), tr("Unit")}, vars);
    m_variables->setObjectName(QStringLiteral("optimiseVariables"));
    m_variables->setToolTip(tr("Tick the values the optimiser may change; the bounds default to the "
                               "parameter's slider range"));
    varsLayout->addWidget(m_variables);
    tables->addWidget(vars, 3);

    auto* right = new QVBoxLayout;
    auto* obj = new QGroupBox(tr("Objective: maximise the weighted sum of relative changes"), this);
    auto* objLayout = new QVBoxLayout(obj);
    m_objectives = makeTable({tr("Use"), tr("Weight"), tr("Sense")}, obj);
    m_objectives->setObjectName(QStringLiteral("optimiseObjectives"));
    objLayout->addWidget(m_objectives);
    right->addWidget(obj);
    auto* con = new QGroupBox(tr("Constraints"), this);
    auto* conLayout = new QVBoxLayout(con);
    m_constraints = makeTable({tr("Use"), tr("Parameter"), tr("Meaning")}, con);
    m_constraints->setObjectName(QStringLiteral("optimiseConstraints"));
    conLayout->addWidget(m_constraints);
    right->addWidget(con);
    tables->addLayout(right, 2);
    layout->addLayout(tables, 3);

    layout->addLayout(buildControls(), 2);

    m_status = new QLabel(tr("Tick variables and objectives, then Run."), this);
    m_status->setObjectName(QStringLiteral("optimiseStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    m_comparison = makeTable({tr("Figure of merit"), tr("Before"), tr("After")}, this);
    m_comparison->setObjectName(QStringLiteral("optimiseComparison"));
    layout->addWidget(m_comparison, 2);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(close);

    connect(m_run, &QPushButton::clicked, this, &OptimiseDialog::run);
    connect(m_cancel, &QPushButton::clicked, this, &OptimiseDialog::cancel);
    connect(m_apply, &QPushButton::clicked, this, &OptimiseDialog::apply);
    connect(m_document, &DesignDocument::documentReplaced, this, &OptimiseDialog::buildTables);
    connect(m_document, &DesignDocument::designChanged, this, [this] { ++m_designGeneration; });
    connect(&m_units, &DisplayUnits::changed, this, &OptimiseDialog::unitsChanged);
    buildTables();
    setBusy(false);
    fitToScreen(this, QSize(1000, 760)); // on a small screen, Close stays on it
}

QHBoxLayout* OptimiseDialog::buildControls() {
    auto* controls = new QHBoxLayout;
    auto* form = new QFormLayout;
    m_budget = new QDoubleSpinBox(this);
    m_budget->setObjectName(QStringLiteral("optimiseBudget"));
    m_budget->setRange(0.0, 3600.0);
    m_budget->setValue(20.0);
    m_budget->setSuffix(tr(" s"));
    m_budget->setToolTip(tr("Wall-clock budget of both stages (0 = none)"));
    form->addRow(tr("Time budget"), m_budget);
    m_evaluations = new QSpinBox(this);
    m_evaluations->setObjectName(QStringLiteral("optimiseEvaluations"));
    m_evaluations->setRange(10, 1000000);
    m_evaluations->setValue(20000);
    form->addRow(tr("Evaluations"), m_evaluations);
    m_seed = new QSpinBox(this);
    m_seed->setRange(0, 1 << 30);
    m_seed->setValue(1);
    m_seed->setToolTip(tr("Seed of the global stage (GN_ISRES): the same seed repeats the run"));
    form->addRow(tr("Seed"), m_seed);
    controls->addLayout(form);
    m_run = new QPushButton(tr("Run"), this);
    m_run->setObjectName(QStringLiteral("optimiseRun"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("optimiseCancel"));
    m_cancel->setToolTip(tr("Stop; the best design found so far is kept"));
    m_apply = new QPushButton(tr("Apply"), this);
    m_apply->setObjectName(QStringLiteral("optimiseApply"));
    m_apply->setToolTip(tr("Replace the design by the result (one undo step)"));
    auto* buttons = new QVBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_apply);
    controls->addLayout(buttons);
    controls->addWidget(buildChart(), 1);
    return controls;
}

QChartView* OptimiseDialog::buildChart() {
    m_series = new QLineSeries;
    m_series->setName(tr("best score"));
    auto* chart = new QChart;
    chart->addSeries(m_series);
    auto* ax = new QValueAxis;
    ax->setTitleText(tr("evaluations"));
    auto* ay = new QValueAxis;
    ay->setTitleText(tr("best score"));
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    m_series->attachAxis(ax);
    m_series->attachAxis(ay);
    chart->legend()->hide();
    keepNiceTicks(chart);
    m_chart = new QChartView(chart, this);
    m_chart->setObjectName(QStringLiteral("optimiseChart"));
    m_chart->setMinimumHeight(160);
    return m_chart;
}

OptimiseDialog::~OptimiseDialog() = default;

void OptimiseDialog::buildTables() {
    const Design& d = m_document->design();
    const auto names = variableNames(d, false);
    m_cellSystem = m_units.system();
    m_variables->setRowCount(0);
    m_variableSpecs.clear();
    for (const std::string& name : names) {
        const auto v = makeVariable(d, name, std::nullopt, std::nullopt, false);
        if (!v.ok())
            continue; // a value outside its own range cannot be a variable
        const int row = m_variables->rowCount();
        m_variableSpecs.push_back(v.value->parameter);
        const DisplayUnit unit = variableUnit(row, m_cellSystem);
        m_variables->insertRow(row);
        m_variables->setItem(row, kVaryColumn, checkItem(toQString(name), false));
        for (const int column : {kMinimumColumn, kMaximumColumn}) {
            auto* item = new QTableWidgetItem;
            setQuantityCell(item, column == kMinimumColumn ? v.value->minimum : v.value->maximum, unit);
            m_variables->setItem(row, column, item);
        }
        m_variables->setItem(row, kUnitColumn, readOnly(unit.symbol));
    }
    m_variables->resizeColumnsToContents();
    m_objectives->setRowCount(0);
    for (const ObjectiveKind kind : kObjectiveKinds) {
        const int row = m_objectives->rowCount();
        m_objectives->insertRow(row);
        m_objectives->setItem(row, 0, checkItem(toQString(enumName(kind)), false));
        m_objectives->setItem(row, 1, new QTableWidgetItem(QStringLiteral("1")));
        m_objectives->setItem(row, 2, readOnly(maximised(kind) ? tr("maximise") : tr("minimise")));
    }
    m_objectives->resizeColumnsToContents();
    m_constraints->setRowCount(0);
    for (const auto& row_name : kConstraintKindNames) {
        const int row = m_constraints->rowCount();
        m_constraints->insertRow(row);
        m_constraints->setItem(row, 0, checkItem(toQString(row_name.name), false));
        auto* parameter = new QTableWidgetItem;
        setQuantityCell(parameter, defaultConstraintParameter(row_name.value),
                        constraintUnit(row_name.value, m_cellSystem));
        m_constraints->setItem(row, 1, parameter);
        m_constraints->setItem(row, 2, readOnly(constraintMeaning(row_name.value)));
    }
    m_constraints->resizeColumnsToContents();
}

DisplayUnit OptimiseDialog::variableUnit(int row, UnitSystem system) const {
    const ParameterSpec* spec = m_variableSpecs[static_cast<std::size_t>(row)];
    return spec != nullptr ? displayUnit(*spec, system) : millimetres(system, 3); // a joint coordinate
}

QString OptimiseDialog::constraintMeaning(ConstraintKind kind) const {
    switch (kind) {
    case ConstraintKind::Travel:
        return tr("travel box inside every limit by this margin (fraction of each range)");
    case ConstraintKind::JointSpacing:
        return tr("closest two joints on a plate at least this far apart [%1]")
            .arg(constraintUnit(kind, m_cellSystem).symbol);
    case ConstraintKind::ActuatorForce:
        return tr("peak actuator force ≤ struts.force_max (no parameter)");
    case ConstraintKind::LowestMode:
        return tr("lowest natural frequency ≥ this multiple of the bandwidth");
    }
    return {};
}

void OptimiseDialog::unitsChanged() {
    // The cells say the same bounds in the new units (a text the user typed is read in the old ones first).
    const UnitSystem now = m_units.system();
    auto convert = [](QTableWidgetItem* item, const DisplayUnit& from, const DisplayUnit& to) {
        if (const auto si = cellQuantity(item, from))
            setQuantityCell(item, *si, to);
    };
    for (int row = 0; row < m_variables->rowCount(); ++row) {
        const DisplayUnit from = variableUnit(row, m_cellSystem), to = variableUnit(row, now);
        convert(m_variables->item(row, kMinimumColumn), from, to);
        convert(m_variables->item(row, kMaximumColumn), from, to);
        m_variables->item(row, kUnitColumn)->setText(to.symbol);
    }
    for (int row = 0; row < m_constraints->rowCount(); ++row) {
        const ConstraintKind kind = kConstraintKindNames[static_cast<std::size_t>(row)].value;
        convert(m_constraints->item(row, 1), constraintUnit(kind, m_cellSystem), constraintUnit(kind, now));
    }
    m_cellSystem = now;
    for (int row = 0; row < m_constraints->rowCount(); ++row)
        m_constraints->item(row, 2)->setText(
            constraintMeaning(kConstraintKindNames[static_cast<std::size_t>(row)].value));
    m_variables->resizeColumnsToContents();
    m_constraints->resizeColumnsToContents();
    if (m_result)
        showComparison();
}

bool OptimiseDialog::setVariable(const QString& name, bool vary, std::optional<double> minimum,
                                 std::optional<double> maximum) {
    for (int row = 0; row < m_variables->rowCount(); ++row) {
        if (m_variables->item(row, kVaryColumn)->text() != name)
            continue;
        m_variables->item(row, kVaryColumn)->setCheckState(vary ? Qt::Checked : Qt::Unchecked);
        const DisplayUnit unit = variableUnit(row, m_cellSystem);
        if (minimum)
            setQuantityCell(m_variables->item(row, kMinimumColumn), *minimum, unit);
        if (maximum)
            setQuantityCell(m_variables->item(row, kMaximumColumn), *maximum, unit);
        return true;
    }
    return false;
}

void OptimiseDialog::setObjective(ObjectiveKind kind, double weight) {
    const int row = static_cast<int>(kind);
    m_objectives->item(row, 0)->setCheckState(weight > 0.0 ? Qt::Checked : Qt::Unchecked);
    if (weight > 0.0)
        m_objectives->item(row, 1)->setText(exact(weight));
}

void OptimiseDialog::setConstraint(ConstraintKind kind, bool use, std::optional<double> parameter) {
    const int row = static_cast<int>(kind);
    m_constraints->item(row, 0)->setCheckState(use ? Qt::Checked : Qt::Unchecked);
    if (parameter)
        setQuantityCell(m_constraints->item(row, 1), *parameter, constraintUnit(kind, m_cellSystem));
}

Result<OptimisationProblem> OptimiseDialog::problem() const {
    Result<OptimisationProblem> r;
    OptimisationProblem p;
    p.design = m_document->design();
    for (int row = 0; row < m_variables->rowCount(); ++row) {
        if (m_variables->item(row, kVaryColumn)->checkState() != Qt::Checked)
            continue;
        const std::string name = m_variables->item(row, kVaryColumn)->text().toStdString();
        const DisplayUnit unit = variableUnit(row, m_cellSystem);
        const auto lo = cellQuantity(m_variables->item(row, kMinimumColumn), unit);
        const auto hi = cellQuantity(m_variables->item(row, kMaximumColumn), unit);
        if (!lo || !hi) {
            r.problems.push_back({"", name,
                                  "bounds must be numbers, got '" +
                                      m_variables->item(row, kMinimumColumn)->text().toStdString() +
                                      "' and '" +
                                      m_variables->item(row, kMaximumColumn)->text().toStdString() + "'"});
            continue;
        }
        auto v = makeVariable(p.design, name, lo, hi, false);
        if (v.ok())
            p.variables.push_back(*v.value);
        else
            r.problems.insert(r.problems.end(), v.problems.begin(), v.problems.end());
    }
    for (int row = 0; row < m_objectives->rowCount(); ++row) {
        if (m_objectives->item(row, 0)->checkState() != Qt::Checked)
            continue;
        const auto w = cellNumber(m_objectives->item(row, 1));
        p.objectives.push_back({kObjectiveKinds[static_cast<size_t>(row)], w.value_or(NAN)});
    }
    for (int row = 0; row < m_constraints->rowCount(); ++row) {
        if (m_constraints->item(row, 0)->checkState() != Qt::Checked)
            continue;
        const ConstraintKind kind = kConstraintKindNames[static_cast<size_t>(row)].value;
        const auto v = cellQuantity(m_constraints->item(row, 1), constraintUnit(kind, m_cellSystem));
        p.constraints.push_back({kind, v.value_or(NAN)});
    }
    for (Problem& q : validateProblem(p))
        r.problems.push_back(std::move(q));
    if (r.problems.empty())
        r.value = std::move(p);
    return r;
}

int OptimiseDialog::plottedPoints() const {
    return static_cast<int>(m_series->count());
}

bool OptimiseDialog::isRunning() const {
    return m_runner.isRunning();
}

void OptimiseDialog::setBusy(bool busy) {
    m_run->setEnabled(!busy);
    m_cancel->setEnabled(busy);
    m_apply->setEnabled(!busy && m_result && m_result->feasible);
}

void OptimiseDialog::run() {
    const Result<OptimisationProblem> p = problem();
    if (!p.ok()) {
        QStringList lines;
        for (const Problem& q : p.problems)
            lines << toQString(formatProblem(q));
        m_status->setText(tr("Not started: %1").arg(lines.join(QStringLiteral("; "))));
        return;
    }
    OptimisationOptions options;
    options.time_budget = m_budget->value();
    options.max_evaluations = m_evaluations->value();
    options.seed = static_cast<std::uint64_t>(m_seed->value());
    m_start = p.value->design;
    m_runGeneration = m_designGeneration;
    m_result.reset();
    m_series->clear();
    setBusy(true);
    m_status->setText(tr("Running: global stage (GN_ISRES)…"));
    m_runner.start<OptimisationProgress>(
        "optimisation",
        [problem = *p.value, options](JobControl<OptimisationProgress>& job) {
            return optimise(problem, options, job.stopToken(),
                            [&job](const OptimisationProgress& progress) { job.report(progress); });
        },
        [this](const OptimisationProgress& progress) {
            m_series->append(progress.evaluations, progress.best_score);
            auto* ax = qobject_cast<QValueAxis*>(m_chart->chart()->axes(Qt::Horizontal).value(0));
            auto* ay = qobject_cast<QValueAxis*>(m_chart->chart()->axes(Qt::Vertical).value(0));
            if (ax && ay) {
                setRangeWithNiceTicks(m_chart->chart(), ax, 0, std::max(10, progress.evaluations));
                double lo = progress.best_score, hi = progress.best_score;
                for (const QPointF& pt : m_series->points())
                    if (pt.y() > -1e5) // refused candidates' penalty stays off the plot
                        lo = std::min(lo, pt.y()), hi = std::max(hi, pt.y());
                setRangeWithNiceTicks(m_chart->chart(), ay, lo - 0.05 * (hi - lo + 1e-9),
                                      hi + 0.05 * (hi - lo + 1e-9));
            }
            m_status->setText(tr("Running (%1): %2 evaluations, best score %3%4")
                                  .arg(progress.stage == 1 ? tr("global GN_ISRES") : tr("local"))
                                  .arg(progress.evaluations)
                                  .arg(formatNumber(progress.best_score, 6))
                                  .arg(progress.best_feasible ? QString() : tr(" (not yet feasible)")));
        },
        [this](JobOutcome<OptimisationResult> outcome) {
            if (outcome.ok())
                m_result = std::move(*outcome.value);
            else
                m_status->setText(tr("Failed: %1").arg(toQString(formatProblem(outcome.problems.front()))));
            setBusy(false);
            if (m_result)
                showResult();
            emit runFinished();
        });
}

void OptimiseDialog::cancel() {
    m_runner.cancel();
}

void OptimiseDialog::apply() {
    if (!m_result || !m_result->feasible)
        return;
    if (m_designGeneration != m_runGeneration) {
        m_status->setText(tr("Not applied: the design was edited after the run started; run again."));
        m_apply->setEnabled(false);
        return;
    }
    const Problems refused = m_document->setDesign(m_result->design, tr("Optimise geometry"));
    m_status->setText(refused.empty() ? tr("Applied: the design is the optimised one (Undo restores it).")
                                      : tr("Not applied: %1").arg(toQString(formatProblem(refused.front()))));
    m_apply->setEnabled(false);
}

void OptimiseDialog::showResult() {
    const OptimisationResult& r = *m_result;
    QString text = r.feasible ? tr("Feasible") : tr("Infeasible: %1").arg(toQString(r.infeasible_message));
    text += tr("; score %1 → %2; %3 evaluations (%4 global), %5 refused, %6 s%7")
                .arg(formatNumber(r.initial_score, 6), formatNumber(r.score, 6))
                .arg(r.evaluations)
                .arg(r.global_evaluations)
                .arg(r.refused_evaluations)
                .arg(formatNumber(r.seconds, 3))
                .arg(r.cancelled ? tr(" — cancelled, best so far kept") : QString());
    m_status->setText(text);
    // Every figure of merit the optimiser knows, before and after (once: a unit switch only reformats).
    const std::vector<ObjectiveTerm> all = allObjectives();
    m_before = evaluateCandidate(m_start, all, {});
    m_after = evaluateCandidate(r.design, all, {});
    showComparison();
}

void OptimiseDialog::showComparison() {
    const OptimisationResult& r = *m_result;
    const UnitSystem system = m_units.system();
    const std::vector<ObjectiveTerm> all = allObjectives();
    const CandidateEvaluation& before = m_before;
    const CandidateEvaluation& after = m_after;
    // Before/after: the variables, the figures of merit, the constraints' margins.
    m_comparison->setRowCount(0);
    auto add = [this](const QString& name, const QString& b, const QString& a) {
        const int row = m_comparison->rowCount();
        m_comparison->insertRow(row);
        m_comparison->setItem(row, 0, readOnly(name));
        m_comparison->setItem(row, 1, readOnly(b));
        m_comparison->setItem(row, 2, readOnly(a));
    };
    auto figure = [](const CandidateEvaluation& e, size_t k, const DisplayUnit& unit) {
        return e.valid ? figureText(e.objectives[k], unit) : tr("n/a");
    };
    for (const VariableResult& v : r.variables) {
        const DisplayUnit unit = v.variable.parameter != nullptr ? displayUnit(*v.variable.parameter, system)
                                                                 : millimetres(system, 3);
        add(toQString(v.variable.name), figureText(v.initial, unit), figureText(v.final, unit));
    }
    for (size_t k = 0; k < all.size(); ++k) {
        const DisplayUnit unit = shownUnitOf(objectiveUnit(all[k].kind), system);
        add(toQString(enumName(all[k].kind)), figure(before, k, unit), figure(after, k, unit));
    }
    for (const ConstraintResult& c : r.constraints)
        add(tr("margin of %1").arg(toQString(c.final.name)), formatNumber(c.initial.margin, 4),
            formatNumber(c.final.margin, 4) + (!c.met     ? tr(" (violated)")
                                               : c.active ? tr(" (active)")
                                                          : QString()));
    m_comparison->resizeColumnsToContents();
}

} // namespace stewart::widgets
