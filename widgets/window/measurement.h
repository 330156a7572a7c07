#pragma once
//! `stewart-designer --measure`: times the path from a slider change to updated readouts and to the next
//! rendered 3D frame over a scripted drag, and the start-up time to the first frame. Printed, never asserted.

#include <QElapsedTimer>

namespace stewart::widgets {

class MainWindow;

//! Wait until the 3D view has rendered a frame (or `timeout_ms` passed). True when one was rendered.
bool waitForFrame(MainWindow& window, int timeout_ms);
//! Run the event loop until the workspace shown in the 3D view (View > Workspace) is computed, or for at most
//! `timeout_ms`; at once when it is hidden. False on timeout.
bool waitForWorkspace(MainWindow& window, int timeout_ms);

//! Run the measurements on a shown window and print them on stdout; `since_start` started in main(). Returns
//! 0.
int runMeasurements(MainWindow& window, const QElapsedTimer& since_start);

} // namespace stewart::widgets
