// The component choices with their verdicts. The catalogue (issue 12's catalogue part) fills this section;
// until a design can name components it says so.
#include "stewart/report/sections.h"

namespace stewart::report {

Section componentsSection(const ReportInput&) {
    Section section;
    section.blocks.push_back(
        Paragraph{"No components chosen: this design names no actuators, joints or sensors "
                  "from a catalogue, so there are no verdicts to show."});
    return section;
}

} // namespace stewart::report
