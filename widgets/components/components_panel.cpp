#include "stewart/widgets/components/components_panel.h"

#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/ranking.h"

#include <algorithm>

#include <QBrush>
#include <QCheckBox>
#include <QColor>
#include <QFont>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace stewart::widgets {

namespace {

using catalogue::Kind;
using catalogue::Level;

QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

//! Background of a row by verdict (light, so the text stays readable in either palette's text colour).
QColor levelColour(Level level) {
    switch (level) {
    case Level::Pass:
        return QColor(200, 235, 200);
    case Level::Possible:
        return QColor(245, 235, 190);
    case Level::Unknown:
        return QColor(225, 225, 225);
    case Level::Fail:
        return QColor(245, 200, 200);
    case Level::NotApplicable:
        break;
    }
    return QColor(255, 255, 255);
}

enum Column { ColumnVerdict, ColumnId, ColumnName, ColumnReasons, ColumnCount };
//! The table width from which the Name column is shown [px].
constexpr int kNameColumnFrom = 760;

} // namespace

ComponentsPanel::ComponentsPanel(DesignDocument* document,
                                 const std::vector<std::filesystem::path>& extra_folders, QWidget* parent)
    : QWidget(parent), m_document(document), m_catalogue(catalogue::loadCatalogues(extra_folders)) {
    auto* layout = new QVBoxLayout(this);
    m_ranking = new QLabel(this);
    m_ranking->setObjectName(QStringLiteral("components_ranking_summary"));
    m_ranking->setWordWrap(true);
    m_ranking->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont bold = m_ranking->font();
    bold.setBold(true);
    m_ranking->setFont(bold);
    layout->addWidget(m_ranking);
    m_advice = new QLabel(this);
    m_advice->setObjectName(QStringLiteral("components_advice"));
    m_advice->setWordWrap(true);
    m_advice->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_advice);
    m_rowHeights = new QTimer(this);
    m_rowHeights->setSingleShot(true);
    m_rowHeights->setInterval(0);
    connect(m_rowHeights, &QTimer::timeout, this, &ComponentsPanel::resizeRows);
    m_tabs = new QTabWidget(this);
    for (const Kind kind : enumValues<Kind>()) {
        QTableWidget* table = makeTable(kind);
        QString title = qstr(enumName(kind));
        title[0] = title[0].toUpper();
        m_tabs->addTab(table, title);
        m_tables.push_back(table);
    }
    layout->addWidget(m_tabs, 1);
    auto* row = new QHBoxLayout;
    m_hideFailing = new QCheckBox(tr("Hide entries that fail"), this);
    m_hideFailing->setToolTip(tr("Show only the entries that pass, may pass (a range) or lack a figure."));
    m_choose = new QPushButton(tr("Choose"), this);
    m_choose->setToolTip(tr("Write the selected entry's figures into the design (struts, joint angle limit, "
                            "sensor, plate density) as one undo step."));
    m_jointAngleWorkspace = new QCheckBox(tr("Joint angle over the reachable workspace"), this);
    m_jointAngleWorkspace->setObjectName(QStringLiteral("components_joint_angle_workspace"));
    m_jointAngleWorkspace->setToolTip(
        tr("Judge the joints against the largest joint angle over the whole reachable workspace (leg-length "
           "and interference limits, the joint-angle limit lifted) instead of over the travel box's "
           "corners. Computed in the background (about 0.1 s)."));
    // Two rows, so that the dock's narrow default width shows every control and the wrapped lines above.
    row->addWidget(m_hideFailing);
    row->addStretch(1);
    row->addWidget(m_choose);
    layout->addLayout(row);
    layout->addWidget(m_jointAngleWorkspace);
    m_summary = new QLabel(this); // the design's side: below the tables, the verdicts first
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_summary);
    m_problems = new QLabel(this);
    m_problems->setWordWrap(true);
    m_problems->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_problems);
    Problems all = m_catalogue.errors;
    all.insert(all.end(), m_catalogue.warnings.begin(), m_catalogue.warnings.end());
    m_problems->setText(all.empty() ? QString() : tr("Catalogue problems:\n") + formatProblems(all));
    m_problems->setVisible(!all.empty());

    connect(m_tabs, &QTabWidget::currentChanged, this, &ComponentsPanel::showRanking);
    connect(m_hideFailing, &QCheckBox::toggled, this, &ComponentsPanel::applyFilter);
    connect(m_jointAngleWorkspace, &QCheckBox::toggled, this, &ComponentsPanel::refresh);
    connect(m_choose, &QPushButton::clicked, this, &ComponentsPanel::chooseSelected);
    connect(m_document, &DesignDocument::designChanged, this, &ComponentsPanel::refresh);
    connect(m_document, &DesignDocument::documentReplaced, this, &ComponentsPanel::refresh);
    refresh();
}

