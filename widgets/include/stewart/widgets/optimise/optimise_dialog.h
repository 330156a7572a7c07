#pragma once
//! The "Optimise geometry" dialog: the core's general optimiser (stewart/optimisation/optimiser.h) over the
//! open document's design.
//!
//! - Variables: one row per name the core accepts (the real rows of the parameter table that apply, and for
//!   a general design the joint coordinates), a check box to vary it and its bounds in the window's
//!   display units (DisplayUnits: mm and deg, or m and rad; default: the core's, from the row's slider
//!   range). Every value the dialog shows (bounds, the joint-spacing constraint, the before/after table)
//!   is in those units and follows View > Units while the dialog is open; the core gets SI.
//! - Objectives: a check box and a weight per objective; constraints: a check box and a parameter each.
//! - Run starts it on the JobRunner (off the GUI thread) with progress (evaluations, best score) and a live
//!   Qt Charts plot of the best score; Cancel stops it and keeps the best design found so far.
//! - Apply replaces the document's design by the result as ONE undo step (DesignDocument::setDesign); the
//!   table below shows the figures of merit before and after, and each constraint's margin.
#include "stewart/optimisation/optimiser.h"
#include "stewart/widgets/jobs/job_runner.h"
#include "stewart/widgets/panels/format.h"

#include <QDialog>

#include <optional>

class QHBoxLayout;
class QLabel;
class QLineSeries;
class QChartView;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QTableWidget;

namespace stewart::widgets {

class DesignDocument;
class DisplayUnits;

class OptimiseDialog : public QDialog {
    Q_OBJECT
public:
    //! The dialog over `document`, its values shown in `units` (which must outlive it).
    OptimiseDialog(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);
    ~OptimiseDialog() override;

    //! Vary the variable `name` (or stop varying it); bounds in SI (shown in the display units), nullopt =
    //! the core's default. False when the name is not a row of the table.
    bool setVariable(const QString& name, bool vary, std::optional<double> minimum = std::nullopt,
                     std::optional<double> maximum = std::nullopt);
    //! Use objective `kind` with `weight` (weight 0 = not used).
    void setObjective(optimisation::ObjectiveKind kind, double weight);
    //! Use constraint `kind` with `parameter` (its default when nullopt), or not.
    void setConstraint(optimisation::ConstraintKind kind, bool use,
                       std::optional<double> parameter = std::nullopt);
    //! The problem the rows describe, or the problems that prevent it (a bad bound names the variable).
    Result<optimisation::OptimisationProblem> problem() const;

    [[nodiscard]] QSpinBox* evaluationsBox() const { return m_evaluations; }
    [[nodiscard]] QDoubleSpinBox* budgetBox() const { return m_budget; }
    [[nodiscard]] QPushButton* runButton() const { return m_run; }
    [[nodiscard]] QPushButton* cancelButton() const { return m_cancel; }
    [[nodiscard]] QPushButton* applyButton() const { return m_apply; }
    [[nodiscard]] QLabel* statusLabel() const { return m_status; }
    [[nodiscard]] QTableWidget* comparisonTable() const { return m_comparison; }
    //! Points of the best-score plot.
    [[nodiscard]] int plottedPoints() const;
    [[nodiscard]] bool isRunning() const;
    //! The last run's result, if any.
    [[nodiscard]] const std::optional<optimisation::OptimisationResult>& result() const { return m_result; }

public slots:
    void run();
    void cancel();
    //! Apply the last result to the document (one undo step). No-op without a feasible result; refused
    //! (the status says why) when the design was edited after the run started.
    void apply();

signals:
    void runFinished();

private:
    //! The budget, evaluations and seed, the Run, Cancel and Apply buttons and the chart.
    QHBoxLayout* buildControls();
    //! The best score against evaluations (m_chart).
    QChartView* buildChart();
    void buildTables();
    void showResult();
    //! The before/after table of the last result, in the current units.
    void showComparison();
    //! The cells and the table again in the new units (the bounds are kept, not rounded).
    void unitsChanged();
    //! The display unit of variable row `row` under `system`.
    [[nodiscard]] DisplayUnit variableUnit(int row, UnitSystem system) const;
    //! What constraint `kind`'s parameter means, with its unit.
    [[nodiscard]] QString constraintMeaning(optimisation::ConstraintKind kind) const;
    void setBusy(bool busy);

    DesignDocument* m_document;
    const DisplayUnits& m_units;
    UnitSystem m_cellSystem;                           //!< the system the editable cells are written in
    std::vector<const ParameterSpec*> m_variableSpecs; //!< per variable row; nullptr: a joint coordinate [m]
    QTableWidget* m_variables = nullptr;
    QTableWidget* m_objectives = nullptr;
    QTableWidget* m_constraints = nullptr;
    QTableWidget* m_comparison = nullptr;
    QSpinBox* m_evaluations = nullptr;
    QSpinBox* m_seed = nullptr;
    QDoubleSpinBox* m_budget = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_apply = nullptr;
    QLabel* m_status = nullptr;
    QChartView* m_chart = nullptr;
    QLineSeries* m_series = nullptr;
    std::optional<optimisation::OptimisationResult> m_result;
    Design m_start;                             //!< the design the last run started from
    optimisation::CandidateEvaluation m_before; //!< every figure of merit of m_start
    optimisation::CandidateEvaluation m_after;  //!< every figure of merit of the last result
    quint64 m_designGeneration = 0;             //!< counts the document's designChanged
    quint64 m_runGeneration = 0;                //!< m_designGeneration when the last run started
    JobRunner m_runner;                         // last: destroyed (stopped, joined) first
};

} // namespace stewart::widgets
