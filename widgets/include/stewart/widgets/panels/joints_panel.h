#pragma once
//! The joints: a table of the twelve joint coordinates (b_1..b_6 in the base frame, a_1..a_6 in the platform
//! frame, x, y, z in the display unit of lengths) and the geometry kind. For a symmetric design the joints
//! follow from its parameters and the table is read-only; for a general design every cell is editable (one
//! undo step per edit).

#include "stewart/widgets/document/design_document.h"

#include <QAbstractTableModel>
#include <QWidget>

class QComboBox;
class QLabel;
class QTableView;

namespace stewart::widgets {

class DisplayUnits;

class JointTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    //! Coordinates of `document` in `units` (the headers, cells and tool tips follow when they change).
    JointTableModel(DesignDocument* document, const DisplayUnits& units, QObject* parent = nullptr);

    //! Rows 0..5 are the base joints b_1..b_6, rows 6..11 the platform joints a_1..a_6.
    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    //! Columns x, y, z.
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    //! DisplayRole: "123.456"; EditRole: the value in the shown unit (mm or m; double); ToolTipRole: what the
    //! cell is.
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
    //! Sets the coordinate (in the shown unit) through the document; false and `problemReported` when
    //! refused.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

signals:
    void problemReported(const QString& message);

private:
    DesignDocument* m_document;
    const DisplayUnits& m_units;
};

class JointsPanel : public QWidget {
    Q_OBJECT
public:
    JointsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);
    [[nodiscard]] JointTableModel* model() const { return m_model; }
    [[nodiscard]] QComboBox* kindBox() const { return m_kind; }

signals:
    void problemReported(const QString& message);

private:
    void refresh();

    DesignDocument* m_document;
    JointTableModel* m_model = nullptr;
    QComboBox* m_kind = nullptr;
    QLabel* m_hint = nullptr;
    QTableView* m_view = nullptr;
};

} // namespace stewart::widgets
