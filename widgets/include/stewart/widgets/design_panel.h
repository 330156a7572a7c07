#pragma once
//! The design panel: a slider and a spin box for every row of the core's parameter table, grouped by the
//! section of the design file the row lives in. A new table row appears here without code changes.
//! Values are shown in the row's display unit and set through DesignDocument::setParameter (SI). A slider
//! drag is one undo step.

#include "stewart/widgets/design_document.h"

#include <QWidget>

#include <memory>
#include <string_view>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSlider;

namespace stewart::widgets {

class DesignPanel : public QWidget {
    Q_OBJECT
public:
    explicit DesignPanel(DesignDocument* document, QWidget* parent = nullptr);
    ~DesignPanel() override;

    //! The slider / spin box of parameter `name` (the table's name), or nullptr.
    [[nodiscard]] QSlider* slider(std::string_view name) const;
    [[nodiscard]] QDoubleSpinBox* spinBox(std::string_view name) const;
    //! SI value of slider position `position` of parameter `name`.
    [[nodiscard]] double sliderValue(std::string_view name, int position) const;

signals:
    //! An edit was refused; `message` says why (for the status bar).
    void problemReported(const QString& message);

private:
    struct Row;
    Row* row(std::string_view name) const;
    void build();
    void refresh();
    void onSliderChanged(Row& row, int position);
    void onSpinBoxChanged(Row& row, double shown);

    DesignDocument* m_document;
    QLineEdit* m_name = nullptr;
    std::vector<std::unique_ptr<Row>> m_rows;
};

} // namespace stewart::widgets
