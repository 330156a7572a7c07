#pragma once
//! The pose panel: six sliders with spin boxes for the displacement of the platform from its home pose
//! (x, y, z − h in µm or mm; rx, ry, rz in mrad or deg), a range control that sets what a slider spans (from
//! the study's ±20 µm / ±1.5 mrad travel up to ±100 mm / ±30 deg), and Home and Centre buttons.
//!
//! Each slider spans centre ± range. "Centre" moves the slider centres to the current pose, so the range can
//! be narrowed around any pose; "Home" returns to the home pose and centres the sliders on it.
//!
//! The "Drive" choice switches between the pose coordinates and the six leg lengths (LegLengthPanel: the
//! platform follows the leg lengths through the forward kinematics, and every assembly mode is listed). The
//! range control sets the leg sliders' span too.

#include "stewart/support/units.h"
#include "stewart/widgets/document/design_document.h"

#include <QWidget>

#include <array>

class QComboBox;
class QHBoxLayout;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QStackedWidget;

namespace stewart::widgets {

class DisplayUnits;

class LegLengthPanel;

class PosePanel : public QWidget {
    Q_OBJECT
public:
    //! One choice of the range control. It is shown as its two ranges in the units the spin boxes use with
    //! it, under the window's unit system ("±20 µm, ±1.5 mrad", under SI "±2e-05 m, ±0.0015 rad"), and
    //! its note.
    struct RangePreset {
        const char* note;     //!< after the ranges ("study travel"), or nullptr
        double linear_range;  //!< half-span of the x, y, z sliders [m]
        bool micrometres;     //!< show x, y, z in µm (else mm)
        double angular_range; //!< half-span of the rx, ry, rz sliders [rad]
        bool milliradians;    //!< show rx, ry, rz in mrad (else deg)
    };
    static const std::array<RangePreset, 5>& rangePresets();
    //! `preset` as the range control shows it under `system`.
    static QString presetLabel(const RangePreset& preset, UnitSystem system);
    //! Index of the preset used by default (±50 mm / ±10 deg).
    static constexpr int kDefaultRangePreset = 3;
    //! Slider positions on each side of the centre.
    static constexpr int kHalfPositions = 1000;

    //! The pose of `document`, shown in `units` (the spin boxes relabel when they change; the pose stays).
    PosePanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);

    [[nodiscard]] QSlider* slider(int coordinate) const {
        return m_rows[static_cast<std::size_t>(coordinate)].slider;
    }
    [[nodiscard]] QDoubleSpinBox* spinBox(int coordinate) const {
        return m_rows[static_cast<std::size_t>(coordinate)].spin;
    }
    [[nodiscard]] QComboBox* rangeBox() const { return m_range; }
    [[nodiscard]] int rangePreset() const;
    void setRangePreset(int index);
    //! Offset [m or rad] that slider position `position` of `coordinate` stands for.
    [[nodiscard]] double sliderValue(int coordinate, int position) const;

    //! What the sliders drive.
    enum class Drive { Pose, LegLengths };
    [[nodiscard]] Drive drive() const;
    void setDrive(Drive drive);
    [[nodiscard]] QComboBox* driveBox() const { return m_drive; }
    [[nodiscard]] LegLengthPanel* legLengthPanel() const { return m_legs; }

public slots:
    //! Centre the slider ranges on the current pose.
    void centreRanges();
    //! Go to the home pose and centre the sliders on it.
    void goHome();

signals:
    void rangePresetChanged(int index);

private:
    struct Row {
        QLabel* label = nullptr;
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        double centre = 0.0; //!< offset at the slider's middle [m or rad]
        quint64 gesture = 0;
    };
    [[nodiscard]] double range(int coordinate) const;
    [[nodiscard]] double scale(int coordinate) const;
    //! The drive and range choices, Home and Centre.
    QHBoxLayout* buildTopBar();
    //! The six pose rows: translations on the left, rotations on the right.
    QWidget* buildPosePage();
    void applyUnits();
    //! The range control's texts in the current unit system.
    void relabelPresets();
    //! The range control's tool tip: the current choice in full, and what it does.
    void showRangeTip();
    void refresh();

    DesignDocument* m_document;
    const DisplayUnits& m_units;
    std::array<Row, 6> m_rows;
    QComboBox* m_range = nullptr;
    QPushButton* m_home = nullptr;
    QPushButton* m_centre = nullptr;
    QComboBox* m_drive = nullptr;
    QStackedWidget* m_pages = nullptr;
    LegLengthPanel* m_legs = nullptr;
};

} // namespace stewart::widgets
