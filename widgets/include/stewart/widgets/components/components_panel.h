#pragma once
//! The "Components" dock (docs/catalogue.md): every catalogue entry — actuators, sensors, joints,
//! plate materials — with its verdict on the current design and the reasons, one line per requirement
//! (mark, offered against needed with units, margin or shortfall), from the core's catalogue layer
//! (verdicts.h, ranking.h). On top, the current kind's ranking summary ("No actuator in the catalogue meets
//! every requirement; closest: ...") and its advice; the rows in the ranking's order (pass, possible,
//! unknown, fail, then by shortfall); row heights recomputed when the dock's width changes. One table per
//! kind, rows coloured by verdict,
//! "Hide entries that fail", and Choose (the button or a double-click), which writes the entry into the
//! design through the core's applyChoice as one undo step (the Dynamics dock's results then go stale; its
//! struts change). The verdicts are recomputed when the design changes (a few milliseconds for the whole
//! catalogue, tests/benchmarks bench_catalogue), so on the GUI thread; with "Joint angle over the reachable
//! workspace" checked θ_req is the maximum over the full reachable workspace (workspace/joint_angle.h,
//! about 0.1 s), so the verdicts are computed off the GUI thread (a JobRunner; a newer design waits and
//! replaces the older request) and the summary says so until they are shown.

#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/ranking.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QLabel;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QTimer;

namespace stewart::widgets {

class ComponentsPanel : public QWidget {
    Q_OBJECT
public:
    //! Loads the catalogues (shipped, the user's folder, then `extra_folders`) once.
    explicit ComponentsPanel(DesignDocument* document,
                             const std::vector<std::filesystem::path>& extra_folders = {},
                             QWidget* parent = nullptr);

    // --- for tests and the main window -------------------------------------------------------------
    [[nodiscard]] const catalogue::Catalogue& catalogue() const { return m_catalogue; }
    //! The table of `kind` (rows in catalogue order; hidden rows fail while the filter is on).
    [[nodiscard]] QTableWidget* table(catalogue::Kind kind) const;
    [[nodiscard]] QTabWidget* tabs() const { return m_tabs; }
    [[nodiscard]] QCheckBox* hideFailingBox() const { return m_hideFailing; }
    [[nodiscard]] QPushButton* chooseButton() const { return m_choose; }
    //! Checked: θ_req over the reachable full workspace instead of the travel box's corners.
    [[nodiscard]] QCheckBox* jointAngleWorkspaceBox() const { return m_jointAngleWorkspace; }
    //! The figures of the verdicts shown.
    [[nodiscard]] const catalogue::DesignFigures& figures() const { return m_figures; }
    //! Verdicts are being computed off the GUI thread (the ones shown are of an older design or setting).
    [[nodiscard]] bool isComputing() const { return m_runner.isBusy(); }
    //! The verdicts shown (every entry, in catalogue order).
    [[nodiscard]] const std::vector<catalogue::Verdict>& verdicts() const { return m_verdicts; }
    //! The core's ranking of each kind shown (catalogue/ranking.h): the tables' rows are in its order.
    [[nodiscard]] const std::vector<catalogue::Ranking>& rankings() const { return m_rankings; }
    //! The line on top: the current tab's ranking summary ("No actuator in the catalogue meets ...").
    [[nodiscard]] QLabel* rankingSummaryLabel() const { return m_ranking; }
    //! The advice under it (what to relax, which entries meet the binding requirement).
    [[nodiscard]] QLabel* adviceLabel() const { return m_advice; }
    //! Choose entry `id` of `kind` into the design (one undo step). Returns the problems when refused.
    Problems choose(catalogue::Kind kind, const std::string& id);

signals:
    void problemReported(const QString& message);
    //! New verdicts are in the tables.
    void verdictsShown();

private:
    struct Shown {
        Design design;
        catalogue::DesignFigures figures;
        std::vector<catalogue::Verdict> verdicts;
    };
    void refresh();
    void display(Shown shown);
    QTableWidget* makeTable(catalogue::Kind kind);
    void addRow(const Design& design, const catalogue::Candidate& candidate);
    void showRanking();
    void resizeRows();
    void applyFilter();
    void chooseSelected();

    DesignDocument* m_document;
    catalogue::Catalogue m_catalogue;
    std::vector<catalogue::Verdict> m_verdicts;
    std::vector<catalogue::Ranking> m_rankings; // points into m_verdicts
    QTabWidget* m_tabs = nullptr;
    std::vector<QTableWidget*> m_tables;
    QCheckBox* m_hideFailing = nullptr;
    QPushButton* m_choose = nullptr;
    QLabel* m_ranking = nullptr;
    QLabel* m_advice = nullptr;
    QTimer* m_rowHeights = nullptr;
    QLabel* m_summary = nullptr;
    QLabel* m_problems = nullptr;
    QCheckBox* m_jointAngleWorkspace = nullptr;
    catalogue::DesignFigures m_figures;
    JobId m_latestJob = 0;
    JobRunner m_runner; // last: destroyed (its job joined) before the catalogue it reads
};

} // namespace stewart::widgets
