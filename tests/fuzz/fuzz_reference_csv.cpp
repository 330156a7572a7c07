// Fuzz target: the reference-trajectory CSV parser (control/reference.h, parseReferenceCsv, what
// `simulate --reference file:PATH.csv` reads) on any bytes. Beyond "no crash, no sanitizer report, no
// exception": a file it accepts has at least one row, strictly increasing finite times and finite poses,
// and q_ref(t) is finite everywhere; a file it refuses says why, in at most the stated number of problems.
#include "stewart/control/reference.h"
#include "stewart/control/request_limits.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_reference_csv: %s\n%s\n", what, detail.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stewart;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const Pose start{0.0, 0.0, 0.26, 0.0, 0.0, 0.0};
    const Result<control::Reference> read = control::parseReferenceCsv(text, "fuzz.csv", start);
    if (!read.ok()) {
        if (read.problems.empty())
            fail("refused without a problem", std::string(text));
        if (read.problems.size() > control::kMaxReferenceCsvProblems + 1)
            fail("more problems listed than the limit", std::to_string(read.problems.size()));
        for (const Problem& p : read.problems)
            if (p.message.empty() || p.file != "fuzz.csv")
                fail("a problem without a message or the file's name", p.message);
        return 0;
    }
    const control::Reference& ref = *read.value;
    if (ref.times.empty() || ref.times.size() != ref.poses.size() ||
        ref.times.size() > control::kMaxReferenceCsvRows)
        fail("accepted rows and poses disagree", std::to_string(ref.times.size()));
    for (std::size_t i = 0; i < ref.times.size(); ++i) {
        if (!std::isfinite(ref.times[i]) || !ref.poses[i].allFinite())
            fail("a non-finite row accepted", std::to_string(i));
        if (i > 0 && !(ref.times[i] > ref.times[i - 1]))
            fail("times not increasing", std::to_string(i));
    }
    // q_ref at, before, between and after the rows.
    const double first = ref.times.front(), last = ref.times.back();
    for (const double t : {first - 1.0, first, 0.5 * (first + last), last, last + 1.0, 0.0}) {
        const Pose q = ref.at(t);
        for (int k = 0; k < 6; ++k)
            if (!std::isfinite(q[k]))
                fail("q_ref not finite", std::to_string(t));
    }
    return 0;
}
