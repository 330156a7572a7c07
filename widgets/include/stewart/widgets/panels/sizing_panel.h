#pragma once
//! The sizing panel: the study's Table 1, live. The peak net force and torque the payload requires, their
//! ratio (labelled "suggested w"), the peak force of one actuator for the force requirement, the
//! torque requirement and both at once (box and ball wrench models), the platform radius the torque needs,
//! the leg stroke over the travel box and the peak leg speed: the core's sizeActuators at the document's
//! current pose, recomputed whenever the design or the pose changes. Every figure carries its unit and a
//! tooltip saying how it is computed; a figure that does not exist (singular pose) says so. The figures'
//! labels, groups, tooltips and dimensions are the core's kSizingFigures (statics/sizing.h), their units the
//! unit table's in the system of the DisplayUnits the panel is given (it reformats when they change).

#include "stewart/statics/sizing.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/panels/format.h"

#include <QWidget>

#include <vector>

class QLabel;

namespace stewart::widgets {

class DisplayUnits;

class SizingPanel : public QWidget {
    Q_OBJECT
public:
    //! The figures, in display order (the core's SizingFigure); `figureText(Figure)` is what the panel
    //! shows for it.
    using Figure = SizingFigure;

    //! One requirement with pass/fail and its margin (the requirements summary).
    struct Check {
        QString name; //!< "Travel box within the leg-length limits"
        bool pass = false;
        double margin = 0.0; //!< smallest distance to failing, negative when failed [SI: m, rad or N]
        QString text;        //!< "pass, margin 12.345 mm"
        QString tooltip;     //!< how it is checked
    };
    //! Every requirement at the document's current pose: the travel box (the 64 corners ±Δx_pp/2,
    //! ±Δφ_pp/2 about the pose) within the leg-length limits, within the joint-angle limit, clear of leg
    //! interference (when legs have a diameter), and finite actuator forces (not singular).
    [[nodiscard]] static std::vector<Check> requirementChecks(const Design& design, const Pose& pose,
                                                              const SizingReport& report, UnitSystem system);
    [[nodiscard]] const std::vector<Check>& checks() const { return m_checks; }

    //! Figures in the system of `units`, reformatted when it changes (`units` must outlive the panel).
    SizingPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);

    //! The text shown for `figure` ("880.3 N", "—" when it does not exist).
    [[nodiscard]] QString figureText(Figure figure) const;
    //! What the panel was last computed from (the core's sizeActuators at the document's pose).
    [[nodiscard]] const SizingReport& report() const { return m_report; }
    //! `figure` of `report` formatted as the panel shows it (tests compare against the core through it).
    [[nodiscard]] static QString format(Figure figure, const SizingReport& report, UnitSystem system);

private:
    void build();
    void refresh();
    [[nodiscard]] UnitSystem system() const;

    DesignDocument* m_document;
    const DisplayUnits* m_units;
    SizingReport m_report;
    std::vector<QLabel*> m_values; //!< one per Figure
    std::vector<Check> m_checks;
    QLabel* m_summary = nullptr; //!< the requirements summary, one line per check
    QLabel* m_note = nullptr;
};

} // namespace stewart::widgets
