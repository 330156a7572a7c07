#pragma once
//! The Dynamics dock's request rows: the reference (kind step, sine or chirp; axis; amplitude in the display
//! units of the axis; frequency or sweep [Hz]) and the simulated duration (ms, s under SI). Their ranges are
//! the core's request limits (control/request_limits.h). A unit switch relabels the amplitude and the
//! duration and keeps their SI values.

#include "stewart/control/reference.h"
#include "stewart/model/design.h"
#include "stewart/support/units.h"
#include "stewart/widgets/panels/format.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;

namespace stewart::widgets {

//! The unit of a reference amplitude or tracking error on pose axis `axis` (0..5): µm or µrad, m or rad
//! under SI.
DisplayUnit dynamicsAxisUnit(int axis, UnitSystem system);
//! Leg-length errors and strokes: µm (m under SI).
DisplayUnit dynamicsLengthUnit(UnitSystem system);
//! Times of a run in engineering units: ms (a run lasts milliseconds).
DisplayUnit dynamicsTimeUnit();
//! Times of a run in `system`: ms in engineering units, s under SI (the duration box follows it).
DisplayUnit dynamicsTimeUnit(UnitSystem system);

class DynamicsReferenceForm : public QWidget {
    Q_OBJECT
public:
    //! The defaults follow `design`'s requirements: a step of a tenth of the linear travel, a sine at the
    //! required bandwidth (a sweep to twice it), 20 ms.
    DynamicsReferenceForm(const Design& design, UnitSystem system, QWidget* parent = nullptr);

    [[nodiscard]] QComboBox* kindBox() const { return m_kind; }
    [[nodiscard]] QComboBox* axisBox() const { return m_axis; }
    [[nodiscard]] QDoubleSpinBox* amplitudeBox() const { return m_amplitude; }
    [[nodiscard]] QDoubleSpinBox* frequencyBox() const { return m_frequency; }
    [[nodiscard]] QDoubleSpinBox* frequencyEndBox() const { return m_frequencyEnd; }
    [[nodiscard]] QDoubleSpinBox* durationBox() const { return m_duration; }

    //! The reference the rows describe, offset from `start` [m, rad].
    [[nodiscard]] control::Reference reference(const Pose& start) const;
    //! The simulated time [s].
    [[nodiscard]] double duration() const;
    //! Show the amplitude and the duration in `system`'s units, keeping their SI values.
    void setUnitSystem(UnitSystem system);

private:
    void buildReferenceRow(QFormLayout* form);
    void buildFrequencyRows(QFormLayout* form, const Design& design);
    void updateAmplitudeUnit(double si_amplitude);
    //! Show the duration `si_duration` [s] in m_system's time unit.
    void updateDurationUnit(double si_duration);
    [[nodiscard]] double amplitudeSI() const;

    UnitSystem m_system;
    int m_shownAxis = 2; //!< the axis whose unit the amplitude box shows
    QComboBox* m_kind = nullptr;
    QComboBox* m_axis = nullptr;
    QDoubleSpinBox* m_amplitude = nullptr;
    QDoubleSpinBox* m_frequency = nullptr;
    QDoubleSpinBox* m_frequencyEnd = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
};

} // namespace stewart::widgets
