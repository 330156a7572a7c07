#pragma once
//! JSON and CSV views of workspace results, shared by `stewart-cli map|workspace|dexterity` and the GUI's
//! export (docs/workspace.md): SI units, snake_case keys, arrays of rows, null for a value that does not
//! exist.

#include "stewart/io/design_file.h"
#include "stewart/support/number_text.h"
#include "stewart/workspace/dexterity.h"
#include "stewart/workspace/map.h"
#include "stewart/workspace/reachable.h"

#include <nlohmann/json.hpp>

#include <string>

namespace stewart {

//! The map as CSV: header `X,Y,METRIC,reason`, then one row per cell (rows of the grid in order, columns
//! within): both coordinates, the metric (empty when it does not exist) and the primary reason code (empty
//! when reachable). Values in SI.
std::string mapToCsv(const workspace::MapResult& result);
//! The same text handed to `sink` in pieces of about 64 KiB (the CSV of the largest map, 267 MB, is never
//! held whole: writeFileAtomically's streaming form writes it); stops when `sink` returns false.
void writeMapCsv(const workspace::MapResult& result, const TextSink& sink);

//! {metric, unit, x{name, unit, minimum, maximum, count, values}, y{...}, pose (array, or null = each
//! cell's home pose), values (arrays of rows, row = y), reasons (primary reason codes, null = reachable),
//! reachable_cells, reason_counts{code: cells}, complete}.
nlohmann::ordered_json mapToJson(const workspace::MapResult& result);
//! The same document as compact JSON text (what `stewart-cli map --json` prints), handed to `sink` in pieces
//! of about 64 KiB; numbers in the shortest form that reads back exactly; stops when `sink` returns false.
void writeMapJson(const workspace::MapResult& result, const TextSink& sink);

//! {kind, pose, volume, volume_unit, volume_error, bounding_box{coordinates, minimum, maximum},
//! sampling_box{...}, singular_fraction, singular_fraction_error, samples, reachable_samples,
//! singular_samples, evaluations, replicas, seed, tolerance, converged, cancelled}.
nlohmann::ordered_json workspaceToJson(const workspace::WorkspaceVolume& volume);

//! {region{pose, half_ranges}, kappa, dexterity_index, dexterity_index_error, mean_condition_number,
//! global_conditioning_index, global_conditioning_index_error, gci_domain, reachable_fraction, samples,
//! singular_samples, gci_samples, gci_reachable_samples, replicas, seed, tolerance, converged, cancelled}.
nlohmann::ordered_json dexterityToJson(const workspace::DexterityResult& result);

} // namespace stewart
