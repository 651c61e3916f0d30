// The spatial chaser from a URDF file: urdf.hpp.
#include "urdf.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace ccsim::scenario::build {
namespace {

constexpr const char* kKey = "system.spatial.urdf";

// 3x3 matrices, row major, and rigid transforms: the little algebra the merge needs (the scenario layer has no Eigen).
using Mat3 = std::array<double, 9>;
constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
Mat3 transpose(const Mat3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }
Vec3 rotate(const Mat3& a, const Vec3& v) {
  return {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
          a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
}
Vec3 plus(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Roll, pitch, yaw about x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll), URDF's and ccsim's convention.
Mat3 fromRpy(const Vec3& rpy) {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
          -sp,     cp * sr,                cp * cr};
}
Vec3 toRpy(const Mat3& r) {
  const double cos_pitch = std::hypot(r[0], r[3]), pitch = std::atan2(-r[6], cos_pitch);
  if (cos_pitch < 1e-12) return {0, pitch, std::atan2(-r[1], r[4])};  // pitch ±90°: roll and yaw turn alike; all yaw
  return {std::atan2(r[7], r[8]), pitch, std::atan2(r[3], r[0])};
}
Mat3 fromQuaternion(const urdf::Rotation& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

struct Frame {  // a child frame in its parent: p_parent = R p_child + t
  Mat3 R = kIdentity;
  Vec3 t{};
  Frame then(const Frame& inner) const { return {mul(R, inner.R), plus(rotate(R, inner.t), t)}; }
};
Frame fromPose(const urdf::Pose& p) {
  return {fromQuaternion(p.rotation), {p.position.x, p.position.y, p.position.z}};
}

// A rigid body being assembled from URDF links (a moving link and every link fixed to it), in the body's frame.
struct Body {
  double mass = 0;
  Vec3 moment{};         // Σ m c
  Mat3 inertia_o{};      // about the body frame's origin
  void add(double m, const Vec3& c, const Mat3& I_c) {  // c and I_c (about c) in the body frame
    mass += m;
    moment = plus(moment, scale(c, m));
    const double cc = dot(c, c);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) inertia_o[3 * i + j] += I_c[3 * i + j] + m * ((i == j ? cc : 0) - c[i] * c[j]);
  }
  Vec3 com() const { return mass > 0 ? scale(moment, 1 / mass) : Vec3{}; }
  Mat3 inertiaAboutCom() const {
    const Vec3 c = com();
    const double cc = dot(c, c);
    Mat3 I = inertia_o;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I[3 * i + j] -= mass * ((i == j ? cc : 0) - c[i] * c[j]);
    return I;
  }
};

Vec6 packed(const Mat3& I) { return {I[0], I[4], I[8], I[1], I[2], I[5]}; }

// The principal moments of a symmetric tensor, ascending (the closed form for 3x3: Smith, CACM 4(4), 1961).
std::array<double, 3> principalMoments(const Mat3& I) {
  const double p1 = I[1] * I[1] + I[2] * I[2] + I[5] * I[5];
  const double q = (I[0] + I[4] + I[8]) / 3;
  if (p1 == 0) {
    std::array<double, 3> d{I[0], I[4], I[8]};
    std::sort(d.begin(), d.end());
    return d;
  }
  const double p2 = (I[0] - q) * (I[0] - q) + (I[4] - q) * (I[4] - q) + (I[8] - q) * (I[8] - q) + 2 * p1;
  const double p = std::sqrt(p2 / 6);
  Mat3 B = I;
  for (int k : {0, 4, 8}) B[k] -= q;
  for (double& b : B) b /= p;
  const double det = B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
                     B[2] * (B[3] * B[7] - B[4] * B[6]);
  const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
  const double e3 = q + 2 * p * std::cos(phi), e1 = q + 2 * p * std::cos(phi + 2 * M_PI / 3);
  return {e1, 3 * q - e1 - e3, e3};
}

// What a rigid body's inertia must be: positive moments, none above the sum of the other two (to 1e-9 of the largest).
std::string inertiaProblem(const Mat3& I) {
  const auto e = principalMoments(I);
  if (!(e[0] > 0)) return "the inertia tensor must be positive definite";
  if (e[2] > (e[0] + e[1]) * (1 + 1e-9))
    return "the inertia tensor is not a body's (a principal moment exceeds the sum of the other two)";
  return {};
}

// urdfdom's own messages (it reports through console_bridge), collected while it parses instead of printed.
class Collect : public console_bridge::OutputHandler {
 public:
  std::vector<std::string> errors;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
};

class Reader {
 public:
  Reader(const UrdfRequest& request, std::vector<std::string>& errors) : rq_(request), errors_(errors) {}

