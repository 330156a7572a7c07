//! The ranking of catalogue entries (catalogue/ranking.h, docs/catalogue.md "Ranking and advice"): closed
//! cases built by hand (a passing entry ranks first whatever the catalogue order, one with no known figure
//! last; failing entries by their
//! shortfall needed/offered; the shortfall of ≥ and ≤ checks and of a range at its favourable end; the
//! advice names the binding requirement and the value to relax it to), then the study's design against the
//! shipped catalogue: no actuator passes, the piezo stacks miss the stroke by 989.2 / 70, the voice coil the
//! force by 880.6 / 43.1.

#include "stewart/catalogue/ranking.h"
#include "stewart/test/random_designs.h"

#include <QtTest/QtTest>

#include <cmath>
#include <deque>

using namespace stewart;
using namespace stewart::catalogue;

namespace {

//! A reason of a ≥ (at_least) or ≤ check with its level as verdicts.cpp would set it.
Reason reason(const std::string& check, std::optional<double> worst, std::optional<double> best,
              bool at_least, double requirement, const std::string& unit = "m") {
    Reason r;
    r.check = check;
    r.figure = check;
    r.worst = worst;
    r.best = best;
    r.at_least = at_least;
    r.requirement_name = check + "_req";
    r.requirement = requirement;
    r.unit = unit;
    auto ok = [&](double x) { return at_least ? x >= requirement : x <= requirement; };
    r.level = !worst              ? Level::Unknown
              : ok(*worst)        ? Level::Pass
              : best && ok(*best) ? Level::Possible
                                  : Level::Fail;
    return r;
}

//! Entries must outlive the verdicts (a deque keeps their addresses).
struct Fixture {
    std::deque<Entry> entries;
    std::vector<Verdict> verdicts;
    void add(const std::string& id, const std::string& technology, std::vector<Reason> reasons) {
        Entry& e = entries.emplace_back();
        e.kind = Kind::Actuators;
        e.id = id;
        e.technology = technology;
        Verdict v;
        v.entry = &e;
        v.reasons = std::move(reasons);
        Level worst = Level::NotApplicable;
        for (const Reason& r : v.reasons)
            if (r.level != Level::NotApplicable &&
                (worst == Level::NotApplicable || static_cast<int>(r.level) > static_cast<int>(worst)))
                worst = r.level;
        v.level = worst;
        verdicts.push_back(std::move(v));
    }
};

std::vector<std::string> order(const Ranking& k) {
    std::vector<std::string> ids;
    for (const Candidate& c : k.candidates)
        ids.push_back(c.verdict->entry->id);
    return ids;
}

} // namespace

class TestCatalogueRanking : public QObject {
    Q_OBJECT
private slots:
    void shortfallOfOneReason();
    void passingEntryRanksFirst();
    void failingEntriesByShortfall();
    void adviceNamesTheBindingRequirement();
    void studyDesignAgainstTheShippedCatalogue();
};

void TestCatalogueRanking::shortfallOfOneReason() {
    // ≥: needed / offered, at the favourable (high) end of a range.
    QCOMPARE(*reasonShortfall(reason("stroke", 7e-6, 70e-6, true, 989.2e-6)), 989.2e-6 / 70e-6);
    // ≤: offered / allowed, at the favourable (low) end.
    QCOMPARE(*reasonShortfall(reason("resolution", 2e-6, 1e-6, false, 0.5e-6)), 2.0);
    QVERIFY(*reasonShortfall(reason("stroke", 2e-3, 2e-3, true, 1e-3)) <= 1.0);
    QVERIFY(std::isinf(*reasonShortfall(reason("stroke", 0.0, 0.0, true, 1e-3))));
    QVERIFY(!reasonShortfall(reason("stroke", std::nullopt, std::nullopt, true, 1e-3)));
    // The margin is at the conservative end: a range 0.9–1.1 of the need has −10 %.
    QVERIFY(std::abs(*reasonMargin(reason("force_box", 90.0, 110.0, true, 100.0, "N")) + 0.1) < 1e-12);
    QVERIFY(std::abs(*reasonMargin(reason("resolution", 1e-6, 1e-6, false, 4e-6)) - 0.75) < 1e-12);
}

void TestCatalogueRanking::passingEntryRanksFirst() {
    Fixture f;
    f.add("unknown-one", "a", {reason("stroke", std::nullopt, std::nullopt, true, 1e-3)}); // nothing known
    f.add("unknown-some", "e",
          {reason("stroke", 2e-3, 2e-3, true, 1e-3), reason("speed", std::nullopt, std::nullopt, true, 1.0)});
    f.add("fails-a-bit", "b", {reason("stroke", 0.9e-3, 0.9e-3, true, 1e-3)});
    f.add("passes", "c",
          {reason("stroke", 2e-3, 2e-3, true, 1e-3), reason("force_box", 120.0, 120.0, true, 100.0, "N")});
    f.add("may-pass", "d", {reason("stroke", 0.5e-3, 1.5e-3, true, 1e-3)});
    const Ranking k = rankCandidates(f.verdicts, Kind::Actuators);
    QCOMPARE(order(k),
             (std::vector<std::string>{"passes", "may-pass", "unknown-some", "fails-a-bit", "unknown-one"}));
    QCOMPARE(k.passing, 1);
    QCOMPARE(k.possible, 1);
    QCOMPARE(k.unknown, 2);
    QCOMPARE(k.failing, 1);
    QVERIFY2(k.summary.rfind("1 actuator meets every requirement; best: passes", 0) == 0, k.summary.c_str());
    // Its tightest requirement: force_box, 20 % to spare (stroke has 100 %).
    QVERIFY2(k.summary.find("tightest: force_box, 20 % to spare") != std::string::npos, k.summary.c_str());
    QVERIFY(k.advice.empty()); // nothing to relax when one passes
}

