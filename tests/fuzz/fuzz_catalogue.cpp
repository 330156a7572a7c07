// Fuzz target: the catalogue reader (addCatalogueText) on any bytes. Beyond "no crash, no sanitizer report,
// no exception": every problem names its file and says what is wrong; every entry it loads has an id, and
// every quantity of it is finite with low ≤ high; and every loaded entry can be judged against the study's
// design (the verdicts, judgeEntry) and chosen into it (applyChoice) without a NaN in a reason.
#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/verdicts.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_catalogue: %s\n%s\n", what, detail.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stewart;
    using namespace stewart::catalogue;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Catalogue c;
    addCatalogueText(c, text, "fuzz.json", "fuzz");
    for (const Problems* list : {&c.errors, &c.warnings})
        for (const Problem& p : *list)
            if (p.message.empty() || p.file != "fuzz.json")
                fail("a problem without a message or a file", formatProblem(p));
    if (c.entries.empty())
        return 0;
    static const Design design = tabletopDesign();
    static const DesignFigures figures = designFigures(design);
    for (const Entry& e : c.entries) {
        if (e.id.empty())
            fail("an entry without an id", std::string(text));
        for (const auto& [key, q] : e.quantities)
            if (!std::isfinite(q.low()) || !std::isfinite(q.high()) || q.low() > q.high())
                fail("a quantity not finite or out of order", key);
        const Verdict v = judgeEntry(e, design, figures, c);
        for (const Reason& r : v.reasons) {
            if ((r.worst && std::isnan(*r.worst)) || (r.best && std::isnan(*r.best)) ||
                std::isnan(r.requirement))
                fail("a NaN in a reason", formatReason(r));
        }
        const auto chosen = applyChoice(design, e, c);
        if (!chosen.ok() && chosen.problems.empty())
            fail("a choice refused without a problem", e.id);
    }
    return 0;
}
