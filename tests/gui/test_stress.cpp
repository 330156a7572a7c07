// GUI stress test (offscreen): thousands of random user actions on the main window — slider drags (edits
// merged by one gesture), typed values including out-of-range and non-finite ones, pose moves, undo/redo,
// workspace display on/off (cancelling its computation mid-way), save, open of good and bad files, revert,
// new — with the invariants checked after every step:
//   - the document's evaluation equals a direct core evaluation of its design at its pose;
//   - the design is always valid (validate) and finite; a refused value changes nothing;
//   - the undo stack is consistent (0 ≤ index ≤ count; clean ⇒ not modified; a drag is one step);
//   - no readout shows NaN or infinity.
// The memory is sampled after a warm-up and at the end and the growth is reported (qInfo): the resident set,
// its anonymous part (resident minus file-backed shared pages), the heap in use (glibc's mallinfo2, under
// ASan its allocator's count: what the program holds; a leak grows it) and the resident set after
// malloc_trim (what the allocator keeps beyond that: fragmentation, not a leak). Run it
// under the asan preset for memory errors (installer/bootstrap.sh check asan -R test_gui_stress).
// STEWART_STRESS_ACTIONS sets the number of actions (default 3000), STEWART_STRESS_SEED the seed,
// STEWART_STRESS_HEAP_CHECK=0 skips the check that the heap stays flat.

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/model/parameters.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/panels/readouts_panel.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QDir>
#include <QLabel>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <malloc.h>
#include <random>
#include <unistd.h>
#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's allocator statistics (GCC ships the runtime but not its header).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! This process's memory [bytes]: the resident set and its file-backed part (/proc/self/statm), and the
//! heap in use (mallinfo2, or the sanitizer allocator's count under ASan: allocated and not freed).
struct MemorySample {
    double resident = 0.0;
    double shared = 0.0;
    double heap_in_use = 0.0;
    [[nodiscard]] double anonymous() const { return resident - shared; }
};

MemorySample sampleMemory() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0, shared = 0;
    statm >> pages >> resident >> shared;
    const double page = static_cast<double>(sysconf(_SC_PAGESIZE));
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer replaces malloc, so glibc's counters stay at zero; its allocator counts instead.
    const double in_use = static_cast<double>(__sanitizer_get_current_allocated_bytes());
#else
    const struct mallinfo2 heap = mallinfo2();
    const double in_use = static_cast<double>(heap.uordblks + heap.hblkhd);
#endif
    return {static_cast<double>(resident) * page, static_cast<double>(shared) * page, in_use};
}

bool showsNonFinite(const QString& text) {
    static const QRegularExpression word(QStringLiteral("\\b(nan|inf|infinity)\\b"),
                                         QRegularExpression::CaseInsensitiveOption);
    return word.match(text).hasMatch();
}

} // namespace

class TestStress : public QObject {
    Q_OBJECT
private slots:
    void randomActionsKeepTheInvariants();
};

