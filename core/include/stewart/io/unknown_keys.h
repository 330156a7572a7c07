#pragma once
//! Unknown keys of a design file. They are kept and written back (docs/conventions.md), but a key this
//! version does not know is often a typo (`payload.mas`), so readers warn about each one, naming the key
//! and the nearest known key. Keys beginning with `x_` are deliberate extensions and draw no warning.

#include "stewart/io/design_file.h"

#include <string>
#include <vector>

namespace stewart {

//! Every key path a design file of this version may hold (`payload.mass`, `geometry.base_joints`, ...;
//! arrays by their own key, `payload.inertia`).
const std::vector<std::string>& knownDesignKeys();

//! The candidate nearest `name` (fewest edits: insertions, deletions, substitutions) when it is close, at
//! most a third of its length edited; "" when none is (the "did you mean" of the warnings below and of the
//! Python module's parameter names).
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);

//! One warning per unknown key of `file.document` (not descending into an unknown object), with `source` as
//! the problem's file: path = the key's JSON path, message = "unknown key, kept as it is; did you mean
//! `payload.mass`?" (the suggestion only when a known key is close: at most a third of its length edited).
Problems unknownKeyWarnings(const DesignFile& file, const std::string& source);

} // namespace stewart
