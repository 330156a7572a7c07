#pragma once
//! What people read on the workspace heat map: the axes they may choose (the six pose coordinates and the
//! rows of the parameter table), each axis's unit and default range, the metrics' names and units, and the
//! reasons a cell is not reachable. Values stay SI everywhere else; only these functions turn them into mm,
//! deg, kN, % and words. Nothing here prints "nan" or "inf".
//!
//! The metrics' symbols, titles, descriptions and dimensions are the core's kMapMetricSpecs
//! (workspace/cell.h), the units its unit table (support/units.h), in the `system` every function is given
//! (a DisplayUnits' system).

#include "stewart/widgets/panels/format.h"
#include "stewart/workspace/map.h"

#include <QString>

#include <vector>

namespace stewart::widgets {

class DesignDocument;

//! Every axis a heat map may use for `design`: x y z rx ry rz, then the design parameters in the parameter
//! table's order (symmetric-only parameters only for a symmetric design). Range and count are not set.
std::vector<workspace::MapAxis> heatmapAxisChoices(const Design& design);

//! The axis named `name` (a pose coordinate or a parameter name) spanning its default range around the
//! document's current value, with `count` values: ±100 mm for x y z, ±20 deg for rx ry rz (z absolute:
//! centred on the current height), the parameter table's slider range for a parameter. Nullopt for an
//! unknown name.
std::optional<workspace::MapAxis> defaultHeatmapAxis(std::string_view name, const DesignDocument& document,
                                                     int count);

//! The axis's value in the document now: the pose coordinate of `pose()` (z absolute) or the parameter
//! [SI].
double currentAxisValue(const workspace::MapAxis& axis, const DesignDocument& document);

//! Unit of an axis under `system`: mm (m) for x y z, deg (rad) for rx ry rz, the parameter table's display
//! unit.
DisplayUnit heatmapAxisUnit(const workspace::MapAxis& axis, UnitSystem system);
//! "x", "rz", "Base radius r_b".
QString heatmapAxisLabel(const workspace::MapAxis& axis);
//! "x [mm]", "Base radius r_b [mm]".
QString heatmapAxisTitle(const workspace::MapAxis& axis, UnitSystem system);

//! Short symbol of a metric: "1/κ₂", "1/κ_F", "|det J′|", "F_max (box)", "stroke used", "clearance".
QString metricSymbol(workspace::MapMetric metric);
//! One line naming the metric: "Inverse condition number 1/κ₂ of J′".
QString metricTitle(workspace::MapMetric metric);
//! One sentence for a tooltip, naming the core's metric key.
QString metricDescription(workspace::MapMetric metric);
//! Unit of a metric for values up to `largest` in magnitude [SI], by its spec's dimension: no symbol for
//! unitless ratios, % for fractions (stroke_used), the length unit of `system` (mm or m) for leg_clearance,
//! N below 1 kN else kN for actuator forces (a force's size, not a unit system's choice).
DisplayUnit metricDisplayUnit(workspace::MapMetric metric, double largest, UnitSystem system);
//! `value` [SI] in `unit` with 4 significant digits and the unit ("0.4321", "0.880 kN"), or `missing`
//! when it does not exist.
QString formatMetricValue(double value, const DisplayUnit& unit,
                          const QString& missing = QStringLiteral("—"));

//! "leg too short", "leg too long", "joint angle", "leg interference", "singular", "invalid design".
QString reasonLabel(workspace::Reason reason);
//! What the reason means, naming the limit (workspace::reasonLimit) from the parameter table, with its value
//! in `design` when given ("a leg is longer than leg_length_max = 400.0 mm").
QString reasonDescription(workspace::Reason reason, const Design* design, UnitSystem system);

} // namespace stewart::widgets
