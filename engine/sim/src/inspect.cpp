#include "ccsim/sim/inspect.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/tree.hpp"

namespace ccsim::sim {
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

std::string inspectState(const scenario::Scenario& s, const std::string& state_path) {
  const Node root = scenario::parseYamlFile(state_path);
  const model::Model m = model::Model::build(model::describe(s.system));
  const std::size_t nw = static_cast<std::size_t>(m.nWheels()), nj = static_cast<std::size_t>(m.nJoints());
  StateReader r(root);
  const Node* base = r.section("base");
  const Node* wheels = nw > 0 ? r.section("wheels") : nullptr;
  const Node* joints = r.section("joints");
  const auto p = r.numbers(base, "base", "position", 2);
  const auto th = r.numbers(base, "base", "angle", 1);
  const auto v = r.numbers(base, "base", "velocity", 2);
  const auto w = r.numbers(base, "base", "angular_velocity", 1);
  const auto q_rw = r.numbers(wheels, "wheels", "angle", nw);
  const auto qd_rw = r.numbers(wheels, "wheels", "rate", nw);
  const auto q = r.numbers(joints, "joints", "angle", nj);
  const auto qd = r.numbers(joints, "joints", "rate", nj);
  if (!r.errors.empty()) throw ScenarioError(r.errors);

  auto vec = [](const std::vector<double>& x) {
    return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())).eval();
  };
  const model::State st = model::State::planar(p[0], p[1], th[0], v[0], v[1], w[0], vec(q_rw), vec(qd_rw), vec(q), vec(qd));
  model::Data d(m);
  model::computeReduced(m, d, st);

  std::vector<std::string> vq = {"v_b.x", "v_b.y", "omega_b.z"};
  std::vector<std::string> act, vcont = {"theta_b_dot", "v_e.x", "v_e.y", "theta_e_dot"}, task = {"x", "y", "theta"};
  for (std::size_t i = 1; i <= nw; ++i) {
    vq.push_back("q_rw" + std::to_string(i) + "_dot");
    act.push_back("tau_rw" + std::to_string(i));
  }
  for (std::size_t i = 1; i <= nj; ++i) {
    vq.push_back("q" + std::to_string(i) + "_dot");
    act.push_back("tau" + std::to_string(i));
  }
  std::ostringstream o;
  o << "{\n";
  o << "  \"system\": \"planar\",\n";
  o << "  \"units\": \"SI: m, kg, s, rad; world frame; base velocity of the CoM; joint rates relative\",\n";
  o << "  \"ordering\": {\n    \"v_q\": " << names(vq) << ",\n    \"v_bar_cont\": " << names(vcont)
    << ",\n    \"Q_c\": " << names(act) << ",\n    \"F_ext\": [\"f.x\", \"f.y\", \"n.z\"],\n    \"task\": "
    << names({"v_e.x", "v_e.y", "omega_e.z"}) << "\n  },\n";
  o << "  \"F_ext_convention\": \"force and moment applied ON the end effector, world frame (eq. 6)\",\n";
  o << "  \"ee_position\": ";
  emitVector(o, d.p_WE.head<2>());
  o << ",\n  \"ee_angle\": ";
  emitNumber(o, d.ee_angle_rad);
  (void)task;
  o << ",\n  \"M_q\": ";
  emitMatrix(o, d.M_q);
  o << ",\n  \"c_q\": ";
  emitVector(o, d.c_q);
  o << ",\n  \"J_e\": ";
  emitMatrix(o, d.J_e);
  o << ",\n  \"M_bar_star\": ";
  emitMatrix(o, d.M_bar_star);
  o << ",\n  \"c_bar_star\": ";
  emitVector(o, d.c_bar_star);
  o << ",\n  \"Jc_bar_star_T\": ";
  emitMatrix(o, d.Jc_bar_star_T);
  o << ",\n  \"Je_bar_star_T\": ";
  emitMatrix(o, d.Je_bar_star_T);
  o << "\n}\n";
  return o.str();
}

}  // namespace ccsim::sim
