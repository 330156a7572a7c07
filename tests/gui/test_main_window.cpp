// The main window's document handling: title and unsaved-changes mark, the prompt before unsaved work is
// lost, open / save / save as / revert / recent files, a bad file reported and the document kept, remembered
// settings. Dialogs are answered by a scripted prompter; 3D is off (STEWART_RENDER_MODE=unavailable).

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/widgets/actions/help.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/heatmap/controller.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/panels/analysis_panel.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/joints_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/panels/readouts_panel.h"
#include "stewart/widgets/panels/sizing_panel.h"
#include "stewart/widgets/window/main_window.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QUndoStack>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! A word for `widget` in a failure message: its class, object name and text.
QString describe(const QWidget* widget) {
    QString text;
    if (const auto* label = qobject_cast<const QLabel*>(widget))
        text = label->text();
    else if (const auto* button = qobject_cast<const QAbstractButton*>(widget))
        text = button->text();
    else if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(widget))
        text = spin->text();
    else if (const auto* combo = qobject_cast<const QComboBox*>(widget))
        text = combo->currentText();
    return QStringLiteral("%1 %2 \"%3\"")
        .arg(QLatin1String(widget->metaObject()->className()), widget->objectName(), text.left(40));
}

//! Why `widget` (a field: value box, button, label) does not show all it holds, or an empty string: narrower
//! or lower than its content needs, a combo box's text wider than its field.
QString squeezed(const QWidget* widget) {
    const QSize need = widget->minimumSizeHint();
    if (const auto* label = qobject_cast<const QLabel*>(widget); label != nullptr && label->wordWrap()) {
        const int height = label->heightForWidth(label->width());
        return label->height() + 1 < height
                   ? QStringLiteral("%1 px high, its text needs %2 px").arg(label->height()).arg(height)
                   : QString();
    }
    if (const auto* combo = qobject_cast<const QComboBox*>(widget)) {
        QStyleOptionComboBox option;
        option.initFrom(combo);
        option.editable = combo->isEditable();
        const QRect field =
            combo->style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, combo);
        const int text = combo->fontMetrics().horizontalAdvance(combo->currentText());
        if (text > field.width())
            return QStringLiteral("field %1 px wide, its text needs %2 px").arg(field.width()).arg(text);
    }
    if (qobject_cast<const QAbstractSpinBox*>(widget) != nullptr) {
        // The number shown must fit its line edit (less QLineEdit's 2 px margin each side).
        const auto* edit = widget->findChild<QLineEdit*>();
        const int text = edit->fontMetrics().horizontalAdvance(edit->text());
        if (text > edit->width() - 4)
            return QStringLiteral("field %1 px wide, its text needs %2 px").arg(edit->width() - 4).arg(text);
    }
    if (need.width() > 0 && widget->width() < need.width())
        return QStringLiteral("%1 px wide, needs %2 px").arg(widget->width()).arg(need.width());
    if (need.height() > 0 && widget->height() < need.height())
        return QStringLiteral("%1 px high, needs %2 px").arg(widget->height()).arg(need.height());
    return {};
}

//! Why `widget` is cut by a widget around it up to `top`, or an empty string: any cut at the left or right,
//! or a cut at the top or bottom other than by a scroll area's viewport (which scrolls vertically).
QString cutByParents(const QWidget* widget, const QWidget* top) {
    int x0 = 0;
    int x1 = widget->width();
    int y0 = 0;
    int y1 = widget->height();
    for (const QWidget* w = widget; w != top && w->parentWidget() != nullptr; w = w->parentWidget()) {
        const QWidget* parent = w->parentWidget();
        x0 += w->x();
        x1 += w->x();
        y0 += w->y();
        y1 += w->y();
        if (x0 < 0 || x1 > parent->width())
            return QStringLiteral("cut at the %1 edge of %2")
                .arg(x0 < 0 ? QStringLiteral("left") : QStringLiteral("right"), describe(parent));
        const auto* area = qobject_cast<const QAbstractScrollArea*>(parent->parentWidget());
        const bool scrolls = area != nullptr && area->viewport() == parent;
        if (!scrolls && y0 < std::min(0, y1) && y1 > 0)
            return QStringLiteral("cut at the top by %1").arg(describe(parent));
        if (!scrolls && y1 > parent->height() && y0 < parent->height())
            return QStringLiteral("cut at the bottom by %1").arg(describe(parent));
        // Inside a viewport only the visible part goes on being checked.
        y0 = std::max(y0, 0);
        y1 = std::min(y1, parent->height());
        if (y1 <= y0)
            return {}; // scrolled out of sight: seen when scrolled to
    }
    return {};
}

