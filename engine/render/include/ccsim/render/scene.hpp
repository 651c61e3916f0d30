#pragma once
// GL-free scene snapshot: plain data handed from the simulation to the renderer.
// World frame: x right, y up on the emulator table (the plane of motion), z towards the viewer.
// Units: metres, radians.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ccsim/plot/plot.hpp"

namespace ccsim::render {

enum class Shape : std::uint8_t { Box, Cylinder, Sphere, Mesh };

struct SceneBody {
  std::string name;                         // for diagnostics only
  Shape shape = Shape::Box;
  // Only for Shape::Mesh: an absolute path, or a file name in the renderer's mesh folder (RendererConfig::mesh_dir:
  // assets/meshes/, the generated spacecraft meshes). A mesh's material colours multiply color_rgba.
  std::string mesh;
  std::array<double, 3> position_m{};       // world position of the body's frame origin
  std::array<double, 4> quaternion_wxyz{1, 0, 0, 0};  // world orientation
  // Box: full extents; Cylinder: (diameter, diameter, height along local z); Sphere: diameter; Mesh: the
  // footprint (x, y) the mesh is fitted into, scaled uniformly (z alike) with its bounds centred on the
  // body's origin.
  std::array<double, 3> size_m{1, 1, 1};
  std::array<float, 4> color_rgba{0.7f, 0.7f, 0.7f, 1.0f};
  // Shape::Mesh only: true draws the mesh in its own coordinates scaled by size_m on each axis (a URDF mesh's scale),
  // its origin at position_m, with no fitting or centring.
  bool mesh_own_frame = false;
};

// A polyline drawn in the scene (EE path, panel centreline, ...).
struct ScenePolyline {
  std::vector<std::array<double, 3>> points_m;
  std::array<float, 4> color_rgba{1, 1, 1, 1};
  float width_px = 2.0f;
};

// How a strip is drawn: Boxes, one lit box per segment in `color_rgba` (overlapping at the nodes); SolarArray,
// one continuous ribbon through the nodes from the first to the last (smooth at the nodes, ends square), its top
// face a solar array (three panels in a silver frame, dark blue cells between lighter lines, drawn from the
// ribbon's own coordinates), its edges and back silver and grey; color_rgba multiplies it.
enum class StripStyle : std::uint8_t { Boxes, SolarArray };

// A deformable strip (the soft-body panel): a chain of nodes drawn between neighbours, `width_m` across (in the
// plane of motion, or along each node's `across`) and `thickness_m` high, so it is lit and casts a shadow. Redrawn
// from its nodes every frame.
struct SceneStrip {
  std::string name;
  std::vector<std::array<double, 3>> nodes_m;  // world positions, >= 2 to be drawn
  // One a node, or empty: the direction of the width at each node (made square to the strip there; a spatial panel
  // bends and twists out of any plane). Empty: horizontal (z × the strip).
  std::vector<std::array<double, 3>> across;
  double width_m = 0.02;
  double thickness_m = 0.05;
  std::array<float, 4> color_rgba{0.85f, 0.80f, 0.35f, 1.0f};
  StripStyle style = StripStyle::Boxes;
};

// The bodies' lighting. Key: the key light (shadowed) and an ambient term, one specular setting for all (the
// plain look). Studio: the same key light and a dimmer ambient, a cool unshadowed fill light from the lower right
// (opposite the key) and each mesh's own specular colour and exponent (foil against paint): the realistic look.
// The table is lit the same in both.
enum class Lighting : std::uint8_t { Key, Studio };

struct Camera {
  std::array<double, 3> eye_m{0, 0.5, 6};
  std::array<double, 3> target_m{0, 0.5, 0};
  std::array<double, 3> up{0, 1, 0};
  double fov_y_deg = 40.0;
};

struct SceneSnapshot {
  double t_s = 0.0;
  Camera camera;
  std::vector<SceneBody> bodies;
  std::vector<ScenePolyline> polylines;
  std::vector<SceneStrip> strips;
  Lighting lighting = Lighting::Key;
  // The table under the bodies (the planar emulator's; it takes their shadows). Off: the bodies float in the
  // background colour (a spatial run's film: space).
  bool table = true;
  std::vector<std::string> caption_lines;   // drawn by the ImGui overlay, top-left
  std::vector<plot::Panel> panels;            // live plots drawn by the overlay, in pixels of the frame
};

// An RGBA8 image, rows top-down, tightly packed (stride = 4 * width).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

}  // namespace ccsim::render
