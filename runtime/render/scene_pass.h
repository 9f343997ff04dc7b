#pragma once
// Draws a scene mesh with OpenGL into its viewport, depth-tested: surfaces
// (pushed back a little, so lines lying on them win), lines, particles, then
// round markers lifted toward the eye, so a dot stays in front of the lines
// that meet at it. It joins an ImGui frame as a callback command in a draw
// list, so the inspector and captions are drawn over it in the same frame.
// The frame clears depth once, so the passes of a frame must have viewports
// that do not overlap (a film strip's frames do not).
// A GL_LINES vertex pair per stick took about half the CPU time of ImGui's
// quads for the same 48,641 sticks (snapshot_bench), and gives depth.
#include "render/scene_mesh.h"

struct ImDrawList;

namespace tether::render {

// Adds the mesh to the list; the mesh must outlive the frame's rendering.
void add_scene_pass(ImDrawList &list, const SceneMesh &mesh);

}  // namespace tether::render
