// DesignDocument: edits through the core, undo/redo, one undo step per gesture, the modified flag, and file
// handling (open / save / reopen round trip keeping unknown keys; a malformed file changes nothing).

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/widgets/document/design_document.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

std::string snapshot(const DesignDocument& doc) {
    return serializeDesign(doc.designFile());
}

const ParameterSpec& spec(std::string_view name) {
    const ParameterSpec* p = findParameter(name);
    if (p == nullptr)
        qFatal("no parameter %s", std::string(name).c_str());
    return *p;
}

} // namespace

class TestDesignDocument : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void startsAtTheTabletopDesign() {
        DesignDocument doc;
        QCOMPARE(doc.design().symmetric.platform_radius, tabletopDesign().symmetric.platform_radius);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.filePath(), QString());
        QCOMPARE(doc.pose(), doc.design().homePose());
        // The evaluation is the core's.
        PoseEvaluation expected;
        evaluatePose(doc.design(), doc.pose(), expected);
        QCOMPARE(doc.evaluation().legs.lengths, expected.legs.lengths);
        QCOMPARE(doc.evaluation().det_weighted_jacobian, expected.det_weighted_jacobian);
    }

    void setParameterGoesThroughTheCore() {
        DesignDocument doc;
        QSignalSpy design(&doc, &DesignDocument::designChanged);
        QSignalSpy evaluation(&doc, &DesignDocument::evaluationChanged);
        QSignalSpy modified(&doc, &DesignDocument::modifiedChanged);
        QVERIFY(!doc.setParameter(spec("platform_radius"), 0.2));
        QCOMPARE(doc.design().symmetric.platform_radius, 0.2);
        QCOMPARE(design.count(), 1);
        QCOMPARE(evaluation.count(), 1);
        QCOMPARE(modified.count(), 1);
        QVERIFY(doc.isModified());
        Design expected = tabletopDesign();
        QVERIFY(!stewart::setParameter(expected, spec("platform_radius"), 0.2));
        QCOMPARE(doc.design().platform_joints, expected.platform_joints);

        // Refused: out of range. Nothing changes, no undo step.
        const auto problem = doc.setParameter(spec("platform_radius"), -1.0);
        QVERIFY(problem.has_value());
        QVERIFY(QString::fromStdString(problem->path).contains(QStringLiteral("platform_radius")));
        QCOMPARE(doc.design().symmetric.platform_radius, 0.2);
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void undoRedoRestore() {
        DesignDocument doc;
        const std::string original = snapshot(doc);
        QVERIFY(!doc.setParameter(spec("base_radius"), 0.35));
        QVERIFY(!doc.setParameter(spec("home_height"), 0.3));
        const std::string edited = snapshot(doc);
        doc.undoStack()->undo();
        QCOMPARE(doc.design().home_height, tabletopDesign().home_height);
        doc.undoStack()->undo();
        QCOMPARE(snapshot(doc), original);
        QVERIFY(!doc.isModified());
        doc.undoStack()->redo();
        doc.undoStack()->redo();
        QCOMPARE(snapshot(doc), edited);
        QVERIFY(doc.isModified());
    }

    void oneGestureIsOneUndoStep() {
        DesignDocument doc;
        const double before = doc.design().symmetric.base_radius;
        const quint64 gesture = doc.newGesture();
        for (double r : {0.31, 0.32, 0.33, 0.34})
            QVERIFY(!doc.setParameter(spec("base_radius"), r, gesture));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.design().symmetric.base_radius, 0.34);
        // Another target in the same gesture is a new step; gesture 0 never merges.
        QVERIFY(!doc.setParameter(spec("home_height"), 0.27, gesture));
        QVERIFY(!doc.setParameter(spec("home_height"), 0.28));
        QVERIFY(!doc.setParameter(spec("home_height"), 0.29));
        QCOMPARE(doc.undoStack()->count(), 4);
        for (int i = 0; i < 4; ++i)
            doc.undoStack()->undo();
        QCOMPARE(doc.design().symmetric.base_radius, before);

        // Pose drags merge too, and a drag back to the start leaves no step.
        const quint64 drag = doc.newGesture();
        doc.setPoseCoordinate(0, 0.01, drag);
        doc.setPoseCoordinate(0, 0.02, drag);
        doc.setPoseCoordinate(0, 0.0, drag);
        QCOMPARE(doc.undoStack()->index(), 0);
    }

    void poseOffsetFollowsHomeHeight() {
        DesignDocument doc;
        doc.setPoseCoordinate(2, 0.01);
        QCOMPARE(doc.pose().z, doc.design().home_height + 0.01);
        QVERIFY(!doc.setParameter(spec("home_height"), 0.3));
        QCOMPARE(doc.pose().z, 0.3 + 0.01);
        doc.goHome();
        QCOMPARE(doc.pose(), doc.design().homePose());
    }

    void poseChangesAloneAreNotModifications() {
        DesignDocument doc;
        doc.setPoseCoordinate(3, 0.01);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(!doc.setParameter(spec("payload_mass"), 6.0));
        QVERIFY(doc.isModified());
        doc.undoStack()->undo(); // the mass
        QVERIFY(!doc.isModified());
        doc.undoStack()->undo(); // the pose
        QCOMPARE(doc.poseOffset(), Pose{});
        QVERIFY(!doc.isModified());
    }

    void jointsOfAGeneralDesign() {
        DesignDocument doc;
        QVERIFY(!doc.setJointCoordinate(JointSide::Base, 0, 0, 0.1).empty()); // symmetric: refused
        doc.setGeometryKind(GeometryKind::General);
        QCOMPARE(doc.design().kind, GeometryKind::General);
        const Joints before = doc.design().base_joints;
        QVERIFY(doc.setJointCoordinate(JointSide::Base, 2, 1, 0.05).empty());
        QCOMPARE(doc.design().base_joints(1, 2), 0.05);
        // Coincident joints are refused with the core's problem (a2 moved onto a1, z last).
        const Joints now = doc.design().platform_joints;
        QVERIFY(doc.setJointCoordinate(JointSide::Platform, 1, 2, now(2, 0) + 0.01).empty());
        QVERIFY(doc.setJointCoordinate(JointSide::Platform, 1, 0, now(0, 0)).empty());
        QVERIFY(doc.setJointCoordinate(JointSide::Platform, 1, 1, now(1, 0)).empty());
        const int steps = doc.undoStack()->count();
        const Problems problems = doc.setJointCoordinate(JointSide::Platform, 1, 2, now(2, 0));
        QVERIFY(!problems.empty());
        QCOMPARE(doc.undoStack()->count(), steps);
        QCOMPARE(doc.design().platform_joints(2, 1), now(2, 0) + 0.01);
        for (int i = 0; i < 4; ++i)
            doc.undoStack()->undo();
        QCOMPARE(doc.design().base_joints, before);
        QCOMPARE(doc.design().platform_joints, now);
        doc.undoStack()->undo();
        QCOMPARE(doc.design().kind, GeometryKind::Symmetric);
    }

    void saveAndReopenKeepsUnknownKeys() {
        // A file with a key this version does not know.
        DesignFile file;
        file.design = tabletopDesign();
        nlohmann::ordered_json json = designToJson(file);
        json["x_lab_notes"] = {{"owner", "optics"}, {"shelf", 3}};
        const QString path = m_dir.filePath(QStringLiteral("unknown-keys.stewart.json"));
        QVERIFY(writeText(path, QByteArray::fromStdString(json.dump(2))));

        DesignDocument doc;
        QSignalSpy replaced(&doc, &DesignDocument::documentReplaced);
        QVERIFY(doc.open(path).empty());
        QCOMPARE(replaced.count(), 1);
        QCOMPARE(doc.filePath(), QFileInfo(path).absoluteFilePath());
        QCOMPARE(doc.displayName(), QStringLiteral("unknown-keys.stewart.json"));
        QVERIFY(!doc.setParameter(spec("base_half_angle"), 0.1));
        QVERIFY(doc.isModified());

        const QString copy = m_dir.filePath(QStringLiteral("copy.stewart.json"));
        QVERIFY(doc.saveAs(copy).empty());
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.filePath(), QFileInfo(copy).absoluteFilePath());

        DesignDocument reopened;
        QVERIFY(reopened.open(copy).empty());
        QCOMPARE(reopened.design().symmetric.base_half_angle, 0.1);
        QCOMPARE(reopened.designFile().document["x_lab_notes"]["shelf"].get<int>(), 3);
        QCOMPARE(snapshot(reopened), snapshot(doc));

        // Save to the same path; revert brings back the saved state.
        QVERIFY(!doc.setParameter(spec("base_half_angle"), 0.2));
        QVERIFY(doc.revert().empty());
        QCOMPARE(doc.design().symmetric.base_half_angle, 0.1);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void malformedFileChangesNothing_data() {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected"); // in the formatted problems
        QTest::addColumn<bool>("hasLine");
        QTest::newRow("syntax") << QByteArray(
                                       "{\n  \"format\": \"stewart-designer/design\",\n  \"version\": 1,\n"
                                       "  \"geometry\": { \"kind\": \"symmetric\", \n")
                                << QString() << true;
        QTest::newRow("field") << QByteArray(
                                      "{ \"format\": \"stewart-designer/design\", \"version\": 1,\n"
                                      "  \"geometry\": { \"kind\": \"symmetric\", \"base_radius\": -0.3,\n"
                                      "  \"platform_radius\": 0.15, \"base_half_angle\": 0, "
                                      "\"platform_half_angle\": 0, \"home_height\": 0.26 },\n"
                                      "  \"weighting_length\": 0.15 }\n")
                               << QStringLiteral("base_radius") << false;
        QTest::newRow("not a design") << QByteArray("[1, 2, 3]\n") << QString() << false;
    }

    void malformedFileChangesNothing() {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        QFETCH(bool, hasLine);
        const QString bad = m_dir.filePath(QStringLiteral("bad.stewart.json"));
        QVERIFY(writeText(bad, text));

        DesignDocument doc;
        QVERIFY(!doc.setParameter(spec("base_radius"), 0.33));
        doc.setPoseCoordinate(0, 0.002);
        const std::string before = snapshot(doc);
        const Pose pose = doc.poseOffset();
        const int steps = doc.undoStack()->count();
        QSignalSpy replaced(&doc, &DesignDocument::documentReplaced);
        QSignalSpy design(&doc, &DesignDocument::designChanged);

        const Problems problems = doc.open(bad);
        QVERIFY(!problems.empty());
        const QString report = formatProblems(problems);
        QVERIFY2(report.contains(QStringLiteral("bad.stewart.json")), qPrintable(report));
        if (!expected.isEmpty())
            QVERIFY2(report.contains(expected), qPrintable(report));
        if (hasLine)
            QVERIFY2(problems.front().line > 0, qPrintable(report));

        QCOMPARE(snapshot(doc), before);
        QCOMPARE(doc.poseOffset(), pose);
        QCOMPARE(doc.undoStack()->count(), steps);
        QVERIFY(doc.isModified());
        QCOMPARE(doc.filePath(), QString());
        QCOMPARE(replaced.count(), 0);
        QCOMPARE(design.count(), 0);
    }

    void missingFileIsAProblem() {
        DesignDocument doc;
        const Problems problems = doc.open(m_dir.filePath(QStringLiteral("nowhere.stewart.json")));
        QVERIFY(!problems.empty());
        QVERIFY(formatProblems(problems).contains(QStringLiteral("nowhere.stewart.json")));
    }

    void saveWithoutPathIsAProblem() {
        DesignDocument doc;
        QVERIFY(!doc.save().empty());
        QVERIFY(!doc.revert().empty());
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestDesignDocument)
#include "test_design_document.moc"
