#pragma once
//! How the 3D view shows the constant-orientation workspace.

namespace stewart::widgets {

enum class WorkspaceDisplay {
    Hidden,  //!< not drawn (nothing is computed)
    Surface, //!< the boundary of the reachable positions as a translucent surface
    Points,  //!< the reachable nodes of the workspace grid as a point cloud
};

} // namespace stewart::widgets