void TestStress::randomActionsKeepTheInvariants() {
    QTemporaryDir dir, settings;
    QVERIFY(dir.isValid() && settings.isValid());
    useTemporarySettings(settings);
    const long actions = qEnvironmentVariableIsSet("STEWART_STRESS_ACTIONS")
                             ? qEnvironmentVariable("STEWART_STRESS_ACTIONS").toLong()
                             : 3000;
    const auto seed = qEnvironmentVariableIsSet("STEWART_STRESS_SEED")
                          ? qEnvironmentVariable("STEWART_STRESS_SEED").toULongLong()
                          : 20261215ULL;
    std::mt19937_64 rng(seed);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };

    MainWindow::Options options;
    options.use_settings = false;
    MainWindow window(options);
    auto prompter = std::make_unique<ScriptedPrompter>();
    ScriptedPrompter* answers = prompter.get();
    answers->save_choice = Prompter::SaveChoice::Discard;
    answers->revert_answer = true;
    window.setPrompter(std::move(prompter));
    QVERIFY(showExposed(window, QSize(1400, 900)));
    DesignDocument* document = window.document();

    const QString good = dir.filePath(QStringLiteral("good.stewart.json"));
    {
        DesignFile file;
        file.design = tabletopDesign();
        QVERIFY(writeDesignFile(std::filesystem::path(good.toStdString()), file).empty());
    }
    const QStringList bad = QDir(QStringLiteral(STEWART_SOURCE_DIR "/tests/data/designs/bad"))
                                .entryList({QStringLiteral("*.json")}, QDir::Files);
    QVERIFY(!bad.isEmpty());
    const auto parameters = designParameters();
    const char* workspaceActions[] = {"actionWorkspaceHidden", "actionWorkspaceSurface",
                                      "actionWorkspacePoints"};

    long counts[12] = {};
    long refused = 0;
    MemorySample warmup;
    PoseEvaluation direct;
    for (long step = 0; step < actions; ++step) {
        const int action = pick(12);
        ++counts[action];
        const int undo_count_before = document->undoStack()->count();
        switch (action) {
        case 0:
        case 1: { // typed value, a quarter of them out of range or not finite
            const ParameterSpec& spec =
                parameters[static_cast<size_t>(pick(static_cast<int>(parameters.size())))];
            double value = uniform(spec.slider_minimum, spec.slider_maximum);
            const int kind = pick(8);
            if (kind == 0)
                value = spec.minimum - std::abs(uniform(0.0, 10.0)) - 1e-9;
            else if (kind == 1)
                value = std::numeric_limits<double>::quiet_NaN();
            else if (kind == 2)
                value = std::numeric_limits<double>::infinity();
            const Design before = document->design();
            if (document->setParameter(spec, value)) {
                ++refused;
                QCOMPARE(document->design().name, before.name);
                QCOMPARE(spec.get(document->design()), spec.get(before)); // a refused value changes nothing
            }
            break;
        }
        case 2: { // slider drag: several values of one gesture, one undo step
            const ParameterSpec& spec =
                parameters[static_cast<size_t>(pick(static_cast<int>(parameters.size())))];
            const quint64 gesture = document->newGesture();
            for (int k = 0; k < 6; ++k)
                document->setParameter(spec, uniform(spec.slider_minimum, spec.slider_maximum), gesture);
            QVERIFY(document->undoStack()->count() <= undo_count_before + 1);
            break;
        }
        case 3: { // pose move, sometimes far out of reach
            const double reach = pick(4) == 0 ? 0.5 : 0.02;
            document->setPoseCoordinate(pick(6), uniform(-reach, reach),
                                        pick(2) ? document->newGesture() : 0);
            break;
        }
        case 4:
            document->undoStack()->undo();
            break;
        case 5:
            document->undoStack()->redo();
            break;
        case 6: { // workspace display on/off; switching again at once cancels the running computation
            auto* a = window.findChild<QAction*>(QLatin1String(workspaceActions[pick(3)]));
            QVERIFY(a != nullptr);
            a->trigger();
            break;
        }
        case 7:
            answers->save_answer = dir.filePath(QStringLiteral("saved-%1.stewart.json").arg(pick(3)));
            window.files()->saveAs();
            break;
        case 8:
            QVERIFY(window.files()->openFile(good, pick(2) == 0));
            break;
        case 9: { // a bad file: refused, the document unchanged
            const Design before = document->design();
            const QString path = QStringLiteral(STEWART_SOURCE_DIR "/tests/data/designs/bad/") +
                                 bad[pick(static_cast<int>(bad.size()))];
            answers->problems.clear(); // the test's own record: kept, it would be the run's only growth
            QVERIFY(!window.files()->openFile(path, false));
            QCOMPARE(document->design().name, before.name);
            // One message, naming the file and at least one problem.
            QCOMPARE(answers->problems.size(), 1);
            QVERIFY2(answers->problems.front().contains(path) &&
                         !answers->problems.front().section(QLatin1Char('\n'), 1).trimmed().isEmpty(),
                     qPrintable(answers->problems.front()));
            break;
        }
        case 10:
            window.files()->revert();
            break;
        case 11:
            if (pick(4) == 0)
                window.files()->newDocument();
            else
                document->goHome();
            break;
        }
        QCoreApplication::processEvents();
        // What the application's event loop does each turn: objects given to deleteLater (the animations
        // of the dock layout, one per geometry change) are deleted. processEvents() called from the test
        // function leaves them queued, which grew the heap by about 1.7 kB per action.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);

        // Invariants.
        QVERIFY2(validate(document->design()).empty(), qPrintable(QStringLiteral("step %1").arg(step)));
        evaluatePose(document->design(), document->pose(), direct, ConditionMetric::Both);
        QCOMPARE(document->evaluation().legs.lengths, direct.legs.lengths);
        QCOMPARE(document->evaluation().det_weighted_jacobian, direct.det_weighted_jacobian);
        QUndoStack* undo = document->undoStack();
        QVERIFY(undo->index() >= 0 && undo->index() <= undo->count());
        if (undo->isClean())
            QVERIFY(!document->isModified());
        for (const QLabel* label : window.readoutsPanel()->findChildren<QLabel*>())
            QVERIFY2(!showsNonFinite(label->text()),
                     qPrintable(QStringLiteral("step %1: readout “%2”").arg(step).arg(label->text())));
        if (step == actions / 10)
            warmup = sampleMemory();
    }
    const MemorySample end = sampleMemory();
    malloc_trim(0);
    const MemorySample trimmed = sampleMemory();
    qInfo(
        "stress: %ld actions (seed %llu): typed %ld (%ld refused), drags %ld, pose %ld, undo %ld, redo %ld, "
        "workspace %ld, save %ld, open %ld, open bad %ld, revert %ld, new/home %ld",
        actions, static_cast<unsigned long long>(seed), counts[0] + counts[1], refused, counts[2], counts[3],
        counts[4], counts[5], counts[6], counts[7], counts[8], counts[9], counts[10], counts[11]);
    const auto mb = [](double bytes) { return bytes / 1e6; };
    qInfo("stress memory [MB] after %ld actions -> at the end (growth): resident %.1f -> %.1f (%+.1f), "
          "anonymous %.1f -> %.1f (%+.1f), heap in use %.1f -> %.1f (%+.1f); resident after malloc_trim %.1f "
          "(%+.1f over the warm-up)",
          actions / 10, mb(warmup.resident), mb(end.resident), mb(end.resident - warmup.resident),
          mb(warmup.anonymous()), mb(end.anonymous()), mb(end.anonymous() - warmup.anonymous()),
          mb(warmup.heap_in_use), mb(end.heap_in_use), mb(end.heap_in_use - warmup.heap_in_use),
          mb(trimmed.resident), mb(trimmed.resident - warmup.resident));
    // The heap stays flat: what the program holds may not grow with the number of actions. Queued
    // deleteLater objects once grew it by 1.7 kB per action (4.9 MB over the default run, measured); today
    // it moves by ±0.5 MB (one-off caches: glyphs, icons). Allowed: 2 MB plus 64 B per measured action.
    // STEWART_STRESS_HEAP_CHECK=0 turns the check off (under heaptrack, whose records share the heap).
    if (qEnvironmentVariable("STEWART_STRESS_HEAP_CHECK") != QLatin1String("0")) {
        const long measured = actions - actions / 10;
        const double allowed = 2e6 + 64.0 * static_cast<double>(measured);
        const double growth = end.heap_in_use - warmup.heap_in_use;
        QVERIFY2(growth <= allowed,
                 qPrintable(QStringLiteral("the heap grew %1 MB over %2 actions (allowed %3 MB)")
                                .arg(growth / 1e6, 0, 'f', 1)
                                .arg(measured)
                                .arg(allowed / 1e6, 0, 'f', 1)));
    }
}

QTEST_MAIN(TestStress)
#include "test_stress.moc"
