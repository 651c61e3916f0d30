#include "ccsim/inspect/inspect.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <cstdio>
#include <sstream>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/files.hpp"
#include "ccsim/scenario/tree.hpp"

namespace ccsim::inspect {
namespace {

using scenario::diagnostic;
using scenario::Node;
using scenario::ScenarioError;

// Reads numbers out of the state file, collecting every problem with its place.
class StateReader {
 public:
  explicit StateReader(const Node& root) : root_(root) {}
  std::vector<std::string> errors;

  const Node* section(const std::string& key) {
    const Node* n = root_.find(key);
    if (n == nullptr || !n->isMap()) {
      errors.push_back(diagnostic(n ? n->origin : root_.origin, key, n ? "expected a map" : "missing required key"));
      return nullptr;
    }
    return n;
  }

  std::vector<double> numbers(const Node* parent, const std::string& path, const std::string& key, std::size_t n) {
    std::vector<double> out(n, 0.0);
    if (parent == nullptr) return out;
    const Node* v = parent->find(key);
    const std::string where = path + "." + key;
    if (v == nullptr) {
      errors.push_back(diagnostic(parent->origin, where, "missing required key"));
      return out;
    }
    if (n == 1 && v->isScalar()) {
      out[0] = number(*v, where);
      return out;
    }
    if (!v->isSeq() || v->items.size() != n) {
      errors.push_back(diagnostic(v->origin, where, "expected " + std::to_string(n) + (n == 1 ? " number" : " numbers")));
      return out;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = number(v->items[i], where + "." + std::to_string(i));
    return out;
  }

 private:
  const Node& root_;
  double number(const Node& v, const std::string& where) {
    double x = 0;
    std::istringstream in(v.scalar);
    if (!v.isScalar() || !(in >> x) || !(in >> std::ws).eof() || !std::isfinite(x)) {
      errors.push_back(diagnostic(v.origin, where, "expected a finite number"));
      return 0;
    }
    return x;
  }
};

void emitNumber(std::ostringstream& o, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  o << buf;
}

void emitVector(std::ostringstream& o, const Eigen::VectorXd& v) {
  o << '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) o << ", ";
    emitNumber(o, v(i));
  }
  o << ']';
}

void emitMatrix(std::ostringstream& o, const Eigen::MatrixXd& m) {
  o << '[';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    o << (r ? ",\n    " : "\n    ");
    emitVector(o, m.row(r).transpose());
  }
  o << "\n  ]";
}

std::string names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
  return s + "]";
}

}  // namespace

// The state file is read whole: only a regular file of at most kMaxStateBytes (a state is a few hundred bytes;
// /dev/zero or a FIFO would otherwise be read for ever).
constexpr std::uintmax_t kMaxStateBytes = 1 << 20;

void checkStateFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() != fs::file_type::regular)
    throw ScenarioError({path + ": --state: " + scenario::describeFile(path, st) + ", expected a regular JSON file"});
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxStateBytes)
    throw ScenarioError({path + ": --state: " + (ec ? ec.message() : std::to_string(size) + " bytes, more than the " +
                                                                        std::to_string(kMaxStateBytes) + " a state may have")});
}

// Every number of the output must be finite (JSON has no NaN or infinity): a state whose values overflow the
// dynamics is an error naming the entry, not "-nan" in the output.
void checkFinite(const std::string& path, const char* name, const Eigen::MatrixXd& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(m(r, c)))  // 1-based, as in every message; a vector has one index
        throw ScenarioError({path + ": " + name + "[" + std::to_string(r + 1) +
                             (m.cols() > 1 ? "][" + std::to_string(c + 1) : std::string()) +
                             "] is not finite at this state (its values overflow the dynamics)"});
}