  UrdfChaser read() {
    std::ifstream in(rq_.file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) return fail(rq_.where, "cannot read " + rq_.file);
    if (!indexLines(text.str())) return {};
    urdf::ModelInterfaceSharedPtr model;
    {
      Collect collect;
      struct Restore {  // console_bridge gets its handler back however parseURDF ends
        ~Restore() { console_bridge::restorePreviousOutputHandler(); }
      };
      console_bridge::useOutputHandler(&collect);
      {
        const Restore restore;
        model = urdf::parseURDF(text.str());
      }
      if (!model) {
        for (const auto& e : collect.errors) fail(lineOfMessage(e), "liburdfdom: " + e);
        if (collect.errors.empty()) fail(Origin{rq_.file, 1, 1}, "liburdfdom could not read the model");
        return {};
      }
    }
    return build(*model);
  }

 private:
  const UrdfRequest& rq_;
  std::vector<std::string>& errors_;
  std::map<std::string, Origin> link_line_, joint_line_;  // each element's start
  UrdfChaser out_;

  UrdfChaser fail(const Origin& where, const std::string& what) {
    errors_.push_back(diagnostic(where, kKey, what));
    return {};
  }
  Origin linkAt(const std::string& name) const {
    auto it = link_line_.find(name);
    return it == link_line_.end() ? Origin{rq_.file, 1, 1} : it->second;
  }
  Origin jointAt(const std::string& name) const {
    auto it = joint_line_.find(name);
    return it == joint_line_.end() ? Origin{rq_.file, 1, 1} : it->second;
  }
  // urdfdom names elements in brackets ("child link [x] of joint [j2] not found"): the line of the first joint it
  // names, else of the first link, else the file's first.
  Origin lineOfMessage(const std::string& e) const {
    std::optional<Origin> link;
    for (std::size_t a = e.find('['); a != std::string::npos; a = e.find('[', a + 1)) {
      const std::size_t b = e.find(']', a);
      if (b == std::string::npos) break;
      const std::string name = e.substr(a + 1, b - a - 1);
      if (joint_line_.count(name) != 0) return jointAt(name);
      if (!link && link_line_.count(name) != 0) link = linkAt(name);
    }
    return link ? *link : Origin{rq_.file, 1, 1};
  }

  // The XML itself, for its syntax errors and each element's line.
  bool indexLines(const std::string& text) {
    TiXmlDocument doc;
    doc.Parse(text.c_str());
    if (doc.Error()) {
      fail(Origin{rq_.file, doc.ErrorRow(), doc.ErrorCol()}, std::string("not XML: ") + doc.ErrorDesc());
      return false;
    }
    const TiXmlElement* robot = doc.FirstChildElement("robot");
    if (robot == nullptr) {
      fail(Origin{rq_.file, 1, 1}, "no <robot> element");
      return false;
    }
    for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      if (name == nullptr) continue;
      if (e->ValueStr() == "link") link_line_.emplace(name, Origin{rq_.file, e->Row(), e->Column()});
      if (e->ValueStr() == "joint") joint_line_.emplace(name, Origin{rq_.file, e->Row(), e->Column()});
    }
    return true;
  }

  // The link's inertial, into `body` through `in_body` (the link's frame in the body's); a link without one is a
  // massless frame.
  void addInertial(const urdf::Link& link, const Frame& in_body, Body& body) {
    if (!link.inertial) return;
    const urdf::Inertial& i = *link.inertial;
    const Mat3 I_inertial{i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz};
    const Frame inertial = in_body.then(fromPose(i.origin));
    const Mat3 I = mul(mul(inertial.R, I_inertial), transpose(inertial.R));
    if (!(i.mass > 0) || !std::isfinite(i.mass)) fail(linkAt(link.name), "link '" + link.name + "': mass must be > 0");
    else if (const std::string problem = inertiaProblem(I_inertial); !problem.empty())
      fail(linkAt(link.name), "link '" + link.name + "': " + problem);
    body.add(i.mass, inertial.t, I);
  }

