#include "stewart/widgets/panels/joints_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

#include <cmath>

namespace stewart::widgets {

namespace {

//! Shown: µm resolution (mm with 3 decimals, or m with 6 under SI units).
DisplayUnit shownUnit(const DisplayUnits& units) {
    return millimetres(units.system(), 3);
}
//! The editor's: finer than shown, so a typed value is kept as typed (down to 1 nm).
DisplayUnit editUnit(const DisplayUnits& units) {
    return millimetres(units.system(), 6);
}

//! Edits a coordinate in the shown unit with a spin box of the table's resolution.
class LengthDelegate : public QStyledItemDelegate {
public:
    LengthDelegate(const DisplayUnits& units, QObject* parent)
        : QStyledItemDelegate(parent), m_units(units) {}
    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
        auto* spin = new QDoubleSpinBox(parent);
        spin->setFrame(false);
        spin->setDecimals(editUnit(m_units).decimals);
        spin->setRange(-100000.0, 100000.0);
        spin->setSuffix(QStringLiteral(" ") + editUnit(m_units).symbol);
        spin->setAlignment(Qt::AlignRight);
        return spin;
    }

private:
    const DisplayUnits& m_units;
};

} // namespace

JointTableModel::JointTableModel(DesignDocument* document, const DisplayUnits& units, QObject* parent)
    : QAbstractTableModel(parent), m_document(document), m_units(units) {
    connect(m_document, &DesignDocument::designChanged, this,
            [this] { emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1)); });
    connect(&m_units, &DisplayUnits::changed, this, [this] {
        emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
    });
}

int JointTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : 2 * kLegCount;
}
int JointTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : 3;
}

QVariant JointTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid))
        return {};
    const bool base = index.row() < kLegCount;
    const int leg = index.row() % kLegCount;
    const Design& design = m_document->design();
    const double value = (base ? design.base_joints : design.platform_joints)(index.column(), leg);
    const double mm = value * shownUnit(m_units).scale; // in the shown unit (mm, or m under SI)
    switch (role) {
    case Qt::DisplayRole:
        return QString::number(mm, 'f', shownUnit(m_units).decimals);
    case Qt::EditRole:
        return mm;
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
        return base ? tr("%1 of base joint b%2, in the base frame B [%3]")
                          .arg(QChar(u"xyz"[index.column()]))
                          .arg(leg + 1)
                          .arg(shownUnit(m_units).symbol)
                    : tr("%1 of platform joint a%2, in the platform frame P [%3]")
                          .arg(QChar(u"xyz"[index.column()]))
                          .arg(leg + 1)
                          .arg(shownUnit(m_units).symbol);
    default:
        return {};
    }
}

QVariant JointTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole)
        return {};
    if (orientation == Qt::Horizontal) {
        if (section < 0 || section > 2)
            return {};
        return QStringLiteral("%1 [%2]").arg(QChar(u"xyz"[section])).arg(shownUnit(m_units).symbol);
    }
    if (section < 0 || section >= 2 * kLegCount)
        return {};
    const bool base = section < kLegCount;
    const int leg = section % kLegCount + 1;
    if (role == Qt::ToolTipRole)
        return base ? tr("Base joint b%1 (in B)").arg(leg) : tr("Platform joint a%1 (in P)").arg(leg);
    return base ? QStringLiteral("b%1").arg(leg) : QStringLiteral("a%1").arg(leg);
}

Qt::ItemFlags JointTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid))
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (m_document->design().kind == GeometryKind::General)
        f |= Qt::ItemIsEditable;
    return f;
}

bool JointTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid))
        return false;
    bool ok = false;
    const double mm = value.toDouble(&ok);
    if (!ok) {
        emit problemReported(tr("Not a number: %1").arg(value.toString()));
        return false;
    }
    // Committing an editor that shows the stored value (rounded to its decimals) changes nothing: the
    // displayed precision must never change the stored coordinate, nor add an undo step.
    const double stored = this->data(index, Qt::EditRole).toDouble();
    const double scale = std::pow(10.0, editUnit(m_units).decimals);
    if (mm == stored || std::round(stored * scale) == std::round(mm * scale))
        return true;
    const JointSide side = index.row() < kLegCount ? JointSide::Base : JointSide::Platform;
    const Problems problems = m_document->setJointCoordinate(side, index.row() % kLegCount, index.column(),
                                                             mm / shownUnit(m_units).scale);
    if (!problems.empty()) {
        emit problemReported(formatProblems(problems));
        return false;
    }
    return true;
}

JointsPanel::JointsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Geometry"), this));
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("geometryKind"));
    m_kind->addItem(tr("Symmetric (from r_a, r_b, α_a, α_b)"));
    m_kind->addItem(tr("General (twelve joints)"));
    m_kind->setToolTip(tr("Symmetric: the study's layout, joints follow from the design parameters.\n"
                          "General: every joint coordinate is edited in the table."));
    top->addWidget(m_kind, 1);
    layout->addLayout(top);

    m_hint = new QLabel(this);
    m_hint->setWordWrap(true);
    layout->addWidget(m_hint);

    m_model = new JointTableModel(document, units, this);
    m_view = new QTableView(this);
    m_view->setObjectName(QStringLiteral("jointTable"));
    m_view->setModel(m_model);
    m_view->setItemDelegate(new LengthDelegate(units, m_view));
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    layout->addWidget(m_view, 1);

    connect(m_model, &JointTableModel::problemReported, this, &JointsPanel::problemReported);
    connect(m_kind, &QComboBox::activated, this, [this](int index) {
        m_document->setGeometryKind(index == 1 ? GeometryKind::General : GeometryKind::Symmetric);
    });
    connect(m_document, &DesignDocument::designChanged, this, &JointsPanel::refresh);
    refresh();
}

void JointsPanel::refresh() {
    const bool general = m_document->design().kind == GeometryKind::General;
    m_kind->setCurrentIndex(general ? 1 : 0);
    m_hint->setText(general
                        ? tr("Double-click a cell to move a joint. Switching back to symmetric derives the "
                             "joints from the design parameters again.")
                        : tr("The joints follow from the design parameters (read-only). Choose General to "
                             "edit them one by one."));
}

} // namespace stewart::widgets