namespace {

// The state file's values for the model's coordinates, checked (every problem, then one ScenarioError).
model::State readState(const std::string& state_path, const model::Model& m) {
  const std::size_t nw = static_cast<std::size_t>(m.nWheels()), nj = static_cast<std::size_t>(m.nJoints());
  const bool spatial = m.dimension() == model::Dimension::Spatial;
  const Node root = scenario::parseYamlFile(state_path);
  StateReader r(root);
  const auto n_lin = static_cast<std::size_t>(m.nLinear()), n_ang = static_cast<std::size_t>(m.nAngular());
  const Node* base = r.section("base");
  const Node* wheels = nw > 0 ? r.section("wheels") : nullptr;
  const Node* joints = r.section("joints");
  const auto p = r.numbers(base, "base", "position", n_lin);
  const auto orient = r.numbers(base, "base", spatial ? "quaternion" : "angle", spatial ? 4 : 1);
  const auto v = r.numbers(base, "base", "velocity", n_lin);
  const auto w = r.numbers(base, "base", "angular_velocity", n_ang);
  const auto q_rw = r.numbers(wheels, "wheels", "angle", nw);
  const auto qd_rw = r.numbers(wheels, "wheels", "rate", nw);
  const auto q = r.numbers(joints, "joints", "angle", nj);
  const auto qd = r.numbers(joints, "joints", "rate", nj);
  if (spatial && base != nullptr) {
    const double norm = std::sqrt(orient[0] * orient[0] + orient[1] * orient[1] + orient[2] * orient[2] +
                                  orient[3] * orient[3]);
    if (std::fabs(norm - 1.0) > 1e-9)
      r.errors.push_back(diagnostic(base->find("quaternion") ? base->find("quaternion")->origin : base->origin,
                                    "base.quaternion", "must be a unit quaternion [w, x, y, z], has norm " +
                                                           std::to_string(norm)));
  }
  if (!r.errors.empty()) throw ScenarioError(r.errors);

  auto vec = [](const std::vector<double>& x) {
    return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())).eval();
  };
  model::State st;
  if (spatial) {
    st.p_WB = Eigen::Vector3d(p[0], p[1], p[2]);
    st.q_WB = Eigen::Quaterniond(orient[0], orient[1], orient[2], orient[3]);
    st.v_WB = Eigen::Vector3d(v[0], v[1], v[2]);
    st.omega_W = Eigen::Vector3d(w[0], w[1], w[2]);
    st.q_rw = vec(q_rw);
    st.qd_rw = vec(qd_rw);
    st.q = vec(q);
    st.qd = vec(qd);
  } else {
    st = model::State::planar(p[0], p[1], orient[0], v[0], v[1], w[0], vec(q_rw), vec(qd_rw), vec(q), vec(qd));
  }
  return st;
}

// The names of the coordinates each vector and matrix is ordered by.
struct Ordering {
  std::vector<std::string> vq, act, task, vcont, force;
};

Ordering ordering(const model::Model& m) {
  const std::size_t nw = static_cast<std::size_t>(m.nWheels()), nj = static_cast<std::size_t>(m.nJoints());
  const bool spatial = m.dimension() == model::Dimension::Spatial;
  Ordering n;
  n.vq = {"v_b.x", "v_b.y", "omega_b.z"};
  n.task = {"v_e.x", "v_e.y", "omega_e.z"};
  n.vcont = {"theta_b_dot", "v_e.x", "v_e.y", "theta_e_dot"};
  n.force = {"f.x", "f.y", "n.z"};
  if (spatial) {
    n.vq = {"v_b.x", "v_b.y", "v_b.z", "omega_b.x", "omega_b.y", "omega_b.z"};
    n.task = {"v_e.x", "v_e.y", "v_e.z", "omega_e.x", "omega_e.y", "omega_e.z"};
    // ZYX Euler angles ordered [phi (x), theta (y), psi (z)] (docs/model.md).
    n.vcont = {"phi_b_dot", "theta_b_dot", "psi_b_dot", "v_e.x", "v_e.y", "v_e.z", "phi_e_dot", "theta_e_dot", "psi_e_dot"};
    n.force = {"f.x", "f.y", "f.z", "n.x", "n.y", "n.z"};
  }
  for (std::size_t i = 1; i <= nw; ++i) {
    n.vq.push_back("q_rw" + std::to_string(i) + "_dot");
    n.act.push_back("tau_rw" + std::to_string(i));
  }
  for (std::size_t i = 1; i <= nj; ++i) {
    n.vq.push_back("q" + std::to_string(i) + "_dot");
    n.act.push_back("tau" + std::to_string(i));
  }
  return n;
}

}  // namespace

