#pragma once
// GL-free scene snapshot: plain data handed from the simulation to the renderer.
// World frame: x right, y up on the emulator table (the plane of motion), z towards the viewer.
// Units: metres, radians.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ccsim/render/plot.hpp"

namespace ccsim::render {

enum class Shape : std::uint8_t { Box, Cylinder, Sphere, Mesh };

struct SceneBody {
  std::string name;                         // for diagnostics only
  Shape shape = Shape::Box;
  std::string mesh;                         // resolved path, only for Shape::Mesh
  std::array<double, 3> position_m{};       // world position of the body's frame origin
  std::array<double, 4> quaternion_wxyz{1, 0, 0, 0};  // world orientation
  // Box: full extents; Cylinder: (diameter, diameter, height along local z); Sphere: diameter; Mesh: the
  // footprint (x, y) the mesh is fitted into, scaled uniformly (z alike) with its bounds centred on the
  // body's origin.
  std::array<double, 3> size_m{1, 1, 1};
  std::array<float, 4> color_rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

// A polyline drawn in the scene (EE path, panel centreline, ...).
struct ScenePolyline {
  std::vector<std::array<double, 3>> points_m;
  std::array<float, 4> color_rgba{1, 1, 1, 1};
  float width_px = 2.0f;
};

// A deformable strip (the soft-body panel): a chain of nodes drawn as boxes between neighbours,
// `width_m` across (in the plane of motion) and `thickness_m` high, so it is lit and casts a shadow.
// Redrawn from its nodes every frame.
struct SceneStrip {
  std::string name;
  std::vector<std::array<double, 3>> nodes_m;  // world positions, >= 2 to be drawn
  double width_m = 0.02;
  double thickness_m = 0.05;
  std::array<float, 4> color_rgba{0.85f, 0.80f, 0.35f, 1.0f};
};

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
  std::vector<std::string> caption_lines;   // drawn by the ImGui overlay, top-left
  std::vector<PlotPanel> panels;            // live plots drawn by the overlay, in pixels of the frame
};

// An RGBA8 image, rows top-down, tightly packed (stride = 4 * width).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

}  // namespace ccsim::render
