// The component choices with their verdicts (catalogue/verdicts.h): the chosen entries with every reason,
// then each kind's ranking (catalogue/ranking.h: its summary line and advice) and its entries, best first,
// with their verdict and the reason that decides it.
#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/ranking.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/report/format.h"
#include "stewart/report/sections.h"

#include <string>

namespace stewart::report {
namespace {

using catalogue::Level;

//! The first reason at the entry's verdict level (the one that decides it), as text; "" when none.
std::string decidingReason(const catalogue::Verdict& v) {
    for (const auto& r : v.reasons)
        if (r.level == v.level)
            return catalogue::formatReason(r);
    return {};
}

Cell levelCell(Level level) {
    const std::string name(enumName(level));
    if (level == Level::Pass)
        return verdictCell(true, name);
    if (level == Level::Fail)
        return verdictCell(false, name);
    return textCell(name);
}

} // namespace

Section componentsSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    const catalogue::Catalogue cat = catalogue::loadCatalogues();
    if (cat.entries.empty()) {
        section.blocks.push_back(Paragraph{"No component catalogue could be read (" +
                                           catalogue::shippedCatalogueFolder().string() +
                                           "), so there are no verdicts to show."});
        return section;
    }
    const catalogue::VerdictSettings settings;
    const std::vector<catalogue::Verdict> verdicts = catalogue::componentVerdicts(design, cat, settings);

    // The chosen entries, every reason.
    if (design.components.empty()) {
        section.blocks.push_back(Paragraph{"No components chosen: the design names no catalogue entry "
                                           "(stewart-cli choose, or the Components view, records one)."});
    } else {
        for (const auto& [kind_name, choice] : design.components) {
            const auto kind = enumFromName<catalogue::Kind>(kind_name);
            const catalogue::Entry* entry = kind ? cat.find(*kind, choice.id) : nullptr;
            const catalogue::Verdict* verdict = nullptr;
            for (const auto& v : verdicts)
                if (v.entry == entry)
                    verdict = &v;
            if (!entry || !verdict) {
                section.blocks.push_back(Paragraph{"Chosen " + kind_name + ": " + choice.id + " (catalogue " +
                                                   choice.catalogue +
                                                   ") is not in the catalogues read, so it is not judged."});
                continue;
            }
            section.blocks.push_back(Heading{"Chosen " + kind_name + ": " + entry->name});
            Table t{.header = {"check", "reason", "verdict"},
                    .caption = entry->name + " (" + entry->id + ", " + entry->catalogue +
                               " catalogue): verdict " + std::string(enumName(verdict->level))};
            for (const auto& r : verdict->reasons)
                t.rows.push_back(
                    {textCell(r.check), textCell(catalogue::formatReason(r)), levelCell(r.level)});
            section.blocks.push_back(std::move(t));
        }
    }

    // Every entry of each kind, ranked, with the reason that decides its verdict.
    for (const catalogue::Ranking& ranking : catalogue::rankAllKinds(verdicts)) {
        const catalogue::Kind kind = ranking.kind;
        const std::string kind_name(enumName(kind));
        section.blocks.push_back(Paragraph{ranking.summary});
        for (const std::string& a : ranking.advice)
            section.blocks.push_back(Paragraph{"• " + a});
        Table t{.header = {"entry", "technology", "verdict", "deciding reason"},
                .caption = "Every entry of the " + kind_name +
                           " catalogues read, against this design (stroke margin " +
                           formatNumber(settings.stroke_margin * 100, 3) + " %, resonances ≥ " +
                           formatNumber(settings.resonance_factor, 3) + " × bandwidth, ΔT " +
                           formatNumber(settings.temperature_change, 3) + " K), best first"};
        for (const catalogue::Candidate& c : ranking.candidates) {
            const catalogue::Verdict& v = *c.verdict;
            t.rows.push_back({textCell(v.entry->name), textCell(v.entry->technology), levelCell(v.level),
                              textCell(decidingReason(v))});
        }
        if (!t.rows.empty())
            section.blocks.push_back(std::move(t));
    }
    if (!cat.errors.empty())
        section.blocks.push_back(Paragraph{std::to_string(cat.errors.size()) +
                                           " catalogue entries or files could not be read and are left out "
                                           "(stewart-cli choose lists them)."});
    return section;
}

} // namespace stewart::report
