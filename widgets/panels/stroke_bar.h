#pragma once
//! A horizontal bar showing how much of a leg's stroke (leg_length_min … leg_length_max) is used: the core's
//! strokeFraction, 0 at the shortest and 1 at the longest allowed length. Outside [0, 1] it is drawn red.

#include <QWidget>

namespace stewart::widgets {

class StrokeBar : public QWidget {
    Q_OBJECT
    Q_PROPERTY(double fraction READ fraction)
public:
    explicit StrokeBar(QWidget* parent = nullptr);
    //! Fraction of the stroke [unitless]; NaN shows "—".
    void setFraction(double fraction);
    [[nodiscard]] double fraction() const { return m_fraction; }
    [[nodiscard]] QSize sizeHint() const override;
    [[nodiscard]] QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double m_fraction = 0.0;
};

} // namespace stewart::widgets
