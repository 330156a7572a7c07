#pragma once
//! The pose panel's "Leg lengths" mode: six sliders with spin boxes for the leg lengths ℓ_1..ℓ_6 [shown in
//! mm] that drive the platform through the core's forward kinematics, and the list of every assembly mode
//! for the current lengths.
//!
//! - A slider or a typed length moves the platform along the straight path of leg lengths from the current
//!   ones with the current assembly mode kept (DesignDocument::driveLegLengths, the core's
//!   followAssemblyMode): it never jumps to another mode, and it stops short of a singularity, saying so.
//! - The warning line says how close the pose is to a singularity: from κ_2(J') > kWarningCondition on, and
//!   where a drive stopped (κ_2 above the core's limit, det J changing sign, the mode ceasing to be real).
//! - The assembly-mode table lists every real pose with the current lengths (the core's assemblyModes, run in
//!   the background while the panel is shown): pose, sign of det J, κ_2, whether it is reachable. The row of
//!   the current pose is marked; selecting another row moves the platform to that mode (undoable).
//!
//! Each slider spans centre ± the range chosen in the pose panel; the centres are the home lengths until
//! "Centre" moves them to the current lengths.

#include "stewart/kinematics/assembly_modes.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"

#include <QWidget>

#include <array>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTableWidget;

namespace stewart::widgets {

class DisplayUnits;

class LegLengthPanel : public QWidget {
    Q_OBJECT
public:
    //! Slider positions on each side of the centre.
    static constexpr int kHalfPositions = 1000;
    //! From this κ_2 of J' on, the warning line says the pose approaches a singularity [unitless]. The drive
    //! itself stops at the core's ContinuationOptions::condition_number_2_limit (1e4).
    static constexpr double kWarningCondition = 1e3;

    //! Leg lengths of `document` in `units` (relabelled when they change).
    LegLengthPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);

    [[nodiscard]] QSlider* slider(int leg) const { return m_rows[static_cast<std::size_t>(leg)].slider; }
    [[nodiscard]] QDoubleSpinBox* spinBox(int leg) const {
        return m_rows[static_cast<std::size_t>(leg)].spin;
    }
    [[nodiscard]] QLabel* warningLabel() const { return m_warning; }
    [[nodiscard]] QTableWidget* modesTable() const { return m_table; }
    [[nodiscard]] QLabel* modesSummary() const { return m_summary; }
    //! The modes listed in the table (row order: the core's one order, assemblyModeBefore, as `fk --all`),
    //! from the last finished computation.
    [[nodiscard]] const std::vector<AssemblyMode>& modes() const { return m_modes; }
    //! Row of the current pose in the table, or −1 when it is not listed (yet).
    [[nodiscard]] int currentModeRow() const;
    //! An assembly-mode computation is running or waiting.
    [[nodiscard]] bool modesPending() const { return m_runner.isBusy(); }

    //! Half-span of every slider [m]; `fine` shows lengths to 0.1 µm instead of 1 µm.
    void setRange(double half_span, bool fine);
    //! Length [m] that slider position `position` of leg `leg` (0..5) stands for.
    [[nodiscard]] double sliderValue(int leg, int position) const;

    //! Drive the platform to `lengths` (leg 1..6) [m] keeping its assembly mode; the warning line tells
    //! where it stopped if it did.
    DesignDocument::LegDrive driveTo(const Vector6& lengths, quint64 gesture = 0);

public slots:
    //! Centre the sliders on the current leg lengths.
    void centreRanges();
    //! Centre the sliders on the home leg lengths.
    void centreOnHome();
    //! Move the platform to the assembly mode of table row `row` (undoable).
    void selectMode(int row);
    //! Recompute the assembly modes for the current lengths (in the background).
    void refreshModes();

signals:
    //! The table shows the modes of the current lengths (a computation finished).
    void modesUpdated();

protected:
    void showEvent(QShowEvent* event) override;

private:
    struct Row {
        QLabel* label = nullptr;
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        double centre = 0.0; //!< length at the slider's middle [m]
        quint64 gesture = 0;
    };
    void drive(int leg, double length, quint64 gesture);
    void refresh();
    void showWarning(const DesignDocument::LegDrive* drive);
    void showModes();
    //! The assembly-mode table (m_table), its headers in the current units.
    QTableWidget* buildModesTable();
    void setTableHeaders();
    //! Follow the document (evaluation, replacement, design) and the display units.
    void connectDocument();

    DesignDocument* m_document;
    const DisplayUnits& m_units;
    bool m_fine = false; //!< the spin boxes show a decimal more (the fine pose ranges)
    std::array<Row, 6> m_rows;
    double m_halfSpan = 50e-3; //!< [m]
    QLabel* m_warning = nullptr;
    QLabel* m_summary = nullptr;
    QTableWidget* m_table = nullptr;
    std::vector<AssemblyMode> m_modes;
    AssemblyModesResult m_result;
    Vector6 m_modesLengths = Vector6::Constant(-1.0); //!< lengths the table is for (or being computed) [m]
    DesignDocument::LegDrive m_lastDrive;
    bool m_lastDriveShown = false;
    JobRunner m_runner; // last: destroyed (stopped, joined) first
};

} // namespace stewart::widgets
