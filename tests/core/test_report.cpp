// The design report's model and HTML (core/report, docs/report.md): SHA-256 against Qt's, every section of
// the shipped design's report present with the core's numbers to the printed digits, the figures as SVG, no
// "nan" or "inf" anywhere; a design with a singular home pose and one without a controller still give every
// section, each saying why where its data do not exist; the plan view's labels do not overlap (their boxes
// approximated from font size × character count in the generated SVG).
#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/io/design_file.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/report/content_hash.h"
#include "stewart/report/format.h"
#include "stewart/report/html.h"
#include "stewart/report/sections.h"
#include "stewart/statics/sizing.h"
#include "stewart/test/random_designs.h"
#include "stewart/test/workspace_designs.h"
#include "stewart/workspace/reachable.h"

#include <QCryptographicHash>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using namespace stewart;
using namespace stewart::report;

namespace {

Design shippedDesign() {
    auto file = readDesignFile(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json");
    if (!file.ok())
        qFatal("cannot read the shipped design");
    return file.value->design;
}

ReportInput inputFor(const Design& design) {
    ReportInput input{.design = design, .design_path = "test.stewart.json", .content_hash = "0"};
    input.options.date = "2026-01-01";
    input.options.threads = 2;
    return input;
}

//! What the HTML shows, parsed as XML: the sections' ids, every table cell's text and every SVG element.
struct ParsedHtml {
    QStringList sections;
    QMap<QString, QStringList> cells; //!< section id -> texts of its <td> in order
    QMap<QString, int> svg_elements;  //!< element name inside <svg> -> count
    int svgs = 0;
    QString text; //!< all character data
    QString error;
};

ParsedHtml parse(const std::string& html) {
    ParsedHtml p;
    QXmlStreamReader xml(QString::fromStdString(html));
    QString section;
    int svg_depth = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const QString name = xml.name().toString();
            if (name == "section") {
                section = xml.attributes().value("id").toString();
                p.sections += section;
            } else if (name == "svg") {
                ++p.svgs;
                ++svg_depth;
            } else if (svg_depth > 0) {
                ++p.svg_elements[name];
            } else if (name == "td") {
                p.cells[section] += xml.readElementText(QXmlStreamReader::IncludeChildElements);
                p.text += p.cells[section].back() + "\n";
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("svg")) {
            --svg_depth;
        } else if (xml.isCharacters()) {
            p.text += xml.text();
        }
    }
    if (xml.hasError())
        p.error = xml.errorString() + " at line " + QString::number(xml.lineNumber());
    return p;
}

//! The cell after the one whose text is `label`, in `cells`.
QString valueAfter(const QStringList& cells, const QString& label) {
    const auto k = cells.indexOf(label);
    return k >= 0 && k + 1 < cells.size() ? cells[k + 1] : QString();
}

const QRegularExpression kNotANumber(QStringLiteral("\\b(nan|inf|infinity)\\b"),
                                     QRegularExpression::CaseInsensitiveOption);

//! A label's box in an SVG [pt, y down]: 0.6 em per character, from 0.8 em above the baseline to 0.2 em
//! below it.
struct LabelBox {
    QString text;
    double x0, y0, x1, y1;
};

std::vector<LabelBox> svgLabelBoxes(const std::string& svg) {
    static const QRegularExpression kText(
        QStringLiteral("<text x=\"([-0-9.e+]+)\" y=\"([-0-9.e+]+)\" font-size=\"([0-9.e+]+)\" "
                       "text-anchor=\"(\\w+)\"[^>]*>([^<]*)</text>"));
    std::vector<LabelBox> out;
    auto it = kText.globalMatch(QString::fromStdString(svg));
    while (it.hasNext()) {
        const auto m = it.next();
        QString text = m.captured(5);
        text.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&amp;", "&");
        const double x = m.captured(1).toDouble(), y = m.captured(2).toDouble(),
                     size = m.captured(3).toDouble();
        const double w = 0.6 * size * static_cast<double>(text.toUcs4().size());
        const double x0 = m.captured(4) == "start" ? x : m.captured(4) == "middle" ? x - w / 2 : x - w;
        out.push_back({text, x0, y - 0.8 * size, x0 + w, y + 0.2 * size});
    }
    return out;
}

} // namespace

