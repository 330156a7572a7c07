#pragma once
//! Ranking the entries of one kind by how far they miss the design's requirements, with a one-line summary
//! and advice (docs/catalogue.md "Ranking and advice"): what the `choose` command, the Components dock and
//! the report put above the verdicts.
//!
//! The shortfall of one reason (a check with a known figure) is the ratio of what is needed to what is
//! offered, taken at the entry's favourable end (the best product of a class):
//!   a ≥ check (force, stroke, bandwidth, speed, angle): r = requirement / best,
//!   a ≤ check (resolution, noise, backlash, the piezo's force-stroke line): r = best / requirement,
//! so r ≤ 1 when the entry meets it (or may, for a range), r > 1 by how many times it misses
//! (989.2 µm needed against a 70 µm stack: r = 14.13), and r = ∞ when nothing is offered where something
//! is needed. An entry's shortfall is the largest r over its known reasons (unknown and not-applicable ones
//! left out, counted as `unknown`); the reason that sets it is the binding requirement.
//!
//! Order: by verdict (pass, possible, unknown, fail: the verdict's own order), except that an entry with no
//! known figure at all (nothing to measure its distance by) comes last; within unknown, fewer unknown
//! figures first; then the smaller shortfall; then catalogue order.
#include "stewart/catalogue/verdicts.h"

#include <optional>
#include <string>
#include <vector>

namespace stewart::catalogue {

//! The shortfall r of `reason` at the entry's favourable end [unitless] (header comment); nullopt when the
//! figure is unknown or the check does not apply; +∞ when the entry offers nothing (0) where a positive
//! requirement is needed, or a ≤ check's allowance is not positive and the figure exceeds it.
std::optional<double> reasonShortfall(const Reason& reason);

//! The margin of `reason` at the entry's conservative end [unitless]: best/requirement − 1 for a ≥ check,
//! 1 − worst/requirement for a ≤ check, using the worst end; +0.02 = 2 % to spare, −0.93 = 93 % short.
//! nullopt when unknown, not applicable, or the requirement is not positive.
std::optional<double> reasonMargin(const Reason& reason);

//! One entry in the ranking.
struct Candidate {
    const Verdict* verdict = nullptr; //!< into the verdicts ranked (which must outlive the ranking)
    std::optional<double> shortfall;  //!< the largest r over the known reasons [unitless]; nullopt: none
    int binding = -1;                 //!< index into verdict->reasons of the reason with that r, or −1
    int unknown = 0;                  //!< reasons whose figure the entry lacks
};

//! The entries of one kind, best first, and what to do about them.
struct Ranking {
    Kind kind = Kind::Actuators;
    std::vector<Candidate> candidates; //!< best first (header comment)
    int passing = 0;                   //!< entries whose verdict is pass
    int possible = 0;                  //!< ... possible (depends on the product)
    int unknown = 0;                   //!< ... unknown (a figure missing, none failing)
    int failing = 0;                   //!< ... fail
    //! One line: "No actuator in the catalogue meets every requirement; closest: piezodrive-sa070742
    //! (stroke 70 µm against 989.2 µm needed, ×14.13 short); 4 cannot be judged (figures missing)."
    std::string summary;
    //! What would change the outcome, one line each: the closest failing entry's missed requirements,
    //! largest first, each with the value it must be relaxed to and the design rows that set it; the
    //! entries that meet that binding requirement; the entries not ruled out for lack of figures.
    std::vector<std::string> advice;
};

//! The ranking of the verdicts of `kind` in `verdicts` (any order; other kinds are skipped).
Ranking rankCandidates(const std::vector<Verdict>& verdicts, Kind kind);

//! The ranking of every kind present in `verdicts`, in the kinds' order (actuators, sensors, joints,
//! materials).
std::vector<Ranking> rankAllKinds(const std::vector<Verdict>& verdicts);

//! The design rows that set the requirement of check `check` ("requirements.linear_travel_pp,
//! requirements.angular_travel_pp" for `stroke`), or "" when none does.
std::string requirementRows(const std::string& check);

//! The mark of a level for one line of a verdict: ✓ pass, ~ possible, ? unknown, ✗ fail, – not applicable.
std::string levelMark(Level level);

//! One reason as one scannable line: mark, check, offered against needed (≥) or allowed (≤) with units, and
//! the margin or shortfall: "✗ stroke: 70 µm offered, 989.2 µm needed ((1 + m_s) s_req): ×14.13 short",
//! "✓ force_box: 900 N offered, 880.6 N needed (F_box): +2.2 %", "? resolution: not given, 824.4 nm
//! allowed (ε s_req)", "– speed: not applicable (direct drive: ...)". The note and source are left to
//! formatReason.
std::string formatReasonLine(const Reason& reason);

//! "×14.13" for a shortfall, "×∞" for an infinite one.
std::string formatShortfall(double shortfall);

} // namespace stewart::catalogue