//! Every field of `dock` (shown in `window`) that is cut off, with why: value boxes, buttons and labels
//! squeezed or cut (above), scroll areas that need a horizontal scroll bar, tab bars that elide or scroll.
QStringList clippedFields(QWidget* window, QDockWidget* dock, const QString& where) {
    QStringList found;
    const auto report = [&](const QWidget* w, const QString& why) {
        found << QStringLiteral("%1: %2 %3").arg(where, describe(w), why);
    };
    // The dock's content (its title bar's buttons are the style's business).
    QList<QWidget*> widgets = dock->widget()->findChildren<QWidget*>();
    widgets << dock->widget();
    // The dock's tab in the window's dock tab bar.
    for (QTabBar* bar : window->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly))
        widgets << bar;
    for (QWidget* w : widgets) {
        if (!w->isVisible() || w->window() != dock->window())
            continue;
        if (auto* area = qobject_cast<QAbstractScrollArea*>(w)) {
            if (area->horizontalScrollBar()->isVisible())
                report(w, QStringLiteral("shows a horizontal scroll bar"));
            continue;
        }
        if (auto* bar = qobject_cast<QTabBar*>(w)) {
            const bool across =
                bar->shape() == QTabBar::RoundedNorth || bar->shape() == QTabBar::RoundedSouth ||
                bar->shape() == QTabBar::TriangularNorth || bar->shape() == QTabBar::TriangularSouth;
            const int has = across ? bar->width() : bar->height();
            const int needs = across ? bar->sizeHint().width() : bar->sizeHint().height();
            if (needs > has)
                report(w, QStringLiteral("elides or scrolls its tab names (%1 px, they need %2 px)")
                              .arg(has)
                              .arg(needs));
            for (int i = 0; i < bar->count(); ++i)
                if (bar->tabRect(i).width() < bar->fontMetrics().horizontalAdvance(bar->tabText(i)))
                    report(w, QStringLiteral("cuts the tab name \"%1\"").arg(bar->tabText(i)));
            continue;
        }
        const bool field = qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) ||
                           qobject_cast<QAbstractButton*>(w) || qobject_cast<QLabel*>(w) ||
                           qobject_cast<QLineEdit*>(w);
        // A spin box's or combo box's own line edit is the box's; a table's cells are its own business.
        if (!field || qobject_cast<QAbstractSpinBox*>(w->parentWidget()) ||
            qobject_cast<QComboBox*>(w->parentWidget()))
            continue;
        if (const QString why = squeezed(w); !why.isEmpty())
            report(w, why);
        else if (const QString cut = cutByParents(w, dock); !cut.isEmpty())
            report(w, cut);
    }
    return found;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_settings.isValid());
        QVERIFY(m_files.isValid());
        useTemporarySettings(m_settings);
        m_design = m_files.filePath(QStringLiteral("tabletop.stewart.json"));
        DesignFile file;
        file.design = tabletopDesign();
        QVERIFY(writeDesignFile(QFile::encodeName(m_design).toStdString(), file).empty());
    }

    void init() {
        QSettings().clear();
        m_window = new MainWindow;
        auto prompter = std::make_unique<ScriptedPrompter>();
        m_prompter = prompter.get();
        m_window->setPrompter(std::move(prompter));
        QVERIFY(showExposed(*m_window));
    }

    void cleanup() {
        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        delete m_window;
        m_window = nullptr;
    }

    void threeDIsUnavailableButEverythingWorks() {
        QCOMPARE(m_window->platformView()->renderMode(), RenderMode::Unavailable);
        QVERIFY(m_window->findChild<QDockWidget*>(QStringLiteral("designDock")) != nullptr);
        const QImage image = m_window->grabWindowImage();
        QCOMPARE(image.size(), m_window->size() * m_window->devicePixelRatio());
    }

    void titleShowsFileAndModifiedMark() {
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled[*]")));
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(m_window->files()->openFile(m_design));
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("tabletop.stewart.json[*]")));
        QVERIFY(m_window->windowTitle().contains(QString::fromStdString(tabletopDesign().name)));
        m_window->designPanel()
            ->slider("home_height")
            ->setValue(m_window->designPanel()->slider("home_height")->value() + 5);
        QVERIFY(m_window->isWindowModified());
        m_window->findChild<QAction*>(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(!m_window->isWindowModified());
        m_window->findChild<QAction*>(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(m_window->isWindowModified());
    }

    void closePromptsBeforeUnsavedWorkIsLost() {
        m_window->designPanel()->slider("base_radius")->setValue(10);
        QVERIFY(m_window->document()->isModified());

        m_prompter->save_choice = Prompter::SaveChoice::Cancel;
        QVERIFY(!m_window->close());
        QCOMPARE(m_prompter->save_questions, 1);
        QVERIFY(m_window->isVisible());

        // Save on a document without a file asks where; cancelling that keeps the window.
        m_prompter->save_choice = Prompter::SaveChoice::Save;
        m_prompter->save_answer.clear();
        QVERIFY(!m_window->close());
        QVERIFY(m_window->isVisible());

        const QString target = m_files.filePath(QStringLiteral("closing.stewart.json"));
        m_prompter->save_answer = target;
        QVERIFY(m_window->close());
        QVERIFY(QFileInfo::exists(target));
        QVERIFY(!m_window->document()->isModified());
    }

    void discardCloses() {
        m_window->posePanel()->slider(0)->setValue(200);
        QVERIFY(m_window->close()); // pose alone: nothing to save, no question
        QCOMPARE(m_prompter->save_questions, 0);
        m_window->show();
        m_window->designPanel()->slider("base_radius")->setValue(10);
        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        QVERIFY(m_window->close());
        QCOMPARE(m_prompter->save_questions, 1);
    }

    void newAndOpenAskFirst() {
        m_window->designPanel()->slider("base_radius")->setValue(10);
        m_prompter->save_choice = Prompter::SaveChoice::Cancel;
        m_window->findChild<QAction*>(QStringLiteral("actionNew"))->trigger();
        QVERIFY(m_window->document()->isModified()); // cancelled: untouched
        m_prompter->open_answer = m_design;
        m_window->findChild<QAction*>(QStringLiteral("actionOpen"))->trigger();
        QCOMPARE(m_window->document()->filePath(), QString());
        QCOMPARE(m_prompter->save_questions, 2);

        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        m_window->findChild<QAction*>(QStringLiteral("actionOpen"))->trigger();
        QCOMPARE(m_window->document()->filePath(), QFileInfo(m_design).absoluteFilePath());
        QVERIFY(!m_window->document()->isModified());
    }

    void badFileIsReportedAndNothingChanges() {
        QVERIFY(m_window->files()->openFile(m_design));
        m_window->designPanel()->slider("platform_radius")->setValue(100);
        const std::string before = serializeDesign(m_window->document()->designFile());
        const QString readout = m_window->readoutsPanel()->legLengthText(0);

        const QString bad = m_files.filePath(QStringLiteral("broken.stewart.json"));
        QVERIFY(writeText(bad, "{ \"format\": \"stewart-designer/design\", \"version\": 1,\n"
                               "  \"geometry\": { \"kind\": \"symmetric\", \"home_height\": \"tall\" } }\n"));
        QVERIFY(!m_window->files()->openFile(bad, false));
        QCOMPARE(m_prompter->problems.size(), 1);
        const QString report = m_prompter->problems.front();
        QVERIFY2(report.contains(QStringLiteral("broken.stewart.json")), qPrintable(report));
        QVERIFY2(report.contains(QStringLiteral("home_height")), qPrintable(report));
        QCOMPARE(serializeDesign(m_window->document()->designFile()), before);
        QCOMPARE(m_window->document()->filePath(), QFileInfo(m_design).absoluteFilePath());
        QVERIFY(m_window->document()->isModified());
        QCOMPARE(m_window->readoutsPanel()->legLengthText(0), readout);
        QVERIFY(!m_window->files()->recentFiles().contains(QFileInfo(bad).absoluteFilePath()));
    }

    void saveAsSaveRevertAndReopen() {
        QVERIFY(m_window->files()->openFile(m_design));
        const QString copy = m_files.filePath(QStringLiteral("copy.stewart.json"));
        m_window->designPanel()->slider("weighting_length")->setValue(200);
        const double w = m_window->document()->design().weighting_length;
        m_prompter->save_answer = copy;
        m_window->findChild<QAction*>(QStringLiteral("actionSaveAs"))->trigger();
        QCOMPARE(m_window->document()->filePath(), QFileInfo(copy).absoluteFilePath());
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("copy.stewart.json")));

        QAction* revert = m_window->findChild<QAction*>(QStringLiteral("actionRevert"));
        QVERIFY(!revert->isEnabled());
        m_window->designPanel()->slider("weighting_length")->setValue(300);
        QVERIFY(revert->isEnabled());
        m_prompter->revert_answer = false;
        revert->trigger();
        QVERIFY(m_window->document()->isModified());
        m_prompter->revert_answer = true;
        revert->trigger();
        QCOMPARE(m_prompter->revert_questions, 2);
        QCOMPARE(m_window->document()->design().weighting_length, w);
        QVERIFY(!m_window->isWindowModified());

        m_window->designPanel()->slider("weighting_length")->setValue(250);
        const double w2 = m_window->document()->design().weighting_length;
        m_window->findChild<QAction*>(QStringLiteral("actionSave"))->trigger();
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(m_window->files()->openFile(m_design));
        QVERIFY(m_window->files()->openFile(copy));
        QCOMPARE(m_window->document()->design().weighting_length, w2);
    }

    void recentFilesAreRemembered() {
        QVERIFY(m_window->files()->openFile(m_design));
        const QString copy = m_files.filePath(QStringLiteral("recent.stewart.json"));
        m_prompter->save_answer = copy;
        QVERIFY(m_window->files()->saveAs());
        const QStringList expected{QFileInfo(copy).absoluteFilePath(),
                                   QFileInfo(m_design).absoluteFilePath()};
        QCOMPARE(m_window->files()->recentFiles().mid(0, 2), expected);
        QMenu* menu = m_window->findChild<QMenu*>(QStringLiteral("recentMenu"));
        QVERIFY(menu->actions().size() >= 3); // two files, a separator, "clear"
        // The second entry opens the design.
        menu->actions().at(1)->trigger();
        QCOMPARE(m_window->document()->filePath(), QFileInfo(m_design).absoluteFilePath());

        // A new window (next start) has them, and the pose range.
        m_window->posePanel()->setRangePreset(0);
        m_window->posePanel()->setDrive(PosePanel::Drive::LegLengths);
        QVERIFY(m_window->close());
        MainWindow next;
        QCOMPARE(next.files()->recentFiles().mid(0, 2),
                 (QStringList{QFileInfo(m_design).absoluteFilePath(), QFileInfo(copy).absoluteFilePath()}));
        QCOMPARE(next.posePanel()->rangePreset(), 0);
        QCOMPARE(next.posePanel()->drive(), PosePanel::Drive::LegLengths);
        next.files()->clearRecentFiles();
        QVERIFY(next.files()->recentFiles().isEmpty());
        MainWindow third;
        QVERIFY(third.files()->recentFiles().isEmpty());
    }

    void windowLayoutIsRemembered() {
        auto* pose = m_window->findChild<QDockWidget*>(QStringLiteral("poseDock"));
        pose->hide();
        const QSize wanted = m_window->minimumSizeHint().expandedTo(QSize(1000, 700)) + QSize(37, 23);
        m_window->resize(wanted);
        QVERIFY(m_window->close());
        MainWindow next;
        QVERIFY(showExposed(next));
        QCOMPARE(next.size(), wanted);
        QVERIFY(next.findChild<QDockWidget*>(QStringLiteral("poseDock"))->isHidden());
    }

    // New is a blank symmetric design; templates and shipped examples open without a
    // path, so Save asks where to write and never overwrites the example.
    void examplesOpenAsTemplates() {
        QVERIFY(m_window->files()->newFromTemplate(QStringLiteral("tabletop-sos.stewart.json")));
        QCOMPARE(m_window->document()->filePath(), QString());
        QCOMPARE(m_window->document()->design().name, tabletopDesign().name);
        const QString shipped = findShippedDesign(QStringLiteral("tabletop-sos.stewart.json"));
        QVERIFY(m_window->files()->openFile(shipped, false));
        QCOMPARE(m_window->document()->filePath(), QString()); // an example is a template
        QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("template")));
        m_prompter->save_answer.clear();
        QVERIFY(!m_window->files()->save()); // Save asked where (cancelled), nothing written
        QCOMPARE(m_prompter->save_as_questions, 1);
        for (const char* name : {"actionTemplateTabletop", "actionTemplateGeneral", "actionTemplateCubic"}) {
            m_prompter->save_choice = Prompter::SaveChoice::Discard;
            m_window->findChild<QAction*>(QLatin1String(name))->trigger();
            QCOMPARE(m_window->document()->filePath(), QString());
            QVERIFY2(validate(m_window->document()->design()).empty(), name);
            QVERIFY2(m_window->document()->violations().empty(), name); // each template is reachable at home
        }
        QCOMPARE(m_window->document()->design().kind, GeometryKind::General);
        // The cubic layout: neighbouring legs are orthogonal at home (n_i · n_j = 0 or ±1).
        const auto& n = m_window->document()->evaluation().legs.unit_vectors;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                const double c = std::abs(n.col(i).dot(n.col(j)));
                QVERIFY2(c < 1e-6 || std::abs(c - 1.0) < 1e-6,
                         qPrintable(QStringLiteral("%1 %2 %3").arg(i).arg(j).arg(c)));
            }
        m_window->findChild<QAction*>(QStringLiteral("actionNew"))->trigger();
        QCOMPARE(m_window->document()->design().kind, GeometryKind::Symmetric);
        for (const ParameterSpec& spec : designParameters())
            QCOMPARE(spec.get(m_window->document()->design()), spec.default_value);
    }

    // An unknown key is kept, and the window warns naming it and the nearest known key.
    void unknownKeyIsWarnedAbout() {
        const QString path = m_files.filePath(QStringLiteral("typo.stewart.json"));
        DesignFile file;
        file.design = tabletopDesign();
        nlohmann::ordered_json doc = designToJson(file);
        doc["payload"]["mas"] = 7.0;
        QVERIFY(writeFileAtomically(QFile::encodeName(path).toStdString(), doc.dump(2)).empty());
        QVERIFY(m_window->files()->openFile(path, false));
        QVERIFY2(m_window->files()->lastWarnings().contains(QStringLiteral("payload.mas")),
                 qPrintable(m_window->files()->lastWarnings()));
        QVERIFY2(m_window->files()->lastWarnings().contains(QStringLiteral("\"payload.mass\"")),
                 qPrintable(m_window->files()->lastWarnings()));
        QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("payload.mas")));
        QVERIFY(m_window->files()->openFile(m_design, false));
        QVERIFY(m_window->files()->lastWarnings().isEmpty());
    }

    // Save As has a shortcut, Recent shows the folder, the 3D status says what it means,
    // the open dialog starts in the last folder used.
    void shortcutsRecentPathsAndFolders() {
        auto* saveAs = m_window->findChild<QAction*>(QStringLiteral("actionSaveAs"));
        QVERIFY(!saveAs->shortcut().isEmpty());
        QVERIFY(m_window->files()->openFile(m_design));
        QMenu* menu = m_window->findChild<QMenu*>(QStringLiteral("recentMenu"));
        QVERIFY2(menu->actions().at(0)->text().contains(QDir::toNativeSeparators(m_files.path())),
                 qPrintable(menu->actions().at(0)->text()));
        auto* status = m_window->findChild<QLabel*>(QStringLiteral("renderModeLabel"));
        QVERIFY(!status->text().contains(QStringLiteral("off-screen")));
        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        QVERIFY(m_window->files()->newFromTemplate(QStringLiteral("cubic.stewart.json")));
        m_prompter->open_answer.clear();
        m_window->files()->open();
        QCOMPARE(m_prompter->asked_folder, QFileInfo(m_design).absolutePath());
    }

    // Help: the user guide is built in and opens; the shortcut list is generated from the actions.
    void helpOpens() {
        QVERIFY(userGuideMarkdown().contains(QStringLiteral("Table 1")));
        m_window->findChild<QAction*>(QStringLiteral("actionUserGuide"))->trigger();
        auto* guide = m_window->findChild<QWidget*>(QStringLiteral("userGuide"));
        QVERIFY(guide != nullptr && guide->isVisible());
        QVERIFY(guide->findChild<QTextBrowser*>()->toPlainText().contains(QStringLiteral("Sizing")));
        m_window->findChild<QAction*>(QStringLiteral("actionKeyboardShortcuts"))->trigger();
        auto* keys = m_window->findChild<QWidget*>(QStringLiteral("keyboardShortcuts"));
        QVERIFY(keys != nullptr && keys->isVisible());
        const QString text = keys->findChild<QTextBrowser*>()->toPlainText();
        for (const char* name : {"actionSaveAs", "actionUndo", "actionHome", "actionUserGuide"}) {
            const auto* action = m_window->findChild<QAction*>(QLatin1String(name));
            QVERIFY2(text.contains(action->shortcut().toString(QKeySequence::NativeText)), name);
        }
        QVERIFY(m_window->findChild<QAction*>(QStringLiteral("actionWhatsThis")) != nullptr);
        // The sizing panel is a dock of the window.
        QVERIFY(m_window->findChild<QDockWidget*>(QStringLiteral("sizingDock")) != nullptr);
        QVERIFY(m_window->sizingPanel() != nullptr);
    }

    // The heat map's settings come back after a restart (the temporary settings file).
    void heatmapSettingsAreRemembered() {
        auto* panel = m_window->findChild<HeatmapPanel*>();
        QVERIFY(panel != nullptr);
        HeatmapSettings s = panel->controller()->settings();
        s.metric = workspace::MapMetric::InverseConditionNumberFrobenius;
        s.x = *workspace::makeMapAxis("base_radius", 0.2, 0.4, 32).value;
        s.y = *workspace::makeMapAxis("rz", -0.1, 0.2, 16).value;
        s.at_home_pose = false;
        panel->controller()->setSettings(s);
        QVERIFY(m_window->close());
        MainWindow next;
        const HeatmapSettings r = next.findChild<HeatmapPanel*>()->controller()->settings();
        QCOMPARE(r.metric, s.metric);
        QCOMPARE(r.x.name(), std::string_view("base_radius"));
        QCOMPARE(r.x.minimum, 0.2);
        QCOMPARE(r.x.maximum, 0.4);
        QCOMPARE(r.x.count, 32);
        QCOMPARE(r.y.name(), std::string_view("rz"));
        QCOMPARE(r.y.minimum, -0.1);
        QCOMPARE(r.y.count, 16);
        QVERIFY(!r.at_home_pose);
        // A stored axis that is no longer valid is ignored, not applied.
        QSettings().setValue(QStringLiteral("heatmap/x/name"), QStringLiteral("no_such_axis"));
        MainWindow third;
        QCOMPARE(third.findChild<HeatmapPanel*>()->controller()->settings().x.name(), std::string_view("x"));
    }

    // The camera fits the mechanism again when it grows far (a 1 m platform), not on
    // every small change.
    void cameraRefitsWhenTheDesignGrows() {
        const int before = m_window->cameraRefits();
        QVERIFY(!m_window->document()->setParameter(*findParameter("platform_radius"), 0.16));
        QCOMPARE(m_window->cameraRefits(), before);
        QVERIFY(!m_window->document()->setParameter(*findParameter("base_radius"), 1.0));
        QVERIFY(!m_window->document()->setParameter(*findParameter("platform_radius"), 1.0));
        QVERIFY(m_window->cameraRefits() > before);
    }

    // Every panel at 1280 × 720 and 1920 × 1080, raised in its dock: nothing is cut off (clippedFields: no
    // value box, button or label narrower than its text or outside what its dock shows, no horizontal scroll
    // bar, no elided tab name), and a picture of each is written to the build folder (panel-NAME-WxH.png) to
    // look at.
    void everyPanelFitsAtCommonSizes() {
        qInfo("window: minimum size %d × %d px", m_window->minimumSizeHint().width(),
              m_window->minimumSizeHint().height());
        QStringList clipped;
        for (const QSize size : {QSize(1280, 720), QSize(1920, 1080)}) {
            // A window opened at that size (the first run on such a screen fits the window to it).
            MainWindow::Options options;
            options.use_settings = false;
            options.render_mode = RenderMode::Unavailable;
            MainWindow window(options);
            QVERIFY(showExposed(window, size));
            QCOMPARE(window.size(), size);
            const QList<QDockWidget*> docks = window.findChildren<QDockWidget*>();
            QVERIFY(docks.size() >= 10);
            for (QDockWidget* dock : docks)
                qInfo("%s: width %d, size hint %d, minimum %d", qPrintable(dock->objectName()), dock->width(),
                      dock->sizeHint().width(), dock->minimumSizeHint().width());
            for (QDockWidget* dock : docks) {
                dock->raise();
                QCoreApplication::processEvents();
                QTRY_VERIFY(dock->widget()->isVisible());
                // Each tab of a dock's own tab widget (the Dynamics dock's plots and parameters) in turn.
                QList<QTabWidget*> tabs = dock->findChildren<QTabWidget*>();
                const QString where = QStringLiteral("%1 at %2×%3")
                                          .arg(dock->objectName())
                                          .arg(size.width())
                                          .arg(size.height());
                clipped += clippedFields(&window, dock, where);
                for (QTabWidget* tab : tabs)
                    for (int i = 0; i < tab->count(); ++i) {
                        tab->setCurrentIndex(i);
                        QCoreApplication::processEvents();
                        clipped += clippedFields(&window, dock,
                                                 where + QStringLiteral(", ") + tab->objectName() +
                                                     QStringLiteral(" tab ") + tab->tabText(i));
                    }
                for (QTabWidget* tab : tabs)
                    tab->setCurrentIndex(0);
                const QString file = QStringLiteral(STEWART_BINARY_DIR "/panel-%1-%2x%3.png")
                                         .arg(dock->objectName())
                                         .arg(size.width())
                                         .arg(size.height());
                QVERIFY(window.grabWindowImage().save(file));
            }
        }
        clipped.removeDuplicates();
        for (const QString& line : clipped)
            qWarning("cut off: %s", qPrintable(line));
        QVERIFY2(clipped.isEmpty(), qPrintable(QStringLiteral("%1 fields cut off").arg(clipped.size())));
    }

    // A unit switch is not an edit: nothing is marked modified, no undo step, no designChanged or
    // evaluationChanged (so no result goes stale), and every panel relabels itself.
    void unitSwitchIsNotAnEdit() {
        QVERIFY(m_window->files()->openFile(m_design));
        DesignDocument* doc = m_window->document();
        const QString title = m_window->windowTitle();
        const int undoSteps = doc->undoStack()->count();
        const int undoIndex = doc->undoStack()->index();
        const Vector6 region = m_window->analysisPanel()->halfRanges();
        QSignalSpy designChanged(doc, &DesignDocument::designChanged);
        QSignalSpy evaluationChanged(doc, &DesignDocument::evaluationChanged);
        QSignalSpy modifiedChanged(doc, &DesignDocument::modifiedChanged);
        QSignalSpy unitsChanged(m_window->displayUnits(), &DisplayUnits::changed);
        m_window->findChild<QAction*>(QStringLiteral("actionUnits_si"))->trigger();
        QCOMPARE(unitsChanged.size(), 1);
        QCOMPARE(designChanged.size(), 0);
        QCOMPARE(evaluationChanged.size(), 0);
        QCOMPARE(modifiedChanged.size(), 0);
        QVERIFY(!doc->isModified());
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(m_window->windowTitle(), title);
        QCOMPARE(doc->undoStack()->count(), undoSteps);
        QCOMPARE(doc->undoStack()->index(), undoIndex);
        // Relabelled in place: the same widgets, in metres, showing the same SI values.
        QDoubleSpinBox* radius = m_window->designPanel()->spinBox("base_radius");
        QCOMPARE(radius->suffix(), QStringLiteral(" m"));
        QCOMPARE(radius->value(), doc->design().symmetric.base_radius);
        QCOMPARE(m_window->posePanel()->spinBox(0)->suffix(), QStringLiteral(" m"));
        QVERIFY(m_window->readoutsPanel()->legLengthText(0).endsWith(QStringLiteral(" m")));
        QVERIFY(m_window->jointsPanel()
                    ->model()
                    ->headerData(0, Qt::Horizontal)
                    .toString()
                    .contains(QStringLiteral("[m]")));
        QVERIFY(m_window->analysisPanel()->halfRanges() == region);
        auto* regionX = m_window->analysisPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("region_x"));
        QVERIFY(regionX != nullptr);
        QCOMPARE(regionX->suffix(), QStringLiteral(" m"));
        QCOMPARE(designChanged.size(), 0); // relabelling set no value back into the document
        QVERIFY(!doc->isModified());
        // Back: the same figures as at the start.
        m_window->findChild<QAction*>(QStringLiteral("actionUnits_engineering"))->trigger();
        QCOMPARE(radius->suffix(), QStringLiteral(" mm"));
        QCOMPARE(radius->value(), doc->design().symmetric.base_radius * 1e3);
        QCOMPARE(unitsChanged.size(), 2);
        QCOMPARE(designChanged.size(), 0);
        QVERIFY(!doc->isModified());
    }

    // View > Units switches every panel between engineering and SI units, and the
    // choice comes back after a restart.
    void unitsPreference() {
        QCOMPARE(m_window->displayUnits()->system(), UnitSystem::Engineering);
        QVERIFY(m_window->readoutsPanel()->legLengthText(0).endsWith(QStringLiteral(" mm")));
        QVERIFY(m_window->designPanel()->spinBox("strut_stiffness") == nullptr); // the Dynamics dock's row
        m_window->findChild<QAction*>(QStringLiteral("actionUnits_si"))->trigger();
        QCOMPARE(m_window->displayUnits()->system(), UnitSystem::SI);
        // Built again in the new units, with the same rows: the dynamics groups stay in the Dynamics dock.
        QVERIFY(m_window->designPanel()->spinBox("strut_stiffness") == nullptr);
        QVERIFY(m_window->designPanel()->spinBox("payload_inertia_xy") != nullptr);
        const QString length = m_window->readoutsPanel()->legLengthText(0);
        QVERIFY2(length.endsWith(QStringLiteral(" m")) && length.startsWith(QStringLiteral("0.362")),
                 qPrintable(length));
        QDoubleSpinBox* radius = m_window->designPanel()->spinBox("base_radius");
        QCOMPARE(radius->suffix(), QStringLiteral(" m"));
        QCOMPARE(radius->value(), 0.3);
        radius->setValue(0.31); // typed in metres
        QCOMPARE(m_window->document()->design().symmetric.base_radius, 0.31);
        QCOMPARE(m_window->sizingPanel()->figureText(SizingPanel::Figure::TorqueToForceRatio),
                 QStringLiteral("0.1500 m"));
        // The pose panel follows too, and still moves the platform by what it shows.
        QDoubleSpinBox* x = m_window->posePanel()->spinBox(0);
        QVERIFY2(x->suffix() == QStringLiteral(" m"), qPrintable(x->suffix()));
        x->setValue(0.002);
        QCOMPARE(m_window->document()->poseOffset().x, 0.002);
        QVERIFY(m_window->jointsPanel()
                    ->model()
                    ->headerData(0, Qt::Horizontal)
                    .toString()
                    .contains(QStringLiteral("[m]")));
        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        QVERIFY(m_window->close());
        MainWindow next; // reads the preference
        QCOMPARE(next.displayUnits()->system(), UnitSystem::SI);
        QVERIFY(next.findChild<QAction*>(QStringLiteral("actionUnits_si"))->isChecked());
        next.findChild<QAction*>(QStringLiteral("actionUnits_engineering"))->trigger();
        QCOMPARE(next.designPanel()->spinBox("base_radius")->suffix(), QStringLiteral(" mm"));
        QVERIFY(next.readoutsPanel()->legLengthText(0).endsWith(QStringLiteral(" mm")));
    }

private:
    QTemporaryDir m_settings;
    QTemporaryDir m_files;
    QString m_design;
    MainWindow* m_window = nullptr;
    ScriptedPrompter* m_prompter = nullptr;
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