QTableWidget* ComponentsPanel::makeTable(Kind kind) {
    auto* table = new QTableWidget(0, ColumnCount, m_tabs);
    table->setObjectName(QStringLiteral("components_") + qstr(enumName(kind)));
    table->setHorizontalHeaderLabels({tr("Verdict"), tr("Entry"), tr("Name"), tr("Reasons")});
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setWordWrap(true);
    table->horizontalHeader()->setStretchLastSection(true);
    table->horizontalHeader()->setSectionResizeMode(ColumnVerdict, QHeaderView::ResizeToContents);
    table->setColumnWidth(ColumnId, 130);
    table->setColumnWidth(ColumnName, 160);
    table->verticalHeader()->setVisible(false);
    // Wrapped reasons need new row heights whenever the Reasons column's width changes (the dock
    // resized or widened, a column dragged); coalesced into one pass after the resize.
    connect(table->horizontalHeader(), &QHeaderView::sectionResized, this, [this] { m_rowHeights->start(); });
    connect(table, &QTableWidget::cellDoubleClicked, this, [this] { chooseSelected(); });
    return table;
}

QTableWidget* ComponentsPanel::table(Kind kind) const {
    return m_tables[static_cast<size_t>(kind)];
}

void ComponentsPanel::refresh() {
    const Design& design = m_document->design();
    catalogue::VerdictSettings settings;
    if (!m_jointAngleWorkspace->isChecked()) {
        m_runner.cancel();
        m_latestJob = 0;
        Shown shown{design, catalogue::designFigures(design, settings), {}};
        for (const catalogue::Entry& e : m_catalogue.entries)
            shown.verdicts.push_back(catalogue::judgeEntry(e, design, shown.figures, m_catalogue, settings));
        display(std::move(shown));
        return;
    }
    // θ_req over the workspace: off the GUI thread (the catalogue outlives the runner).
    settings.joint_angle_workspace = workspace::WorkspaceKind::Full;
    m_summary->setText(tr("Computing the largest joint angle over the reachable workspace…"));
    const catalogue::Catalogue* catalogue = &m_catalogue;
    m_latestJob = m_runner.start(
        "components",
        [design, settings, catalogue](JobControl<NoProgress>&) {
            Shown shown{design, catalogue::designFigures(design, settings), {}};
            for (const catalogue::Entry& e : catalogue->entries)
                shown.verdicts.push_back(
                    catalogue::judgeEntry(e, design, shown.figures, *catalogue, settings));
            return shown;
        },
        [this](JobOutcome<Shown> outcome) {
            if (outcome.id != m_latestJob || !m_jointAngleWorkspace->isChecked())
                return; // superseded by a newer request or by the corners
            if (!outcome.ok()) {
                emit problemReported(formatProblems(outcome.problems));
                return;
            }
            display(std::move(*outcome.value));
        });
}

void ComponentsPanel::display(Shown shown) {
    const Design& design = shown.design;
    m_figures = shown.figures;
    m_verdicts = std::move(shown.verdicts);
    const catalogue::DesignFigures& f = m_figures;
    auto fig = [](std::optional<double> x, const char* unit) {
        return x ? qstr(catalogue::formatFigure(*x, unit)) : QStringLiteral("—");
    };
    m_summary->setText(tr("Requirements at home: F_box %1, F_ball %2, leg stroke s_req %3, leg speed %4, "
                          "bandwidth %5, joint angle θ_req %6 (%8), lowest mode %7.")
                           .arg(fig(f.force_box, "N"), fig(f.force_ball, "N"), fig(f.stroke, "m"),
                                fig(f.speed, "m/s"), fig(f.bandwidth, "Hz"), fig(f.joint_angle, "rad"),
                                fig(f.lowest_mode, "Hz"), qstr(catalogue::jointAngleSetText(f))));
    for (QTableWidget* t : m_tables)
        t->setRowCount(0);
    m_rankings = catalogue::rankAllKinds(m_verdicts);
    for (const catalogue::Ranking& k : m_rankings)
        for (const catalogue::Candidate& c : k.candidates)
            addRow(design, c);
    showRanking();
    resizeRows();
    applyFilter();
    emit verdictsShown();
}

