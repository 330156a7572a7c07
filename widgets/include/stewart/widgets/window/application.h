#pragma once
//! The stewart-designer program, so that its main() is a few lines:
//!   stewart-designer [FILE]                      open FILE (or the study's tabletop design)
//!   stewart-designer --screenshot PNG [FILE]     render the main window off screen to PNG and exit
//!   stewart-designer --measure [FILE]            print start-up and slider-to-readout times and exit
//!   stewart-designer --catalogue DIR[:DIR] ...   also load these catalogue folders (the Components dock)
//! Exit status: 0 success, 1 failure (image not written, or no display to show a window on), 2 bad usage,
//! 3 invalid design file. With no display at all the program never aborts: --screenshot still works (3D is
//! then "unavailable") and an interactive start says that there is no display.

namespace stewart::widgets {

int runStewartDesigner(int argc, char** argv);

} // namespace stewart::widgets
