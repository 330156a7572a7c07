#pragma once
//! The Dynamics dock's summary as rich text: the stale note, why anything was not computed, the bandwidth
//! verdict, the run's status, the peak force verdict, the step figures, the last tuning's note. Formats only;
//! every number comes from the run.

#include "stewart/support/units.h"
#include "stewart/widgets/dynamics/dynamics_controller.h"

#include <QString>

namespace stewart::widgets {

//! The summary of `run` (nullptr: none yet) in `system`'s units.
QString dynamicsSummaryHtml(const DynamicsRun* run, bool stale, const QString& tuneNote, UnitSystem system);

} // namespace stewart::widgets