class TestReport : public QObject {
    Q_OBJECT

private slots:
    void sha256MatchesQt() {
        QCOMPARE(sha256Hex(""),
                 std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QCOMPARE(sha256Hex("abc"),
                 std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QRandomGenerator random(12);
        // Every length across the one- and two-block paddings, and some long messages.
        for (int length : {1, 54, 55, 56, 57, 63, 64, 65, 119, 120, 127, 128, 129, 1000, 100000}) {
            std::string bytes(static_cast<size_t>(length), '\0');
            for (char& c : bytes)
                c = static_cast<char>(random.bounded(256));
            const QByteArray qt =
                QCryptographicHash::hash(QByteArray(bytes.data(), length), QCryptographicHash::Sha256)
                    .toHex();
            QCOMPARE(QString::fromStdString(sha256Hex(bytes)), QString::fromLatin1(qt));
        }
    }

    void formatNeverShowsNan() {
        QCOMPARE(formatNumber(std::nan("")), std::string("n/a"));
        QCOMPARE(formatNumber(INFINITY), std::string("n/a"));
        QCOMPARE(formatNumber(std::nullopt), std::string("n/a"));
        QCOMPARE(formatNumber(6.715316, 6), std::string("6.71532"));
        QVERIFY(!numberCell(std::nan(""), 1.0, "mm").value);
    }

    void shippedDesignReport() {
        const Design design = shippedDesign();
        const auto made = makeReport(inputFor(design));
        QVERIFY(made.ok());
        const ParsedHtml html = parse(renderHtml(*made.value));
        QVERIFY2(html.error.isEmpty(), qPrintable(html.error));
        QStringList ids;
        for (const auto& s : reportSections())
            ids += QString::fromUtf8(s.id.data(), static_cast<qsizetype>(s.id.size()));
        QCOMPARE(html.sections, ids);
        QVERIFY2(!kNotANumber.match(html.text).hasMatch(),
                 qPrintable(kNotANumber.match(html.text).captured()));

        // Figures of merit: the core's values to the printed digits.
        PoseEvaluation e;
        evaluatePose(design, design.homePose(), e, ConditionMetric::Both);
        const auto& merit = html.cells["merit"];
        QCOMPARE(valueAfter(merit, "|det J'|"),
                 QString::fromStdString(formatNumber(std::abs(e.det_weighted_jacobian))));
        QCOMPARE(valueAfter(merit, "|det J'|"), QString("6.71532")); // docs/design-study-notes.md
        QCOMPARE(valueAfter(merit, "condition number κ_2 of J'"),
                 QString::fromStdString(formatNumber(e.conditionNumber2())));
        QCOMPARE(valueAfter(merit, "condition number κ_F of J' (Frobenius)"),
                 QString::fromStdString(formatNumber(e.conditionNumberFrobenius())));
        QVERIFY(merit.contains(QString::fromStdString(formatNumber(e.legs.lengths[0] * 1e3)) + " mm"));

        // Sizing: the study's Table 1 numbers (about 1 kN and 150 N m) as the core computes them.
        const SizingReport sizing = sizeActuators(design, design.homePose());
        const auto& sizing_cells = html.cells["sizing"];
        QCOMPARE(valueAfter(sizing_cells, "net force (peak) ½ m Δx_pp (2πf)²"),
                 QString::fromStdString(formatNumber(sizing.requirement.net_force_peak)) + " N");
        QCOMPARE(valueAfter(sizing_cells, "net force (peak) ½ m Δx_pp (2πf)²"), QString("986.96 N"));
        QCOMPARE(valueAfter(sizing_cells, "leg stroke over the travel box"),
                 QString::fromStdString(formatNumber(sizing.leg_stroke * 1e6)) + " µm");

        // Workspace: the same volume as reachableWorkspace with the report's options (same seed).
        const ReportOptions options = inputFor(design).options;
        const auto volume =
            workspace::reachableWorkspace(design, {.kind = workspace::WorkspaceKind::Position,
                                                   .pose = design.homePose(),
                                                   .tolerance = options.workspace_tolerance,
                                                   .min_samples = options.workspace_min_samples,
                                                   .threads = 2});
        QVERIFY(volume.ok());
        QCOMPARE(valueAfter(html.cells["workspace"], "position"),
                 QString::fromStdString(formatNumber(volume.value->volume * 1e6)) + " cm³");

        // Design: every parameter row and the program version.
        const auto& design_cells = html.cells["design"];
        for (const auto& spec : designParameters())
            if (appliesTo(spec, design.kind))
                QVERIFY2(design_cells.contains(
                             QString::fromUtf8(spec.name.data(), static_cast<qsizetype>(spec.name.size()))),
                         spec.name.data());

        // Figures: plan view, two heat maps, step, Bode magnitude and phase; the plan's 12 joints as circles.
        QCOMPARE(html.svgs, 6);
        QVERIFY(html.svg_elements["circle"] >= 12);
        QVERIFY(html.svg_elements["rect"] >= 2 * options.map_resolution * options.map_resolution);
        QVERIFY(html.svg_elements["polyline"] >= 12);
        for (int i = 1; i <= 6; ++i) {
            QVERIFY(html.text.contains(QString("b%1").arg(i)));
            QVERIFY(html.text.contains(QString("a%1").arg(i)));
        }
        // Requirements: one verdict per row, and the shipped design's known shortfalls (Table 1's combined
        // box force 1.74 kN > 1 kN; the shipped gains' 11 Hz loop < 500 Hz).
        const auto& req = html.cells["requirements"];
        QVERIFY(req.count("pass") + req.count("fail") >= 6);
        QVERIFY(req.contains("fail"));

        // Components: every catalogue entry with the verdict the catalogue layer gives it (the shipped
        // design's 824 µm stroke fails every piezo stack).
        const auto catalogue = catalogue::loadCatalogues();
        const auto verdicts = catalogue::componentVerdicts(design, catalogue);
        QVERIFY(verdicts.size() >= 30);
        const auto& components = html.cells["components"];
        for (const auto& v : verdicts) {
            const qsizetype at = components.indexOf(QString::fromStdString(v.entry->name));
            QVERIFY2(at >= 0 && at + 2 < components.size(), v.entry->name.c_str());
            QCOMPARE(components[at + 2], QString::fromUtf8(enumName(v.level).data()));
        }
    }

    void planLabelsDoNotOverlap() {
        std::vector<Design> designs{shippedDesign()};
        for (const char* name : {"cubic", "general-6-6"}) {
            auto file = readDesignFile(std::string(STEWART_SOURCE_DIR "/resources/designs/") + name +
                                       ".stewart.json");
            QVERIFY(file.ok());
            designs.push_back(file.value->design);
        }
        std::mt19937_64 rng(22);
        for (int k = 0; k < 20; ++k)
            designs.push_back(stewart::test::randomSymmetricDesign(rng));
        for (const Design& design : designs) {
            const Section plan = planSection(inputFor(design));
            QVERIFY(!plan.blocks.empty() && std::holds_alternative<Figure>(plan.blocks.front()));
            const auto boxes = svgLabelBoxes(figureToSvg(std::get<Figure>(plan.blocks.front())));
            QVERIFY(boxes.size() >= 14); // b1..b6, a1..a6, x, y
            for (size_t i = 0; i < boxes.size(); ++i)
                for (size_t j = i + 1; j < boxes.size(); ++j) {
                    const LabelBox& a = boxes[i];
                    const LabelBox& b = boxes[j];
                    const bool meet = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
                    QVERIFY2(!meet,
                             qPrintable(QStringLiteral("%1: \"%2\" meets \"%3\"")
                                            .arg(QString::fromStdString(design.name), a.text, b.text)));
                }
        }
    }

    void chosenMaterialShowsItsThermalPoseError() {
        // The chosen plate material's every reason is in the components section, the thermal one with the
        // pose error at home (catalogue/plate.h thermalPoseError) as the catalogue layer words it.
        const auto catalogue = catalogue::loadCatalogues();
        const catalogue::Entry* aluminium = catalogue.find(catalogue::Kind::Materials, "aluminium-6061-t6");
        QVERIFY(aluminium);
        const auto chosen = catalogue::applyChoice(shippedDesign(), *aluminium, catalogue);
        QVERIFY(chosen.ok());
        const Design& design = chosen.value->design;
        std::string thermal;
        for (const auto& v : catalogue::componentVerdicts(design, catalogue))
            if (v.entry->id == aluminium->id)
                for (const auto& r : v.reasons)
                    if (r.check == "thermal_expansion")
                        thermal = catalogue::formatReason(r);
        QVERIFY2(thermal.find("pose error at home") != std::string::npos, thermal.c_str());
        const auto made = makeReport(inputFor(design));
        QVERIFY(made.ok());
        const ParsedHtml html = parse(renderHtml(*made.value));
        QVERIFY2(html.error.isEmpty(), qPrintable(html.error));
        QVERIFY2(html.cells["components"].contains(QString::fromStdString(thermal)), thermal.c_str());
    }

    void singularHomePoseSaysWhy() {
        const Design design = test::shellDesign(); // six parallel legs: every pose singular
        const auto made = makeReport(inputFor(design));
        QVERIFY(made.ok());
        QCOMPARE(static_cast<int>(made.value->sections.size()), static_cast<int>(reportSections().size()));
        const std::string html = renderHtml(*made.value);
        const ParsedHtml parsed = parse(html);
        QVERIFY2(parsed.error.isEmpty(), qPrintable(parsed.error));
        QVERIFY(!kNotANumber.match(parsed.text).hasMatch());
        QVERIFY(parsed.text.contains("The home pose is singular"));
        QVERIFY(parsed.text.contains("The dynamics cannot be computed"));
        QCOMPARE(valueAfter(parsed.cells["merit"], "condition number κ_2 of J'"), QString("n/a"));
    }

    void noControllerSaysWhy() {
        Design design = shippedDesign();
        design.control.kind = ControllerKind::None;
        const auto made = makeReport(inputFor(design), {"dynamics", "requirements"});
        QVERIFY(made.ok());
        QCOMPARE(made.value->sections.size(), size_t{2});
        const ParsedHtml parsed = parse(renderHtml(*made.value));
        QVERIFY(parsed.text.contains("no controller (control.kind = none)"));
        QVERIFY(!kNotANumber.match(parsed.text).hasMatch());
    }

    void unknownSectionIsNamed() {
        const auto made = makeReport(inputFor(shippedDesign()), {"merit", "colours"});
        QVERIFY(!made.ok());
        QVERIFY(QString::fromStdString(made.problems.front().message).contains("'colours'"));
    }
};

QTEST_GUILESS_MAIN(TestReport)
#include "test_report.moc"