std::string inspectState(const scenario::Scenario& s, const std::string& state_path) {
  checkStateFile(state_path);
  const model::Model m = model::Model::build(model::describe(s.system));
  const bool spatial = m.dimension() == model::Dimension::Spatial;
  const model::State st = readState(state_path, m);
  model::Data d(m);
  // The reduced form needs at least as many joints as EE task coordinates (6 in space): a 3-joint arm
  // described spatially has joint-space dynamics only.
  const bool reduced = m.nJoints() >= m.nTask();
  if (reduced)
    model::computeReduced(m, d, st);
  else
    model::computeDynamics(m, d, st);

  checkFinite(state_path, "ee_position", d.p_WE);
  checkFinite(state_path, "M_q", d.M_q);
  checkFinite(state_path, "c_q", d.c_q);
  checkFinite(state_path, "J_e", d.J_e);
  if (reduced) {
    checkFinite(state_path, "M_bar_star", d.M_bar_star);
    checkFinite(state_path, "c_bar_star", d.c_bar_star);
    checkFinite(state_path, "Jc_bar_star_T", d.Jc_bar_star_T);
    checkFinite(state_path, "Je_bar_star_T", d.Je_bar_star_T);
  }
  const Ordering n = ordering(m);
  std::ostringstream o;
  o << "{\n";
  o << "  \"system\": \"" << (spatial ? "spatial" : "planar") << "\",\n";
  o << "  \"units\": \"SI: m, kg, s, rad; world frame; base velocity of the CoM; joint rates relative\",\n";
  o << "  \"ordering\": {\n    \"v_q\": " << names(n.vq) << ",\n    \"v_bar_cont\": " << names(n.vcont)
    << ",\n    \"Q_c\": " << names(n.act) << ",\n    \"F_ext\": " << names(n.force) << ",\n    \"task\": " << names(n.task)
    << "\n  },\n";
  o << "  \"F_ext_convention\": \"force and moment applied ON the end effector, world frame (eq. 6)\",\n";
  o << "  \"ee_position\": ";
  emitVector(o, spatial ? Eigen::VectorXd(d.p_WE) : Eigen::VectorXd(d.p_WE.head<2>()));
  auto field = [&o](const char* name) -> std::ostringstream& {
    o << ",\n  \"" << name << "\": ";
    return o;
  };
  if (spatial) {
    const Eigen::Quaterniond q_WE(d.T_WE.rotation());
    emitVector(field("ee_quaternion"), Eigen::Vector4d(q_WE.w(), q_WE.x(), q_WE.y(), q_WE.z()));
  } else {
    emitNumber(field("ee_angle"), d.ee_angle_rad);
  }
  emitMatrix(field("M_q"), d.M_q);
  emitVector(field("c_q"), d.c_q);
  emitMatrix(field("J_e"), d.J_e);
  if (reduced) {
    emitMatrix(field("M_bar_star"), d.M_bar_star);
    emitVector(field("c_bar_star"), d.c_bar_star);
    emitMatrix(field("Jc_bar_star_T"), d.Jc_bar_star_T);
    emitMatrix(field("Je_bar_star_T"), d.Je_bar_star_T);
  } else {
    for (const char* name : {"M_bar_star", "c_bar_star", "Jc_bar_star_T", "Je_bar_star_T"}) field(name) << "null";
    field("reduced_note") << "\"the reduced form needs at least " << m.nTask()
                          << " joints (the EE task coordinates); this arm has " << m.nJoints() << "\"";
  }
  o << "\n}\n";
  return o.str();
}

}  // namespace ccsim::inspect