void ComponentsPanel::addRow(const Design& design, const catalogue::Candidate& c) {
    const catalogue::Verdict& v = *c.verdict;
    QTableWidget* t = table(v.entry->kind);
    const int r = t->rowCount();
    t->insertRow(r);
    // One line per requirement (mark, offered against needed, margin); notes and sources in the tooltip.
    QStringList lines, details;
    for (const catalogue::Reason& reason : v.reasons) {
        lines << qstr(catalogue::formatReasonLine(reason));
        details << qstr(catalogue::formatReason(reason));
    }
    for (const std::string& i : v.info) {
        lines << QStringLiteral("· ") + qstr(i);
        details << qstr(i);
    }
    if (v.entry->kind == Kind::Joints) // which set the joint angle was taken over, once per joint
        lines << QStringLiteral("· θ_req ") + qstr(catalogue::jointAngleSetText(m_figures, false));
    const auto chosen = design.components.find(enumName(v.entry->kind));
    const bool is_chosen = chosen != design.components.end() && chosen->second.id == v.entry->id;
    QString verdict = qstr(enumName(v.level));
    if (c.shortfall && *c.shortfall > 1.0)
        verdict += QLatin1Char(' ') + qstr(catalogue::formatShortfall(*c.shortfall));
    if (is_chosen)
        verdict += tr(" (chosen)");
    const QString cells[ColumnCount] = {verdict, qstr(v.entry->id), qstr(v.entry->name),
                                        lines.join(QLatin1Char('\n'))};
    for (int col = 0; col < ColumnCount; ++col) {
        auto* item = new QTableWidgetItem(cells[col]);
        item->setBackground(levelColour(v.level));
        item->setForeground(QBrush(Qt::black));
        item->setData(Qt::UserRole, static_cast<int>(v.level));
        if (col == ColumnReasons)
            item->setToolTip(details.join(QLatin1Char('\n')));
        else
            item->setToolTip(qstr(v.entry->name));
        t->setItem(r, col, item);
    }
}

void ComponentsPanel::showRanking() {
    const Kind kind = static_cast<Kind>(std::max(0, m_tabs->currentIndex()));
    for (const catalogue::Ranking& k : m_rankings) {
        if (k.kind != kind)
            continue;
        m_ranking->setText(qstr(k.summary));
        QStringList advice;
        for (const std::string& a : k.advice)
            advice << QStringLiteral("• ") + qstr(a);
        m_advice->setText(advice.join(QLatin1Char('\n')));
        m_advice->setVisible(!advice.isEmpty());
        return;
    }
    m_ranking->setText(tr("No %1 in the catalogue.").arg(qstr(enumName(kind))));
    m_advice->clear();
    m_advice->setVisible(false);
}

void ComponentsPanel::resizeRows() {
    for (QTableWidget* t : m_tables) {
        // The Name column only where the reasons keep room for a line (the names are in the Entry
        // column's tooltips anyway).
        t->setColumnHidden(ColumnName, t->viewport()->width() < kNameColumnFrom);
        t->resizeRowsToContents();
    }
}

void ComponentsPanel::applyFilter() {
    for (QTableWidget* t : m_tables)
        for (int r = 0; r < t->rowCount(); ++r)
            t->setRowHidden(r, m_hideFailing->isChecked() &&
                                   t->item(r, ColumnVerdict)->data(Qt::UserRole).toInt() ==
                                       static_cast<int>(Level::Fail));
}

Problems ComponentsPanel::choose(Kind kind, const std::string& id) {
    const catalogue::Entry* entry = m_catalogue.find(kind, id);
    if (!entry)
        return {Problem{"", "", "no loaded catalogue entry \"" + id + "\"", 0, 0}};
    const auto applied = catalogue::applyChoice(m_document->design(), *entry, m_catalogue);
    if (!applied.ok())
        return applied.problems;
    return m_document->setDesign(applied.value->design, tr("Choose %1").arg(qstr(entry->id)));
}

void ComponentsPanel::chooseSelected() {
    const Kind kind = static_cast<Kind>(m_tabs->currentIndex());
    QTableWidget* t = table(kind);
    const int r = t->currentRow();
    if (r < 0 || t->isRowHidden(r))
        return;
    const Problems problems = choose(kind, t->item(r, ColumnId)->text().toStdString());
    if (!problems.empty())
        emit problemReported(formatProblems(problems));
}

} // namespace stewart::widgets