  // The link's box, cylinder, sphere and mesh visuals, on the body being gathered (visual_body_: −1 the base, i link i; −2 a
  // wheel, whose visuals are not drawn), in that body's frame (the base's later shifted to its CoM).
  void addVisuals(const urdf::Link& link, const Frame& in_body) {
    if (visual_body_ < -1) return;
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      SpatialVisual out;
      out.body = visual_body_;
      const urdf::Geometry& g = *v->geometry;
      if (g.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(g);
        out.shape = "box";
        out.size_m = {b.dim.x, b.dim.y, b.dim.z};
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        out.shape = "cylinder";
        out.size_m = {2 * c.radius, 2 * c.radius, c.length};
      } else if (g.type == urdf::Geometry::SPHERE) {
        const auto& sp = static_cast<const urdf::Sphere&>(g);
        out.shape = "sphere";
        out.size_m = {2 * sp.radius, 2 * sp.radius, 2 * sp.radius};
      } else if (g.type == urdf::Geometry::MESH) {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        const std::string file = meshPath(mesh.filename, link.name);
        if (file.empty()) continue;  // package:// not found beside the URDF: the body is drawn from its mass properties
        out.shape = "mesh";
        out.mesh_file = file;
        out.size_m = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      } else {
        continue;
      }
      const Frame f = in_body.then(fromPose(v->origin));
      out.position_m = f.t;
      out.rpy_rad = toRpy(f.R);
      if (v->material) out.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
      out_.visuals.push_back(out);
    }
  }
  int visual_body_ = -1;

  // A mesh visual's file: absolute, relative to the URDF's folder, or file://; package://<package>/<path> is looked
  // for as <path> beside the URDF and one folder up (a ROS package's layout), and skipped when it is in neither (the
  // empty string). A path that names no file is an error at the link's line.
  std::string meshPath(const std::string& name, const std::string& link) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(rq_.file).parent_path();
    const std::string package = "package://", file_url = "file://";
    if (name.rfind(package, 0) == 0) {
      const std::string rest = name.substr(package.size());
      const std::size_t slash = rest.find('/');
      if (slash == std::string::npos) return "";
      std::error_code ec;  // a name the file system refuses (too long, …) is found nowhere, as a missing one
      for (const fs::path& candidate : {dir / rest.substr(slash + 1), dir.parent_path() / rest.substr(slash + 1)})
        if (fs::is_regular_file(candidate, ec)) return fs::weakly_canonical(candidate, ec).string();
      return "";
    }
    fs::path p = name.rfind(file_url, 0) == 0 ? fs::path(name.substr(file_url.size())) : fs::path(name);
    if (p.is_relative()) p = dir / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      fail(linkAt(link), "link '" + link + "': its visual mesh '" + name + "' is not a file (looked for " + p.string() + ")");
      return "";
    }
    return fs::weakly_canonical(p, ec).string();
  }

  struct Moving {  // a revolute or continuous joint leaving a body, with its frame in that body
    urdf::JointConstSharedPtr joint;
    Frame in_body;
  };

  // `link` and every link fixed below it into `body`; the moving joints found below are returned.
  std::vector<Moving> gather(const urdf::Link& link, const Frame& in_body, Body& body,
                             std::map<std::string, Frame>& frames) {
    frames[link.name] = in_body;
    addInertial(link, in_body, body);
    addVisuals(link, in_body);
    std::vector<Moving> moving;
    for (std::size_t k = 0; k < link.child_joints.size(); ++k) {
      const urdf::Joint& j = *link.child_joints[k];
      const Frame child = in_body.then(fromPose(j.parent_to_joint_origin_transform));
      if (j.type == urdf::Joint::FIXED) {
        const auto more = gather(*link.child_links[k], child, body, frames);
        moving.insert(moving.end(), more.begin(), more.end());
      } else if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
        if (j.mimic)
          fail(jointAt(j.name), "joint '" + j.name + "': a mimic joint cannot be built (ccsim drives each joint)");
        moving.push_back({link.child_joints[k], child});
      } else {
        fail(jointAt(j.name), "joint '" + j.name + "': ccsim builds revolute and continuous joints, and fixed ones "
                              "(merged into their parent), not " + typeName(j.type));
      }
    }
    return moving;
  }

  static std::string typeName(int type) {
    switch (type) {
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::FLOATING: return "floating";
      case urdf::Joint::PLANAR: return "planar";
      default: return "an unknown type";
    }
  }

  Vec3 unitAxis(const urdf::Joint& j, const Mat3& R) {
    const Vec3 a = rotate(R, {j.axis.x, j.axis.y, j.axis.z});
    const double n = std::sqrt(dot(a, a));
    if (!(n > 1e-12)) {
      fail(jointAt(j.name), "joint '" + j.name + "': the axis has no direction");
      return {0, 0, 1};
    }
    return scale(a, 1 / n);
  }

  // A wheel: the continuous joint's child and what is fixed to it, in the base's CoM frame.
  void addWheel(const Moving& m, const urdf::ModelInterface& model, const Vec3& base_com) {
    const urdf::Joint& j = *m.joint;
    Body wheel;
    std::map<std::string, Frame> frames;
    const int body_before = visual_body_;
    visual_body_ = -2;
    const auto below = gather(*model.getLink(j.child_link_name), Frame{}, wheel, frames);
    visual_body_ = body_before;
    for (const auto& b : below)
      fail(jointAt(b.joint->name), "joint '" + b.joint->name + "': a wheel carries no moving joint");
    if (!(wheel.mass > 0)) {
      fail(jointAt(j.name), "wheel '" + j.name + "': its link has no inertial");
      return;
    }
    // About the wheel's CoM, in base axes; its spin axis in base axes.
    const Mat3 I = mul(mul(m.in_body.R, wheel.inertiaAboutCom()), transpose(m.in_body.R));
    const Vec3 a = unitAxis(j, m.in_body.R);
    const double spin = dot(a, rotate(I, a));
    const double trace = I[0] + I[4] + I[8], transverse = (trace - spin) / 2;
    // Axisymmetric about the spin axis: I = spin a aᵀ + transverse (1 − a aᵀ), to 1e-6 of the trace (URDF files
    // commonly carry six significant digits).
    double residual = 0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double rotor = spin * a[r] * a[c] + transverse * ((r == c ? 1.0 : 0.0) - a[r] * a[c]);
        residual = std::max(residual, std::fabs(I[3 * r + c] - rotor));
      }
    if (residual > 1e-6 * trace)
      fail(jointAt(j.name), "wheel '" + j.name + "': its inertia is not symmetric about its spin axis (ccsim's "
                            "wheel is a rotor: spin and transverse inertia)");
    // The rotor spins about its joint's axis: its CoM must be on it (a rotor off its axis is no wheel of ccsim's).
    const Vec3 c = wheel.com(), axis = rotate(transpose(m.in_body.R), a);  // both in the joint's frame
    const Vec3 off = sub(c, scale(axis, dot(c, axis)));
    if (std::sqrt(dot(off, off)) > 1e-6)
      fail(jointAt(j.name), "wheel '" + j.name + "': its CoM is " + std::to_string(std::sqrt(dot(off, off))) +
                                " m off its spin axis (a rotor spins about an axis through its CoM)");
    const Vec3 com = plus(rotate(m.in_body.R, c), m.in_body.t);
    // The joint's <limit>: effort the drive's torque limit, velocity its speed limit (the momentum capacity spin · v).
    const double effort = j.limits ? j.limits->effort : 0, velocity = j.limits ? j.limits->velocity : 0;
    out_.wheels.push_back(SpatialWheel{a, sub(com, base_com), wheel.mass, spin, transverse, std::max(effort, 0.0),
                                       std::max(velocity, 0.0) * spin});
  }

  UrdfChaser build(const urdf::ModelInterface& model) {
    const urdf::LinkConstSharedPtr root = model.getRoot();
    for (std::size_t k = 0; k < rq_.wheels.size(); ++k) {
      const std::string& w = rq_.wheels[k];
      const Origin& named = k < rq_.wheel_where.size() ? rq_.wheel_where[k] : rq_.where;
      const urdf::JointConstSharedPtr j = model.getJoint(w);
      if (!j) fail(named, "wheels: no joint '" + w + "' in " + rq_.file);
      else if (j->type != urdf::Joint::CONTINUOUS)
        fail(jointAt(w), "joint '" + w + "': a wheel's joint must be continuous");
    }
    if (!model.getLink(rq_.ee_link)) fail(rq_.ee_where, "ee_link: no link '" + rq_.ee_link + "' in " + rq_.file);
    if (!errors_.empty()) return {};
    // The base: the root and everything fixed to it. ccsim's base frame is at the base's CoM, in the root's axes.
    Body base;
    std::map<std::string, Frame> frames;
    const std::vector<Moving> moving = gather(*root, Frame{}, base, frames);
    if (!(base.mass > 0)) return fail(linkAt(root->name), "the base (root link '" + root->name + "') has no mass");
    const Vec3 base_com = base.com();
    for (auto& v : out_.visuals) v.position_m = sub(v.position_m, base_com);  // into B, at the base's CoM
    out_.base_mass_kg = base.mass;
    out_.base_inertia_kgm2 = packed(base.inertiaAboutCom());
    if (const std::string problem = inertiaProblem(base.inertiaAboutCom()); !problem.empty())
      return fail(linkAt(root->name), "the base (root link '" + root->name + "' and what is fixed to it): " + problem);
    std::vector<Moving> arm;
    for (const auto& m : moving) {
      if (std::find(rq_.wheels.begin(), rq_.wheels.end(), m.joint->name) != rq_.wheels.end())
        addWheel(m, model, base_com);
      else
        arm.push_back(m);
    }
    for (const auto& w : rq_.wheels)
      if (frames.count(model.getJoint(w)->parent_link_name) == 0)
        fail(jointAt(w), "wheel '" + w + "': a wheel must be on the base (its parent link the root or fixed to it)");
    if (!errors_.empty()) return {};
    // The arm: one chain of moving joints from the base. Joint 1 is placed in the base frame (at the base's CoM),
    // every later joint in the previous link's frame (at its joint).
    const bool ee_on_base = frames.count(rq_.ee_link) != 0;
    long ee_on_link = -1;
    while (!arm.empty()) {
      if (arm.size() > 1)
        return fail(jointAt(arm[1].joint->name), "joint '" + arm[1].joint->name + "': the arm branches (joints '" +
                                                     arm[0].joint->name + "' and '" + arm[1].joint->name +
                                                     "' leave the same body); ccsim builds one serial chain");
      const Moving m = arm.front();
      const urdf::Joint& j = *m.joint;
      Body body;
      frames.clear();
      visual_body_ = static_cast<int>(out_.links.size());
      std::vector<Moving> below = gather(*model.getLink(j.child_link_name), Frame{}, body, frames);
      if (!(body.mass > 0)) return fail(jointAt(j.name), "joint '" + j.name + "': its link has no inertial");
      const Vec3 position = out_.links.empty() ? sub(m.in_body.t, base_com) : m.in_body.t;
      out_.links.push_back(SpatialLink{position, toRpy(m.in_body.R), unitAxis(j, kIdentity), body.com(), body.mass,
                                       packed(body.inertiaAboutCom()),
                                       j.limits ? std::max(j.limits->effort, 0.0) : 0.0});  // <limit effort>
      if (frames.count(rq_.ee_link) != 0) {
        const Frame ee = frames[rq_.ee_link].then(Frame{fromRpy(rq_.ee_rpy_rad), rq_.ee_position_m});
        out_.ee_position_m = ee.t;
        out_.ee_rpy_rad = toRpy(ee.R);
        ee_on_link = static_cast<long>(out_.links.size()) - 1;
      }
      for (const auto& b : below)
        if (std::find(rq_.wheels.begin(), rq_.wheels.end(), b.joint->name) != rq_.wheels.end())
          return fail(jointAt(b.joint->name), "wheel '" + b.joint->name + "': a wheel must be on the base");
      arm = std::move(below);
    }
    if (out_.links.empty()) return fail(linkAt(root->name), "no arm: no revolute or continuous joint leaves the base");
    if (ee_on_base || ee_on_link != static_cast<long>(out_.links.size()) - 1)
      return fail(linkAt(rq_.ee_link), "ee_link '" + rq_.ee_link + "' is not on the arm's last link (it must be that "
                                       "link or fixed to it)");
    return out_;
  }
};

}  // namespace

UrdfChaser readUrdfChaser(const UrdfRequest& request, std::vector<std::string>& errors) {
  std::vector<std::string> mine;  // the reader stops at its own problems, not at the scenario's
  Reader reader(request, mine);
  UrdfChaser c = reader.read();
  errors.insert(errors.end(), mine.begin(), mine.end());
  return c;
}

}  // namespace ccsim::scenario::build
