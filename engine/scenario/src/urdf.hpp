#pragma once
// The spatial chaser from a URDF file (system.spatial.urdf, docs/scenarios.md and docs/plant.md "The chaser from a
// URDF"): liburdfdom reads the tree, TinyXML gives each link and joint its line for the messages, and the tree becomes
// the spatial description (base inertia and mass, wheels, the serial arm, the EE frame) that the model and the plant
// take. Fixed joints are merged into their parent (mass, CoM and inertia combined); continuous joints named as wheels
// on the base are reaction wheels; the remaining revolute or continuous joints must form one chain from the base.
#include <string>
#include <vector>

#include "ccsim/scenario/scenario.hpp"

namespace ccsim::scenario::build {

struct UrdfRequest {
  std::string file;                 // absolute
  std::vector<std::string> wheels;  // continuous joints on the base that are reaction wheels
  std::vector<Origin> wheel_where;  // where each is named in the scenario
  std::string ee_link;              // the link that carries the EE (the last moving link or one fixed to it)
  Origin ee_where;                  // where ee_link is named
  Vec3 ee_position_m{};             // the EE in ee_link's frame
  Vec3 ee_rpy_rad{};
  Origin where;                     // the scenario's urdf key, for problems of the request itself
};

struct UrdfChaser {
  double base_mass_kg{};
  Vec6 base_inertia_kgm2{};         // about the base CoM, base link axes
  std::vector<SpatialWheel> wheels;
  std::vector<SpatialLink> links;
  Vec3 ee_position_m{};             // in the last link's frame
  Vec3 ee_rpy_rad{};
  std::vector<SpatialVisual> visuals;  // the base's and the links' visuals (a package:// mesh found nowhere skipped)
};

// Every problem goes to `errors` as "urdf_file:line:col: system.spatial.urdf: what" (the request's own problems at
// `where`); the result is meaningful only when none was added.
UrdfChaser readUrdfChaser(const UrdfRequest& request, std::vector<std::string>& errors);

}  // namespace ccsim::scenario::build
