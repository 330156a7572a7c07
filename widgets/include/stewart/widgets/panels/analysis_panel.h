#pragma once
//! The analysis panel: the figures over many poses that `stewart-cli workspace` and `dexterity` compute —
//! the position and orientation workspace volumes at the current pose, with their standard errors and
//! extents, the dexterity index DI over the region V* (editable: the current pose ± six half-ranges) and the
//! global conditioning index GCI, with their errors. Computed in the background by a JobRunner on request
//! (Compute), coarse first (5 % relative error) and then to the chosen tolerance; Cancel keeps what was
//! computed. A change of the design or the pose marks the figures as out of date.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"
#include "stewart/workspace/dexterity.h"
#include "stewart/workspace/reachable.h"

#include <QWidget>

#include <array>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace stewart {
class WorkerPool;
}

namespace stewart::widgets {

class DisplayUnits;

class AnalysisPanel : public QWidget {
    Q_OBJECT
public:
    //! Everything one computation gives; a field is empty when its part failed or was not reached.
    struct Figures {
        std::optional<workspace::WorkspaceVolume> position;
        std::optional<workspace::WorkspaceVolume> orientation;
        std::optional<workspace::DexterityResult> dexterity;
        Problems problems;    //!< of the parts that failed
        double tolerance = 0; //!< the relative error these figures were computed to
    };

    //! Figures of `document`, shown in `units` (relabelled when they change, without going stale).
    AnalysisPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);
    ~AnalysisPanel() override;

    //! Start a computation of the document now (Compute). `tolerance` relative standard error [unitless].
    void compute();
    void cancel();
    [[nodiscard]] bool isRunning() const;
    //! The latest figures on show (coarse or final), or nullopt before the first.
    [[nodiscard]] const std::optional<Figures>& figures() const { return m_figures; }
    //! V*'s half-ranges as edited (x y z [m], rx ry rz [rad]).
    [[nodiscard]] Vector6 halfRanges() const;
    //! The text of the results, for tests and the status bar.
    [[nodiscard]] QString resultText() const;

signals:
    //! A computation has delivered its final figures (or stopped).
    void computed();

private:
    void show(const Figures& figures, bool final);
    void markStale();
    //! Show the region's spin boxes in the current units (same SI values, no staleness) and the figures.
    void applyUnits();

    DesignDocument* m_document;
    const DisplayUnits& m_units;
    std::array<QDoubleSpinBox*, 6> m_region{};
    std::array<double, 6> m_half{}; //!< V*'s half-ranges as set [m, rad] (the boxes show them rounded)
    QComboBox* m_tolerance = nullptr;
    QPushButton* m_compute = nullptr;
    QPushButton* m_cancel = nullptr;
    QLabel* m_result = nullptr;
    QLabel* m_state = nullptr;
    std::optional<Figures> m_figures;
    bool m_stale = false;
    std::unique_ptr<WorkerPool> m_pool;
    JobRunner m_runner; // last: its jobs use m_pool; destroyed (stopped, joined) first
};

} // namespace stewart::widgets