void TestCatalogueRanking::failingEntriesByShortfall() {
    Fixture f;
    f.add("far", "a", {reason("force_box", 43.0, 43.0, true, 880.6, "N")}); // ×20.5
    f.add("near", "b", {reason("stroke", 70e-6, 70e-6, true, 989.2e-6)});   // ×14.1
    f.add("nearest", "c",
          {reason("speed", 1.0, 1.0, true, 1.3, "m/s"), reason("stroke", 2e-3, 2e-3, true, 1e-3)}); // ×1.3
    f.add("worst", "d", {reason("stroke", 0.0, 0.0, true, 1e-3)});                                  // ∞
    const Ranking k = rankCandidates(f.verdicts, Kind::Actuators);
    QCOMPARE(order(k), (std::vector<std::string>{"nearest", "near", "far", "worst"}));
    QCOMPARE(*k.candidates[0].shortfall, 1.3);
    QCOMPARE(k.candidates[0].binding, 0); // speed, not the stroke that passes
    QVERIFY2(k.summary.rfind("No actuator in the catalogue meets every requirement; closest: nearest (speed",
                             0) == 0,
             k.summary.c_str());
}

void TestCatalogueRanking::adviceNamesTheBindingRequirement() {
    Fixture f;
    f.add("stack", "piezoelectric",
          {reason("force_box", 1800.0, 1800.0, true, 880.6, "N"),
           reason("stroke", 70e-6, 70e-6, true, 989.2e-6)});
    f.add("stepper", "piezoelectric_stepper",
          {reason("stroke", 10e-3, 10e-3, true, 989.2e-6),
           reason("speed", 0.5e-3, 0.5e-3, true, 1.295, "m/s")});
    f.add("hydraulic", "hydraulic", {reason("stroke", std::nullopt, std::nullopt, true, 989.2e-6)});
    const Ranking k = rankCandidates(f.verdicts, Kind::Actuators);
    QVERIFY(!k.advice.empty());
    // The closest failing entry is the stack; its binding requirement is the stroke, relaxed to 70 µm.
    const std::string& first = k.advice.front();
    QVERIFY2(first.find("To choose stack: relax stroke") == 0, first.c_str());
    QVERIFY2(first.find("from 989.2 µm to 70 µm") != std::string::npos, first.c_str());
    QVERIFY2(first.find("requirements.linear_travel_pp") != std::string::npos, first.c_str());
    // The kind that meets the stroke, and the entry that cannot be judged yet.
    bool met = false, open = false;
    for (const std::string& a : k.advice) {
        met = met || a.find("stroke is met by stepper (piezoelectric_stepper, misses speed") == 0;
        open = open || (a.find("Not ruled out") == 0 &&
                        a.find("hydraulic (hydraulic, 1 figure missing)") != std::string::npos);
    }
    QVERIFY(met);
    QVERIFY(open);
}

void TestCatalogueRanking::studyDesignAgainstTheShippedCatalogue() {
    const Design d = tabletopDesign();
    const Catalogue c = loadCatalogues();
    const std::vector<Verdict> verdicts = componentVerdicts(d, c, {}, Kind::Actuators);
    const Ranking k = rankCandidates(verdicts, Kind::Actuators);
    QCOMPARE(k.passing, 0);
    QVERIFY2(k.summary.rfind("No actuator in the catalogue meets every requirement; closest: ", 0) == 0,
             k.summary.c_str());
    // The stacks miss the stroke: (1 + m_s) s_req = 989.2 µm against the 70 µm of the longest stack.
    const Candidate* stack = nullptr;
    const Candidate* coil = nullptr;
    for (const Candidate& cand : k.candidates) {
        if (cand.verdict->entry->id == "piezodrive-sa070742")
            stack = &cand;
        if (cand.verdict->entry->id == "voice-coil")
            coil = &cand;
    }
    QVERIFY(stack && coil);
    const Reason& s = stack->verdict->reasons[static_cast<size_t>(stack->binding)];
    QCOMPARE(s.check, std::string("stroke"));
    QVERIFY(std::abs(*stack->shortfall - s.requirement / 70e-6) < 1e-9);
    QVERIFY(std::abs(s.requirement - 989.2e-6) < 0.1e-6);
    const Reason& f = coil->verdict->reasons[static_cast<size_t>(coil->binding)];
    QCOMPARE(f.check, std::string("force_box"));
    QVERIFY(std::abs(*coil->shortfall - f.requirement / 43.1) < 0.05);
    // Failing entries come in order of shortfall.
    std::optional<double> last;
    for (const Candidate& cand : k.candidates)
        if (cand.verdict->level == Level::Fail) {
            QVERIFY(!last || *cand.shortfall >= *last);
            last = cand.shortfall;
        }
}

QTEST_APPLESS_MAIN(TestCatalogueRanking)
#include "test_catalogue_ranking.moc"
