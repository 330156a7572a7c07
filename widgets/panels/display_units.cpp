#include "stewart/widgets/panels/display_units.h"

namespace stewart::widgets {

DisplayUnits::DisplayUnits(UnitSystem system, QObject* parent) : QObject(parent), m_system(system) {}

void DisplayUnits::setSystem(UnitSystem system) {
    if (system == m_system)
        return;
    m_system = system;
    emit changed(system);
}

} // namespace stewart::widgets
