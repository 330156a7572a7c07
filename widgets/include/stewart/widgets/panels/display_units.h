#pragma once
//! The GUI's one display-unit choice (View > Units), as a value that the main window owns and every panel
//! subscribes to: no process-wide global. `changed` fires only when the system really changes, so a panel
//! reformats its figures and relabels its controls without touching the document (a unit switch is not an
//! edit: nothing is marked modified, no result goes stale).
//!
//! The units themselves (symbol, scale, decimals per dimension) come from the core's unit table
//! (support/units.h); format.h turns them into DisplayUnit values for a given UnitSystem.

#include "stewart/support/units.h"

#include <QObject>

namespace stewart::widgets {

class DisplayUnits : public QObject {
    Q_OBJECT
public:
    explicit DisplayUnits(UnitSystem system = UnitSystem::Engineering, QObject* parent = nullptr);

    [[nodiscard]] UnitSystem system() const { return m_system; }
    //! Sets the system; emits `changed` when it differs from the current one.
    void setSystem(UnitSystem system);

signals:
    void changed(stewart::UnitSystem system);

private:
    UnitSystem m_system;
};

} // namespace stewart::widgets
