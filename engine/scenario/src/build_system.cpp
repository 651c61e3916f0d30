// buildScenario's simulation and system sections (the spatial description, the planar bodies, the arm, the target,
// the contact, the panel, the gripper, the drives, the slosh).
#include <algorithm>
#include <initializer_list>
#include <stdexcept>
#include <optional>
#include <tuple>
#include <cstdio>

#include "build_common.hpp"
#include "ccsim/scenario/panel_truss_limits.hpp"
#include "urdf.hpp"

namespace ccsim::scenario::build {

void buildSimulation(const Node& root, Scenario& s, Errors& errors) {
  const Node& sim = at(root, "simulation");
  s.simulation.step_s = number(sim, "step_s");
  s.simulation.duration_s = number(sim, "duration_s");
  s.simulation.seed = static_cast<std::uint64_t>(number(sim, "seed"));
  {  // The run is a whole number of steps, at least one and at most 1e10 (a bound far above any run that finishes).
    const double steps = s.simulation.duration_s / s.simulation.step_s;
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", steps);
    if (!(steps >= 1.0 - 1e-9) || steps > 1e10)
      errors.push_back(diagnostic(at(sim, "step_s").origin, "simulation.step_s",
                                  std::string("duration_s / step_s = ") + text + " steps: a run is 1 to 1e10 steps"));
    else if (std::fabs(steps - std::round(steps)) > 1e-6 * steps)
      errors.push_back(diagnostic(at(sim, "duration_s").origin, "simulation.duration_s",
                                  std::string("must be a whole number of simulation.step_s steps (") + text +
                                      " steps)"));
  }
}

namespace {

// A schema key's default, read as the scenario's own YAML reads a value (the project's parser, not a second one).
Node schemaDefault(std::initializer_list<const char*> path) {
  const Field* f = &scenarioSchema();
  for (const char* key : path) {
    const auto it = std::find_if(f->children.begin(), f->children.end(), [&](const Field& c) { return c.key == key; });
    if (it == f->children.end()) throw std::logic_error(std::string("schema: no key ") + key);
    f = &*it;
  }
  return parseYaml("v: " + f->default_yaml, "<schema default>");
}
// Whether `key` of `section` was written in the file with a value other than its schema default (at `path`): a default
// is no second source, since a run's scenario.yaml lists every key with its value and must load again (ccsim run
// RUN/scenario.yaml, ccsim render RUN).
bool givenOtherThanDefault(const Node& section, const char* key, std::initializer_list<const char*> path) {
  const Node& n = at(section, key);
  if (n.origin.line <= 0) return false;
  const Node d = schemaDefault(path);
  return n.isSeq() ? numbers(section, key) != numbers(d, "v") : number(section, key) != number(d, "v");
}

// system.spatial.urdf.file given: the URDF replaces base_inertia_kgm2, wheels and links (and gives the base's mass), and the
// EE offset is read in urdf.ee_link's frame. A scenario that also lists wheels or links, or a base inertia other than
// the default, is refused (one source).
std::optional<double> buildUrdfChaser(const Node& sys, Scenario& s, Errors& errors) {
  const Node& sp = at(sys, "spatial");
  const Node& urdf = at(sp, "urdf");
  const Node* file = urdf.find("file");
  if (file == nullptr || s.system.dimension != "spatial") return std::nullopt;  // a planar system is not read from it
  const std::size_t before = errors.size();
  for (const char* key : {"wheels", "links"})
    if (!at(sp, key).items.empty())
      errors.push_back(diagnostic(at(sp, key).origin, std::string("system.spatial.") + key,
                                  "given by system.spatial.urdf.file: list the chaser in one place"));
  if (givenOtherThanDefault(sp, "base_inertia_kgm2", {"system", "spatial", "base_inertia_kgm2"}))
    errors.push_back(diagnostic(at(sp, "base_inertia_kgm2").origin, "system.spatial.base_inertia_kgm2",
                                "given by system.spatial.urdf.file: list the chaser in one place"));
  if (urdf.find("ee_link") == nullptr) {
    errors.push_back(diagnostic(file->origin, "system.spatial.urdf.ee_link",
                                "missing required key with urdf.file (the link that carries the EE)"));
    return std::nullopt;
  }
  auto& ss = s.system.spatial;
  build::UrdfRequest rq{text(urdf, "file"), {}, {}, text(urdf, "ee_link"), at(urdf, "ee_link").origin,
                        ss.ee_position_m, ss.ee_rpy_rad, file->origin};
  for (const auto& w : at(urdf, "wheels").items) {
    rq.wheels.push_back(w.scalar);
    rq.wheel_where.push_back(w.origin);
  }
  const build::UrdfChaser c = build::readUrdfChaser(rq, errors);
  if (errors.size() != before) return std::nullopt;  // the URDF's or the scenario's problems: nothing taken
  ss.base_inertia_kgm2 = c.base_inertia_kgm2;
  ss.wheels = c.wheels;
  ss.links = c.links;
  ss.ee_position_m = c.ee_position_m;
  ss.ee_rpy_rad = c.ee_rpy_rad;
  ss.urdf_file = rq.file;
  ss.visuals = c.visuals;
  return c.base_mass_kg;
}

std::optional<double> buildSpatial(const Node& sys, Scenario& s, Errors& errors) {
  const Node& sp = at(sys, "spatial");
  auto v6 = [&](const Node& n, const std::string& key) {
    auto v = numbers(n, key);
    return Vec6{v.at(0), v.at(1), v.at(2), v.at(3), v.at(4), v.at(5)};
  };
  auto& ss = s.system.spatial;
  ss.base_inertia_kgm2 = v6(sp, "base_inertia_kgm2");
  for (const auto& w : at(sp, "wheels").items)
    ss.wheels.push_back(SpatialWheel{vec3(w, "axis"), vec3(w, "position_m"), number(w, "mass_kg"),
                                     number(w, "spin_inertia_kgm2"), number(w, "transverse_inertia_kgm2"),
                                     number(w, "max_torque_Nm"), number(w, "max_momentum_Nms")});
  for (const auto& l : at(sp, "links").items) {
    const Vec3 rpy = vec3(l, "joint_rpy_deg");
    ss.links.push_back(SpatialLink{vec3(l, "joint_position_m"),
                                   {rpy[0] * kDegToRad, rpy[1] * kDegToRad, rpy[2] * kDegToRad},
                                   vec3(l, "axis"), vec3(l, "com_m"), number(l, "mass_kg"), v6(l, "inertia_kgm2"),
                                   number(l, "max_torque_Nm")});
  }
  ss.ee_position_m = vec3(sp, "ee_position_m");
  const Vec3 ee_rpy = vec3(sp, "ee_rpy_deg");
  ss.ee_rpy_rad = {ee_rpy[0] * kDegToRad, ee_rpy[1] * kDegToRad, ee_rpy[2] * kDegToRad};
  const std::optional<double> urdf_base_mass_kg = buildUrdfChaser(sys, s, errors);
  // A URDF that could not be taken has been reported: the checks below would only repeat it.
  if (at(sp, "urdf").find("file") != nullptr && !urdf_base_mass_kg) return std::nullopt;
  const Node& init = at(sp, "initial");
  const Vec3 base_rpy = vec3(init, "base_rpy_deg"), base_w = vec3(init, "base_angular_velocity_dps");
  ss.initial = SpatialInitial{vec3(init, "base_position_m"),
                              {base_rpy[0] * kDegToRad, base_rpy[1] * kDegToRad, base_rpy[2] * kDegToRad},
                              vec3(init, "base_velocity_mps"),
                              {base_w[0] * kDegToRad, base_w[1] * kDegToRad, base_w[2] * kDegToRad},
                              numbers(init, "wheel_rates_dps", kDegToRad), numbers(init, "joint_angles_deg", kDegToRad),
                              numbers(init, "joint_rates_dps", kDegToRad)};
  for (const auto& [key, got, want] : {std::tuple{"wheel_rates_dps", ss.initial.wheel_rates_radps.size(), ss.wheels.size()},
                                       std::tuple{"joint_angles_deg", ss.initial.joint_angles_rad.size(), ss.links.size()},
                                       std::tuple{"joint_rates_dps", ss.initial.joint_rates_radps.size(), ss.links.size()}})
    if (got != 0 && got != want)
      errors.push_back(diagnostic(at(init, key).origin, std::string("system.spatial.initial.") + key,
                                  "expected one entry per " + std::string(key[0] == 'w' ? "wheel" : "link") + " (" +
                                      std::to_string(want) + ") or none, got " + std::to_string(got)));
  const Node& tg = at(sp, "target");
  const Vec3 t_rpy = vec3(tg, "rpy_deg"), t_w = vec3(tg, "angular_velocity_dps");
  ss.target = SpatialTarget{flag(tg, "enabled"), number(tg, "mass_kg"), v6(tg, "inertia_kgm2"), vec3(tg, "size_m"),
                            vec3(tg, "position_m"),
                            {t_rpy[0] * kDegToRad, t_rpy[1] * kDegToRad, t_rpy[2] * kDegToRad},
                            vec3(tg, "velocity_mps"), {t_w[0] * kDegToRad, t_w[1] * kDegToRad, t_w[2] * kDegToRad},
                            vec3(tg, "fixture_point_m"), vec3(tg, "fixture_normal")};
  if (s.system.dimension == "spatial" && ss.links.empty())
    errors.push_back(diagnostic(at(sp, "links").origin, "system.spatial.links",
                                "a spatial system needs at least one link"));
  if (s.system.dimension == "spatial") {
    // An inertia tensor [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] must be positive definite (Sylvester: leading minors > 0);
    // an axis must have a direction.
    auto positiveDefinite = [](const Vec6& I) {
      const double m1 = I[0], m2 = I[0] * I[1] - I[3] * I[3];
      const double m3 = I[0] * (I[1] * I[2] - I[5] * I[5]) - I[3] * (I[3] * I[2] - I[5] * I[4]) +
                        I[4] * (I[3] * I[5] - I[1] * I[4]);
      return m1 > 0 && m2 > 0 && m3 > 0;
    };
    auto norm = [](const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
    if (ss.target.enabled && !positiveDefinite(ss.target.inertia_kgm2))
      errors.push_back(diagnostic(at(tg, "inertia_kgm2").origin, "system.spatial.target.inertia_kgm2",
                                  "the inertia tensor must be positive definite"));
    if (ss.target.enabled && !(norm(ss.target.fixture_normal) > 1e-12))
      errors.push_back(diagnostic(at(tg, "fixture_normal").origin, "system.spatial.target.fixture_normal",
                                  "the fixture's normal has no direction"));
    if (urdf_base_mass_kg == std::nullopt && !positiveDefinite(ss.base_inertia_kgm2))  // a URDF's: checked there
      errors.push_back(diagnostic(at(sp, "base_inertia_kgm2").origin, "system.spatial.base_inertia_kgm2",
                                  "the inertia tensor must be positive definite"));
    const auto& links = at(sp, "links").items;
    for (std::size_t i = 0; i < links.size() && i < ss.links.size(); ++i) {
      const std::string where = "system.spatial.links." + std::to_string(i);  // 0-based, as --set and the validator
      if (!positiveDefinite(ss.links[i].inertia_kgm2))
        errors.push_back(diagnostic(at(links[i], "inertia_kgm2").origin, where + ".inertia_kgm2",
                                    "the inertia tensor must be positive definite"));
      if (!(norm(ss.links[i].axis) > 1e-12))
        errors.push_back(diagnostic(at(links[i], "axis").origin, where + ".axis", "the joint axis has no direction"));
    }
    const auto& wheels = at(sp, "wheels").items;
    for (std::size_t i = 0; i < wheels.size() && i < ss.wheels.size(); ++i)
      if (!(norm(ss.wheels[i].axis) > 1e-12))
        errors.push_back(diagnostic(at(wheels[i], "axis").origin,
                                    "system.spatial.wheels." + std::to_string(i) + ".axis",
                                    "the spin axis has no direction"));
  }
  return urdf_base_mass_kg;
}

void buildArm(const Node& sys, Scenario& s, Errors& errors) {
  const Node& arm = at(sys, "arm");
  s.system.arm.mount_m = vec2(arm, "mount_m");
  for (const auto& l : at(arm, "links").items)
    s.system.arm.links.push_back(Link{number(l, "mass_kg"), number(l, "inertia_kgm2"), number(l, "joint_to_com_m"),
                                      number(l, "com_to_next_m"), number(l, "width_m"), number(l, "max_torque_Nm")});
  const Node& brakes = at(arm, "brakes");
  s.system.arm.brakes = JointBrakes{flag(brakes, "enabled"), number(brakes, "holding_torque_Nm"),
                                    number(brakes, "engage_time_s")};
  s.system.arm.initial_angles_rad = numbers(arm, "initial_angles_deg", kDegToRad);
  onePerLink(s, arm, "initial_angles_deg", "system.arm.initial_angles_deg", s.system.arm.initial_angles_rad.size(), errors);
}

void buildTarget(const Node& sys, Scenario& s, Errors& errors) {
  const Node& target = at(sys, "target");
  s.system.target = Target{number(target, "mass_kg"), number(target, "inertia_kgm2"), vec2(target, "size_m"),
                           vec2(target, "position_m"), number(target, "angle_deg") * kDegToRad,
                           vec2(target, "velocity_mps"), number(target, "angular_velocity_dps") * kDegToRad};
  auto& tg = s.system.target;
  tg.contact_point_m = target.find("contact_point_m") ? vec2(target, "contact_point_m") : Vec2{0, -tg.size_m[1] / 2};
  tg.contact_normal = vec2(target, "contact_normal");
  const double n_len = std::hypot(tg.contact_normal[0], tg.contact_normal[1]);
  if (std::fabs(n_len - 1.0) > 1e-9)
    errors.push_back(diagnostic(at(target, "contact_normal").origin, "system.target.contact_normal",
                                "must be a unit vector, has length " + std::to_string(n_len)));
  const Node& contact = at(sys, "contact");
  s.system.contact = Contact{number(contact, "stiffness_Npm"), number(contact, "damping_Nspm"), number(contact, "friction")};
  const Node& panel = at(sys, "panel");
  s.system.panel = Panel{flag(panel, "enabled"), number(panel, "youngs_modulus_Pa"), number(panel, "density_kgpm3"),
                         number(panel, "length_m"), number(panel, "thickness_m"), number(panel, "height_m"),
                         integer(panel, "bays"), number(panel, "chord_spacing_m"), vec2(panel, "mount_m"),
                         number(panel, "direction_deg") * kDegToRad, number(panel, "initial_tip_velocity_mps")};
  const Node& grip = at(sys, "gripper");
  s.system.gripper = Gripper{flag(grip, "enabled"), number(grip, "closing_time_s"), number(grip, "capture_radius_m"),
                             number(grip, "capture_angle_deg") * kDegToRad};
  s.system.actuators = Actuators{flag(at(sys, "actuators"), "limits")};
  const Node& slosh = at(sys, "slosh");
  s.system.slosh = Slosh{flag(slosh, "enabled"), number(slosh, "mass_kg"), number(slosh, "stiffness_Npm"),
                         number(slosh, "damping_Nspm"), flag(slosh, "included_in_base_mass"),
                         vec2(slosh, "initial_displacement_m")};
  if (s.system.slosh.enabled && s.system.slosh.included_in_base_mass &&
      !(s.system.slosh.mass_kg < s.system.base.mass_kg))
    errors.push_back(diagnostic(at(slosh, "mass_kg").origin, "system.slosh.mass_kg",
                                "must be less than system.base.mass_kg when included_in_base_mass is true"));
}

// system.spatial.panel, and what the spatial truss needs of system.panel's plate (checked for a spatial system with the
// panel on): an axis and a normal normal to it, a plate no thicker than wide, its centre nodes inside its width and
// far enough apart, bays short enough (panel_truss_limits.hpp); the planar panel's placement keys are not used there,
// so a value other than their default is refused (one source).
void buildSpatialPanel(const Node& sys, Scenario& s, Errors& errors) {
  const Node& sp = at(at(sys, "spatial"), "panel");
  s.system.spatial.panel = SpatialPanel{vec3(sp, "mount_m"), vec3(sp, "axis"), vec3(sp, "normal"),
                                        number(sp, "poisson_ratio"), number(sp, "initial_edgewise_tip_velocity_mps"),
                                        number(sp, "initial_tip_twist_rate_dps") * kDegToRad};
  if (s.system.dimension != "spatial" || !s.system.panel.enabled) return;
  const auto& p = s.system.spatial.panel;
  const auto& plate = s.system.panel;
  const Node& pn = at(sys, "panel");
  auto fail = [&](const Node& n, const std::string& key, const std::string& why) {
    errors.push_back(diagnostic(n.origin, key, why));
  };
  auto norm = [](const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
  if (!(norm(p.axis) > 1e-12))
    fail(at(sp, "axis"), "system.spatial.panel.axis", "the axis has no direction");
  else if (!(norm(p.normal) > 1e-12))
    fail(at(sp, "normal"), "system.spatial.panel.normal", "the normal has no direction");
  else if (std::fabs(p.axis[0] * p.normal[0] + p.axis[1] * p.normal[1] + p.axis[2] * p.normal[2]) >
           1e-9 * norm(p.axis) * norm(p.normal))
    fail(at(sp, "normal"), "system.spatial.panel.normal", "must be normal to system.spatial.panel.axis");
  if (givenOtherThanDefault(pn, "mount_m", {"system", "panel", "mount_m"}))
    fail(at(pn, "mount_m"), "system.panel.mount_m", "a spatial panel is placed by system.spatial.panel.mount_m");
  if (givenOtherThanDefault(pn, "direction_deg", {"system", "panel", "direction_deg"}))
    fail(at(pn, "direction_deg"), "system.panel.direction_deg",
         "a spatial panel is turned by system.spatial.panel.axis and normal");
  if (!(plate.thickness_m <= plate.height_m)) {
    fail(at(pn, "thickness_m"), "system.panel.thickness_m",
         "a spatial panel's thickness must not exceed its height (a plate bending across W)");
    return;  // the truss's limits below assume it
  }
  const double d_min = smallestSpatialTrussSpacing_m(plate.thickness_m, plate.height_m);
  if (!(plate.chord_spacing_m < plate.height_m / 2) || !(plate.chord_spacing_m > d_min)) {
    fail(at(pn, "chord_spacing_m"), "system.panel.chord_spacing_m",
         "a spatial panel's chord spacing must lie between " + std::to_string(d_min) + " m (its truss's torsion "
         "diagonals would shear it more stiffly than the plate) and half its height, " +
             std::to_string(plate.height_m / 2) + " m");
    return;
  }
  const double bay_max = longestSpatialTrussBay_m(plate.youngs_modulus_Pa, p.poisson_ratio, plate.thickness_m,
                                                  plate.height_m, plate.chord_spacing_m);
  if (!(plate.length_m / plate.bays < bay_max))
    fail(at(pn, "bays"), "system.panel.bays",
         "a spatial panel of this plate needs more than " + std::to_string(static_cast<int>(plate.length_m / bay_max)) +
             " bays (its truss's torsion diagonals would bend longer bays more stiffly than the plate)");
}

}  // namespace

void buildSystem(const Node& root, Scenario& s, Errors& errors) {
  const Node& sys = at(root, "system");
  s.system.dimension = text(sys, "dimension");
  const std::optional<double> urdf_base_mass_kg = buildSpatial(sys, s, errors);
  const Node& base = at(sys, "base");
  s.system.base = Base{number(base, "mass_kg"), number(base, "inertia_kgm2"), vec2(base, "size_m"),
                       vec2(base, "position_m"), number(base, "angle_deg") * kDegToRad,
                       vec2(base, "velocity_mps"), number(base, "angular_velocity_dps") * kDegToRad};
  if (urdf_base_mass_kg) s.system.base.mass_kg = *urdf_base_mass_kg;
  for (const auto& w : at(sys, "wheels").items)
    s.system.wheels.push_back(
        Wheel{number(w, "inertia_kgm2"), number(w, "mass_kg"), number(w, "initial_rate_dps") * kDegToRad,
              number(w, "max_torque_Nm"), number(w, "max_momentum_Nms")});
  buildArm(sys, s, errors);
  buildTarget(sys, s, errors);
  buildSpatialPanel(sys, s, errors);
}

}  // namespace ccsim::scenario::build
